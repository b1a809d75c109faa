#pragma once
/// \file
/// Rigid, impassable obstacles of a scene (tree trunks, rocks) and the 2D clearance to them.

#include "pe_rrtstar/common/geometry.h"

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// A rigid obstacle modelled as a vertical cylinder footprint: centre (x, y) in metres,
/// footprint radius in metres (a tree's trunk, a rock's base), height in metres above
/// the ground at the centre, and its kind ("tree", "rock").
struct Obstacle {
  std::string kind;
  double x = 0.0;
  double y = 0.0;
  double radius = 0.0;
  double height = 0.0;
};

/// 2D clearance of point p to the obstacle's surface: centre distance − radius (negative
/// inside), the paper's "safety degree" for one obstacle.
inline double clearance(const Obstacle& o, const Eigen::Vector2d& p) {
  return (p - Eigen::Vector2d(o.x, o.y)).norm() - o.radius;
}

/// Smallest 2D clearance of the segment a–b to the obstacle's surface (exact, not sampled).
inline double segmentClearance(const Obstacle& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return distanceToSegment(Eigen::Vector2d(o.x, o.y), a, b) - o.radius;
}

/// Smallest 2D clearance of the polyline `path` (its points and the segments between them)
/// to the obstacle's surface; +inf for an empty path.
inline double pathClearance(const Obstacle& o, const std::vector<Eigen::Vector2d>& path) {
  if (path.empty()) return std::numeric_limits<double>::infinity();
  double c = clearance(o, path.front());
  for (std::size_t i = 1; i < path.size(); ++i) c = std::min(c, segmentClearance(o, path[i - 1], path[i]));
  return c;
}

/// Smallest clearance of p to any obstacle (+infinity if there are none); `nearest` gets
/// the index of the nearest obstacle (unchanged if there are none).
inline double minClearance(const std::vector<Obstacle>& obstacles, const Eigen::Vector2d& p,
                           std::size_t* nearest = nullptr) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const double c = clearance(obstacles[i], p);
    if (c < best) {
      best = c;
      if (nearest) *nearest = i;
    }
  }
  return best;
}

}  // namespace pe_rrtstar
