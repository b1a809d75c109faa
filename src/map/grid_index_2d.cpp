#include "pe_rrtstar/map/grid_index_2d.h"

#include "pe_rrtstar/common/error.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace pe_rrtstar {
namespace {

constexpr double kTargetPointsPerCell = 16.0;
// Bounds the grid's memory (4 bytes a cell) on sparse or elongated clouds.
constexpr double kMaxCellsPerPoint = 4.0;
constexpr double kMaxCells = 1 << 26;

double chooseCellSize(std::size_t n, double width, double height, double requested) {
  const double area = std::max(width, 1e-3) * std::max(height, 1e-3);
  double cell = requested > 0.0 ? requested : std::sqrt(area * kTargetPointsPerCell / std::max<std::size_t>(n, 1));
  // Never more cells than the memory bound allows, whatever was requested.
  const double max_cells = std::min(kMaxCells, kMaxCellsPerPoint * static_cast<double>(n) + 1.0);
  const double min_cell = std::sqrt(area / max_cells);
  return std::max({cell, min_cell, 1e-4});
}

}  // namespace

GridIndex2D::GridIndex2D(std::vector<Point> points, double cell_size) {
  if (!(cell_size == cell_size)) throw InputError("GridIndex2D: cell size is NaN");
  if (points.size() >= std::numeric_limits<std::uint32_t>::max())
    throw InputError("GridIndex2D: " + std::to_string(points.size()) + " points exceed the index limit of 2^32-1");
  if (points.empty()) return;

  lower_ = points.front().head<2>();
  upper_ = lower_;
  for (const Point& p : points) {
    lower_ = lower_.cwiseMin(p.head<2>());
    upper_ = upper_.cwiseMax(p.head<2>());
  }
  const double width = static_cast<double>(upper_.x()) - lower_.x();
  const double height = static_cast<double>(upper_.y()) - lower_.y();
  cell_size_ = chooseCellSize(points.size(), width, height, cell_size);
  inv_cell_ = static_cast<float>(1.0 / cell_size_);
  nx_ = static_cast<std::int64_t>(std::floor(width / cell_size_)) + 1;
  ny_ = static_cast<std::int64_t>(std::floor(height / cell_size_)) + 1;

  // Counting sort by cell: count, prefix-sum, scatter.
  std::vector<std::uint32_t> cell_of(points.size());
  cell_start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::int64_t c = std::clamp<std::int64_t>(cellY(points[i].y()), 0, ny_ - 1) * nx_ +
                           std::clamp<std::int64_t>(cellX(points[i].x()), 0, nx_ - 1);
    cell_of[i] = static_cast<std::uint32_t>(c);
    ++cell_start_[static_cast<std::size_t>(c) + 1];
  }
  for (std::size_t c = 1; c < cell_start_.size(); ++c) cell_start_[c] += cell_start_[c - 1];
  std::vector<std::uint32_t> cursor(cell_start_.begin(), cell_start_.end() - 1);
  points_.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) points_[cursor[cell_of[i]]++] = points[i];
  // Highest first within each cell, so that a query for points above a bound can stop at
  // the first one below it (forEachInRadiusAbove). Ties keep the input order.
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c) sortHighestFirst(cell_start_[c], cell_start_[c + 1]);
  // A cell's highest z is its first point's (-inf for none, or only NaN), kept apart so
  // that a query skips a cell without touching its points.
  cell_max_z_.assign(static_cast<std::size_t>(nx_ * ny_), -std::numeric_limits<float>::infinity());
  for (std::size_t c = 0; c < cell_max_z_.size(); ++c)
    if (cell_start_[c] < cell_start_[c + 1] && !std::isnan(points_[cell_start_[c]].z()))
      cell_max_z_[c] = points_[cell_start_[c]].z();
}

double GridIndex2D::medianOccupiedDensity() const {
  std::vector<std::uint32_t> counts;
  for (std::size_t c = 0; c + 1 < cell_start_.size(); ++c)
    if (cell_start_[c + 1] > cell_start_[c]) counts.push_back(cell_start_[c + 1] - cell_start_[c]);
  if (counts.empty()) return 0.0;
  const auto middle = counts.begin() + static_cast<std::ptrdiff_t>(counts.size() / 2);
  std::nth_element(counts.begin(), middle, counts.end());
  return static_cast<double>(*middle) / (cell_size_ * cell_size_);
}

void GridIndex2D::sortHighestFirst(std::uint32_t begin, std::uint32_t end) {
  constexpr std::uint32_t kInsertionLimit = 32;  // a cell holds about 16 points
  // A NaN z sorts last (and the order stays a strict weak one, as the sorts need).
  const auto higher = [](const Point& a, const Point& b) {
    return a.z() > b.z() || (!std::isnan(a.z()) && std::isnan(b.z()));
  };
  if (end - begin > kInsertionLimit) {
    std::stable_sort(points_.begin() + begin, points_.begin() + end, higher);
    return;
  }
  // Insertion sort: no buffer to allocate per cell, and stable.
  for (std::uint32_t i = begin + 1; i < end; ++i) {
    const Point p = points_[i];
    std::uint32_t j = i;
    for (; j > begin && higher(p, points_[j - 1]); --j) points_[j] = points_[j - 1];
    points_[j] = p;
  }
}

void GridIndex2D::radiusQuery(float x, float y, float r, std::vector<Point>& out) const {
  forEachInRadius(x, y, r, [&out](const Point& p) { out.push_back(p); });
}

}  // namespace pe_rrtstar
