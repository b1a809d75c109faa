#pragma once
/// \file
/// Small 2D geometry shared by the scene's clearances and the planner's pruning.

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pe_rrtstar {

/// 2D distance from point `p` to the segment a–b (exact; a degenerate segment is its point),
/// in the units of the inputs.
inline double distanceToSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

/// The point at `fraction` (clamped to [0, 1]) of the 2D polyline's length, measured from its
/// first vertex: uniform draws of `fraction` give points uniform along the polyline. A
/// polyline of zero length gives its first vertex. \pre `polyline` is not empty.
inline Eigen::Vector2d pointAlongPolyline(const std::vector<Eigen::Vector2d>& polyline, double fraction) {
  if (polyline.size() < 2) return polyline.front();
  double total = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) total += (polyline[i] - polyline[i - 1]).norm();
  double remaining = std::clamp(fraction, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double length = (polyline[i] - polyline[i - 1]).norm();
    if (remaining <= length && length > 0.0)
      return polyline[i - 1] + (polyline[i] - polyline[i - 1]) * (remaining / length);
    remaining -= length;
  }
  return total > 0.0 ? polyline.back() : polyline.front();
}

}  // namespace pe_rrtstar
