#pragma once
/// \file
/// The point-cloud map: loading (PCD, PLY), re-centring, and cylinder queries.

#include "pe_rrtstar/map/grid_index_2d.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// What loading a cloud found.
struct MapLoadReport {
  std::string path;             ///< The file read (empty when built from memory).
  std::string format;           ///< "pcd" or "ply" ("memory" when built from memory).
  std::size_t points_read = 0;  ///< Points in the input, finite or not.
  std::size_t dropped_non_finite = 0;  ///< Points with a NaN or infinite coordinate.
};

/// Options of the map.
struct PointCloudMapOptions {
  /// Side of the spatial index's square cells in metres; <= 0 chooses it from the
  /// point density (about 16 points a cell).
  double index_cell_size = 0.0;
};

/// An immutable 3D point-cloud map with a 2D spatial index.
///
/// Points are kept as float relative to an origin chosen at load time (the rounded centre
/// of the bounding box), so UTM-scale coordinates (x ~ 5e5 m, y ~ 5e6 m) lose no precision
/// in arithmetic. Every public coordinate — query arguments, bounds, origin — is in the
/// input's frame (metres, double); local() and the index work in the re-centred frame.
/// Thread-safe for concurrent reads.
class PointCloudMap {
 public:
  PointCloudMap() = default;

  /// Loads a PCD (ascii, binary, binary_compressed) or PLY file whose x, y, z fields are
  /// float or double. Non-finite points are dropped and counted in loadReport().
  /// \throws InputError if the file is missing, unreadable, corrupt, lacks x/y/z, or has no
  ///         finite point; the message names the file and the problem.
  static PointCloudMap load(const std::string& path, const PointCloudMapOptions& options = {});

  /// Builds a map from points in the input frame (metres); non-finite points are dropped.
  static PointCloudMap fromPoints(const std::vector<Eigen::Vector3d>& points,
                                  const PointCloudMapOptions& options = {});

  std::size_t size() const { return index_.size(); }
  bool empty() const { return index_.empty(); }
  const MapLoadReport& loadReport() const { return report_; }

  /// Input-frame coordinates of the local frame's origin.
  const Eigen::Vector3d& origin() const { return origin_; }

  /// 2D bounding box of the points, input frame.
  Eigen::Vector2d lowerBound() const { return origin_.head<2>() + index_.lower().cast<double>(); }
  Eigen::Vector2d upperBound() const { return origin_.head<2>() + index_.upper().cast<double>(); }

  /// Converts between the input frame (double) and the local frame (float).
  Eigen::Vector3f toLocal(const Eigen::Vector3d& p) const { return (p - origin_).cast<float>(); }
  Eigen::Vector3d toInput(const Eigen::Vector3f& p) const { return p.cast<double>() + origin_; }

  /// The spatial index over the local-frame points.
  const GridIndex2D& local() const { return index_; }

  /// The points a vertical cylinder of radius r (metres) typically holds: π r² times the
  /// index's median density over its occupied cells (GridIndex2D::medianOccupiedDensity).
  /// A Surf-Plane radius whose cylinder typically holds fewer than the fit's min_points is
  /// too small for the map: most fits would find too few points.
  double typicalPointsWithin(double r) const;

  /// Appends the local-frame points within horizontal distance r (metres) of the
  /// input-frame location (x, y) to `out`: a vertical cylinder query.
  void cylinderQuery(double x, double y, double r, std::vector<Eigen::Vector3f>& out) const;

 private:
  PointCloudMap(std::vector<Eigen::Vector3f> local_points, const Eigen::Vector3d& origin,
                MapLoadReport report, const PointCloudMapOptions& options);

  GridIndex2D index_;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();
  MapLoadReport report_;
};

}  // namespace pe_rrtstar
