#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/scene/sampling.h"
#include "pe_rrtstar/scene/scene.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pe_rrtstar {
namespace {

constexpr double kSteepSlope = radians(35.0);
constexpr std::uint64_t kStreamPoints = 4, kStreamDrive = 5, kStreamGoal = 6, kStreamTrees = 7;

/// The seed every stream derives from: the user's seed mixed with the preset's name
/// (FNV-1a), so that two presets with the same seed are independent.
std::uint64_t streamSeed(const std::string& preset, std::uint64_t seed) {
  std::uint64_t h = 0xCBF29CE484222325ULL;
  for (const char c : preset) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001B3ULL;
  return mixSeed(seed, h);
}
std::uint64_t streamSeed(const Scene& scene) { return streamSeed(scene.spec.name, scene.seed); }

// ---------------------------------------------------------------------------------------
// The simulated map.

/// Appends the returns of one map cell (top surface plus extra returns inside vegetation).
class CellSampler {
 public:
  CellSampler(const Scene& scene, std::vector<Eigen::Vector3d>& points, std::vector<ReturnKind>& kinds,
              SceneStatistics& stats)
      : terrain_(scene.terrain), spec_(scene.spec), options_(scene.options), points_(points), kinds_(kinds),
        stats_(stats) {}

  void sample(double cx, double cy, SplitMix64& rng) {
    const double res = options_.resolution;
    const double x = cx + (rng.uniform() - 0.5) * res, y = cy + (rng.uniform() - 0.5) * res;
    if (terrain_.trunkAt(x, y) >= 0) return;  // trunk returns are added per tree
    const int rock = terrain_.rockAt(x, y);
    if (rock >= 0) {
      push(x, y, terrain_.rockSurface(rock, x, y) + noise(rng), ReturnKind::kRock);
      return;
    }
    const VegetationSample top = terrain_.vegetation(x, y);
    if (top.height <= 0.0) {
      push(x, y, terrain_.groundHeight(x, y) + noise(rng), ReturnKind::kGround);
      return;
    }
    // One top-surface return plus, on average, height·extra_returns_per_m more.
    const double extra = top.height * spec_.vegetation.extra_returns_per_m;
    int returns = 1 + static_cast<int>(extra);
    if (rng.uniform() < extra - std::floor(extra)) ++returns;
    for (int k = 0; k < returns; ++k) {
      double px = x, py = y;
      VegetationSample v = top;
      if (k > 0) {
        px = cx + (rng.uniform() - 0.5) * res;
        py = cy + (rng.uniform() - 0.5) * res;
        if (terrain_.trunkAt(px, py) >= 0 || terrain_.rockAt(px, py) >= 0) continue;
        v = terrain_.vegetation(px, py);
      }
      vegetationReturn(px, py, v, rng);
    }
  }

 private:
  // Beer–Lambert: the return's depth below the vegetation top is exponential with the
  // vegetation's penetration length; a depth beyond the vegetation reaches the ground.
  void vegetationReturn(double x, double y, const VegetationSample& v, SplitMix64& rng) {
    const double ground = terrain_.groundHeight(x, y);
    const bool dense = v.kind == VegetationKind::kGrass && v.height >= options_.dense_vegetation;
    if (v.height <= 0.0) {
      push(x, y, ground + noise(rng), ReturnKind::kGround);
      return;
    }
    const double depth = exponential(rng, v.penetration);
    const bool reaches_ground = depth >= v.height;
    if (dense) {
      ++stats_.dense_grass_returns;
      if (reaches_ground) ++stats_.dense_grass_ground_returns;
    }
    if (reaches_ground)
      push(x, y, ground + noise(rng), ReturnKind::kGroundUnderVegetation);
    else
      push(x, y, ground + v.height - depth + noise(rng), ReturnKind::kVegetation);
  }

  double noise(SplitMix64& rng) const { return spec_.sensor.range_noise * standardNormal(rng); }
  void push(double x, double y, double z, ReturnKind kind) {
    points_.emplace_back(x, y, z);
    kinds_.push_back(kind);
  }

  const SceneTerrain& terrain_;
  const PresetSpec& spec_;
  const SceneOptions& options_;
  std::vector<Eigen::Vector3d>& points_;
  std::vector<ReturnKind>& kinds_;
  SceneStatistics& stats_;
};


/// Returns on a trunk's cylinder surface (one per res × res patch), from the ground up into
/// the middle of the canopy, and canopy returns above the canopy base (inside the scene).
void sampleTree(const Scene& scene, const Tree& tree, SplitMix64& rng, std::vector<Eigen::Vector3d>& points,
                std::vector<ReturnKind>& kinds) {
  const double res = scene.options.resolution;
  const double sigma = scene.spec.sensor.range_noise;
  const Obstacle& trunk = tree.trunk;
  const double canopy_half = 0.5 * (trunk.height - tree.canopy_base);
  const double canopy_centre = tree.ground_z + tree.canopy_base + canopy_half;
  const int around = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * trunk.radius / res)));
  for (int a = 0; a < around; ++a) {
    const double angle = (a + rng.uniform()) * 2.0 * kPi / around;
    const double ca = std::cos(angle), sa = std::sin(angle);
    const double gx = trunk.x + trunk.radius * ca, gy = trunk.y + trunk.radius * sa;
    const double base = scene.terrain.groundHeight(gx, gy);
    for (double z = base; z < canopy_centre; z += res) {
      const double r = trunk.radius + sigma * standardNormal(rng);
      points.emplace_back(trunk.x + r * ca, trunk.y + r * sa, z + rng.uniform() * res);
      kinds.push_back(ReturnKind::kTrunk);
    }
  }
  const double rc = tree.canopy_radius;
  const int cells = static_cast<int>(std::ceil(rc / res));
  const ObstacleSpec& os = scene.spec.obstacles;
  for (int j = -cells; j <= cells; ++j) {
    for (int i = -cells; i <= cells; ++i) {
      if (rng.uniform() >= os.canopy_density) continue;
      const double x = trunk.x + (i + rng.uniform() - 0.5) * res, y = trunk.y + (j + rng.uniform() - 0.5) * res;
      const double q = 1.0 - ((x - trunk.x) * (x - trunk.x) + (y - trunk.y) * (y - trunk.y)) / (rc * rc);
      if (q <= 0.0) continue;
      if (x < scene.lower.x() || x > scene.upper.x() || y < scene.lower.y() || y > scene.upper.y()) continue;
      const double half = canopy_half * std::sqrt(q);
      const double depth = std::min(exponential(rng, os.canopy_penetration), 2.0 * half);
      points.emplace_back(x, y, canopy_centre + half - depth + sigma * standardNormal(rng));
      kinds.push_back(ReturnKind::kCanopy);
    }
  }
}

void sampleMap(Scene& scene) {
  const double res = scene.options.resolution;
  const auto nx = static_cast<std::size_t>(std::llround((scene.upper.x() - scene.lower.x()) / res));
  const auto ny = static_cast<std::size_t>(std::llround((scene.upper.y() - scene.lower.y()) / res));
  scene.points.reserve(nx * ny * 2);
  scene.kinds.reserve(nx * ny * 2);
  CellSampler sampler(scene, scene.points, scene.kinds, scene.stats);
  const std::uint64_t cell_seed = mixSeed(streamSeed(scene), kStreamPoints);
  for (std::size_t j = 0; j < ny; ++j) {
    const double cy = scene.lower.y() + (double(j) + 0.5) * res;
    for (std::size_t i = 0; i < nx; ++i) {
      SplitMix64 rng(mixSeed(cell_seed, j * nx + i));
      sampler.sample(scene.lower.x() + (double(i) + 0.5) * res, cy, rng);
    }
  }
  const std::uint64_t tree_seed = mixSeed(streamSeed(scene), kStreamTrees);
  for (std::size_t t = 0; t < scene.terrain.trees().size(); ++t) {
    SplitMix64 rng(mixSeed(tree_seed, t));
    sampleTree(scene, scene.terrain.trees()[t], rng, scene.points, scene.kinds);
  }
  scene.stats.points = scene.points.size();
  for (const ReturnKind k : scene.kinds) ++scene.stats.points_by_kind[static_cast<int>(k)];
}

// ---------------------------------------------------------------------------------------
// The previous drive.

/// Whether the robot may drive at p: inside the scene (1 m margin), away from obstacles,
/// not too steep, not in bushes.
class DriveRules {
 public:
  DriveRules(const Scene& scene, double clearance)
      : scene_(scene), drive_(scene.spec.drive), clearance_(clearance) {}

  bool allows(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d lo = scene_.lower.array() + 1.0, hi = scene_.upper.array() - 1.0;
    if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any()) return false;
    if (minClearance(scene_.terrain.obstacles(), p) < clearance_) return false;
    if (scene_.terrain.slope(p.x(), p.y()) > radians(drive_.max_slope_deg)) return false;
    return scene_.terrain.vegetation(p.x(), p.y()).height <= drive_.max_vegetation;
  }
  /// Whether the straight stretch from p along heading (rad) is drivable for `length` m.
  bool allowsAhead(const Eigen::Vector2d& p, double heading, double length) const {
    const Eigen::Vector2d u(std::cos(heading), std::sin(heading));
    for (double s = 0.1; s <= length + 1e-9; s += 0.1)
      if (!allows(p + s * u)) return false;
    return true;
  }

 private:
  const Scene& scene_;
  const DriveSpec& drive_;
  double clearance_;
};

/// One attempt at a drive: a smooth wander (heading random walk, bounded turn rate) that
/// steers around whatever the look-ahead finds undrivable. Empty on failure.
std::vector<std::pair<Eigen::Vector2d, double>> tryDrive(const Scene& scene, const DriveRules& rules, SplitMix64& rng) {
  const DriveSpec& d = scene.spec.drive;
  const double step = d.speed / d.rate;
  const double length = uniformIn(rng, d.length.lo, d.length.hi);
  const double max_turn = radians(d.max_turn_deg);
  const double lookahead = d.lookahead;
  Eigen::Vector2d p(uniformIn(rng, scene.lower.x() + 2.0, scene.upper.x() - 2.0),
                    uniformIn(rng, scene.lower.y() + 2.0, scene.upper.y() - 2.0));
  double heading = uniformIn(rng, -kPi, kPi);
  if (!rules.allowsAhead(p, heading, lookahead) || !rules.allows(p)) return {};
  double target = heading;
  std::vector<std::pair<Eigen::Vector2d, double>> drive{{p, heading}};
  for (double s = 0.0; s < length; s += step) {
    target += radians(d.heading_walk_deg) * standardNormal(rng);
    if (!rules.allowsAhead(p, target, lookahead)) {
      bool found = false;
      for (int m = 1; m <= 12 && !found; ++m)
        for (const double sign : {1.0, -1.0})
          if (!found && rules.allowsAhead(p, target + sign * radians(15.0 * m), lookahead)) {
            target += sign * radians(15.0 * m);
            found = true;
          }
      if (!found) return {};
    }
    const double turn = std::remainder(target - heading, 2.0 * kPi);
    heading += std::clamp(turn, -max_turn, max_turn);
    target = heading + std::remainder(target - heading, 2.0 * kPi);
    p += step * Eigen::Vector2d(std::cos(heading), std::sin(heading));
    if (!rules.allows(p)) return {};
    drive.emplace_back(p, heading);
  }
  return drive;
}

double vegetationShare(const Scene& scene, const std::vector<std::pair<Eigen::Vector2d, double>>& drive) {
  std::size_t in = 0;
  const double threshold = scene.spec.drive.vegetation_threshold;
  for (const auto& [p, h] : drive) in += scene.terrain.vegetation(p.x(), p.y()).height > threshold ? 1 : 0;
  return drive.empty() ? 0.0 : double(in) / double(drive.size());
}

/// Body orientation on the true ground: z = ground normal, x = heading projected on the plane.
Eigen::Quaterniond orientationOnGround(const Eigen::Vector3d& n, double heading) {
  const Eigen::Vector3d h(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d x = (h - h.dot(n) * n).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = n.cross(x);
  r.col(2) = n;
  return Eigen::Quaterniond(r);
}

void planDrive(Scene& scene) {
  const DriveSpec& d = scene.spec.drive;
  const DriveRules rules(scene, d.clearance);
  const bool grassy = scene.spec.vegetation.grass_cover > 0.0;
  std::vector<std::pair<Eigen::Vector2d, double>> drive;
  const std::uint64_t seed = mixSeed(streamSeed(scene), kStreamDrive);
  for (std::uint64_t attempt = 0; attempt < 2000 && drive.empty(); ++attempt) {
    SplitMix64 rng(mixSeed(seed, attempt));
    drive = tryDrive(scene, rules, rng);
    if (!drive.empty() && grassy && vegetationShare(scene, drive) < d.min_vegetation_share) drive.clear();
  }
  if (drive.empty())
    throw InputError("scene preset '" + scene.spec.name + "': no drivable " + std::to_string(d.length.lo) +
                     " m drive found (scene too cluttered or too small)");
  SplitMix64 noise(mixSeed(seed, 0xD00D));
  for (std::size_t i = 0; i < drive.size(); ++i) {
    const auto& [p, heading] = drive[i];
    Pose pose;
    pose.t = double(i) / d.rate;
    const Eigen::Vector3d n = scene.terrain.groundNormal(p.x(), p.y());
    const Eigen::Vector3d rot(d.angle_noise * standardNormal(noise), d.angle_noise * standardNormal(noise),
                              d.angle_noise * standardNormal(noise));
    pose.orientation = orientationOnGround(n, heading);
    if (rot.norm() > 0.0) pose.orientation = pose.orientation * Eigen::AngleAxisd(rot.norm(), rot.normalized());
    pose.orientation.normalize();
    pose.position = {p.x() + d.position_noise * standardNormal(noise), p.y() + d.position_noise * standardNormal(noise),
                     scene.terrain.groundHeight(p.x(), p.y()) + d.base_height + d.height_noise * standardNormal(noise)};
    scene.trajectory.push_back(pose);
    scene.true_drive.push_back(p);
    if (i > 0) scene.stats.drive_length += (p - drive[i - 1].first).norm();
  }
  scene.stats.drive_vegetation_share = vegetationShare(scene, drive);
  scene.start = drive.back().first;
}

// ---------------------------------------------------------------------------------------
// The goal.

/// What blocks the straight line a→b: the first obstacle it crosses ("tree 3": kind and
/// index in obstacles()), else the first point steeper than 35° (sampled every 5 cm;
/// "steep 1": index in hazards()); empty if nothing.
std::string blockerOf(const SceneTerrain& t, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  for (std::size_t i = 0; i < t.obstacles().size(); ++i)
    if (segmentClearance(t.obstacles()[i], a, b) < 0.0)
      return t.obstacles()[i].kind + " " + std::to_string(i);
  const double len = (b - a).norm();
  for (double s = 0.0; s <= len; s += 0.05) {
    const Eigen::Vector2d p = a + (b - a) * (s / std::max(len, 1e-12));
    if (t.slope(p.x(), p.y()) > kSteepSlope) {
      for (std::size_t h = 0; h < t.hazards().size(); ++h) {
        const GroundBump& m = t.hazards()[h].mound;
        if ((p - Eigen::Vector2d(m.x, m.y)).norm() < 4.0 * m.sigma) return "steep " + std::to_string(h);
      }
      return "steep";
    }
  }
  return {};
}

struct Blocker {
  Eigen::Vector2d centre;
  double radius;
};

void placeGoal(Scene& scene) {
  const DriveRules rules(scene, scene.spec.drive.clearance);
  const double far = 0.5 * std::min(scene.upper.x() - scene.lower.x(), scene.upper.y() - scene.lower.y());
  std::vector<Blocker> blockers;
  for (const auto& o : scene.terrain.obstacles()) blockers.push_back({{o.x, o.y}, o.radius});
  for (const auto& h : scene.terrain.hazards()) blockers.push_back({{h.mound.x, h.mound.y}, h.mound.sigma});
  SplitMix64 rng(mixSeed(streamSeed(scene), kStreamGoal));
  for (std::size_t i = blockers.size(); i > 1; --i)  // Fisher–Yates
    std::swap(blockers[i - 1], blockers[rng.below(static_cast<std::uint32_t>(i))]);

  auto accept = [&](const Eigen::Vector2d& g) {
    if (!rules.allows(g) || (g - scene.start).norm() < far) return false;
    scene.goal = g;
    scene.stats.goal_blocker = blockerOf(scene.terrain, scene.start, g);
    scene.stats.goal_blocked = !scene.stats.goal_blocker.empty();
    return scene.stats.goal_blocked;
  };
  // Aim through a blocker and put the goal some metres behind it.
  for (const Blocker& b : blockers) {
    const Eigen::Vector2d to = b.centre - scene.start;
    if (to.norm() < 2.0) continue;
    const Eigen::Vector2d u = to.normalized();
    for (const double behind : {3.0, 5.0, 7.0, 9.0, 12.0, 15.0, 20.0})
      if (accept(b.centre + u * (b.radius + behind))) return;
  }
  // No blocker usable (e.g. flat_grass): the drivable point farthest from the start on a
  // lattice, deterministic.
  double best = -1.0;
  Eigen::Vector2d best_goal = scene.start;
  for (double y = scene.lower.y() + 1.5; y <= scene.upper.y() - 1.5; y += 0.5)
    for (double x = scene.lower.x() + 1.5; x <= scene.upper.x() - 1.5; x += 0.5) {
      const Eigen::Vector2d g(x, y);
      const double dist = (g - scene.start).norm();
      if (dist > best && rules.allows(g)) {
        best = dist;
        best_goal = g;
      }
    }
  if (best < 0.0) throw InputError("scene preset '" + scene.spec.name + "': no drivable goal found");
  scene.goal = best_goal;
  scene.stats.goal_blocker = blockerOf(scene.terrain, scene.start, best_goal);
  scene.stats.goal_blocked = !scene.stats.goal_blocker.empty();
}

void terrainStatistics(Scene& scene) {
  std::size_t steep = 0, total = 0;
  double max_slope = 0.0;
  for (double y = scene.lower.y(); y <= scene.upper.y(); y += 0.1)
    for (double x = scene.lower.x(); x <= scene.upper.x(); x += 0.1) {
      const double s = scene.terrain.slope(x, y);
      max_slope = std::max(max_slope, s);
      steep += s > kSteepSlope ? 1 : 0;
      ++total;
    }
  scene.stats.steep_area_share = double(steep) / double(std::max<std::size_t>(total, 1));
  scene.stats.max_slope_deg = degrees(max_slope);
  const double lambda = scene.spec.vegetation.grass_penetration;
  scene.stats.hidden_ground_bound = lambda > 0.0 ? std::exp(-scene.options.dense_vegetation / lambda) : 0.0;
}

void validate(const PresetSpec& spec, const SceneOptions& o) {
  if (!(o.resolution > 0.0) || o.resolution > 1.0)
    throw InputError("scene resolution must be in (0, 1] m, got " + std::to_string(o.resolution));
  if (spec.size_x < 8.0 || spec.size_y < 8.0 || spec.size_x > 1000.0 || spec.size_y > 1000.0)
    throw InputError("scene size must be between 8 m and 1000 m, got " + std::to_string(spec.size_x) + " x " +
                     std::to_string(spec.size_y));
  if (!(spec.drive.rate > 0.0) || !(spec.drive.speed > 0.0))
    throw InputError("preset '" + spec.name + "': drive speed and rate must be > 0");
}

}  // namespace

Scene generateScene(const PresetSpec& preset, std::uint64_t seed, const SceneOptions& options) {
  Scene scene;
  scene.spec = preset;
  if (options.size_x > 0.0) scene.spec.size_x = options.size_x;
  if (options.size_y > 0.0) scene.spec.size_y = options.size_y;
  validate(scene.spec, options);
  scene.seed = seed;
  scene.options = options;
  scene.upper = 0.5 * Eigen::Vector2d(scene.spec.size_x, scene.spec.size_y);
  scene.lower = -scene.upper;
  scene.terrain = SceneTerrain::generate(scene.spec, streamSeed(scene), scene.lower, scene.upper);
  terrainStatistics(scene);
  planDrive(scene);
  placeGoal(scene);
  sampleMap(scene);
  return scene;
}

}  // namespace pe_rrtstar
