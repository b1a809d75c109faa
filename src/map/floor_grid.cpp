#include "pe_rrtstar/map/floor_grid.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/lowest.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace pe_rrtstar {
namespace {

constexpr std::int64_t kReach = 2;  // cells on each side: a 5 × 5 block
constexpr double kMaxCellsPerReturn = 4.0;

// The floor is the kLowest-th lowest return of the block, not the lowest: real LiDAR has
// isolated returns below the ground (multipath, noise), and one of them 2 m down made every
// return above it overhead, no surface for a metre around (docs/reliability.md).
constexpr std::size_t kLowest = 5;
using Lowest = std::array<float, kLowest>;  // ascending, padded with +infinity

Lowest noneYet() {
  Lowest l;
  l.fill(std::numeric_limits<float>::infinity());
  return l;
}

// The kLowest lowest of two such lists: those of their union.
Lowest merged(const Lowest& a, const Lowest& b) {
  Lowest out;
  std::size_t i = 0, j = 0;
  for (float& o : out) o = (j >= kLowest || (i < kLowest && a[i] <= b[j])) ? a[i++] : b[j++];
  return out;
}

// In place: each cell's list becomes that of its 2·kReach + 1 neighbours along one axis of
// a row-major grid (the kLowest lowest of a union are among each part's kLowest lowest, so
// the 5 × 5 block is one pass along x and one along y).
void lowestAlong(std::vector<Lowest>& v, std::int64_t nx, std::int64_t ny, bool along_x) {
  const std::int64_t n = along_x ? nx : ny, lines = along_x ? ny : nx;
  std::vector<Lowest> line(static_cast<std::size_t>(n));
  for (std::int64_t l = 0; l < lines; ++l) {
    const auto at = [&](std::int64_t i) -> Lowest& {
      return v[static_cast<std::size_t>(along_x ? l * nx + i : i * nx + l)];
    };
    for (std::int64_t i = 0; i < n; ++i) line[static_cast<std::size_t>(i)] = at(i);
    for (std::int64_t i = 0; i < n; ++i) {
      Lowest m = noneYet();
      // A list whose lowest is no lower than m's highest adds nothing: on a sparse map most
      // cells are empty, and the merge would dominate the build.
      for (std::int64_t j = std::max<std::int64_t>(0, i - kReach); j <= std::min(n - 1, i + kReach); ++j)
        if (const Lowest& other = line[static_cast<std::size_t>(j)]; other.front() < m.back()) m = merged(m, other);
      at(i) = m;
    }
  }
}

}  // namespace

FloorGrid::FloorGrid(const GridIndex2D& points, double window) : window_(window) {
  if (!(window > 0.0) || !std::isfinite(window))
    throw InputError("floor grid: window must be finite and > 0 m (got " + std::to_string(window) + ")");
  if (points.empty()) return;
  lower_ = points.lower();
  const Eigen::Vector2f extent = points.upper() - lower_;
  // Memory: at most kMaxCellsPerReturn cells a return (and 2^20 in any case), each 20 bytes
  // while the grid is built; on a map that sparse the cells grow and the block with them.
  const double area = (static_cast<double>(extent.x()) + window) * (static_cast<double>(extent.y()) + window);
  const double max_cells = std::max(static_cast<double>(1 << 20), kMaxCellsPerReturn * static_cast<double>(points.size()));
  cell_ = static_cast<float>(std::max(0.5 * window, std::sqrt(area / max_cells)));
  inv_cell_ = 1.0f / cell_;
  nx_ = static_cast<std::int64_t>(std::floor(extent.x() * inv_cell_)) + 1;
  ny_ = static_cast<std::int64_t>(std::floor(extent.y() * inv_cell_)) + 1;
  std::vector<Lowest> lowest(static_cast<std::size_t>(nx_ * ny_), noneYet());
  for (const auto& p : points.points()) {
    const auto ix = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.x() - lower_.x()) * inv_cell_), 0, nx_ - 1);
    const auto iy = std::clamp<std::int64_t>(static_cast<std::int64_t>((p.y() - lower_.y()) * inv_cell_), 0, ny_ - 1);
    offerLowest(lowest[static_cast<std::size_t>(iy * nx_ + ix)].data(), kLowest, p.z());
  }
  lowestAlong(lowest, nx_, ny_, true);
  lowestAlong(lowest, nx_, ny_, false);
  lowest_.resize(lowest.size());
  for (std::size_t c = 0; c < lowest.size(); ++c) lowest_[c] = lowest[c].back();
}

float FloorGrid::lowestNear(float x, float y) const {
  const float fx = (x - lower_.x()) * inv_cell_, fy = (y - lower_.y()) * inv_cell_;
  if (!(fx >= 0.0f && fy >= 0.0f) || !(fx < static_cast<float>(nx_) && fy < static_cast<float>(ny_)))
    return std::numeric_limits<float>::infinity();
  return lowest_[static_cast<std::size_t>(static_cast<std::int64_t>(fy) * nx_ + static_cast<std::int64_t>(fx))];
}

}  // namespace pe_rrtstar
