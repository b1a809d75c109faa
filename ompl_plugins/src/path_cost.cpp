#include "pe_rrtstar/ompl/path_cost.h"

#include "pe_rrtstar/ompl/planar_state_space.h"

#include <cmath>
#include <limits>

namespace pe_rrtstar::ompl_layer {

double recomputePathCost(const TerrainEstimator& estimator, const std::vector<Eigen::Vector2d>& waypoints) {
  double total = 0.0;
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const TerrainEstimate from = estimator.estimate(waypoints[i - 1].x(), waypoints[i - 1].y());
    const TerrainEstimate to = estimator.estimate(waypoints[i].x(), waypoints[i].y());
    if (!to.has_surface || to.obstacle || to.traversability >= 1.0) return std::numeric_limits<double>::infinity();
    const double from_z = from.has_surface ? from.support.z : to.support.z;
    const Eigen::Vector3d a(waypoints[i - 1].x(), waypoints[i - 1].y(), from_z);
    const Eigen::Vector3d b(waypoints[i].x(), waypoints[i].y(), to.support.z);
    total += (b - a).norm() / (1.0 - to.traversability);
  }
  return total;
}

std::vector<Eigen::Vector2d> waypoints(const ompl::geometric::PathGeometric& path) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(path.getStateCount());
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(positionOf(path.getState(i)));
  return out;
}

double recomputePathCost(const TerrainEstimator& estimator, const ompl::geometric::PathGeometric& path) {
  return recomputePathCost(estimator, waypoints(path));
}

}  // namespace pe_rrtstar::ompl_layer
