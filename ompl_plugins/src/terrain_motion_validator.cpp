#include "pe_rrtstar/ompl/terrain_motion_validator.h"

#include "pe_rrtstar/common/error.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pe_rrtstar::ompl_layer {
namespace {

double heading(const ompl::base::State* s1, const ompl::base::State* s2) {
  const auto* a = s1->as<ompl::base::RealVectorStateSpace::StateType>();
  const auto* b = s2->as<ompl::base::RealVectorStateSpace::StateType>();
  return std::atan2(b->values[1] - a->values[1], b->values[0] - a->values[0]);
}

// Whether valid(i) holds for every i in 1..steps, asked in coarse-to-fine order: `steps`
// (s2) first, then the points at odd multiples of the largest power-of-two stride, then of
// half that stride, down to 1. Each point is asked once; an invalid stretch of the segment
// is met after a few points instead of after all the points before it.
template <class Valid>
bool allValidCoarseToFine(unsigned int steps, const Valid& valid) {
  if (!valid(steps)) return false;
  unsigned int stride = 1;
  while (stride <= steps / 2) stride *= 2;
  for (; stride >= 1; stride /= 2)
    for (unsigned int i = stride; i < steps; i += 2 * stride)
      if (!valid(i)) return false;
  return true;
}

}  // namespace

// Check point i of s1→s2 (at i/steps, i = 1..steps), interpolated into one scratch state
// that the object owns.
class TerrainMotionValidator::CheckPoints {
 public:
  CheckPoints(const ompl::base::SpaceInformation& si, const ompl::base::State* s1, const ompl::base::State* s2,
              unsigned int steps)
      : si_(si), s1_(s1), s2_(s2), steps_(steps), probe_(si.allocState()) {}
  ~CheckPoints() { si_.freeState(probe_); }
  CheckPoints(const CheckPoints&) = delete;
  CheckPoints& operator=(const CheckPoints&) = delete;

  unsigned int steps() const { return steps_; }
  const ompl::base::State* at(unsigned int i) const {
    si_.getStateSpace()->interpolate(s1_, s2_, static_cast<double>(i) / steps_, probe_);
    return probe_;
  }

 private:
  const ompl::base::SpaceInformation& si_;
  const ompl::base::State* s1_;
  const ompl::base::State* s2_;
  unsigned int steps_;
  ompl::base::State* probe_;  // owned: freed by the destructor
};

TerrainMotionValidator::TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const TerrainValidityChecker> checker,
                                               double resolution)
    : ompl::base::MotionValidator(si), checker_(std::move(checker)), resolution_(resolution) {
  if (!checker_) throw InputError("terrain motion validator: the checker is null");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("terrain motion validator: resolution must be finite and > 0 m (got " +
                     std::to_string(resolution) + ")");
}

unsigned int TerrainMotionValidator::stepsOf(const ompl::base::State* s1, const ompl::base::State* s2) const {
  return std::max(1u, static_cast<unsigned int>(std::ceil(si_->distance(s1, s2) / (0.5 * resolution_))));
}

// Check points are at most resolution/2 apart, so every point of the segment is within
// resolution/4 of one or of s1, and a check point is within resolution/√2 of its lattice
// node: each segment point lies within (1/4 + 1/√2) ≈ 0.96 resolution of s1, s2 or a node
// whose estimate judged it, inside that estimate's Surf-Plane disc when the resolution is
// the plane radius. Nodes come out the same for every motion, so the estimator's cache
// (keyed by location) computes each once.
Eigen::Vector2d TerrainMotionValidator::latticeNode(const ompl::base::State* state) const {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  return {std::round(s->values[0] / resolution_) * resolution_, std::round(s->values[1] / resolution_) * resolution_};
}

// Check point i of `points`: its end (a tree vertex, estimated there already) exactly;
// the others by their lattice node, the body at every second one (one a resolution apart).
bool TerrainMotionValidator::validAt(const CheckPoints& points, unsigned int i, double yaw) const {
  const ompl::base::State* state = points.at(i);
  if (i == points.steps()) return checker_->isValid(state, yaw);
  // A check point is within resolution/√2 of its node (half a side in x and in y).
  return checker_->isValidAlongMotion(state, yaw, latticeNode(state), i % 2 == 0, resolution_ * std::sqrt(0.5));
}

// Two passes with the same check points: first the checks that need no estimate (bounds,
// inflation of the known obstacles) over the whole segment, then the full check, in order,
// only before the first point that failed them. The result is the sequential answer, but a
// segment through a known obstacle's inflation costs no estimate and no body check.
unsigned int TerrainMotionValidator::firstInvalidStep(const ompl::base::State* s1, const ompl::base::State* s2,
                                                      unsigned int& steps) const {
  steps = stepsOf(s1, s2);
  const CheckPoints points(*si_, s1, s2, steps);
  const unsigned int quick_bad = firstQuickFailure(points);
  const unsigned int last = quick_bad == 0 ? steps : quick_bad - 1;
  const double yaw = heading(s1, s2);
  for (unsigned int i = 1; i <= last; ++i)
    if (!validAt(points, i, yaw)) return i;
  return quick_bad;
}

// The same check points as firstInvalidStep, but only the verdict is wanted: the quick
// checks over the whole segment, then the full ones coarse to fine. The verdict does not
// depend on the order (an estimate depends only on its location); the cost does: half the
// planner's edge checks fail, and a failing edge now usually fails on an early point.
bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const unsigned int steps = stepsOf(s1, s2);
  const CheckPoints points(*si_, s1, s2, steps);
  if (firstQuickFailure(points) != 0) return false;
  const double yaw = heading(s1, s2);
  return allValidCoarseToFine(steps,
                              [&](unsigned int i) { return impliedByNeighbour(points, i) || validAt(points, i, yaw); });
}

// An odd interior check point is judged by its node's terrain alone (no body). If an
// adjacent interior point with a body check has the same node, that point judges the same
// estimate, so once the quick checks have passed (they run over every point first) the odd
// point's verdict adds nothing to the motion's. Most odd points share their node so.
bool TerrainMotionValidator::impliedByNeighbour(const CheckPoints& points, unsigned int i) const {
  if (i % 2 == 0 || i >= points.steps()) return false;
  const Eigen::Vector2d node = latticeNode(points.at(i));
  return (i > 2 && latticeNode(points.at(i - 1)) == node) ||
         (i + 1 < points.steps() && latticeNode(points.at(i + 1)) == node);
}

unsigned int TerrainMotionValidator::firstQuickFailure(const CheckPoints& points) const {
  for (unsigned int i = 1; i <= points.steps(); ++i)
    if (!checker_->passesQuickChecks(points.at(i))) return i;
  return 0;
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                         std::pair<ompl::base::State*, double>& lastValid) const {
  unsigned int steps = 0;
  const unsigned int bad = firstInvalidStep(s1, s2, steps);
  if (bad == 0) return true;
  lastValid.second = static_cast<double>(bad - 1) / steps;
  if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
  return false;
}

}  // namespace pe_rrtstar::ompl_layer
