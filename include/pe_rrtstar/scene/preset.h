#pragma once
/// \file
/// Scene presets as data: every parameter of the synthetic vegetated-terrain generator.
/// All lengths are in metres, angles in degrees (named *_deg), densities per metre.

#include <string>
#include <vector>

namespace pe_rrtstar {

/// A closed interval [lo, hi] from which the generator draws uniformly.
struct Range {
  double lo = 0.0;
  double hi = 0.0;
};

/// The rigid ground: a tilted plane plus Gaussian bumps, ridges and a few steep mounds.
struct GroundSpec {
  Range base_slope_deg{0, 0};   ///< slope of the underlying plane (direction random)
  int bumps = 0;                ///< Gaussian bumps/hollows, signed amplitude
  Range bump_amplitude{0, 0};   ///< |amplitude| (m); the sign is random
  Range bump_sigma{1, 1};       ///< standard deviation of a bump (m)
  int ridges = 0;               ///< Gaussian ridges/gullies along random straight lines
  Range ridge_amplitude{0, 0};  ///< |amplitude| (m); the sign is random
  Range ridge_width{1, 1};      ///< standard deviation across the ridge (m)
  int steep_mounds = 0;         ///< hazards: mounds whose steepest slope exceeds 35°
  Range steep_amplitude{0, 0};  ///< mound height (m)
  Range steep_slope_deg{40, 40};///< steepest slope of a mound (deg); sets its width
};

/// Penetrable vegetation: grass patches and bushes.
struct VegetationSpec {
  double grass_cover = 0.0;       ///< fraction of the area with grass, in [0, 1]
  Range grass_height{0, 0};       ///< grass height inside a patch (m)
  double grass_patch_scale = 3.0; ///< size of grass / bare patches (m)
  double grass_height_scale = 1.0;///< length over which the grass height varies (m)
  double grass_penetration = 0.025;  ///< mean depth of a return below the grass top (m)
  int bushes = 0;                 ///< dome-shaped bush patches
  Range bush_radius{0, 0};        ///< (m)
  Range bush_height{0, 0};        ///< (m)
  double bush_penetration = 0.08; ///< mean depth of a return below the bush top (m)
  double extra_returns_per_m = 10.0;  ///< extra returns per map cell per metre of vegetation
};

/// Rigid obstacles: rocks (half-ellipsoid domes) and trees (trunk cylinder + canopy).
struct ObstacleSpec {
  int rocks = 0;
  Range rock_radius{0, 0};     ///< footprint radius (m)
  Range rock_height{0, 0};     ///< (m)
  int trees = 0;
  Range trunk_radius{0.1, 0.4};///< (m)
  Range tree_height{4, 8};     ///< top of the canopy above the ground (m)
  Range canopy_base{2, 3};     ///< bottom of the canopy above the ground (m)
  Range canopy_radius{1, 2.5}; ///< (m)
  double canopy_density = 0.3; ///< probability that a map cell under the canopy gets a canopy return
  double canopy_penetration = 0.3;  ///< mean depth of a canopy return below the canopy top (m)
  double min_gap = 1.5;        ///< smallest free gap between two obstacles' footprints (m)
};

/// The simulated sensor and map.
struct SensorSpec {
  /// σ of the Gaussian range noise (m): vertical for returns from above (ground, vegetation,
  /// rocks, canopy), radial for trunk returns.
  double range_noise = 0.015;
};

/// The robot's previous drive and its odometry noise (white, per pose).
struct DriveSpec {
  Range length{10, 20};           ///< driven length (m)
  double speed = 0.5;             ///< (m/s)
  double rate = 10.0;             ///< poses per second (Hz)
  double base_height = 0.15;      ///< base frame above the ground contact (m)
  double max_slope_deg = 20.0;    ///< steepest true slope the drive may cross
  double max_vegetation = 0.28;   ///< tallest vegetation the drive may cross (m): grass, not bushes
  double clearance = 0.8;         ///< smallest clearance to obstacles along the drive (m)
  double min_vegetation_share = 0.3;  ///< at least this share of the poses is in vegetation (if the preset has grass)
  double vegetation_threshold = 0.02; ///< vegetation taller than this counts for that share (m)
  double heading_walk_deg = 2.0;  ///< σ of the heading random walk per pose (deg)
  double max_turn_deg = 6.0;      ///< largest heading change per pose (deg)
  double lookahead = 2.0;         ///< the drive steers around what is undrivable this far ahead (m)
  double position_noise = 0.01;   ///< σ of x and y noise (m)
  double height_noise = 0.005;    ///< σ of z noise (m)
  double angle_noise = 0.005;     ///< σ of roll, pitch, yaw noise (rad), a small body rotation
};

/// A whole preset: a name, a size and the parameters above.
struct PresetSpec {
  std::string name;
  std::string description;
  double size_x = 30.0;  ///< (m)
  double size_y = 30.0;  ///< (m)
  GroundSpec ground;
  VegetationSpec vegetation;
  ObstacleSpec obstacles;
  SensorSpec sensor;
  DriveSpec drive;
};

/// Names of the built-in presets: "hillside", "garden", "park", "flat_grass".
std::vector<std::string> presetNames();

/// The built-in preset of that name.
/// \throws InputError naming the unknown preset and the known ones.
PresetSpec presetSpec(const std::string& name);

}  // namespace pe_rrtstar
