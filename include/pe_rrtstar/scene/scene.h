#pragma once
/// \file
/// Synthetic vegetated-terrain scenes with ground truth: generation and writing.

#include "pe_rrtstar/estimation/estimator_parameters.h"
#include "pe_rrtstar/scene/preset.h"
#include "pe_rrtstar/scene/terrain.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// Version of the generator's output. Same preset, seed, options and version ⇒ the same bytes.
constexpr int kSceneGeneratorVersion = 1;

/// What surface a simulated return hit.
enum class ReturnKind : std::uint8_t {
  kGround = 0,                 ///< bare ground
  kGroundUnderVegetation = 1,  ///< ground seen through vegetation
  kVegetation = 2,             ///< grass or bush
  kRock = 3,
  kTrunk = 4,
  kCanopy = 5,
};

/// Options that override or complete a preset.
struct SceneOptions {
  double resolution = 0.02;  ///< map cell (m): one top-surface return per cell
  double size_x = 0.0;       ///< scene width (m); 0 keeps the preset's
  double size_y = 0.0;       ///< scene depth (m); 0 keeps the preset's
  /// Vegetation at least this tall (m) counts as "dense" for the hidden-ground statistic.
  double dense_vegetation = 0.10;
};

/// Facts about a generated scene (all deterministic).
struct SceneStatistics {
  std::size_t points = 0;
  std::array<std::size_t, 6> points_by_kind{};  ///< indexed by ReturnKind
  std::size_t dense_grass_returns = 0;  ///< returns at points with grass ≥ dense_vegetation
  std::size_t dense_grass_ground_returns = 0;  ///< ... of which reached the ground
  double hidden_ground_bound = 0.0;     ///< exp(−dense_vegetation / grass_penetration)
  double steep_area_share = 0.0;        ///< share of the area with slope > 35° (0.1 m lattice)
  double max_slope_deg = 0.0;           ///< on the same lattice
  double drive_length = 0.0;            ///< 2D length of the true drive (m)
  double drive_vegetation_share = 0.0;  ///< share of the poses over vegetation > drive.vegetation_threshold
  bool goal_blocked = false;            ///< the straight start→goal line is blocked
  /// What blocks the straight start→goal line: "<kind> <i>" with i the index in the
  /// terrain's obstacles() (= obstacles.json "obstacles"), or "steep <i>" with i the index
  /// in hazards(); empty if not blocked.
  std::string goal_blocker;
};

/// A generated scene: its inputs, the analytic truth, the simulated map, the previous drive
/// (noisy odometry poses), the planning problem and statistics. Coordinates in metres,
/// scene centred on the origin: x in [−size_x/2, size_x/2], y likewise.
struct Scene {
  PresetSpec spec;
  std::uint64_t seed = 0;
  SceneOptions options;
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();
  SceneTerrain terrain;
  std::vector<Eigen::Vector3d> points;
  std::vector<ReturnKind> kinds;  ///< one per point
  std::vector<Pose> trajectory;   ///< odometry poses (with noise), 10 Hz by default
  std::vector<Eigen::Vector2d> true_drive;  ///< the true (x, y) of each pose
  Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< the drive's end
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  SceneStatistics stats;
};

/// Generates a scene from a preset, a seed and options.
/// \throws InputError on an invalid option (resolution ≤ 0, size < 8 m) or if no drive
///         or goal can be placed (a preset too cluttered for its size).
Scene generateScene(const PresetSpec& spec, std::uint64_t seed, const SceneOptions& options = {});

/// The estimator parameters a scene's scene.cfg sets, the rest at their defaults: the
/// drive's base height, the map's point spacing as map_resolution, and a Surf-Plane inlier
/// band of one map cell (not below the default 2 cm, the LiDAR's range noise), as
/// docs/parameters.md prescribes. Programs that plan on a generated scene without reading
/// its scene.cfg (benchmarks, tests) start from these, so that they plan as `perrt plan`.
EstimatorParameters sceneEstimatorParameters(const Scene& scene);

/// How a scene is written.
struct SceneWriteOptions {
  double truth_resolution = 0.05;  ///< node spacing of the ground-truth grids (m)
  /// Added to every written coordinate (map, trajectory, truth grids and heights, obstacles,
  /// scene.cfg), e.g. a UTM easting/northing/altitude. A non-zero origin writes the map with
  /// float64 fields, since float32 would lose centimetres at UTM magnitudes.
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/// Writes a scene into `dir` (created if needed): map.pcd, trajectory.tum, scene.cfg,
/// obstacles.json, scene.json and truth/{ground_height, ground_normal_x, ground_normal_y,
/// ground_normal_z, vegetation_height}.asc. docs/scenes.md describes every file.
/// \throws InputError if a file cannot be written.
void writeScene(const Scene& scene, const std::string& dir, const SceneWriteOptions& options = {});

}  // namespace pe_rrtstar
