#pragma once
/// \file
/// Every parameter of the support-plane estimator, settable by name (the same names in
/// `.cfg` files, with `--set` and in code). docs/parameters.md gives each default's reason.

#include "pe_rrtstar/estimation/traversability.h"
#include "pe_rrtstar/gp/fit.h"
#include "pe_rrtstar/gp/training_window.h"
#include "pe_rrtstar/plane/surf_plane.h"

#include <cstddef>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// What the estimator believes the ground is.
enum class EstimatorMode {
  kPe,   ///< PE-RRT*: Pro-Plane and EP-Plane fused by their uncertainty (the paper).
  kPf,   ///< PF-RRT*: the plane fitted on the cloud is the ground; PUTN-style τ.
  kPro,  ///< Proprioception only: the trajectory's MV-GPR; the map is not used.
};

/// "pe", "pf" or "pro". \throws InputError for any other name.
EstimatorMode parseEstimatorMode(const std::string& name);
const char* estimatorModeName(EstimatorMode mode);

/// The largest EstimatorParameters::support_floor_rank.
inline constexpr std::size_t kMaxSupportFloorRank = 16;

/// The estimator's parameters. Units: metres, radians.
struct EstimatorParameters {
  EstimatorMode mode = EstimatorMode::kPe;
  SurfPlaneOptions surf;                ///< plane_radius, inlier_threshold, min_points, kappa_*.
  TraversabilityModel traversability;   ///< h_crit, s_crit, eps_crit, alpha_*, mu.
  double base_height = 0.15;    ///< Odometry origin above the ground contact, along the body z axis, m.
  double pose_variance_z = 1e-4;  ///< σ²_Pro,z,i of a pose's contact height ("from TF"), m².
  /// pe mode: scale the EP-Plane's roll/pitch variances by how much the Surf-Plane's
  /// understate its angle error against the Pro-Plane along the trajectory
  /// (AngleVarianceScale). Off by default (the paper's κ-times-residual variances): it
  /// lowers the angle RMSE (docs/accuracy.md), but far from the drive it hands the angles
  /// to the Pro-Plane, which smooths steep mounds away: planner paths then cross true
  /// slopes of 35–41° (docs/accuracy.md, "Calibrated angle variances").
  bool calibrate_angles = false;
  /// pe mode: the vegetation-depth GP models the depth around a straight line in the
  /// Surf-Plane's point count K (DepthTrend), fitted on the trajectory's contacts, instead
  /// of around a constant. Vegetation returns the LiDAR at several depths, so K grows with
  /// its height; along the drive the line learns by how much. Far from the drive the
  /// constant mean knows nothing of the local vegetation (docs/accuracy.md).
  bool depth_trend = true;
  /// pe mode: the EP-Plane's roll and pitch are the Surf-Plane's less the tilt its density
  /// gradient predicts (TiltTrend), fitted on the trajectory's contacts against the poses'
  /// angles: where vegetation grows taller across the disc, its top is tilted against the
  /// ground (docs/accuracy.md).
  bool tilt_trend = true;
  /// pe mode: the ground is no higher than its own returns. Under vegetation deeper than the
  /// drive saw, the fused S-Plane can sit inside the layer while returns from the ground lie
  /// below it: when the support_floor_rank-th lowest return of the plane's disc (heights
  /// along the vertical) lies more than support_floor_margin below the S-Plane, the plane
  /// comes down, tilt kept, to support_floor_margin above it. The rank leaves up to
  /// rank − 1 stray returns below the ground (multipath) without effect; the margin keeps
  /// bare ground's noise from moving it. 0 turns it off (docs/accuracy.md).
  std::size_t support_floor_rank = 3;  ///< At most kMaxSupportFloorRank.
  double support_floor_margin = 0.03;  ///< m; about twice the S-Plane's height noise.
  /// pe mode: where the EP-Plane is steeper than ring_tilt_slope and its Surf-Plane's height
  /// residuals exceed ring_tilt_roughness (RMS: a curved top, not a tilted layer), its tilt
  /// is re-read from the support heights z − h around it: six Surf-Plane heights on a ring
  /// of the tilt disc's radius (tilt_radius_factor × plane_radius), each less the depth
  /// model's h at its own K, and the centre's, through a plane robust to a ring point on
  /// something else. A bush's rim is the case: the Surf-Plane follows the dome's flank
  /// (30–48° over ground of 10°), the support heights the ground (docs/accuracy.md).
  bool ring_tilt = true;
  double ring_tilt_slope = 0.2617993877991494;  ///< rad (15°, half the default s_crit).
  double ring_tilt_roughness = 0.04;            ///< m, RMS vertical residual of the Surf-Plane.
  /// pe mode: where the EP-Plane's roll or pitch differs from the Pro-Plane's by more than
  /// this many standard deviations of the two combined, the EP-Plane's tilt is re-read from
  /// the ring (ring_tilt, without its slope and roughness limits) and, if the Surf-Plane is
  /// smooth (RMS residual below ring_tilt_roughness: a layer, whose top follows the ground),
  /// the Pro-Plane's variance of each angle that still differs so is raised to the squared
  /// difference before fusion (withAnglesGated). The GP's angle variance beside the drive is
  /// its smoothness assumption, not a measurement: a drive along the foot of a bank
  /// predicts its level ground 1–2 m up the bank with σ of about 1° (docs/accuracy.md).
  /// 0 turns it off.
  double angle_gate = 3.0;
  /// pe, pf: on a map coarser than 2 cm (map_resolution above 0.02 m), the Surf-Plane's
  /// tilt disc is at least coarse_map_tilt_radius × sqrt(map_resolution / 0.02 m) wide
  /// (SurfPlaneOptions::min_tilt_radius): a least-squares tilt's noise grows as the cell
  /// over the disc's radius squared, so that radius gives the tilt on the coarser map the
  /// noise of a disc of coarse_map_tilt_radius on a 2 cm map (the default's, 1.5 × 0.15 m).
  /// On 5 cm maps the default disc spans 4.5 cells and its tilt follows the edges of grass
  /// patches: 0.8–6.7% of normals more than 10° off against 0.1–0.3% at 2 cm, 0.4–1.4% with
  /// this floor (docs/accuracy.md). Metres; 0 turns it off.
  double coarse_map_tilt_radius = 0.225;
  TrainingWindowOptions training;     ///< training_size, training_spacing.
  GpFitOptions gp;                    ///< Hyperparameter fits of both GPs.
  /// Map resolution (point spacing), m: pf mode's sparsity term (the fraction of the disc's
  /// expected points that is missing), and the tilt disc's floor (coarse_map_tilt_radius).
  double map_resolution = 0.02;
  std::size_t cache_capacity = 1u << 17;  ///< Estimates kept per estimator (about 0.4 KiB each); 0 disables the cache.

  /// Sets the parameter `name` from its text `value`.
  /// \throws InputError for an unknown name (listing the known ones) or a value that does
  ///         not parse; range checks are validate()'s.
  void set(const std::string& name, const std::string& value);

  /// The value of `name` as text (round-trips through set()). \throws InputError if unknown.
  std::string get(const std::string& name) const;

  /// The tilt disc's floor for this map_resolution (coarse_map_tilt_radius), metres; 0 on
  /// maps no coarser than 2 cm, where tilt_radius_factor alone sets the disc.
  double minTiltRadius() const;

  /// Every settable name, in a stable order, with a one-line description each.
  static std::vector<std::pair<std::string, std::string>> describe();

  /// \throws InputError naming the first invalid parameter and its value.
  void validate() const;
};

}  // namespace pe_rrtstar
