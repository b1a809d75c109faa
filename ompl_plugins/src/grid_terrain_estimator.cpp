#include "pe_rrtstar/ompl/grid_terrain_estimator.h"

#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <string>

namespace pe_rrtstar::ompl_layer {

GridTerrainEstimator::GridTerrainEstimator(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper,
                                           double resolution, std::size_t max_cells)
    : lower_(lower), resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("traversability grid: grid_resolution must be finite and > 0 m (got " +
                     std::to_string(resolution) + ")");
  if (!lower.allFinite() || !upper.allFinite() || !(lower.array() < upper.array()).all())
    throw InputError("traversability grid: the bounds are empty or not finite");
  const Eigen::Vector2d extent = upper - lower;
  const double cols = std::ceil(extent.x() / resolution);
  const double rows = std::ceil(extent.y() / resolution);
  if (cols * rows > static_cast<double>(max_cells))
    throw InputError("traversability grid: " + std::to_string(cols) + " x " + std::to_string(rows) +
                     " cells exceed the limit of " + std::to_string(max_cells) + "; use a coarser grid_resolution");
  cols_ = static_cast<std::size_t>(cols);
  rows_ = static_cast<std::size_t>(rows);
}

bool GridTerrainEstimator::build(const TerrainEstimator& source, const std::function<bool()>& cancelled) {
  built_ = false;
  cells_.assign(cols_ * rows_, TerrainEstimate{});
  for (std::size_t r = 0; r < rows_; ++r) {
    if (cancelled && cancelled()) return false;
    const double y = lower_.y() + (static_cast<double>(r) + 0.5) * resolution_;
    for (std::size_t c = 0; c < cols_; ++c)
      cells_[r * cols_ + c] = source.estimate(lower_.x() + (static_cast<double>(c) + 0.5) * resolution_, y);
  }
  built_ = true;
  return true;
}

TerrainEstimate GridTerrainEstimator::estimate(double x, double y) const {
  TerrainEstimate out;
  const double fc = std::floor((x - lower_.x()) / resolution_);
  const double fr = std::floor((y - lower_.y()) / resolution_);
  const bool inside = built_ && std::isfinite(fc) && std::isfinite(fr) && fc >= 0.0 && fr >= 0.0 &&
                      fc < static_cast<double>(cols_) && fr < static_cast<double>(rows_);
  if (inside) out = cells_[static_cast<std::size_t>(fr) * cols_ + static_cast<std::size_t>(fc)];
  out.x = x;
  out.y = y;
  if (!inside) out.has_surface = false;
  return out;
}

}  // namespace pe_rrtstar::ompl_layer
