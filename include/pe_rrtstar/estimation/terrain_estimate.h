#pragma once
/// \file
/// What a terrain estimator says about one 2D location, and the interface planners use.

#include "pe_rrtstar/plane/surf_plane.h"

namespace pe_rrtstar {

/// A plane estimate at a location: height of the plane's centre, its orientation (REP-103
/// at yaw 0, see orientation.h) and the variances of the three.
struct PlaneEstimate {
  double z = 0.0;          ///< Height of the plane at the query (x, y), metres.
  double roll = 0.0;       ///< rad.
  double pitch = 0.0;      ///< rad.
  double var_z = 0.0;      ///< m².
  double var_roll = 0.0;   ///< rad².
  double var_pitch = 0.0;  ///< rad².
};

/// Everything estimated at one (x, y): the support plane (S-Plane) of the rigid ground and
/// its judgement, with the intermediate planes that produced it.
struct TerrainEstimate {
  double x = 0.0;  ///< Query, input frame, metres.
  double y = 0.0;
  /// False when nothing supports an estimate here (no Surf-Plane and the mode needs one).
  bool has_surface = false;
  PlaneEstimate support;  ///< S-Plane: the fused estimate of the rigid ground.
  SurfPlane surf;         ///< Surf-Plane fitted on the map (top of the vegetation).
  PlaneEstimate pro;      ///< Pro-Plane: MV-GPR over the robot's trajectory.
  PlaneEstimate ep;       ///< EP-Plane: Surf-Plane minus the predicted vegetation depth.
  double w_z = 0.0;       ///< Fusion weight of the Pro-Plane on z: σ²_EP/(σ²_EP+σ²_Pro).
  double w_roll = 0.0;    ///< Likewise on roll.
  double w_pitch = 0.0;   ///< Likewise on pitch.
  double vegetation_height = 0.0;  ///< h = z_Surf − z_S, metres.
  double slope = 0.0;              ///< s = arccos(cos r cos p) of the S-Plane, rad.
  double uncertainty = 0.0;        ///< ε = σ²_z + μ(σ²_roll + σ²_pitch) of the S-Plane.
  double traversability = 1.0;     ///< τ; τ >= 1 is not traversable.
  /// Share of the Surf-Plane disc's points more than h_crit above the S-Plane: rigid
  /// structure (a trunk, a rock) that the robust fit looked past.
  double rigid_fraction = 0.0;
  bool obstacle = false;           ///< ObsCheck: h > h_crit, or rigid_fraction > obstacle_fraction.
  /// pe: the EP-Plane's tilt was re-read from the support heights around (ring_tilt, or
  /// angle_gate where the planes' tilts disagreed).
  bool tilt_from_ring = false;
  /// pe: the fusion raised the Pro-Plane's variance of an angle to its disagreement with
  /// the EP-Plane's (angle_gate over a smooth top); `pro` keeps the GP's own variances.
  bool angles_gated = false;

  /// A robot may stand here: a surface, no obstacle, τ < 1.
  bool traversable() const { return has_surface && !obstacle && traversability < 1.0; }
};

/// `e` moved to (x, y) along its S-Plane: the same plane, its height taken at (x, y), and
/// x, y set to the query; every other field is e's. For an estimate without a surface only
/// x and y change.
TerrainEstimate movedAlongSupport(TerrainEstimate e, double x, double y);

/// Estimates the terrain at 2D locations. Implementations are thread-safe: estimate() may
/// be called concurrently from several threads.
class TerrainEstimator {
 public:
  virtual ~TerrainEstimator() = default;

  /// The estimate at input-frame (x, y), metres. Never throws for a finite (x, y); a
  /// location outside the data gives has_surface = false.
  virtual TerrainEstimate estimate(double x, double y) const = 0;
};

}  // namespace pe_rrtstar
