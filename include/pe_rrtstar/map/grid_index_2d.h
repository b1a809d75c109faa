#pragma once
/// \file
/// A uniform 2D grid over points in a local frame, answering vertical-cylinder queries.

#include "pe_rrtstar/common/integer_floor.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace pe_rrtstar {

/// Stores 3D points sorted by the 2D grid cell (x, y) they fall in, in one contiguous
/// array, so that "all points within radius r of (x, y)" visits one contiguous span of
/// memory per grid row; within a cell, highest first. Build is a counting sort by cell,
/// then a sort of each cell's few points by z; a query costs the cells it overlaps.
/// Coordinates are metres in the map's local (re-centred) frame, as float.
class GridIndex2D {
 public:
  using Point = Eigen::Vector3f;

  GridIndex2D() = default;

  /// Builds the index over `points` with square cells of `cell_size` metres; cell_size <= 0
  /// chooses it from the density so that a cell holds about 16 points on average.
  GridIndex2D(std::vector<Point> points, double cell_size);

  std::size_t size() const { return points_.size(); }
  bool empty() const { return points_.empty(); }
  double cellSize() const { return cell_size_; }

  /// Points in the index's order (sorted by cell, then by z, highest first).
  const std::vector<Point>& points() const { return points_; }

  /// Points per m² of the median cell among those that hold points (0 when empty): the
  /// map's typical density where it has returns, whatever its holes and edges.
  double medianOccupiedDensity() const;

  /// Lower-left and upper-right corner of the points' 2D bounding box (local frame).
  const Eigen::Vector2f& lower() const { return lower_; }
  const Eigen::Vector2f& upper() const { return upper_; }

  /// Calls f(const Point&) for every point with (px−x)² + (py−y)² <= r².
  template <class F>
  void forEachInRadius(float x, float y, float r, F&& f) const;

  /// Calls f(const Point* begin, const Point* end) once for each grid row that the square
  /// [x−r, x+r] × [y−r, y+r] overlaps, with the points of that row's cells in the square's
  /// columns: a superset of the row's points within r of (x, y), contiguous, in the index's
  /// order. Nothing is called for a non-finite query or r < 0. A caller that tests the
  /// distance itself can keep points without a branch a point.
  template <class F>
  void forEachRowSpan(float x, float y, float r, F&& f) const;

  /// As forEachInRadius, but only for the points of each grid cell with z >=
  /// floor_of_cell(lower_xy, upper_xy), a double from the cell's 2D box (local frame,
  /// widened by a rounding margin, so every point of the cell lies in it); -infinity keeps
  /// the cell whole. A caller that can bound the height of what it looks for per cell
  /// (a point above a plane) touches only the cells' points above that bound: a cell's
  /// points are visited highest first and the visit stops at the first one below it.
  template <class FloorOfCell, class F>
  void forEachInRadiusAbove(float x, float y, float r, FloorOfCell&& floor_of_cell, F&& f) const;

  /// The points within radius r of (x, y) whose height above a plane, n·(p − c) with n its
  /// unit normal (n.z > 0, else every point of the disc), may lie in [lowest, highest),
  /// in forEachInRadius's order: each cell's points are bounded by a floor and a ceiling
  /// over its box (split into a term per column and one per row), those above the ceiling
  /// skipped by a binary search (highest first: a canopy over the band costs nothing), and
  /// only the cells that reach into the disc are visited. The caller tests the height
  /// itself (the bounds are loose by a cell's tilt).
  template <class F>
  void forEachInRadiusNearPlane(float x, float y, float r, const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                                double lowest, double highest, F&& f) const;

  /// As above, with the lower bound of each grid cell's band its own:
  /// lowest_of_cell(std::size_t cell) (cell < cellCount()), no lower than `lowest`. A cell
  /// whose points may not reach `lowest` is passed over without asking; the others are
  /// asked once each.
  template <class LowestOfCell, class F>
  void forEachInRadiusNearPlaneByCell(float x, float y, float r, const Eigen::Vector3d& c, const Eigen::Vector3d& n,
                                      double lowest, LowestOfCell&& lowest_of_cell, double highest, F&& f) const;

  /// Appends every point within radius r of (x, y) to `out` (which is not cleared).
  void radiusQuery(float x, float y, float r, std::vector<Point>& out) const;

  /// Number of grid cells (nx · ny; 0 when empty).
  std::size_t cellCount() const { return cell_max_z_.size(); }
  /// The grid cell holding (x, y), clamped into the grid as the build clamps points, in
  /// [0, cellCount()). \pre the index is not empty and (x, y) is finite.
  std::size_t cellOf(float x, float y) const {
    return static_cast<std::size_t>(std::clamp<std::int64_t>(cellY(y), 0, ny_ - 1) * nx_ +
                                    std::clamp<std::int64_t>(cellX(x), 0, nx_ - 1));
  }
  /// The points of grid cell `c` (< cellCount()), highest first.
  const Point* cellBegin(std::size_t c) const { return points_.data() + cell_start_[c]; }
  const Point* cellEnd(std::size_t c) const { return points_.data() + cell_start_[c + 1]; }
  /// Lower-left and upper-right corner of grid cell `c` (< cellCount()), metres in the local
  /// frame, widened by the queries' rounding margin so that every point of the cell lies in
  /// it; a border cell's box reaches ±1e30 outwards (it holds the points clamped into it).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> cellBox(std::size_t c) const {
    const auto cx = static_cast<std::int64_t>(c) % nx_, cy = static_cast<std::int64_t>(c) / nx_;
    const auto [xlo, xhi] = cellEdges(cx, nx_, lower_.x());
    const auto [ylo, yhi] = cellEdges(cy, ny_, lower_.y());
    return {{xlo, ylo}, {xhi, yhi}};
  }

 private:
  // What the queries widen a cell's box by for the rounding of float coordinates, metres.
  double edgeMargin() const { return 1e-3 + 1e-6 * cell_size_; }
  // The edges of cell k of `count` along an axis starting at `lower`, widened by
  // edgeMargin(); the border cells' reach outwards to ±1e30.
  std::pair<double, double> cellEdges(std::int64_t k, std::int64_t count, float lower) const {
    return {k == 0 ? -1e30 : lower + k * cell_size_ - edgeMargin(),
            k == count - 1 ? 1e30 : lower + (k + 1) * cell_size_ + edgeMargin()};
  }
  // Calls f for cell c's points with floor <= z < ceiling within sqrt(r2) of (x, y).
  template <class F>
  void visitCell(std::size_t c, double floor, double ceiling, float x, float y, float r2, F& f) const;
  // Sorts points_[begin, end) by z, highest first, stably.
  void sortHighestFirst(std::uint32_t begin, std::uint32_t end);
  // Cell coordinate, clamped to [-1, n] so that far-away queries cannot overflow.
  static std::int64_t cellCoordinate(float offset, float inv_cell, std::int64_t n) {
    const double c = static_cast<double>(offset) * inv_cell;
    if (!(c >= -1.0)) return -1;  // also NaN
    if (c >= static_cast<double>(n)) return n;
    return floorToInt(c);
  }
  std::int64_t cellX(float x) const { return cellCoordinate(x - lower_.x(), inv_cell_, nx_); }
  std::int64_t cellY(float y) const { return cellCoordinate(y - lower_.y(), inv_cell_, ny_); }

  std::vector<Point> points_;
  std::vector<std::uint32_t> cell_start_;  // size nx*ny+1, prefix sums of counts
  std::vector<float> cell_max_z_;          // size nx*ny, highest z in each cell (-inf if empty)
  Eigen::Vector2f lower_ = Eigen::Vector2f::Zero();
  Eigen::Vector2f upper_ = Eigen::Vector2f::Zero();
  double cell_size_ = 1.0;
  float inv_cell_ = 1.0f;
  std::int64_t nx_ = 0;
  std::int64_t ny_ = 0;
};

template <class F>
void GridIndex2D::forEachRowSpan(float x, float y, float r, F&& f) const {
  if (points_.empty() || !std::isfinite(x) || !std::isfinite(y) || !(r >= 0.0f) || !std::isfinite(r)) return;
  const std::int64_t x0 = cellX(x - r), x1 = cellX(x + r);
  const std::int64_t y0 = cellY(y - r), y1 = cellY(y + r);
  if (x1 < 0 || y1 < 0 || x0 >= nx_ || y0 >= ny_) return;
  for (std::int64_t cy = std::max<std::int64_t>(y0, 0); cy <= std::min(y1, ny_ - 1); ++cy) {
    const std::int64_t row = cy * nx_;
    const Point* const first = points_.data();
    f(first + cell_start_[row + std::max<std::int64_t>(x0, 0)], first + cell_start_[row + std::min(x1, nx_ - 1) + 1]);
  }
}

template <class F>
void GridIndex2D::forEachInRadius(float x, float y, float r, F&& f) const {
  const float r2 = r * r;
  forEachRowSpan(x, y, r, [&](const Point* begin, const Point* end) {
    for (const Point* p = begin; p != end; ++p) {
      const float dx = p->x() - x, dy = p->y() - y;
      if (dx * dx + dy * dy <= r2) f(*p);
    }
  });
}

template <class F>
void GridIndex2D::visitCell(std::size_t c, double floor, double ceiling, float x, float y, float r2, F& f) const {
  const double top = static_cast<double>(cell_max_z_[c]);
  if (!(top >= floor)) return;  // the whole cell is below
  const Point* p = points_.data() + cell_start_[c];
  const Point* const end = points_.data() + cell_start_[c + 1];
  if (top >= ceiling)  // highest first (a NaN z sorts last): skip those above
    p = std::partition_point(p, end, [&](const Point& q) { return static_cast<double>(q.z()) >= ceiling; });
  for (; p != end; ++p) {
    if (static_cast<double>(p->z()) < floor) break;  // so is every later point
    const float dx = p->x() - x, dy = p->y() - y;
    if (dx * dx + dy * dy <= r2) f(*p);
  }
}

template <class FloorOfCell, class F>
void GridIndex2D::forEachInRadiusAbove(float x, float y, float r, FloorOfCell&& floor_of_cell, F&& f) const {
  if (points_.empty() || !std::isfinite(x) || !std::isfinite(y) || !(r >= 0.0f) || !std::isfinite(r)) return;
  const std::int64_t x0 = cellX(x - r), x1 = cellX(x + r);
  const std::int64_t y0 = cellY(y - r), y1 = cellY(y + r);
  if (x1 < 0 || y1 < 0 || x0 >= nx_ || y0 >= ny_) return;
  const float r2 = r * r;
  for (std::int64_t cy = std::max<std::int64_t>(y0, 0); cy <= std::min(y1, ny_ - 1); ++cy) {
    const std::int64_t row = cy * nx_;
    const auto [ylo, yhi] = cellEdges(cy, ny_, lower_.y());
    for (std::int64_t cx = std::max<std::int64_t>(x0, 0); cx <= std::min(x1, nx_ - 1); ++cx) {
      const std::size_t c = static_cast<std::size_t>(row + cx);
      if (cell_start_[c] == cell_start_[c + 1]) continue;
      const auto [xlo, xhi] = cellEdges(cx, nx_, lower_.x());
      visitCell(c, floor_of_cell(Eigen::Vector2d(xlo, ylo), Eigen::Vector2d(xhi, yhi)),
                std::numeric_limits<double>::infinity(), x, y, r2, f);
    }
  }
}

template <class F>
void GridIndex2D::forEachInRadiusNearPlane(float x, float y, float r, const Eigen::Vector3d& c,
                                           const Eigen::Vector3d& n, double lowest, double highest, F&& f) const {
  forEachInRadiusNearPlaneByCell(x, y, r, c, n, lowest, [lowest](std::size_t) { return lowest; }, highest, f);
}

template <class LowestOfCell, class F>
void GridIndex2D::forEachInRadiusNearPlaneByCell(float x, float y, float r, const Eigen::Vector3d& c,
                                                 const Eigen::Vector3d& n, double lowest,
                                                 LowestOfCell&& lowest_of_cell, double highest, F&& f) const {
  if (!(n.z() > 0.0)) {
    forEachInRadius(x, y, r, f);
    return;
  }
  if (points_.empty() || !std::isfinite(x) || !std::isfinite(y) || !(r >= 0.0f) || !std::isfinite(r)) return;
  const std::int64_t x0 = std::max<std::int64_t>(cellX(x - r), 0), x1 = std::min(cellX(x + r), nx_ - 1);
  const std::int64_t y0 = std::max<std::int64_t>(cellY(y - r), 0), y1 = std::min(cellY(y + r), ny_ - 1);
  if (x1 < x0 || y1 < y0) return;
  const float r2 = r * r;
  const double margin = edgeMargin(), inverse_nz = 1.0 / n.z();
  // Over a cell's box (cellEdges) n.xy·(xy − c.xy) lies between the sums of each axis'
  // smaller and larger corner term.
  const auto terms = [](double a, std::pair<double, double> e, double centre) {
    const double u = a * (e.first - centre), v = a * (e.second - centre);
    return std::pair<double, double>{std::min(u, v), std::max(u, v)};
  };
  std::vector<std::pair<double, double>> column(static_cast<std::size_t>(x1 - x0 + 1));
  for (std::int64_t cx = x0; cx <= x1; ++cx)
    column[static_cast<std::size_t>(cx - x0)] = terms(n.x(), cellEdges(cx, nx_, lower_.x()), c.x());
  for (std::int64_t cy = y0; cy <= y1; ++cy) {
    const auto [ylo, yhi] = cellEdges(cy, ny_, lower_.y());
    // The columns whose cells reach the disc in this row.
    const double dy = std::max({0.0, ylo - y, y - yhi});
    if (dy > r) continue;
    const double half = std::sqrt(static_cast<double>(r) * r - dy * dy) + margin;
    const std::int64_t first = std::max(x0, cellX(static_cast<float>(x - half)));
    const std::int64_t last = std::min(x1, cellX(static_cast<float>(x + half)));
    const auto [row_least, row_most] = terms(n.y(), {ylo, yhi}, c.y());
    const double ceiling_base = c.z() + (highest - row_least) * inverse_nz;
    const std::int64_t row = cy * nx_;
    for (std::int64_t cx = first; cx <= last; ++cx) {
      const std::size_t k = static_cast<std::size_t>(row + cx);
      if (cell_start_[k] == cell_start_[k + 1]) continue;
      const auto [col_least, col_most] = column[static_cast<std::size_t>(cx - x0)];
      const auto floorOver = [&](double least) { return c.z() + (least - row_most) * inverse_nz - col_most * inverse_nz; };
      if (!(static_cast<double>(cell_max_z_[k]) >= floorOver(lowest))) continue;  // below even `lowest`
      visitCell(k, floorOver(static_cast<double>(lowest_of_cell(k))), ceiling_base - col_least * inverse_nz, x, y,
                r2, f);
    }
  }
}

}  // namespace pe_rrtstar
