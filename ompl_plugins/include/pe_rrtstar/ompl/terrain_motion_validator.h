#pragma once
/// \file
/// Edge validation on estimated terrain at a fixed spatial resolution.

#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/MotionValidator.h>

#include <Eigen/Core>

#include <memory>
#include <utility>

namespace pe_rrtstar::ompl_layer {

/// MotionValidator for the 2D (x, y) space: checks the straight segment s1→s2 at points at
/// most `resolution`/2 metres apart, s2 included, s1 assumed valid as OMPL's contract says.
/// s2 is checked exactly (TerrainValidityChecker::isValid(state, yaw), the body heading
/// along the motion). An interior point's terrain is judged by the estimate at the nearest
/// node of a square lattice of side `resolution`, and at every second point the body is
/// posed at the point itself, on that estimate's S-Plane extended to it
/// (TerrainValidityChecker::isValidAlongMotion). Tie the resolution to the Surf-Plane
/// radius: every point of the segment then lies inside the plane disc of s1, s2 or a node
/// that judged it, and motions through the same ground share the nodes' cached estimates
/// instead of each estimating new points. The estimate-free checks
/// (TerrainValidityChecker::passesQuickChecks: bounds, inflation) run over the whole segment
/// first, so a segment through a known obstacle's inflation costs no estimate. Thread-safe;
/// it does not update OMPL's valid/invalid motion counters (they are unsynchronised).
class TerrainMotionValidator : public ompl::base::MotionValidator {
 public:
  /// \throws InputError if checker is null or resolution is not finite and > 0.
  TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const TerrainValidityChecker> checker, double resolution = 0.15);

  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// On failure, lastValid gets the last valid state (if non-null) and the time in [0, 1).
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;

  double resolution() const { return resolution_; }

 private:
  /// Number of check points of s1→s2: ceil(length / (resolution / 2)), at least 1.
  unsigned int stepsOf(const ompl::base::State* s1, const ompl::base::State* s2) const;
  /// The node of the square lattice of side `resolution` (input frame) nearest to state.
  Eigen::Vector2d latticeNode(const ompl::base::State* state) const;
  class CheckPoints;
  bool validAt(const CheckPoints& points, unsigned int i, double yaw) const;
  /// Whether check point i's verdict follows from an adjacent point's (checkMotion only:
  /// the verdict is the same, the first failing point may not be).
  bool impliedByNeighbour(const CheckPoints& points, unsigned int i) const;
  /// Index of the first check point failing the estimate-free checks, or 0 if none.
  unsigned int firstQuickFailure(const CheckPoints& points) const;
  /// Index of the first invalid check point in 1..n (n = number of steps), or 0 if none.
  unsigned int firstInvalidStep(const ompl::base::State* s1, const ompl::base::State* s2, unsigned int& steps) const;

  std::shared_ptr<const TerrainValidityChecker> checker_;
  double resolution_;
};

}  // namespace pe_rrtstar::ompl_layer
