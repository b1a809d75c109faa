#pragma once
/// \file
/// The analytic truth of a synthetic scene: rigid ground, penetrable vegetation, rigid
/// obstacles (tree trunks, rocks) and steep hazards, all as closed-form fields of (x, y).

#include "pe_rrtstar/scene/obstacle.h"
#include "pe_rrtstar/scene/preset.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace pe_rrtstar {

/// What covers the ground at a point.
enum class VegetationKind : std::uint8_t { kNone = 0, kGrass = 1, kBush = 2 };

/// Vegetation at a point: height above the ground (m), the mean depth (m) a LiDAR return
/// penetrates below its top (Beer–Lambert: a return reaches the ground with probability
/// exp(−height / penetration)), and its kind.
struct VegetationSample {
  double height = 0.0;
  double penetration = 0.0;
  VegetationKind kind = VegetationKind::kNone;
};

/// A Gaussian bump of the ground: amplitude·exp(−r²/2σ²) (m), truncated (and shifted to
/// stay continuous) at r = 4σ.
struct GroundBump {
  double x = 0.0, y = 0.0, amplitude = 0.0, sigma = 1.0;
};

/// A Gaussian ridge (amplitude > 0) or gully (< 0) along the infinite line through
/// (x, y) with unit direction (dx, dy); width is the σ across it (m).
struct GroundRidge {
  double x = 0.0, y = 0.0, dx = 1.0, dy = 0.0, amplitude = 0.0, width = 1.0;
};

/// A hazard the planner must avoid without a point-cloud obstacle: a steep mound
/// (a GroundBump) whose steepest flank, max_slope radians, exceeds 35°.
struct SteepHazard {
  GroundBump mound;
  double max_slope = 0.0;
};

/// A bush patch: a dome of vegetation, height·sqrt(1 − r²/radius²) (m).
struct Bush {
  double x = 0.0, y = 0.0, radius = 0.0, height = 0.0;
};

/// A tree: its trunk (footprint obstacle, kind "tree", height = top of the canopy) and an
/// ellipsoidal canopy from canopy_base to the top, of horizontal radius canopy_radius (m).
struct Tree {
  Obstacle trunk;
  double ground_z = 0.0;  ///< ground height at the trunk's centre (m)
  double canopy_base = 2.0;
  double canopy_radius = 1.5;
};

/// A rock: a half-ellipsoid dome on the ground height at its centre (footprint obstacle,
/// kind "rock").
struct Rock {
  Obstacle footprint;
  double ground_z = 0.0;
};

/// Indices of discs (centre, radius) binned on a square grid for fast point queries.
class DiscIndex {
 public:
  DiscIndex() = default;
  DiscIndex(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double bin);
  /// Registers disc `id` with the given centre and radius (m).
  void add(std::uint32_t id, double x, double y, double radius);
  /// The ids whose discs may contain (x, y) (a superset; empty outside the bounds).
  const std::vector<std::uint32_t>& candidates(double x, double y) const;

 private:
  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero();
  double bin_ = 1.0;
  long cols_ = 0, rows_ = 0;
  std::vector<std::vector<std::uint32_t>> bins_;
  std::vector<std::uint32_t> none_;
};

/// The analytic truth of one scene on the rectangle [lower, upper] (m). Deterministic in
/// (spec, seed). Ground height is continuous with a continuous gradient almost
/// everywhere; the normal is the exact upward unit normal of the height field.
class SceneTerrain {
 public:
  /// Draws every feature of `spec` with the given seed (generateScene() passes the user's
  /// seed mixed with the preset's name).
  static SceneTerrain generate(const PresetSpec& spec, std::uint64_t seed, const Eigen::Vector2d& lower,
                               const Eigen::Vector2d& upper);

  const Eigen::Vector2d& lower() const { return lower_; }
  const Eigen::Vector2d& upper() const { return upper_; }

  /// Ground height (m) and its gradient (dz/dx, dz/dy) at (x, y).
  double groundHeight(double x, double y) const;
  Eigen::Vector2d groundGradient(double x, double y) const;
  /// Upward unit normal of the ground at (x, y).
  Eigen::Vector3d groundNormal(double x, double y) const;
  /// Slope angle of the ground at (x, y), radians.
  double slope(double x, double y) const;

  /// Vegetation at (x, y): none inside rock and trunk footprints.
  VegetationSample vegetation(double x, double y) const;

  /// Index into rocks() of the rock whose footprint contains (x, y), or -1.
  int rockAt(double x, double y) const;
  /// Index into trees() of the tree whose trunk contains (x, y), or -1.
  int trunkAt(double x, double y) const;
  /// Height of rock `i`'s surface at (x, y) (m), never below the ground.
  double rockSurface(int i, double x, double y) const;

  /// Trunks and rocks as footprint obstacles (trees first).
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  const std::vector<Tree>& trees() const { return trees_; }
  const std::vector<Rock>& rocks() const { return rocks_; }
  const std::vector<SteepHazard>& hazards() const { return hazards_; }
  const std::vector<Bush>& bushes() const { return bushes_; }

 private:
  void heightAndGradient(double x, double y, double& h, Eigen::Vector2d& g) const;
  double grassHeight(double x, double y) const;

  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero(), upper_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d plane_gradient_ = Eigen::Vector2d::Zero();
  std::vector<GroundBump> bumps_;  // the gentle bumps and the steep mounds
  std::vector<GroundRidge> ridges_;
  std::vector<SteepHazard> hazards_;
  std::vector<Bush> bushes_;
  std::vector<Tree> trees_;
  std::vector<Rock> rocks_;
  std::vector<Obstacle> obstacles_;
  DiscIndex bump_index_, bush_index_, rock_index_, trunk_index_;
  VegetationSpec vegetation_;
  std::uint64_t grass_seed_ = 0;
  double grass_threshold_ = 1.0;  // cover-noise level above which grass grows
};

}  // namespace pe_rrtstar
