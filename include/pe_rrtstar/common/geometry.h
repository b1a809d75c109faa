#pragma once
/// \file
/// Small 2D geometry shared by the scene's clearances and the planner's pruning.

#include <Eigen/Core>

#include <algorithm>

namespace pe_rrtstar {

/// 2D distance from point `p` to the segment a–b (exact; a degenerate segment is its point),
/// in the units of the inputs.
inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

}  // namespace pe_rrtstar
