#pragma once
/// \file
/// Traversability τ of a support plane (paper IV-C.4) and the obstacle check.

#include "pe_rrtstar/estimation/terrain_estimate.h"

namespace pe_rrtstar {

/// τ = α1 s/s_crit + α2 ε/ε_crit + α3 h/h_crit with s = arccos(cos r cos p) and
/// ε = σ²_z + μ(σ²_roll + σ²_pitch), and τ = 1 (not traversable) wherever s >= s_crit:
/// s_crit is the steepest slope the robot climbs, a limit and not only a weight (with
/// α1 = 0.5 the sum alone would reach 1 only at 2 s_crit). ObsCheck: h > h_crit is an
/// obstacle (the paper), and so is a disc whose share of points higher than h_crit above
/// the S-Plane exceeds obstacle_fraction: the robust Surf-Plane fits the ground beside a
/// trunk, so h alone would miss a trunk at the edge of the disc. Defaults are robot-scale (docs/parameters.md
/// gives the reason for each).
struct TraversabilityModel {
  double h_crit = 0.3;         ///< Highest vegetation a wheel pushes through, m.
  double obstacle_fraction = 0.1;  ///< Share of rigid points in the disc that is an obstacle.
  double s_crit = 0.5236;      ///< Steepest slope the robot climbs (30°), rad.
  double eps_crit = 0.01;      ///< Largest acceptable uncertainty ε.
  double alpha_slope = 0.5;    ///< α1.
  double alpha_uncertainty = 0.2;  ///< α2.
  double alpha_height = 0.3;   ///< α3.
  double mu = 0.1;             ///< μ, m²/rad²: weight of angular variance in ε.

  /// \throws InputError naming the first invalid field and value (non-positive critical
  /// values, negative weights, weights not summing to 1 within 1e-6, negative μ).
  void validate() const;

  /// Fills slope, uncertainty, vegetation_height, obstacle and traversability of `e` from
  /// e.support, e.surf and e.rigid_fraction.
  void evaluate(TerrainEstimate& e) const;

  /// The τ to report for a weighted sum `tau` at slope `slope` (rad): at least 1 when
  /// slope >= s_crit, 1 when tau is not finite, else tau. Every mode's τ goes through it.
  double limited(double tau, double slope) const;
};

}  // namespace pe_rrtstar
