#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/plane/orientation.h"
#include "pe_rrtstar/scene/ground_truth.h"
#include "pe_rrtstar/scene/scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>

#include <unistd.h>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

fs::path tempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("pe_rrtstar_test_scene_" + name);
  fs::remove_all(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// A small hillside (12 m x 12 m at 4 cm) that still has every kind of feature.
SceneOptions smallOptions() {
  SceneOptions o;
  o.resolution = 0.04;
  o.size_x = 14.0;
  o.size_y = 14.0;
  return o;
}

/// "section.key" -> value of an INI file (enough for checking scene.cfg).
std::map<std::string, std::string> readCfg(const fs::path& p) {
  std::map<std::string, std::string> out;
  std::ifstream in(p);
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (line[0] == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    if (eq != std::string::npos) out[section + "." + line.substr(0, eq)] = line.substr(eq + 3);
  }
  return out;
}

const char* kFiles[] = {"map.pcd", "trajectory.tum", "scene.cfg", "obstacles.json", "scene.json",
                        "truth/ground_height.asc", "truth/ground_normal_x.asc", "truth/ground_normal_y.asc",
                        "truth/ground_normal_z.asc", "truth/vegetation_height.asc"};

TEST(sceneGenerate, SameSeedSameBytesDifferentSeedDifferentBytes) {
  const fs::path a = tempDir("det_a"), b = tempDir("det_b"), c = tempDir("det_c");
  writeScene(generateScene(presetSpec("hillside"), 17, smallOptions()), a.string());
  writeScene(generateScene(presetSpec("hillside"), 17, smallOptions()), b.string());
  writeScene(generateScene(presetSpec("hillside"), 18, smallOptions()), c.string());
  for (const char* f : kFiles) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_FALSE(fs::exists(a / (std::string(f) + ".partial"))) << f;
    EXPECT_EQ(slurp(a / f), slurp(b / f)) << f << " differs between two runs with the same seed";
  }
  for (const char* f : {"map.pcd", "trajectory.tum", "obstacles.json", "truth/ground_height.asc"})
    EXPECT_NE(slurp(a / f), slurp(c / f)) << f << " is the same for seeds 17 and 18";
  for (const auto& d : {a, b, c}) fs::remove_all(d);
}

class sceneHillside : public ::testing::Test {
 protected:
  // One 20 m x 20 m hillside at the default 2 cm, shared by the suite's tests.
  static void SetUpTestSuite() {
    // ctest runs each test in its own process, possibly in parallel: one directory each.
    dir_ = std::make_unique<fs::path>(tempDir("hillside_" + std::to_string(::getpid())));
    SceneOptions o;
    o.resolution = 0.02;
    o.size_x = o.size_y = 20.0;
    scene_ = std::make_unique<Scene>(generateScene(presetSpec("hillside"), 3, o));
    writeScene(*scene_, dir_->string());
    truth_ = std::make_unique<GroundTruth>(GroundTruth::load(dir_->string()));
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    truth_.reset();
    scene_.reset();
    dir_.reset();
  }
  static inline std::unique_ptr<fs::path> dir_;
  static inline std::unique_ptr<Scene> scene_;
  static inline std::unique_ptr<GroundTruth> truth_;
};

TEST_F(sceneHillside, TrajectoryLiesOnTheTrueGroundWithinItsNoise) {
  const DriveSpec& d = scene_->spec.drive;
  const auto poses = readTumFile((*dir_ / "trajectory.tum").string(), {10, 1e-3});
  ASSERT_EQ(poses.size(), scene_->trajectory.size());
  const double tan_max = std::tan(radians(d.max_slope_deg));
  // 5σ of the z noise plus the height change under 5σ of the xy noise on the steepest slope.
  const double z_tol = 5.0 * d.height_noise + tan_max * 5.0 * std::sqrt(2.0) * d.position_noise + 1e-3;
  // 5σ of a rotation-noise component, plus the change of the normal over the xy noise.
  const double angle_tol = 5.0 * std::sqrt(2.0) * d.angle_noise + 0.01;
  double z_err2 = 0.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    const double x = p.position.x(), y = p.position.y();
    ASSERT_TRUE(truth_->contains(x, y));
    const double dz = p.position.z() - d.base_height - truth_->groundHeight(x, y);
    z_err2 += dz * dz;
    EXPECT_LT(std::abs(dz), z_tol) << "pose " << i;
    const RollPitch body = rollPitchFromNormal(p.orientation.toRotationMatrix().col(2));
    const RollPitch ground = truth_->groundRollPitch(x, y);
    EXPECT_LT(std::abs(body.roll - ground.roll), angle_tol) << "pose " << i;
    EXPECT_LT(std::abs(body.pitch - ground.pitch), angle_tol) << "pose " << i;
    // Body x follows the direction of (true) travel, up to one step's turn and noise.
    if (i + 1 < poses.size()) {
      const Eigen::Vector2d step = scene_->true_drive[i + 1] - scene_->true_drive[i];
      EXPECT_GT((p.orientation * Eigen::Vector3d::UnitX()).head<2>().normalized().dot(step.normalized()),
                std::cos(radians(d.max_turn_deg) + angle_tol));
    }
    if (i > 0) {
      EXPECT_NEAR(p.t - poses[i - 1].t, 1.0 / d.rate, 1e-9);
    }
  }
  // The z error is noise, not bias: its RMS is near the combined σ.
  EXPECT_LT(std::sqrt(z_err2 / double(poses.size())), 2.0 * (d.height_noise + tan_max * d.position_noise));
}

TEST_F(sceneHillside, DriveAvoidsObstaclesSteepGroundAndBushesAndCrossesGrass) {
  const DriveSpec& d = scene_->spec.drive;
  EXPECT_GE(scene_->stats.drive_length, d.length.lo - 0.1);
  EXPECT_LE(scene_->stats.drive_length, d.length.hi + 0.1);
  EXPECT_GE(scene_->stats.drive_vegetation_share, d.min_vegetation_share);
  for (const Eigen::Vector2d& p : scene_->true_drive) {
    EXPECT_GE(minClearance(truth_->obstacles(), p), d.clearance - 1e-9);
    EXPECT_LE(truth_->slope(p.x(), p.y()), radians(d.max_slope_deg) + 0.01);
    EXPECT_LE(truth_->vegetationHeight(p.x(), p.y()), d.max_vegetation + 0.01);
  }
  EXPECT_EQ(scene_->start, scene_->true_drive.back());
}

TEST_F(sceneHillside, ConfigNamesEveryFileAndTheProblem) {
  const auto cfg = readCfg(*dir_ / "scene.cfg");
  for (const char* key : {"problem.map", "problem.trajectory", "problem.start.x", "problem.start.y", "problem.goal.x",
                          "problem.goal.y", "problem.threshold", "problem.bounds.low.x", "problem.bounds.low.y",
                          "problem.bounds.high.x", "problem.bounds.high.y", "estimator.base_height", "scene.preset",
                          "scene.seed", "scene.resolution", "scene.ground_height", "scene.vegetation_height",
                          "scene.obstacles"})
    ASSERT_TRUE(cfg.count(key)) << key;
  EXPECT_EQ(cfg.at("problem.map"), "map.pcd");
  EXPECT_EQ(cfg.at("problem.threshold"), "0.3");
  EXPECT_EQ(cfg.at("estimator.base_height"), "0.15");
  // The estimator is told the map's spacing and fits its planes with a one-cell inlier band.
  EXPECT_EQ(std::stod(cfg.at("estimator.map_resolution")), std::stod(cfg.at("scene.resolution")));
  EXPECT_EQ(std::stod(cfg.at("estimator.inlier_threshold")), std::max(0.02, std::stod(cfg.at("scene.resolution"))));
  EXPECT_EQ(cfg.at("scene.preset"), "hillside");
  EXPECT_EQ(cfg.at("scene.seed"), "3");
  EXPECT_EQ(std::stod(cfg.at("problem.bounds.low.x")), -10.0);
  EXPECT_EQ(std::stod(cfg.at("problem.bounds.high.y")), 10.0);
  for (const char* key : {"problem.map", "problem.trajectory", "scene.ground_height", "scene.ground_normal_x",
                          "scene.ground_normal_y", "scene.ground_normal_z", "scene.vegetation_height", "scene.obstacles"})
    EXPECT_TRUE(fs::exists(*dir_ / cfg.at(key))) << key;
  // The map reads back with every point, in float32 within 1e-5 m of the generated ones.
  const PointCloudMap map = PointCloudMap::load((*dir_ / cfg.at("problem.map")).string());
  EXPECT_EQ(map.size(), scene_->points.size());
  EXPECT_EQ(map.loadReport().format, "pcd");
  EXPECT_LE(map.upperBound().x(), 10.0 + 1e-5);
  // The start is where the previous drive ended.
  EXPECT_EQ(std::stod(cfg.at("problem.start.x")), scene_->true_drive.back().x());
  EXPECT_EQ(std::stod(cfg.at("problem.goal.y")), scene_->goal.y());
}

TEST_F(sceneHillside, StraightLineToTheGoalIsBlockedAndTheGoalIsDrivable) {
  ASSERT_TRUE(scene_->stats.goal_blocked) << "no blocker";
  const Eigen::Vector2d s = scene_->start, g = scene_->goal;
  bool through_obstacle = false;
  for (const Obstacle& o : truth_->obstacles()) through_obstacle |= segmentClearance(o, s, g) < 0.0;
  double steepest = 0.0;
  for (double t = 0.0; t <= 1.0; t += 0.001) {
    const Eigen::Vector2d p = s + t * (g - s);
    steepest = std::max(steepest, truth_->slope(p.x(), p.y()));
  }
  EXPECT_TRUE(through_obstacle || steepest > radians(35.0));
  EXPECT_GE((g - s).norm(), 0.5 * 20.0);
  EXPECT_GE(minClearance(truth_->obstacles(), g), scene_->spec.drive.clearance);
  EXPECT_LE(truth_->slope(g.x(), g.y()), radians(scene_->spec.drive.max_slope_deg) + 0.01);
}

TEST_F(sceneHillside, GroundTruthFilesMatchTheAnalyticTerrain) {
  ASSERT_EQ(truth_->obstacles().size(), scene_->terrain.obstacles().size());
  for (std::size_t i = 0; i < truth_->obstacles().size(); ++i) {
    EXPECT_EQ(truth_->obstacles()[i].kind, scene_->terrain.obstacles()[i].kind);
    EXPECT_EQ(truth_->obstacles()[i].x, scene_->terrain.obstacles()[i].x);
    EXPECT_EQ(truth_->obstacles()[i].radius, scene_->terrain.obstacles()[i].radius);
  }
  SplitMix64 rng(5);
  double worst_z = 0.0;
  for (int k = 0; k < 5000; ++k) {
    const double x = -10 + 20 * rng.uniform(), y = -10 + 20 * rng.uniform();
    if (minClearance(truth_->obstacles(), Eigen::Vector2d(x, y)) < 0.1) continue;  // vegetation steps at footprints
    worst_z = std::max(worst_z, std::abs(truth_->groundHeight(x, y) - scene_->terrain.groundHeight(x, y)));
    EXPECT_LT(std::acos(std::min(1.0, truth_->groundNormal(x, y).dot(scene_->terrain.groundNormal(x, y)))), 0.05);
  }
  EXPECT_LT(worst_z, 0.01);
}

TEST_F(sceneHillside, GroundUnderDenseGrassIsHidden) {
  // Recount the returns under grass at least 10 cm tall from the points themselves.
  const SceneTerrain& t = scene_->terrain;
  std::size_t under = 0, ground = 0;
  for (std::size_t i = 0; i < scene_->points.size(); ++i) {
    const ReturnKind k = scene_->kinds[i];
    if (k != ReturnKind::kVegetation && k != ReturnKind::kGroundUnderVegetation) continue;
    const Eigen::Vector3d& p = scene_->points[i];
    const VegetationSample v = t.vegetation(p.x(), p.y());
    if (v.kind != VegetationKind::kGrass || v.height < scene_->options.dense_vegetation) continue;
    ++under;
    ground += k == ReturnKind::kGroundUnderVegetation ? 1 : 0;
    if (k == ReturnKind::kGroundUnderVegetation) {
      EXPECT_NEAR(p.z(), t.groundHeight(p.x(), p.y()), 0.1);
    }
  }
  ASSERT_GT(under, 100000u);
  EXPECT_EQ(under, scene_->stats.dense_grass_returns);
  EXPECT_EQ(ground, scene_->stats.dense_grass_ground_returns);
  const double bound = std::exp(-scene_->options.dense_vegetation / scene_->spec.vegetation.grass_penetration);
  EXPECT_LT(double(ground) / double(under), bound) << "documented bound exp(-h/lambda)";
}

TEST(sceneGenerate, FlatGrassHidesTheGroundFromTheMap) {
  SceneOptions o;
  o.resolution = 0.02;
  o.size_x = o.size_y = 10.0;
  const Scene s = generateScene(presetSpec("flat_grass"), 1, o);
  EXPECT_FALSE(s.stats.goal_blocked);
  EXPECT_EQ(s.stats.points_by_kind[static_cast<int>(ReturnKind::kGround)], 0u);
  // The ground is z = 0 under 0.10-0.20 m grass: few returns come within 3 cm of it, and
  // the lowest return of a 0.15 m disc (the Surf-Plane radius) is mostly well above it.
  std::size_t near_ground = 0;
  for (const auto& p : s.points) near_ground += p.z() < 0.03 ? 1 : 0;
  EXPECT_LT(double(near_ground) / double(s.points.size()), 0.05);
  const PointCloudMap map = PointCloudMap::fromPoints(s.points);
  std::size_t hidden = 0, discs = 0;
  std::vector<Eigen::Vector3f> disc;
  for (double y = -4.0; y <= 4.0; y += 0.5)
    for (double x = -4.0; x <= 4.0; x += 0.5) {
      disc.clear();
      map.cylinderQuery(x, y, 0.15, disc);
      ASSERT_GT(disc.size(), 100u);
      std::size_t ground = 0;
      for (const auto& p : disc) ground += map.toInput(p).z() < 0.03 ? 1 : 0;
      hidden += double(ground) / double(disc.size()) < 0.05 ? 1 : 0;
      ++discs;
    }
  EXPECT_GT(double(hidden) / double(discs), 0.8);
}

TEST(sceneGenerate, EveryPresetGenerates) {
  for (const auto& name : presetNames()) {
    SceneOptions o;
    o.resolution = 0.05;
    const Scene s = generateScene(presetSpec(name), 2, o);
    EXPECT_GT(s.points.size(), 10000u) << name;
    EXPECT_GE(s.trajectory.size(), 100u) << name;
    EXPECT_EQ(s.points.size(), s.kinds.size());
    if (!s.terrain.obstacles().empty() || !s.terrain.hazards().empty()) {
      EXPECT_TRUE(s.stats.goal_blocked) << name;
    }
    EXPECT_GT(s.stats.steep_area_share, name == "flat_grass" ? -1.0 : 0.0) << name;
  }
}

TEST(sceneGenerate, RejectsBadOptionsAndUnknownPresets) {
  SceneOptions o;
  o.resolution = 0.0;
  EXPECT_THROW(generateScene(presetSpec("hillside"), 1, o), InputError);
  o.resolution = 0.02;
  o.size_x = 2.0;
  EXPECT_THROW(generateScene(presetSpec("hillside"), 1, o), InputError);
  try {
    presetSpec("forest");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("hillside"), std::string::npos);
  }
}

TEST(sceneGenerate, OriginShiftsEveryWrittenCoordinate) {
  const fs::path d = tempDir("origin");
  SceneOptions o = smallOptions();
  o.resolution = 0.1;
  const Scene scene = generateScene(presetSpec("hillside"), 4, o);
  SceneWriteOptions w;
  w.origin = {512000.0, 5403000.0, 280.0};
  writeScene(scene, d.string(), w);
  const GroundTruth truth = GroundTruth::load(d.string());
  EXPECT_EQ(truth.lower(), scene.lower + w.origin.head<2>());
  const Eigen::Vector2d p(1.3, -2.1);
  EXPECT_NEAR(truth.groundHeight(p.x() + w.origin.x(), p.y() + w.origin.y()),
              scene.terrain.groundHeight(p.x(), p.y()) + w.origin.z(), 2e-3);
  ASSERT_FALSE(truth.obstacles().empty());
  EXPECT_NEAR(truth.obstacles()[0].x, scene.terrain.obstacles()[0].x + w.origin.x(), 1e-9);
  // The map is float64: points keep millimetres at UTM magnitudes.
  const PointCloudMap map = PointCloudMap::load((d / "map.pcd").string());
  ASSERT_EQ(map.size(), scene.points.size());
  EXPECT_NEAR(map.lowerBound().x(), scene.lower.x() + w.origin.x(), 0.1);
  const auto poses = readTumFile((d / "trajectory.tum").string());
  EXPECT_NEAR(poses.back().position.x(), scene.trajectory.back().position.x() + w.origin.x(), 1e-9);
  const auto cfg = readCfg(d / "scene.cfg");
  EXPECT_NEAR(std::stod(cfg.at("problem.goal.y")), scene.goal.y() + w.origin.y(), 1e-6);
  EXPECT_EQ(cfg.at("scene.origin.z"), "280");
  fs::remove_all(d);
}

TEST(sceneGroundTruthLoad, ReportsMissingAndCorruptFiles) {
  EXPECT_THROW(GroundTruth::load("/nonexistent/scene"), InputError);
  const fs::path d = tempDir("corrupt");
  SceneOptions o = smallOptions();
  o.resolution = 0.1;
  writeScene(generateScene(presetSpec("garden"), 1, o), d.string());
  EXPECT_NO_THROW(GroundTruth::load((d / "scene.cfg").string()));
  std::ofstream(d / "obstacles.json") << "{\"obstacles\": [{\"kind\": \"tree\", \"x\": 1}]}";
  try {
    GroundTruth::load(d.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("obstacles[0]"), std::string::npos) << e.what();
  }
  fs::remove(d / "truth" / "vegetation_height.asc");
  EXPECT_THROW(GroundTruth::load(d.string()), InputError);
  fs::remove_all(d);
}

}  // namespace
}  // namespace pe_rrtstar
