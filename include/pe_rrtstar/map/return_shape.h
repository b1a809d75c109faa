#pragma once
/// \file
/// Facts about the shape of the returns around each map point: solid or not, one surface
/// layer or not. They depend on the map alone, so each is computed once.

#include "pe_rrtstar/common/integer_floor.h"
#include "pe_rrtstar/map/point_cloud_map.h"

#include <Eigen/Core>

#include <array>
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
///   cell must hold no more than 1.5 a column (inside vegetation every point is ruled out
///   at once), and 90% of the columns of the cell's tile of the grid (a fixed block of
///   8 × 8 columns) must hold a return: on a map sparser than its grid, vegetation's
///   scattered returns would fill the finer columns about one each.
///
/// The map's grid has the side `map_resolution` (metres) and the input frame's axes; it
/// starts at the input frame's origin, as PCL's VoxelGrid lays it out, unless the returns
/// cluster at another phase of the columns (gridOffset()). The rule is meant for a map
/// filtered to that grid (about one return per occupied voxel). Points are the map's
/// local points (PointCloudMap::local()), by index. Thread-safe: concurrent callers may
/// compute the same fact twice, never a different one. Memory: one byte per return for
/// each fact, one per index cell and one per tile (while the tiles are no more than the
/// index cells).
class ReturnShape {
 public:
  /// Horizontal radius of the solid test and the drop below the point it looks for, metres.
  static constexpr double kSolidRadius = 0.1, kSolidDrop = 0.1;
  /// The single-layer test's disc (map cells), depth band (metres), bound on returns per
  /// occupied column and the disc's share the columns must cover.
  static constexpr double kLayerRadius = 4.0, kLayerDepth = 0.1, kLayerReturnsPerColumn = 1.5,
                          kLayerCoverage = 0.5;
  /// The share of its tile's columns that must hold a return for a cell to hold
  /// single-layer points (the tile holding the cell's highest return).
  static constexpr double kLayerFill = 0.9;

  /// \throws InputError if map is null, map_resolution is not finite and > 0, or the map
  ///         spans more than 10^12 of its columns.
  ReturnShape(std::shared_ptr<const PointCloudMap> map, double map_resolution);

  /// Whether local point `i` (< map size) is solid.
  bool solid(std::size_t i) const;
  /// Whether local point `i` lies in a single surface layer (its cell's test included).
  bool singleLayer(std::size_t i) const;
  /// Whether index cell `c` (< GridIndex2D::cellCount()) may hold single-layer points.
  bool singleLayerCell(std::size_t c) const;

  double mapResolution() const { return resolution_; }
  /// Where the grid's columns start, metres in the input frame: (0, 0) (the input frame's
  /// own grid, as a voxel filter lays it out) unless the returns cluster at one phase of
  /// the columns, in which case the grid is shifted so that they lie at the columns'
  /// centres (a lattice of points at multiples of map_resolution would otherwise straddle
  /// the column edges, float rounding scattering them over two columns).
  const Eigen::Vector2d& gridOffset() const { return offset_; }

  /// The median share of occupied columns in windows of 8 × 8 map-grid columns around
  /// the highest return of up to 1024 index cells spread evenly over the map: near 1 on a
  /// map sampled at map_resolution (a surface fills its columns), about (map_resolution /
  /// spacing)² on one whose surfaces' returns lie `spacing` apart, where the single-layer
  /// test reads vegetation as a surface (docs/design.md, "Steps").
  double columnOccupancy() const { return occupancy_; }

 private:
  using Memo = std::unique_ptr<std::atomic<std::uint8_t>[]>;  // 0 unknown, 1 true, 2 false
  using Column = std::array<std::int64_t, 2>;
  static constexpr std::size_t kOccupancySamples = 1024;
  static constexpr std::int64_t kFillWindow = 8;  // columns

  void alignGrid();
  // The grid column holding a local point; inline, as the single-layer test takes it for
  // every return around each point it decides. Finite: the map's points are, and the
  // constructor bounds the columns across the map.
  Column columnOf(const Eigen::Vector3f& local) const {
    return {floorToInt((static_cast<double>(local.x()) + shift_.x()) * columns_per_metre_),
            floorToInt((static_cast<double>(local.y()) + shift_.y()) * columns_per_metre_)};
  }
  double fillFrom(const Column& corner) const;
  Column tileOf(const Eigen::Vector3f& local) const;  // the kFillWindow-column tile of a local point
  bool filledTile(const Eigen::Vector3f& local) const;
  double medianOccupancy() const;

  std::shared_ptr<const PointCloudMap> map_;
  double resolution_;
  double columns_per_metre_;  // 1 / resolution_, for the hot column computation
  double occupancy_ = 0.0;
  Eigen::Vector2d offset_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d shift_ = Eigen::Vector2d::Zero();  // local → grid frame: origin − offset
  Memo solid_, layer_, layer_cells_, filled_tiles_;
  Column first_tile_{}, tiles_{};  // the tiles over the points' bounding box
};

}  // namespace pe_rrtstar
