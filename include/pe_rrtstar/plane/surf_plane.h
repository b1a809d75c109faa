#pragma once
/// \file
/// The Surf-Plane (paper IV-C.2): a robust plane fitted to the map points around a location.

#include "pe_rrtstar/map/floor_grid.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/plane/orientation.h"

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// Parameters of the Surf-Plane fit. Defaults suit a ground robot's map at 2 cm resolution;
/// airborne data (~1 pt/m²) needs a radius and threshold of metres.
struct SurfPlaneOptions {
  double radius = 0.15;            ///< Radius of the vertical cylinder of points, metres (paper: 0.15).
  std::size_t min_points = 10;     ///< Fewer points than this in the cylinder: no surface. At least 3.
  double inlier_threshold = 0.02;  ///< RANSAC inlier distance to the plane, metres (one map cell).
  double max_tilt = 1.0471975511965976;  ///< Candidate planes steeper than this are not ground, rad (60°).
  std::size_t max_iterations = 100;      ///< Upper bound on RANSAC iterations.
  double confidence = 0.99;        ///< Stop once an all-inlier sample was drawn with this probability.
  double kappa_roll = 1.0;         ///< κ_r: σ²_roll = κ_r Σ[n·(p_k−c)]²/(K−1), rad²/m².
  double kappa_pitch = 1.0;        ///< κ_p: likewise for pitch, rad²/m².
  /// Points higher than this above the fitted plane are overhead (a tree's canopy, above the
  /// robot) and are left out of K and the variances, m. Infinity keeps every point.
  double overhead_clearance = 1.5;
  /// The final least-squares fit takes the points within this many robust standard
  /// deviations of the RANSAC plane (1.4826 × the median over footprint cells of each
  /// cell's median distance), clamped to [inlier_threshold, 4 inlier_threshold]; 0 keeps
  /// the RANSAC band, inlier_threshold.
  double refine_sigmas = 2.5;
  /// SurfPlaneFitter::fit sets the plane's tilt, and measures density_gradient, over the
  /// map's points within this many times `radius` (>= 1; 1: the fit's own points); the
  /// height at the centre stays that of the fit over `radius`. Tilt and gradient noise fall
  /// about as (disc radius)⁻², while the ground's slope and the vegetation's height change
  /// over metres. fitSurfPlane() uses the points it is given for both.
  double tilt_radius_factor = 1.5;
  /// The tilt's disc is never narrower than this, metres (0: tilt_radius_factor alone).
  /// SPlaneEstimator sets it from the map's resolution, whatever it is given
  /// (EstimatorParameters::coarse_map_tilt_radius).
  double min_tilt_radius = 0.0;
  /// A column of density_gradient's grid (inlier_threshold wide) holding a point more than
  /// this above the plane, and not overhead, is rigid structure (a trunk's or a rock's
  /// side) and is left out of density_gradient with its area, metres; infinity keeps every
  /// column. Vegetation does not stand this far above its own top, and a trunk just outside
  /// the fit's disc but inside the wider one would otherwise read as a steep change of
  /// density.
  double rigid_height = 0.3;
  /// Whether fits measure density_gradient (false: it stays zero). It costs about a sixth
  /// of a fit (docs/benchmarks.md) and only the tilt trend reads it, so SPlaneEstimator
  /// sets this from its mode and tilt_trend, whatever it is given.
  bool measure_density_gradient = true;
  /// SurfPlaneFitter leaves out, before fitting, the points more than overhead_clearance
  /// above the floor within this distance (FloorGrid: its fifth lowest return, so that a
  /// few stray returns below the ground do not set it), metres; 0 turns it off.
  /// Inside a trunk the map holds only the canopy, metres up: with the floor taken outside
  /// the trunk, such a disc has no surface instead of a plane in the canopy. It must exceed
  /// the thickest trunk's radius; ground steeper than about 55° over that distance would
  /// lose points.
  double floor_window = 0.5;
  std::uint64_t seed = 0;          ///< Base seed; each query mixes its location into it.

  /// Radius of the disc the tilt is fitted over, metres: max(1, tilt_radius_factor) × radius,
  /// or min_tilt_radius if that is wider.
  double tiltRadius() const {
    return std::max((tilt_radius_factor > 1.0 ? tilt_radius_factor : 1.0) * radius, min_tilt_radius);
  }

  /// \throws InputError naming the first invalid field and its value.
  void validate() const;
};

/// Why a fit has no surface.
enum class SurfPlaneStatus {
  kOk,           ///< A plane was fitted.
  kTooFewPoints, ///< Fewer than min_points points in the cylinder.
  kDegenerate,   ///< The points do not span a plane (colinear, or every candidate too steep).
};

/// The Surf-Plane at a location: the top of whatever the map shows there (the ground, or
/// the top of the vegetation). Heights and centre are in the frame of the points given.
struct SurfPlane {
  SurfPlaneStatus status = SurfPlaneStatus::kTooFewPoints;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< (x, y, plane height at (x, y)), metres.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ(); ///< Upward unit normal.
  double roll = 0.0;       ///< rad, REP-103 at yaw 0 (see orientation.h).
  double pitch = 0.0;      ///< rad.
  double var_z = 0.0;      ///< σ²_z: mean squared vertical residual to the plane, m².
  double var_roll = 0.0;   ///< σ²_roll, rad².
  double var_pitch = 0.0;  ///< σ²_pitch, rad².
  std::size_t points = 0;  ///< K: points in the cylinder, overhead points excluded.
  std::size_t overhead = 0;  ///< Points in the cylinder higher than overhead_clearance above the plane.
  std::size_t inliers = 0; ///< Points within inlier_threshold of the final plane.
  /// ∇K: how fast K would change per metre of moving the disc, points/m, if the disc were
  /// fully covered: the K points' first moment about the mean of the covered part of the
  /// disc (the disc clipped to the inlier_threshold-sized cells that hold points), divided
  /// by that part's second moment about its mean, times πr². On a fully covered disc of
  /// radius r this is 4 Σ_k (x_k − x, y_k − y) / r², exact for a density linear across it;
  /// a disc reaching past the map's edge or into a hole reads no gradient from its missing
  /// side. Cells empty by chance count as holes, which lowers it where points are sparse
  /// (11% on the unit test's layer). 0 on a uniform density. SurfPlaneFitter::fit
  /// measures it over the tilt's disc (tiltRadius()), with this plane's overhead rule and
  /// without rigid columns (rigid_height), and scales it to this disc's K. Zero when the
  /// options say not to measure it (measure_density_gradient).
  Eigen::Vector2d density_gradient = Eigen::Vector2d::Zero();

  bool valid() const { return status == SurfPlaneStatus::kOk; }
  double z() const { return center.z(); }
};

/// Reusable buffers for Surf-Plane fits. A fit that is given one allocates nothing once the
/// buffers have grown to the largest cylinder seen; without one, each fit allocates its own.
/// Not thread-safe: use one workspace per thread. Its contents are private to the fit.
class SurfPlaneWorkspace {
 public:
  SurfPlaneWorkspace();
  ~SurfPlaneWorkspace();
  SurfPlaneWorkspace(SurfPlaneWorkspace&&) noexcept;
  SurfPlaneWorkspace& operator=(SurfPlaneWorkspace&&) noexcept;

  struct Buffers;  ///< Defined in the implementation only.
  Buffers& buffers() { return *buffers_; }

 private:
  std::unique_ptr<Buffers> buffers_;
};

/// Fits the Surf-Plane to `points` (any frame, metres) around (x, y).
///
/// RANSAC over 3-point samples (iterations adapted to the inlier ratio, steep candidates
/// rejected), then least-squares refinement on the inliers, so a trunk or a stone in the
/// cylinder does not tilt the plane; then a last least-squares fit over the band that the
/// points' own spread sets (refine_sigmas), so that the whole layer of vegetation returns
/// sets the tilt, not a one-cell slice of it. The least-squares fits minimise vertical
/// residuals, since returns scatter vertically through vegetation. The normal points up.
/// Variances, over the K points of the cylinder that are not overhead (see
/// overhead_clearance):
///   σ²_z = Σ_k (z_k − z_plane(x_k, y_k))² / (K−1),
///   σ²_roll = κ_r Σ_k [n·(p_k − c)]² / (K−1), σ²_pitch likewise with κ_p.
/// The paper writes z_Surf (the centre height) in σ²_z; we use the plane's height at each
/// point, so that σ²_z measures roughness, not the slope already counted by τ.
/// Deterministic for a given `seed`.
SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed);

/// As above, with `workspace`'s buffers.
SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed, SurfPlaneWorkspace& workspace);

/// Why `map` is too sparse for Surf-Planes of `options`, "" if it is not: a cylinder of
/// options.radius typically holds fewer than options.min_points of its points
/// (PointCloudMap::typicalPointsWithin), so most fits would find too few and most places
/// would read as having no surface. Names the typical count and the radius, to the
/// centimetre above, whose cylinder typically holds min_points.
std::string sparseMapProblem(const PointCloudMap& map, const SurfPlaneOptions& options);

/// Fits Surf-Planes on a map. Thread-safe: fit() is const and keeps no state (a workspace
/// passed to it belongs to the calling thread).
class SurfPlaneFitter {
 public:
  /// \throws InputError if the options are invalid. The map must outlive the fitter.
  SurfPlaneFitter(const PointCloudMap& map, const SurfPlaneOptions& options);

  /// The Surf-Plane at input-frame (x, y); the result is in the input frame. Fitted as
  /// fitSurfPlane() does over the points within options.radius, then tilted to the
  /// least-squares plane of the points within options.tiltRadius() in the fit's band
  /// (refitted until the normal settles, no steeper than max_tilt), through the fit's centre
  /// height. The RANSAC seed is mixed from options.seed and (x, y), so the same query gives
  /// the same plane in any order and on any thread.
  SurfPlane fit(double x, double y) const;

  /// As fit(x, y), with `workspace`'s buffers (no allocation once warm).
  SurfPlane fit(double x, double y, SurfPlaneWorkspace& workspace) const;

  /// The same plane's height at (x, y) and its count K (SurfPlane::points), for a caller
  /// that needs no more: fitted over options.radius only, without the wider tilt disc and
  /// without density_gradient (zero), so its normal and variances are those of the plane
  /// radius's own fit. The centre height and K equal fit()'s, which tilts the plane through
  /// that height; only the plane radius's points are read.
  SurfPlane fitHeight(double x, double y, SurfPlaneWorkspace& workspace) const;

  const SurfPlaneOptions& options() const { return options_; }
  const PointCloudMap& map() const { return map_; }

 private:
  // The fit over options.radius with its tilt over `disc` (>= radius) and ∇K if asked.
  SurfPlane fitWithin(double x, double y, double disc, bool measure_gradient, SurfPlaneWorkspace& workspace) const;

  const PointCloudMap& map_;
  SurfPlaneOptions options_;
  std::optional<FloorGrid> floor_;  // with floor_window > 0
};

}  // namespace pe_rrtstar
