#include "pe_rrtstar/ompl/obstacle_set.h"

#include "pe_rrtstar/common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <string>

namespace pe_rrtstar::ompl_layer {
namespace {

void checkRadius(double radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw InputError("obstacle set: inflation_radius must be finite and >= 0 m (got " + std::to_string(radius) + ")");
}

}  // namespace

ObstacleSet::ObstacleSet(double inflation_radius, double cell_size) : cell_size_(cell_size), radius_(inflation_radius) {
  checkRadius(inflation_radius);
  if (!(cell_size > 0.0) || !std::isfinite(cell_size))
    throw InputError("obstacle set: cell_size must be finite and > 0 m (got " + std::to_string(cell_size) + ")");
}

void ObstacleSet::setInflationRadius(double radius) {
  checkRadius(radius);
  std::unique_lock lock(mutex_);
  radius_ = radius;
}

double ObstacleSet::inflationRadius() const {
  std::shared_lock lock(mutex_);
  return radius_;
}

ObstacleSet::CellKey ObstacleSet::pack(std::int64_t ix, std::int64_t iy) {
  // 32 bits per axis: cells of >= 1 mm cover ±2000 km, far beyond any map.
  return static_cast<CellKey>((static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffULL));
}

ObstacleSet::CellKey ObstacleSet::key(double x, double y) const {
  return pack(static_cast<std::int64_t>(std::floor(x / cell_size_)),
              static_cast<std::int64_t>(std::floor(y / cell_size_)));
}

void ObstacleSet::add(double x, double y) {
  if (!std::isfinite(x) || !std::isfinite(y)) return;
  std::unique_lock lock(mutex_);
  points_.emplace_back(x, y);
  cells_[key(x, y)].emplace_back(x, y);
}

void ObstacleSet::clear() {
  std::unique_lock lock(mutex_);
  points_.clear();
  cells_.clear();
}

std::size_t ObstacleSet::size() const {
  std::shared_lock lock(mutex_);
  return points_.size();
}

bool ObstacleSet::anyWithin(double x, double y, double radius) const {
  if (points_.empty()) return false;
  const double r2 = radius * radius;
  const auto lo_x = static_cast<std::int64_t>(std::floor((x - radius) / cell_size_));
  const auto hi_x = static_cast<std::int64_t>(std::floor((x + radius) / cell_size_));
  const auto lo_y = static_cast<std::int64_t>(std::floor((y - radius) / cell_size_));
  const auto hi_y = static_cast<std::int64_t>(std::floor((y + radius) / cell_size_));
  // A huge radius would visit more cells than there are points: scan the points instead.
  const double cells = static_cast<double>(hi_x - lo_x + 1) * static_cast<double>(hi_y - lo_y + 1);
  if (cells > static_cast<double>(points_.size())) {
    for (const auto& p : points_)
      if ((p - Eigen::Vector2d(x, y)).squaredNorm() <= r2) return true;
    return false;
  }
  for (std::int64_t ix = lo_x; ix <= hi_x; ++ix) {
    for (std::int64_t iy = lo_y; iy <= hi_y; ++iy) {
      const auto it = cells_.find(pack(ix, iy));
      if (it == cells_.end()) continue;
      for (const auto& p : it->second)
        if ((p - Eigen::Vector2d(x, y)).squaredNorm() <= r2) return true;
    }
  }
  return false;
}

bool ObstacleSet::inInflation(double x, double y) const {
  std::shared_lock lock(mutex_);
  return anyWithin(x, y, radius_);
}

double ObstacleSet::nearestDistance(double x, double y) const {
  std::shared_lock lock(mutex_);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : points_) best = std::min(best, (p - Eigen::Vector2d(x, y)).norm());
  return best;
}

std::vector<Eigen::Vector2d> ObstacleSet::points() const {
  std::shared_lock lock(mutex_);
  return points_;
}

}  // namespace pe_rrtstar::ompl_layer
