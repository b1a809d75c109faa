#pragma once
/// \file
/// Edge validation on estimated terrain at a fixed spatial resolution.

#include "pe_rrtstar/common/integer_floor.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/MotionValidator.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// MotionValidator for the 2D (x, y) space: checks the straight segment s1→s2, s1 assumed
/// valid as OMPL's contract says (but a segment with an end not finite or outside the
/// space's bounds is invalid). s2 is checked exactly (TerrainValidityChecker::isValid(
/// state, yaw), the body heading along the motion). The terrain along the segment is judged
/// by the estimates at the nodes of a square lattice of side √2·`resolution`, one for every
/// lattice cell the segment crosses (each cell the points nearest its node). With the
/// resolution the Surf-Plane radius r, every cell lies inside its node's plane disc (its
/// corners are r from the node), so every point of the segment is inside the disc of a
/// node that judged it; and motions through the same ground share the nodes' cached
/// estimates instead of each estimating new points. Between two neighbouring nodes the
/// S-Plane may rise or fall by at most the lattice side times tan(RobotBodyOptions::s_crit)
/// (the body's): a step or a low rock's flank gives no steep plane (each plane fits one
/// side of it) but shows as a rise from the plane on one side to the plane on the other.
/// With RobotBodyOptions::rise_across (the default) the same bound holds from each node to
/// its four lattice neighbours beside the segment, which the padded body covers. The body
/// is posed at points at most
/// `resolution` apart, each on the S-Plane of the cell it lies in, extended to the point
/// (TerrainValidityChecker::bodyFreeAlongMotion). The estimate-free checks
/// (TerrainValidityChecker::passesQuickChecks: bounds, inflation) run first at points at
/// most `resolution`/2 apart, so a segment through a known obstacle's inflation costs no
/// estimate. Thread-safe; it does not update OMPL's valid/invalid motion counters (they
/// are unsynchronised).
class TerrainMotionValidator : public ompl::base::MotionValidator {
 public:
  /// \throws InputError if checker is null or resolution (metres) is not finite and > 0.
  TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const TerrainValidityChecker> checker, double resolution = 0.15);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure, lastValid gets the last quick-check point before the first failing check
  /// (if lastValid.first is non-null) and its time in [0, 1).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  double resolution() const { return resolution_; }
  /// Side of the terrain lattice, LatticeTerrainEstimator::sideForResolution(resolution)
  /// = √2·resolution metres; node (i, j) is at (i·side, j·side).
  double latticeSide() const { return side_; }

  /// A lattice cell a segment crosses: its node (input frame, metres), the node's lattice
  /// index (node = index·side), and the segment's parameter in [0, 1] where it enters the
  /// cell (0 for the first).
  struct LatticeCell {
    Eigen::Vector2d node;
    double entry;
    std::array<std::int64_t, 2> index;
  };
  /// The cells the segment a→b crosses, in order, a's first and b's last.
  /// \throws InputError if a or b is not finite or the segment crosses more than 10⁸ cells.
  std::vector<LatticeCell> cellsCrossed(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

  /// Does the terrain work a motion through the lattice cell holding p (metres) starts
  /// with: estimates the cell's node and, when it is traversable, looks up the rigid points
  /// the body check poses on its plane (TerrainValidityChecker::prefetchRigidPoints). Both
  /// land in caches that no verdict depends on, so calling it ahead of the checks
  /// (EstimatePrefetcher) only makes them cheaper. Thread-safe; p not finite or beyond the
  /// lattice cellsCrossed walks is ignored.
  void prefetchCell(const Eigen::Vector2d& p) const;

 private:
  class SegmentChecks;
  /// Cells a segment may cross, per axis and in all: one of 21 000 km at 0.15 m.
  static constexpr double kMaxCells = 1e8;
  /// p (metres) in lattice cell units, LatticeTerrainEstimator::cellCoordinate per axis:
  /// its integer part is the cell's index.
  Eigen::Vector2d cellCoordinates(const Eigen::Vector2d& p) const;
  /// The index of the cell at cell coordinates u (their integer parts). \pre |u| < kMaxCells.
  static std::array<std::int64_t, 2> cellIndex(const Eigen::Vector2d& u) {
    return {floorToInt(u.x()), floorToInt(u.y())};
  }
  /// How far a body point may be from its cell's node: the cell's half-diagonal, metres.
  double reach() const { return resolution_; }
  /// The node of lattice index (i, j), metres.
  Eigen::Vector2d nodeAt(const std::array<std::int64_t, 2>& index) const {
    return {static_cast<double>(index[0]) * side_, static_cast<double>(index[1]) * side_};
  }
  /// Whether two neighbouring nodes' S-Plane heights (metres) differ by at most max_rise_.
  bool withinRise(double z, double neighbour_z) const { return std::abs(z - neighbour_z) <= max_rise_; }
  /// The time of the last quick-check point before the first failing check, in order; 1
  /// when every check passes.
  double lastValidTime(const SegmentChecks& checks) const;

  std::shared_ptr<const TerrainValidityChecker> checker_;
  double resolution_;
  double side_;
  double max_rise_ = 0.0;  ///< Metres the S-Plane may rise between neighbouring nodes: side·tan(s_crit).
};

}  // namespace pe_rrtstar::ompl_layer
