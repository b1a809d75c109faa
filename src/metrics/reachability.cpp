#include "pe_rrtstar/metrics/reachability.h"

#include "truth_area.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <string>
#include <vector>

namespace pe_rrtstar {
namespace {

void requirePositive(const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v))
    throw InputError(std::string("reachability: ") + name + " must be finite and > 0, got " + formatShortest(v));
}

// Cell centres at lower + (i + 0.5)·cell, i in [0, n), covering the truth's rectangle.
class CellGrid {
 public:
  CellGrid(const GroundTruth& truth, double cell) : lower_(truth.lower()), cell_(cell) {
    const Eigen::Vector2d extent = truth.upper() - truth.lower();
    const double nx = std::max(1.0, std::floor(extent.x() / cell)), ny = std::max(1.0, std::floor(extent.y() / cell));
    if (nx * ny > 1e8)
      throw InputError("reachability: a cell of " + formatShortest(cell) + " m over the truth's " +
                       formatShortest(extent.x()) + " x " + formatShortest(extent.y()) + " m makes more than 10^8 cells");
    nx_ = static_cast<int>(nx);
    ny_ = static_cast<int>(ny);
  }
  std::size_t size() const { return static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_); }
  Eigen::Vector2d centre(int ix, int iy) const { return lower_ + cell_ * Eigen::Vector2d(ix + 0.5, iy + 0.5); }
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - lower_.x()) / cell_)), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - lower_.y()) / cell_)), 0, ny_ - 1); }
  std::size_t index(int ix, int iy) const {
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(ix);
  }
  int nx() const { return nx_; }
  int ny() const { return ny_; }

 private:
  Eigen::Vector2d lower_;
  double cell_;
  int nx_ = 1, ny_ = 1;
};

// Each cell's true slope at its centre (rad), or +infinity where the vegetation or an
// obstacle closes it whatever the slope.
std::vector<double> cellSlopes(const GroundTruth& truth, const CellGrid& grid, const ReachabilityOptions& o) {
  std::vector<double> slope(grid.size());
  for (int iy = 0; iy < grid.ny(); ++iy)
    for (int ix = 0; ix < grid.nx(); ++ix) {
      const Eigen::Vector2d c = grid.centre(ix, iy);
      const bool open = truth.vegetationHeight(c.x(), c.y()) <= o.max_vegetation &&
                        !(minClearance(truth.obstacles(), c) < o.clearance);
      slope[grid.index(ix, iy)] = open ? truth.slope(c.x(), c.y()) : std::numeric_limits<double>::infinity();
    }
  return slope;
}

// The least, over 8-connected walks from `from`, of the steepest cell slope along the walk
// (the start's own cell left out: the robot is there): a minimax Dijkstra.
std::vector<double> bottlenecks(const CellGrid& grid, const std::vector<double>& slope, int fx, int fy) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> best(grid.size(), kInf);
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  best[grid.index(fx, fy)] = 0.0;
  open.emplace(0.0, grid.index(fx, fy));
  const auto nx = static_cast<std::size_t>(grid.nx());
  while (!open.empty()) {
    const auto [b, i] = open.top();
    open.pop();
    if (b > best[i]) continue;
    const int ix = static_cast<int>(i % nx), iy = static_cast<int>(i / nx);
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int jx = ix + dx, jy = iy + dy;
        if (jx < 0 || jy < 0 || jx >= grid.nx() || jy >= grid.ny()) continue;
        const std::size_t j = grid.index(jx, jy);
        const double through = std::max(b, slope[j]);
        if (through < best[j]) {
          best[j] = through;
          open.emplace(through, j);
        }
      }
  }
  return best;
}

}  // namespace

Reachability trueReachability(const GroundTruth& truth, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                              double goal_radius, const ReachabilityOptions& options) {
  metrics_detail::requireInsideTruth(truth, start.x(), start.y(), "reachability: the start");
  metrics_detail::requireInsideTruth(truth, goal.x(), goal.y(), "reachability: the goal");
  if (!(goal_radius >= 0.0) || !std::isfinite(goal_radius))
    throw InputError("reachability: the goal radius must be finite and >= 0, got " + formatShortest(goal_radius));
  if (!(options.clearance >= 0.0) || !std::isfinite(options.clearance))
    throw InputError("reachability: clearance must be finite and >= 0, got " + formatShortest(options.clearance));
  requirePositive("max_slope", options.max_slope);
  requirePositive("max_vegetation", options.max_vegetation);
  requirePositive("cell", options.cell);

  const CellGrid grid(truth, options.cell);
  const std::vector<double> slope = cellSlopes(truth, grid, options);
  const int sx = grid.column(start.x()), sy = grid.row(start.y());
  const std::vector<double> through = bottlenecks(grid, slope, sx, sy);
  const int gx = grid.column(goal.x()), gy = grid.row(goal.y());
  // The goal's own cell counts even when no centre lies within the radius (a radius below a cell).
  const auto isGoal = [&](int ix, int iy) {
    return (ix == gx && iy == gy) || (grid.centre(ix, iy) - goal).norm() <= goal_radius;
  };
  Reachability r;
  r.cells = grid.size();
  r.start_passes = slope[grid.index(sx, sy)] <= options.max_slope;
  r.bottleneck_slope = std::numeric_limits<double>::infinity();
  for (int iy = 0; iy < grid.ny(); ++iy)
    for (int ix = 0; ix < grid.nx(); ++ix) {
      const std::size_t i = grid.index(ix, iy);
      const bool passes = slope[i] <= options.max_slope;
      r.passing += passes;
      r.reached += through[i] <= options.max_slope;
      if (!isGoal(ix, iy)) continue;
      r.goal_region_passes = r.goal_region_passes || passes;
      r.bottleneck_slope = std::min(r.bottleneck_slope, through[i]);
    }
  r.reachable = r.bottleneck_slope <= options.max_slope;
  return r;
}

}  // namespace pe_rrtstar
