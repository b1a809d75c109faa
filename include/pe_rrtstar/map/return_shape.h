#pragma once
/// \file
/// Facts about the shape of the returns around each map point: solid or not, one surface
/// layer or not. They depend on the map alone, so each is computed once.

#include "pe_rrtstar/map/point_cloud_map.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>

namespace pe_rrtstar {

/// Memoised, per-return tests that tell a rock's surface from vegetation at the same height.
///
/// - *Solid*: no return within 0.1 m horizontally lies more than 0.1 m below the point.
///   Vegetation scatters its returns in depth; a rock's cap hides what is under it, and a
///   trunk's own returns run down beside it.
/// - *Single layer*: among the returns within 4 map cells horizontally and 0.1 m of the
///   point's height, at most 1.5 per occupied column of the map's grid, and those columns
///   cover at least half of the disc. A surface shows one return a column; vegetation at
///   step height two or more (its own and those under it), a stray return covers nothing
///   around it. First, and memoised per index cell, the returns of the point's whole index
///   cell must hold no more than 1.5 a column: inside vegetation every point is ruled out
///   at once.
///
/// The map's grid has the side `map_resolution` (metres) and is aligned with the input
/// frame's axes and origin, as PCL's VoxelGrid lays it out; the rule is meant for a map
/// filtered to that grid (about one return per occupied voxel). Points are the map's
/// local points (PointCloudMap::local()), by index. Thread-safe: concurrent callers may
/// compute the same fact twice, never a different one. Memory: one byte per return for
/// each fact and one per index cell.
class ReturnShape {
 public:
  /// Horizontal radius of the solid test and the drop below the point it looks for, metres.
  static constexpr double kSolidRadius = 0.1, kSolidDrop = 0.1;
  /// The single-layer test's disc (map cells), depth band (metres), bound on returns per
  /// occupied column and the disc's share the columns must cover.
  static constexpr double kLayerRadius = 4.0, kLayerDepth = 0.1, kLayerReturnsPerColumn = 1.5,
                          kLayerCoverage = 0.5;

  /// \throws InputError if map is null or map_resolution is not finite and > 0.
  ReturnShape(std::shared_ptr<const PointCloudMap> map, double map_resolution);

  /// Whether local point `i` (< map size) is solid.
  bool solid(std::size_t i) const;
  /// Whether local point `i` lies in a single surface layer (its cell's test included).
  bool singleLayer(std::size_t i) const;
  /// Whether index cell `c` (< GridIndex2D::cellCount()) may hold single-layer points.
  bool singleLayerCell(std::size_t c) const;

  double mapResolution() const { return resolution_; }

 private:
  using Memo = std::unique_ptr<std::atomic<std::uint8_t>[]>;  // 0 unknown, 1 true, 2 false

  std::shared_ptr<const PointCloudMap> map_;
  double resolution_;
  double columns_per_metre_;  // 1 / resolution_, for the hot column computation
  Memo solid_, layer_, layer_cells_;
};

}  // namespace pe_rrtstar
