#pragma once
// The support-plane accuracy study of docs/accuracy.md: estimates in pe, pf and pro modes
// on generated scenes, against the generator's analytic truth.

#include "pe_rrtstar/estimation/estimator_parameters.h"
#include "pe_rrtstar/scene/scene.h"

#include <cstdint>
#include <string>
#include <vector>

namespace pe_rrtstar::study {

/// Errors of one mode on one set of query points.
struct ModeErrors {
  std::size_t points = 0;     ///< Queries with a surface.
  std::size_t no_surface = 0; ///< Queries without one.
  double rmse_z = 0.0;        ///< m.
  double rmse_roll = 0.0;     ///< rad.
  double rmse_pitch = 0.0;    ///< rad.
  std::size_t tilted = 0;     ///< Queries whose support normal lies more than 10° from the true one.
};

/// Errors of the vegetation height h = z_Surf − z_S (TerrainEstimate::vegetation_height)
/// on one kind of vegetation, against the scene's true height and against its visible top:
/// the true height less the kind's penetration, the mean depth of a return below the top
/// (VegetationSample), where the Surf-Plane through the returns lies.
struct VegetationErrors {
  std::size_t points = 0;      ///< Queries with a surface on this kind.
  double mean_true = 0.0;      ///< Mean true height, m.
  double bias_true = 0.0;      ///< Mean of h − true height, m.
  double bias_visible = 0.0;   ///< Mean of h − (true height − penetration), m.
  double rmse_visible = 0.0;   ///< RMS of the same, m.
};

/// The study's result on one scene.
struct SceneAccuracy {
  std::string preset;
  std::uint64_t seed = 0;
  ModeErrors pe_far, pf_far, pro_far;     ///< Under vegetation, within 10 m of the drive.
  ModeErrors pe_near, pro_near;           ///< Under vegetation, within 2 m of the drive.
  /// pe read on the plane radius's terrain lattice (LatticeTerrainEstimator), at pe_far's
  /// points: what a tree vertex sees with terrain_on_lattice.
  ModeErrors pe_lattice_far;
  VegetationErrors grass_height, bush_height;  ///< pe's h at pe_far's points, by kind.
  /// pe at pe_far's points within the tilt disc's radius (SurfPlaneOptions::tiltRadius) of
  /// a bush's rim, where the disc holds both the dome's flank and the ground beside it.
  ModeErrors pe_bush_rim;
  std::size_t trunk_queries = 0;          ///< Inside a trunk or within plane_radius of it.
  std::size_t trunk_flagged = 0;          ///< ... flagged as obstacle or without surface.
  std::size_t grass_queries = 0;          ///< Grass ≤ 0.25 m, no obstacle or bush in the disc.
  std::size_t grass_flagged = 0;          ///< ... flagged as obstacle.
  double estimate_seconds = 0.0;          ///< Wall time of the pe estimates (cold cache).
  std::size_t pe_tilt_from_ring = 0;      ///< pe_far's points whose tilt the ring re-read.
  std::size_t pe_angles_gated = 0;        ///< pe_far's points whose fusion gated the angles.
};

/// Generates the scene (with `scene`'s size and resolution), builds the three estimators with
/// `base` parameters (mode and base_height set per mode and scene) and evaluates them at
/// seeded query points.
SceneAccuracy runScene(const std::string& preset, std::uint64_t seed, const EstimatorParameters& base,
                       const SceneOptions& scene = {});

/// RMS error (rad) of the pe estimates' roll and pitch, pooled, at `queries` seeded points
/// within `band` m of the scene's lower x edge, where its map ends: one figure for each of
/// `variants` (the parameters, with mode and base_height set as runScene does), on one
/// generated scene.
std::vector<double> mapEdgeAngleErrors(const std::string& preset, std::uint64_t seed,
                                       const std::vector<EstimatorParameters>& variants, double band = 0.1,
                                       int queries = 400);

/// RMSE over several scenes' errors, weighted by their point counts.
ModeErrors pool(const std::vector<ModeErrors>& parts);

/// Means and RMSE over several scenes' vegetation errors, weighted by their point counts.
VegetationErrors pool(const std::vector<VegetationErrors>& parts);

}  // namespace pe_rrtstar::study
