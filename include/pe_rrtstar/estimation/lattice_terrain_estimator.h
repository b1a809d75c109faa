#pragma once
/// \file
/// The terrain read on a square lattice: every location answered by its cell's node.

#include "pe_rrtstar/estimation/terrain_estimate.h"

#include <Eigen/Core>

#include <cmath>
#include <memory>

namespace pe_rrtstar {

/// Answers every location with the estimate of its node on a square lattice of `side`
/// metres, moved along the node's S-Plane to the location (movedAlongSupport). Node (i, j)
/// lies at (i·side, j·side), input frame, and its cell is the square of that side centred
/// on it. A planner that checks its edges at the nodes of the cells they cross then reads
/// its vertices on the same nodes: one estimate per cell, shared by every vertex and edge
/// point in it, instead of one more for each vertex. Thread-safe if the inner estimator is.
class LatticeTerrainEstimator : public TerrainEstimator {
 public:
  /// \throws InputError if `inner` is null or `side` (metres) is not finite and > 0.
  LatticeTerrainEstimator(std::shared_ptr<const TerrainEstimator> inner, double side);

  /// The inner estimate at nodeOf(x, y), moved to (x, y). A non-finite query is passed to
  /// the inner estimator as it is.
  TerrainEstimate estimate(double x, double y) const override;

  /// The node of the cell holding (x, y): floor(cellCoordinate(v, side))·side on each axis,
  /// so a node's own coordinates map to themselves exactly.
  Eigen::Vector2d nodeOf(double x, double y) const;

  /// v / side + 1/2, for a coordinate v and a side in metres: the position in cells whose
  /// floor is the index of the cell holding v, and whose node is that index times side. The
  /// one definition nodeOf and TerrainMotionValidator's cell walk share, so that the two
  /// name the same node to the bit (and share its cache entry).
  static double cellCoordinate(double v, double side) { return v / side + 0.5; }

  double side() const { return side_; }
  /// √2·resolution: the side of the coarsest square lattice whose every point lies within
  /// `resolution` metres of its cell's node (TerrainMotionValidator's lattice).
  static double sideForResolution(double resolution) { return resolution * std::sqrt(2.0); }
  const std::shared_ptr<const TerrainEstimator>& inner() const { return inner_; }

 private:
  std::shared_ptr<const TerrainEstimator> inner_;
  double side_;
};

}  // namespace pe_rrtstar
