#include "pe_rrtstar/ompl/terrain_motion_validator.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"
#include "pe_rrtstar/ompl/planar_state_space.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace pe_rrtstar::ompl_layer {
namespace {

double heading(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return std::atan2(b.y() - a.y(), b.x() - a.x()); }

// Whether valid(i) holds for every i in 1..steps, asked in coarse-to-fine order: `steps`
// first, then the indices at odd multiples of the largest power-of-two stride, then of half
// that stride, down to 1. Each index is asked once; an invalid stretch of the segment is met
// after a few checks instead of after all the checks before it.
template <class Valid>
bool allValidCoarseToFine(std::size_t steps, const Valid& valid) {
  if (!valid(steps)) return false;
  std::size_t stride = 1;
  while (stride <= steps / 2) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (std::size_t i = stride; i < steps; i += 2 * stride)
      if (!valid(i)) return false;
  return true;
}

}  // namespace

// The checks of one segment s1→s2, with the scratch state they interpolate into (owned).
// Quick checks: points i/quick_steps (i = 1..quick_steps), at most resolution/2 apart.
// Terrain: the node of every lattice cell the segment crosses, and the rise between the
// S-Planes of each two neighbouring nodes. Body: the interior points k/body_steps
// (k = 1..body_steps−1), at most `resolution` apart, each posed on the S-Plane of the cell
// it lies in. The end, s2, is checked where it is.
class TerrainMotionValidator::SegmentChecks {
 public:
  SegmentChecks(const TerrainMotionValidator& v, const ompl::base::State* s1, const ompl::base::State* s2)
      : v_(v), s1_(s1), s2_(s2), probe_(v.si_->allocState()) {
    const Eigen::Vector2d a = positionOf(s1), b = positionOf(s2);
    // OMPL's bounds test passes NaN; a segment between two points of the (finite) bounds
    // has a finite length and crosses finitely many cells.
    in_bounds_ = a.allFinite() && b.allFinite() && v.si_->satisfiesBounds(s1) && v.si_->satisfiesBounds(s2);
    if (!in_bounds_) return;
    const double length = v.si_->distance(s1, s2);
    yaw_ = heading(a, b);
    quick_steps_ = stepsOver(length, 0.5 * v.resolution_);
    body_steps_ = stepsOver(length, v.resolution_);
    cells_ = v.cellsCrossed(a, b);
    heights_.assign(cells_.size(), std::numeric_limits<double>::quiet_NaN());
    // Cell c holds the body points k with its entry ≤ k/body_steps < the next cell's entry.
    first_body_.resize(cells_.size() + 1);
    unsigned int k = 1;
    for (std::size_t c = 0; c < cells_.size(); ++c) {
      first_body_[c] = k;
      const double end = c + 1 < cells_.size() ? cells_[c + 1].entry : std::numeric_limits<double>::infinity();
      while (k < body_steps_ && bodyTime(k) < end) ++k;
    }
    first_body_[cells_.size()] = k;
  }
  ~SegmentChecks() { v_.si_->freeState(probe_); }
  SegmentChecks(const SegmentChecks&) = delete;
  SegmentChecks& operator=(const SegmentChecks&) = delete;

  // Both ends finite and within the space's bounds; nothing else is checked otherwise.
  bool inBounds() const { return in_bounds_; }
  unsigned int quickSteps() const { return quick_steps_; }
  std::size_t cells() const { return cells_.size(); }
  double entryOf(std::size_t c) const { return cells_[c].entry; }

  // Index of the first quick-check point that fails, or 0 if none.
  unsigned int firstQuickFailure() const {
    for (unsigned int i = 1; i <= quick_steps_; ++i)
      if (!v_.checker_->passesQuickChecks(at(static_cast<double>(i) / quick_steps_))) return i;
    return 0;
  }
  bool endValid() const { return v_.checker_->isValid(s2_, yaw_); }
  // The time of cell c's first failing check: its terrain (at the cell's entry), then the
  // body at each of its body points before `limit`, posed on the cell's S-Plane; infinity
  // if none fails.
  double firstFailure(std::size_t c, double limit = std::numeric_limits<double>::infinity()) const {
    const Eigen::Vector2d& node = cells_[c].node;
    const TerrainEstimate e = v_.checker_->estimator()->estimate(node.x(), node.y());
    if (!e.traversable()) return cells_[c].entry;
    heights_[c] = e.support.z;
    if (v_.checker_->body().rise_across && !sidesClimbable(c)) return cells_[c].entry;
    for (unsigned int k = first_body_[c]; k < first_body_[c + 1] && bodyTime(k) < limit; ++k)
      if (!v_.checker_->bodyFreeAlongMotion(at(bodyTime(k)), yaw_, e, v_.reach())) return bodyTime(k);
    return std::numeric_limits<double>::infinity();
  }
  bool cellValid(std::size_t c) const { return std::isinf(firstFailure(c)); }
  // Whether the S-Plane of cell c (c >= 1) lies within the climbable rise of cell c − 1's,
  // both cells having passed firstFailure(). The nodes are one lattice side apart (the walk
  // steps to a side neighbour). The rise between two planes is what a step or a rock's
  // flank shows in the estimates: each plane fits its own side of it, level enough.
  bool riseClimbable(std::size_t c) const { return v_.withinRise(heights_[c], heights_[c - 1]); }
  // Whether every side neighbour of cell c (its four lattice neighbours but the walk's
  // previous and next cells) with a surface lies within the climbable rise of c's S-Plane:
  // the body's width covers those cells too (RobotBodyOptions::rise_across).
  bool sidesClimbable(std::size_t c) const {
    const std::array<std::int64_t, 2>& at = cells_[c].index;
    const std::array<std::array<std::int64_t, 2>, 4> around = {
        {{at[0] + 1, at[1]}, {at[0] - 1, at[1]}, {at[0], at[1] + 1}, {at[0], at[1] - 1}}};
    for (const std::array<std::int64_t, 2>& n : around) {
      if ((c > 0 && n == cells_[c - 1].index) || (c + 1 < cells_.size() && n == cells_[c + 1].index)) continue;
      const Eigen::Vector2d node = v_.nodeAt(n);
      const TerrainEstimate e = v_.checker_->estimator()->estimate(node.x(), node.y());
      if (e.has_surface && !v_.withinRise(e.support.z, heights_[c])) return false;
    }
    return true;
  }

 private:
  double bodyTime(unsigned int k) const { return static_cast<double>(k) / body_steps_; }
  const ompl::base::State* at(double t) const {
    v_.si_->getStateSpace()->interpolate(s1_, s2_, t, probe_);
    return probe_;
  }
  static unsigned int stepsOver(double length, double spacing) {
    return std::max(1u, static_cast<unsigned int>(std::ceil(length / spacing)));
  }

  const TerrainMotionValidator& v_;
  const ompl::base::State* s1_;
  const ompl::base::State* s2_;
  ompl::base::State* probe_;  // owned: freed by the destructor
  bool in_bounds_ = false;
  double yaw_ = 0.0;
  unsigned int quick_steps_ = 1, body_steps_ = 1;
  std::vector<LatticeCell> cells_;
  std::vector<unsigned int> first_body_;  // by cell, and one past the last
  mutable std::vector<double> heights_;   // by cell: its S-Plane's height, once judged traversable
};

TerrainMotionValidator::TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const TerrainValidityChecker> checker,
                                               double resolution)
    : ompl::base::MotionValidator(si),
      checker_(std::move(checker)),
      resolution_(resolution),
      side_(LatticeTerrainEstimator::sideForResolution(resolution)) {
  if (!checker_) throw InputError("terrain motion validator: the checker is null");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("terrain motion validator: resolution must be finite and > 0 m (got " +
                     std::to_string(resolution) + ")");
  const double s_crit = checker_->body().s_crit;  // > 0, the checker validated it
  max_rise_ = s_crit < 0.5 * kPi ? side_ * std::tan(s_crit) : std::numeric_limits<double>::infinity();
}

Eigen::Vector2d TerrainMotionValidator::cellCoordinates(const Eigen::Vector2d& p) const {
  return {LatticeTerrainEstimator::cellCoordinate(p.x(), side_), LatticeTerrainEstimator::cellCoordinate(p.y(), side_)};
}

void TerrainMotionValidator::prefetchCell(const Eigen::Vector2d& p) const {
  const Eigen::Vector2d u = cellCoordinates(p);
  if (!(u.array().abs() < kMaxCells).all()) return;  // also NaN
  const Eigen::Vector2d node = nodeAt(cellIndex(u));
  // As SegmentChecks::firstFailure asks: the node's estimate, then its rigid points.
  const TerrainEstimate e = checker_->estimator()->estimate(node.x(), node.y());
  if (e.traversable()) checker_->prefetchRigidPoints(e, reach());
}

// The lattice's cells, walked in the order the segment enters them (Amanatides and Woo):
// u = p/side + 1/2 (LatticeTerrainEstimator::cellCoordinate) has integer part the cell's
// index, and the segment crosses one cell boundary at a time, |Δi| + |Δj| of them. At a
// corner both neighbours are visited in turn. Once an axis has reached b's index only the
// other one steps, so rounding can neither skip b's cell nor walk past it.
std::vector<TerrainMotionValidator::LatticeCell> TerrainMotionValidator::cellsCrossed(const Eigen::Vector2d& a,
                                                                                      const Eigen::Vector2d& b) const {
  const Eigen::Vector2d ua = cellCoordinates(a), ub = cellCoordinates(b);
  if (!(ua.array().abs() < kMaxCells).all() || !(ub.array().abs() < kMaxCells).all() ||
      !((ub - ua).array().abs().sum() < kMaxCells))
    throw InputError("terrain motion validator: the segment (" + std::to_string(a.x()) + ", " + std::to_string(a.y()) +
                     ") to (" + std::to_string(b.x()) + ", " + std::to_string(b.y()) +
                     ") is not finite or crosses too many lattice cells");
  std::array<std::int64_t, 2> cell = cellIndex(ua);
  const std::array<std::int64_t, 2> last = cellIndex(ub);
  const Eigen::Vector2d du = ub - ua;
  std::int64_t step[2];
  double next[2], delta[2];
  for (int axis = 0; axis < 2; ++axis) {
    step[axis] = last[axis] > cell[axis] ? 1 : -1;
    const double boundary = static_cast<double>(cell[axis] + (step[axis] > 0 ? 1 : 0));
    next[axis] = du[axis] != 0.0 ? (boundary - ua[axis]) / du[axis] : std::numeric_limits<double>::infinity();
    delta[axis] = du[axis] != 0.0 ? std::abs(1.0 / du[axis]) : std::numeric_limits<double>::infinity();
  }
  const std::int64_t crossings = std::abs(last[0] - cell[0]) + std::abs(last[1] - cell[1]);
  std::vector<LatticeCell> cells;
  cells.reserve(static_cast<std::size_t>(crossings) + 1);
  cells.push_back({nodeAt(cell), 0.0, cell});
  for (std::int64_t n = 0; n < crossings; ++n) {
    const int axis = cell[0] == last[0] ? 1 : cell[1] == last[1] ? 0 : (next[0] <= next[1] ? 0 : 1);
    const double entry = std::clamp(next[axis], cells.back().entry, 1.0);
    cell[axis] += step[axis];
    next[axis] += delta[axis];
    cells.push_back({nodeAt(cell), entry, cell});
  }
  return cells;
}

// The first failing check in the order of the segment, as the time of the quick-check
// point before it: the quick checks over the whole segment first (they need no estimate),
// then the cells and their body points in order, only before the first point that failed
// the quick checks, and then the end. The result is the sequential answer, but a segment through
// a known obstacle's inflation costs no estimate and no body check. Returns a time in
// [0, 1), or 1 when every check passes.
double TerrainMotionValidator::lastValidTime(const SegmentChecks& checks) const {
  if (!checks.inBounds()) return 0.0;
  const unsigned int quick_bad = checks.firstQuickFailure();
  const unsigned int quick = checks.quickSteps();
  const double limit =
      quick_bad == 0 ? std::numeric_limits<double>::infinity() : static_cast<double>(quick_bad) / quick;
  // The last quick-check point strictly before time t (0: s1).
  const double last_passed = static_cast<double>(quick_bad == 0 ? quick : quick_bad - 1);
  const auto before = [&](double t) { return std::clamp(std::ceil(t * quick) - 1.0, 0.0, last_passed) / quick; };
  for (std::size_t c = 0; c < checks.cells() && checks.entryOf(c) < limit; ++c) {
    const double failed = checks.firstFailure(c, limit);
    if (!std::isinf(failed)) return before(failed);
    if (c > 0 && !checks.riseClimbable(c)) return before(checks.entryOf(c));
  }
  if (quick_bad != 0) return before(limit);
  return checks.endValid() ? 1.0 : before(1.0);
}

// The verdict only: the quick checks over the whole segment, then the end, then the cells
// coarse to fine, each with its body points, then the rises between them. The verdict does
// not depend on the order (an estimate depends only on its location); the cost does: half
// the planner's edge checks fail, and a failing edge now usually fails on an early cell.
bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const SegmentChecks checks(*this, s1, s2);
  if (!checks.inBounds() || checks.firstQuickFailure() != 0 || !checks.endValid()) return false;
  // Cells 1..n: the last (s2's) first.
  if (!allValidCoarseToFine(checks.cells(), [&](std::size_t c) { return checks.cellValid(c - 1); })) return false;
  for (std::size_t c = 1; c < checks.cells(); ++c)
    if (!checks.riseClimbable(c)) return false;
  return true;
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                         std::pair<ompl::base::State*, double>& lastValid) const {
  const SegmentChecks checks(*this, s1, s2);
  const double t = lastValidTime(checks);
  if (t >= 1.0) return true;
  lastValid.second = t;
  if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, t, lastValid.first);
  return false;
}

}  // namespace pe_rrtstar::ompl_layer
