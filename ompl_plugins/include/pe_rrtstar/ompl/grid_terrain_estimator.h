#pragma once
/// \file
/// A precomputed traversability grid answering as a TerrainEstimator (the RRT*+PrevMap map).

#include "pe_rrtstar/estimation/terrain_estimate.h"

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// A grid of TerrainEstimates over the rectangle [lower, upper] (metres, input frame) with
/// square cells of `resolution` metres, estimated at the cell centres by another estimator.
/// estimate(x, y) returns the estimate of the cell containing (x, y) with x, y set to the
/// query (the plane height is the cell centre's, not extrapolated); outside the grid it has
/// no surface. Immutable after build(), thread-safe for reads.
class GridTerrainEstimator : public TerrainEstimator {
 public:
  /// \throws InputError if resolution is not finite and > 0 or the rectangle is empty or
  /// not finite, or if it would hold more than `max_cells` cells (a cell keeps a whole
  /// TerrainEstimate, a few hundred bytes: the default caps the grid near 1 GB).
  GridTerrainEstimator(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double resolution,
                       std::size_t max_cells = 3'000'000);

  /// Estimates every cell with `source`, row by row; `cancelled` (may be empty) is polled
  /// once a row and stops the build early (then built() stays false). Returns built().
  bool build(const TerrainEstimator& source, const std::function<bool()>& cancelled = {});

  bool built() const { return built_; }
  std::size_t cols() const { return cols_; }
  std::size_t rows() const { return rows_; }
  double resolution() const { return resolution_; }

  TerrainEstimate estimate(double x, double y) const override;

 private:
  Eigen::Vector2d lower_;
  double resolution_;
  std::size_t cols_ = 0;
  std::size_t rows_ = 0;
  std::vector<TerrainEstimate> cells_;
  bool built_ = false;
};

}  // namespace pe_rrtstar::ompl_layer
