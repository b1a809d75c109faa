#include "pe_rrtstar/map/near_points_2d.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/integer_floor.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pe_rrtstar {

NearPoints2D::NearPoints2D(const std::vector<Eigen::Vector2f>& points, float reach) : reach2_(reach * reach) {
  if (!(reach > 0.0f) || !std::isfinite(reach))
    throw InputError("near points: reach must be finite and > 0 m (got " + std::to_string(reach) + ")");
  if (points.empty()) return;
  Eigen::Vector2d lower = points.front().cast<double>(), upper = lower;
  for (const Eigen::Vector2f& p : points) {
    if (!p.allFinite()) throw InputError("near points: a point is not finite");
    lower = lower.cwiseMin(p.cast<double>());
    upper = upper.cwiseMax(p.cast<double>());
  }
  lower_ = lower;
  // A thousandth over the reach: a point within reach then lies at most one bucket away
  // after the float rounding of both coordinates.
  side_ = std::max(1.001 * static_cast<double>(reach), (upper - lower).maxCoeff() / (kMaxBuckets - 1));
  per_metre_ = 1.0 / side_;
  for (int axis = 0; axis < 2; ++axis)
    buckets_[axis] = static_cast<std::int64_t>((upper[axis] - lower[axis]) * per_metre_) + 1;
  // Points lie at or above lower_: truncation is the floor.
  const auto bucketOf = [&](const Eigen::Vector2f& p) {
    const auto i = std::min(static_cast<std::int64_t>((p.x() - lower_.x()) * per_metre_), buckets_[0] - 1);
    const auto j = std::min(static_cast<std::int64_t>((p.y() - lower_.y()) * per_metre_), buckets_[1] - 1);
    return static_cast<std::size_t>(j * buckets_[0] + i);
  };
  start_.assign(static_cast<std::size_t>(buckets_[0] * buckets_[1]) + 1, 0);
  for (const Eigen::Vector2f& p : points) ++start_[bucketOf(p) + 1];
  for (std::size_t b = 1; b < start_.size(); ++b) start_[b] += start_[b - 1];
  std::vector<std::uint32_t> cursor(start_.begin(), start_.end() - 1);
  points_.resize(points.size());
  for (const Eigen::Vector2f& p : points) points_[cursor[bucketOf(p)]++] = p;
}

std::pair<std::int64_t, std::int64_t> NearPoints2D::bucketsOver(double lo, double hi, int axis) const {
  // Clamped in double before the conversion: a border cell's box reaches ±1e30.
  const double top = static_cast<double>(buckets_[axis]);
  const double first = std::clamp((lo - lower_[axis]) * per_metre_, -1.0, top);
  const double last = std::clamp((hi - lower_[axis]) * per_metre_, -1.0, top);
  return {std::max<std::int64_t>(floorToInt(first), 0), std::min(floorToInt(last), buckets_[axis] - 1)};
}

bool NearPoints2D::anyWithin(std::int64_t i, std::int64_t j, float x, float y) const {
  const std::size_t b = static_cast<std::size_t>(j * buckets_[0] + i);
  for (std::uint32_t k = start_[b]; k < start_[b + 1]; ++k) {
    const float dx = points_[k].x() - x, dy = points_[k].y() - y;
    if (dx * dx + dy * dy <= reach2_) return true;
  }
  return false;
}

bool NearPoints2D::near(float x, float y) const {
  if (points_.empty() || !std::isfinite(x) || !std::isfinite(y)) return false;
  // A point within reach lies in a bucket overlapping [x − side, x + side] (side_ > reach).
  const auto [i0, i1] = bucketsOver(static_cast<double>(x) - side_, static_cast<double>(x) + side_, 0);
  const auto [j0, j1] = bucketsOver(static_cast<double>(y) - side_, static_cast<double>(y) + side_, 1);
  for (std::int64_t j = j0; j <= j1; ++j)
    for (std::int64_t i = i0; i <= i1; ++i)
      if (anyWithin(i, j, x, y)) return true;
  return false;
}

bool NearPoints2D::mayReach(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper) const {
  if (points_.empty()) return false;
  const auto [i0, i1] = bucketsOver(lower.x() - side_, upper.x() + side_, 0);
  const auto [j0, j1] = bucketsOver(lower.y() - side_, upper.y() + side_, 1);
  for (std::int64_t j = j0; j <= j1; ++j) {
    const std::size_t row = static_cast<std::size_t>(j * buckets_[0]);
    if (i0 <= i1 && start_[row + static_cast<std::size_t>(i0)] != start_[row + static_cast<std::size_t>(i1) + 1])
      return true;
  }
  return false;
}

}  // namespace pe_rrtstar
