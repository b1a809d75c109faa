#pragma once
/// \file
/// Small geometry shared by the scene's clearances, the planner's pruning, the path metrics
/// and the body check.

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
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

/// The polyline with points inserted so that no piece is longer than `max_step` (> 0):
/// each segment a–b is cut into ceil(|b − a| / max_step) equal pieces (at least one, so a
/// repeated vertex stays), at a + (b − a)·k/pieces. Its vertices are kept exactly.
inline std::vector<Eigen::Vector2d> densified(const std::vector<Eigen::Vector2d>& polyline, double max_step) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_step)));
    for (int k = 0; k < pieces; ++k) out.push_back(k == 0 ? a : Eigen::Vector2d(a + (b - a) * (double(k) / pieces)));
  }
  if (!polyline.empty()) out.push_back(polyline.back());
  return out;
}

/// Whether the segment a–b meets the closed axis-aligned box [−half, half] (Liang–Barsky
/// clipping against the three slabs; a degenerate segment is its point), in the units of
/// the inputs. \pre half >= 0 componentwise.
inline bool segmentMeetsBox(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& half) {
  double enter = 0.0, leave = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) {
      if (std::abs(a[axis]) > half[axis]) return false;
      continue;
    }
    double t0 = (-half[axis] - a[axis]) / d[axis], t1 = (half[axis] - a[axis]) / d[axis];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
    if (enter > leave) return false;
  }
  return true;
}

}  // namespace pe_rrtstar
