#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/plane/orientation.h"

#include <cmath>
#include <utility>

namespace pe_rrtstar {

TerrainEstimate movedAlongSupport(TerrainEstimate e, double x, double y) {
  if (e.has_surface) {
    const Eigen::Vector3d n = normalFromRollPitch(RollPitch{e.support.roll, e.support.pitch});
    e.support.z += gradientFromNormal(n).dot(Eigen::Vector2d(x - e.x, y - e.y));
  }
  e.x = x;
  e.y = y;
  return e;
}

LatticeTerrainEstimator::LatticeTerrainEstimator(std::shared_ptr<const TerrainEstimator> inner, double side)
    : inner_(std::move(inner)), side_(side) {
  if (!inner_) throw InputError("lattice terrain estimator: the inner estimator is null");
  if (!(side > 0.0) || !std::isfinite(side))
    throw InputError("lattice terrain estimator: side must be finite and > 0 m (got " + formatShortest(side) + ")");
}

Eigen::Vector2d LatticeTerrainEstimator::nodeOf(double x, double y) const {
  return {std::floor(cellCoordinate(x, side_)) * side_, std::floor(cellCoordinate(y, side_)) * side_};
}

TerrainEstimate LatticeTerrainEstimator::estimate(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) return inner_->estimate(x, y);
  const Eigen::Vector2d node = nodeOf(x, y);
  return movedAlongSupport(inner_->estimate(node.x(), node.y()), x, y);
}

}  // namespace pe_rrtstar
