#pragma once
/// \file
/// Whether any of a fixed set of points lies within a horizontal reach of a query.

#include <Eigen/Core>

#include <cstdint>
#include <utility>
#include <vector>

namespace pe_rrtstar {

/// A fixed set of 2D points, bucketed in squares no smaller than `reach`, so that a query
/// reads its own bucket and the eight around it instead of every point. Coordinates are
/// metres in one frame, as float (the map's local points); the distance test is the float
/// one, (x − px)² + (y − py)² <= reach². At most 64 × 64 buckets: a reach far below the
/// points' extent widens them.
class NearPoints2D {
 public:
  /// \throws InputError if reach is not finite and > 0 or a point is not finite.
  NearPoints2D(const std::vector<Eigen::Vector2f>& points, float reach);

  /// Whether some point lies within reach of (x, y). A non-finite query has none.
  bool near(float x, float y) const;
  /// False only if no point lies within reach of the box [lower, upper] (corners in the
  /// same frame, as GridIndex2D::cellBox gives them); true may also mean a point lies only
  /// within about two reaches of it. \pre no corner is NaN (±1e30 is fine).
  bool mayReach(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) const;

 private:
  static constexpr std::int64_t kMaxBuckets = 64;  // a side

  // The bucket range [first, last] along one axis overlapping [lo, hi] (clamped to the
  // buckets; first > last when it misses them all).
  std::pair<std::int64_t, std::int64_t> bucketsOver(double lo, double hi, int axis) const;
  bool anyWithin(std::int64_t i, std::int64_t j, float x, float y) const;

  float reach2_;
  double side_ = 1.0;  // metres, > reach
  double per_metre_ = 1.0;  // 1 / side_
  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero();
  std::int64_t buckets_[2] = {0, 0};
  std::vector<std::uint32_t> start_;    // by bucket (row-major in y), prefix sums
  std::vector<Eigen::Vector2f> points_;  // sorted by bucket
};

}  // namespace pe_rrtstar
