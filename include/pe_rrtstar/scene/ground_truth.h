#pragma once
/// \file
/// The ground truth of a scene, loaded from its files, with bilinear lookup.

#include "pe_rrtstar/plane/orientation.h"
#include "pe_rrtstar/scene/grid.h"
#include "pe_rrtstar/scene/obstacle.h"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// True rigid ground (height, upward unit normal), vegetation height above it and the rigid
/// obstacles of a scene, in metres. The fields are sampled on one grid and interpolated
/// bilinearly (the normal is renormalised), so they are defined on the grid's rectangle;
/// callers check contains() first (lookups outside are clamped to the edge).
class GroundTruth {
 public:
  /// Loads a scene written by writeScene(): `path` is the scene directory or its scene.cfg,
  /// whose [scene] section names the grid files and the obstacle file (relative to it).
  /// \throws InputError naming the file and the problem if a file is missing or corrupt or
  ///         the grids do not share one layout.
  static GroundTruth load(const std::string& path);

  /// Builds the truth from grids with one layout (normal components need not be unit).
  /// \throws InputError if the layouts differ.
  GroundTruth(Grid2D ground_height, Grid2D normal_x, Grid2D normal_y, Grid2D normal_z, Grid2D vegetation_height,
              std::vector<Obstacle> obstacles);

  /// Samples analytic fields on a grid of spacing `cell` over [lower, upper] (tests and
  /// tools). `normal` may be empty: it is then taken from central differences of `height`.
  static GroundTruth sample(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double cell,
                            const std::function<double(double, double)>& height,
                            const std::function<Eigen::Vector3d(double, double)>& normal,
                            const std::function<double(double, double)>& vegetation_height,
                            std::vector<Obstacle> obstacles);

  bool contains(double x, double y) const { return height_.contains(x, y); }
  Eigen::Vector2d lower() const { return height_.lower(); }
  Eigen::Vector2d upper() const { return height_.upper(); }

  double groundHeight(double x, double y) const { return height_.bilinear(x, y); }
  /// Upward unit normal of the true ground.
  Eigen::Vector3d groundNormal(double x, double y) const;
  /// Roll/pitch of the true ground (REP-103, see orientation.h), radians.
  RollPitch groundRollPitch(double x, double y) const { return rollPitchFromNormal(groundNormal(x, y)); }
  /// Slope angle of the true ground, radians.
  double slope(double x, double y) const;
  /// Height of the vegetation above the true ground (m), ≥ 0.
  double vegetationHeight(double x, double y) const;
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }

 private:
  Grid2D height_, nx_, ny_, nz_, vegetation_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace pe_rrtstar
