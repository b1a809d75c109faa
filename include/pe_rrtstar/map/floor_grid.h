#pragma once
/// \file
/// The lowest map return near each location, for telling what is overhead.

#include "pe_rrtstar/map/grid_index_2d.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pe_rrtstar {

/// The floor within about `window` metres of a location: a grid of window/2 cells over the
/// points' extent, each holding the fifth lowest z of the returns in the 5 × 5 block of
/// cells centred on it, so that lowestNear(x, y) looks at least `window` and at most
/// 1.5 `window` along each axis from (x, y). The fifth, not the lowest: up to four stray
/// returns below the ground (multipath, noise) in a block do not set it. In the points'
/// (local) frame, metres. On a map so sparse that the cells would outnumber its returns
/// four to one (and 2^20), the cells grow to that count, and the block with them.
///
/// Inside a trunk a LiDAR sees no ground, only the canopy metres above: a Surf-Plane there
/// fits the canopy. Measured from the lowest return nearby, which lies outside the trunk
/// when `window` exceeds its radius, the canopy is overhead.
class FloorGrid {
 public:
  /// \throws InputError if window is not finite and > 0.
  FloorGrid(const GridIndex2D& points, double window);

  /// The floor's z near local (x, y); +infinity where the block holds fewer than five
  /// returns or (x, y) is outside the grid.
  float lowestNear(float x, float y) const;

  double window() const { return window_; }

 private:
  double window_;
  float cell_ = 1.0f, inv_cell_ = 1.0f;
  Eigen::Vector2f lower_ = Eigen::Vector2f::Zero();
  std::int64_t nx_ = 0, ny_ = 0;
  std::vector<float> lowest_;  // by cell, row-major: the 5 × 5 block's fifth lowest z
};

}  // namespace pe_rrtstar
