#include "pe_rrtstar/ompl/planar_state_space.h"

#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <string>

namespace pe_rrtstar::ompl_layer {

std::shared_ptr<ompl::base::RealVectorStateSpace> makePlanarStateSpace(const PointCloudMap& map, double margin) {
  if (map.empty()) throw InputError("planar state space: the map has no point");
  if (!(margin >= 0.0) || !std::isfinite(margin))
    throw InputError("planar state space: margin must be finite and >= 0 m (got " + std::to_string(margin) + ")");
  const Eigen::Vector2d lo = map.lowerBound().array() + margin;
  const Eigen::Vector2d hi = map.upperBound().array() - margin;
  if (!(lo.array() < hi.array()).all())
    throw InputError("planar state space: a margin of " + std::to_string(margin) +
                     " m leaves no area inside the map's bounds");
  return makePlanarStateSpace(lo, hi);
}

std::shared_ptr<ompl::base::RealVectorStateSpace> makePlanarStateSpace(const Eigen::Vector2d& lo,
                                                                       const Eigen::Vector2d& hi) {
  if (!lo.allFinite() || !hi.allFinite() || !(lo.array() < hi.array()).all())
    throw InputError("planar state space: the box (" + std::to_string(lo.x()) + ", " + std::to_string(lo.y()) +
                     ") – (" + std::to_string(hi.x()) + ", " + std::to_string(hi.y()) + ") has no area");
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  ompl::base::RealVectorBounds bounds(2);
  bounds.setLow(0, lo.x());
  bounds.setLow(1, lo.y());
  bounds.setHigh(0, hi.x());
  bounds.setHigh(1, hi.y());
  space->setBounds(bounds);
  space->setName("PE-RRT* planar (x, y)");
  return space;
}

}  // namespace pe_rrtstar::ompl_layer
