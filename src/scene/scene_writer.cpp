#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/cloud_file.h"
#include "pe_rrtstar/scene/grid.h"
#include "pe_rrtstar/scene/scene.h"
#include "pe_rrtstar/common/text_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using pe_rrtstar::formatShortest;

constexpr const char* kTruthFiles[5] = {"truth/ground_height.asc", "truth/ground_normal_x.asc",
                                        "truth/ground_normal_y.asc", "truth/ground_normal_z.asc",
                                        "truth/vegetation_height.asc"};

json rangeJson(const Range& r) { return json::array({r.lo, r.hi}); }

json specJson(const PresetSpec& s) {
  json j;
  j["name"] = s.name;
  j["description"] = s.description;
  j["size"] = {s.size_x, s.size_y};
  const GroundSpec& g = s.ground;
  j["ground"] = {{"base_slope_deg", rangeJson(g.base_slope_deg)}, {"bumps", g.bumps},
                 {"bump_amplitude", rangeJson(g.bump_amplitude)}, {"bump_sigma", rangeJson(g.bump_sigma)},
                 {"ridges", g.ridges}, {"ridge_amplitude", rangeJson(g.ridge_amplitude)},
                 {"ridge_width", rangeJson(g.ridge_width)}, {"steep_mounds", g.steep_mounds},
                 {"steep_amplitude", rangeJson(g.steep_amplitude)}, {"steep_slope_deg", rangeJson(g.steep_slope_deg)}};
  const VegetationSpec& v = s.vegetation;
  j["vegetation"] = {{"grass_cover", v.grass_cover}, {"grass_height", rangeJson(v.grass_height)},
                     {"grass_patch_scale", v.grass_patch_scale}, {"grass_height_scale", v.grass_height_scale},
                     {"grass_penetration", v.grass_penetration}, {"bushes", v.bushes},
                     {"bush_radius", rangeJson(v.bush_radius)}, {"bush_height", rangeJson(v.bush_height)},
                     {"bush_penetration", v.bush_penetration}, {"extra_returns_per_m", v.extra_returns_per_m}};
  const ObstacleSpec& o = s.obstacles;
  j["obstacles"] = {{"rocks", o.rocks}, {"rock_radius", rangeJson(o.rock_radius)},
                    {"rock_height", rangeJson(o.rock_height)}, {"trees", o.trees},
                    {"trunk_radius", rangeJson(o.trunk_radius)}, {"tree_height", rangeJson(o.tree_height)},
                    {"canopy_base", rangeJson(o.canopy_base)}, {"canopy_radius", rangeJson(o.canopy_radius)},
                    {"canopy_density", o.canopy_density}, {"canopy_penetration", o.canopy_penetration},
                    {"min_gap", o.min_gap}};
  j["sensor"] = {{"range_noise", s.sensor.range_noise}};
  const DriveSpec& d = s.drive;
  j["drive"] = {{"length", rangeJson(d.length)}, {"speed", d.speed}, {"rate", d.rate},
                {"base_height", d.base_height}, {"max_slope_deg", d.max_slope_deg},
                {"max_vegetation", d.max_vegetation}, {"clearance", d.clearance},
                {"min_vegetation_share", d.min_vegetation_share}, {"vegetation_threshold", d.vegetation_threshold},
                {"heading_walk_deg", d.heading_walk_deg}, {"max_turn_deg", d.max_turn_deg},
                {"lookahead", d.lookahead}, {"position_noise", d.position_noise},
                {"height_noise", d.height_noise}, {"angle_noise", d.angle_noise}};
  return j;
}

json statsJson(const SceneStatistics& s) {
  const char* names[6] = {"ground", "ground_under_vegetation", "vegetation", "rock", "trunk", "canopy"};
  json by_kind;
  for (int k = 0; k < 6; ++k) by_kind[names[k]] = s.points_by_kind[k];
  const double hidden = s.dense_grass_returns > 0 ? double(s.dense_grass_ground_returns) / double(s.dense_grass_returns) : 0.0;
  return {{"points", s.points},
          {"points_by_kind", by_kind},
          {"dense_grass_returns", s.dense_grass_returns},
          {"dense_grass_ground_returns", s.dense_grass_ground_returns},
          {"dense_grass_ground_fraction", hidden},
          {"hidden_ground_bound", s.hidden_ground_bound},
          {"steep_area_share", s.steep_area_share},
          {"max_slope_deg", s.max_slope_deg},
          {"drive_length", s.drive_length},
          {"drive_vegetation_share", s.drive_vegetation_share},
          {"goal_blocked", s.goal_blocked},
          {"goal_blocker", s.goal_blocker}};
}

json obstaclesJson(const SceneTerrain& t, const Eigen::Vector3d& o) {
  json obstacles = json::array();
  for (const Obstacle& ob : t.obstacles())
    obstacles.push_back({{"kind", ob.kind}, {"x", ob.x + o.x()}, {"y", ob.y + o.y()}, {"radius", ob.radius}, {"height", ob.height}});
  json trees = json::array();
  for (const Tree& tr : t.trees())
    trees.push_back({{"x", tr.trunk.x + o.x()}, {"y", tr.trunk.y + o.y()}, {"trunk_radius", tr.trunk.radius},
                     {"height", tr.trunk.height}, {"ground_z", tr.ground_z + o.z()}, {"canopy_base", tr.canopy_base},
                     {"canopy_radius", tr.canopy_radius}});
  json rocks = json::array();
  for (const Rock& r : t.rocks())
    rocks.push_back({{"x", r.footprint.x + o.x()}, {"y", r.footprint.y + o.y()}, {"radius", r.footprint.radius},
                     {"height", r.footprint.height}, {"ground_z", r.ground_z + o.z()}});
  json hazards = json::array();
  for (const SteepHazard& h : t.hazards())
    hazards.push_back({{"kind", "steep_mound"}, {"x", h.mound.x + o.x()}, {"y", h.mound.y + o.y()},
                       {"amplitude", h.mound.amplitude}, {"sigma", h.mound.sigma},
                       {"max_slope_deg", degrees(h.max_slope)}});
  json bushes = json::array();
  for (const Bush& b : t.bushes())
    bushes.push_back({{"x", b.x + o.x()}, {"y", b.y + o.y()}, {"radius", b.radius}, {"height", b.height}});
  return {{"obstacles", obstacles}, {"trees", trees}, {"rocks", rocks}, {"hazards", hazards}, {"bushes", bushes}};
}

void writeTruthGrids(const Scene& scene, const fs::path& dir, double cell, const Eigen::Vector3d& o) {
  const Eigen::Vector2d size = scene.upper - scene.lower;
  const auto cols = static_cast<std::size_t>(std::llround(size.x() / cell)) + 1;
  const auto rows = static_cast<std::size_t>(std::llround(size.y() / cell)) + 1;
  // Nodes are computed in the scene frame; the written grid is shifted by the origin.
  const Grid2D layout(cols, rows, scene.lower.x(), scene.lower.y(), cell);
  std::vector<Grid2D> grids(5, Grid2D(cols, rows, scene.lower.x() + o.x(), scene.lower.y() + o.y(), cell));
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols; ++i) {
      const Eigen::Vector2d p = layout.nodePosition(i, j);
      const Eigen::Vector3d n = scene.terrain.groundNormal(p.x(), p.y());
      grids[0].at(i, j) = scene.terrain.groundHeight(p.x(), p.y()) + o.z();
      grids[1].at(i, j) = n.x();
      grids[2].at(i, j) = n.y();
      grids[3].at(i, j) = n.z();
      grids[4].at(i, j) = scene.terrain.vegetation(p.x(), p.y()).height;
    }
  const int decimals[5] = {5, 6, 6, 6, 5};  // 10 µm heights, 1e-6 normal components
  for (int k = 0; k < 5; ++k) writeAsciiGrid((dir / kTruthFiles[k]).string(), grids[k], decimals[k]);
}

std::string sceneConfig(const Scene& scene, const SceneWriteOptions& options) {
  std::string c;
  auto kv = [&c](const std::string& k, const std::string& v) { c += k + " = " + v + "\n"; };
  const Eigen::Vector3d& o = options.origin;
  const Eigen::Vector2d start = scene.start + o.head<2>(), goal = scene.goal + o.head<2>();
  const Eigen::Vector2d low = scene.lower + o.head<2>(), high = scene.upper + o.head<2>();
  c += "# PE-RRT* synthetic scene (perrt scene, generator version " + std::to_string(kSceneGeneratorVersion) +
       "). Paths are relative to this file; metres.\n";
  c += "[problem]\n";
  kv("map", "map.pcd");
  kv("trajectory", "trajectory.tum");
  kv("start.x", formatShortest(start.x()));
  kv("start.y", formatShortest(start.y()));
  kv("goal.x", formatShortest(goal.x()));
  kv("goal.y", formatShortest(goal.y()));
  kv("threshold", "0.3");
  kv("bounds.low.x", formatShortest(low.x()));
  kv("bounds.low.y", formatShortest(low.y()));
  kv("bounds.high.x", formatShortest(high.x()));
  kv("bounds.high.y", formatShortest(high.y()));
  c += "\n[estimator]\n";
  const EstimatorParameters estimator = sceneEstimatorParameters(scene);
  kv("base_height", formatShortest(estimator.base_height));
  kv("map_resolution", formatShortest(estimator.map_resolution));
  kv("inlier_threshold", formatShortest(estimator.surf.inlier_threshold));
  c += "\n[scene]\n";
  kv("preset", scene.spec.name);
  kv("seed", std::to_string(scene.seed));
  kv("resolution", formatShortest(scene.options.resolution));
  kv("version", std::to_string(kSceneGeneratorVersion));
  kv("truth_resolution", formatShortest(options.truth_resolution));
  kv("origin.x", formatShortest(o.x()));
  kv("origin.y", formatShortest(o.y()));
  kv("origin.z", formatShortest(o.z()));
  kv("ground_height", kTruthFiles[0]);
  kv("ground_normal_x", kTruthFiles[1]);
  kv("ground_normal_y", kTruthFiles[2]);
  kv("ground_normal_z", kTruthFiles[3]);
  kv("vegetation_height", kTruthFiles[4]);
  kv("obstacles", "obstacles.json");
  kv("description", "scene.json");
  return c;
}

}  // namespace

EstimatorParameters sceneEstimatorParameters(const Scene& scene) {
  EstimatorParameters p;
  p.base_height = scene.spec.drive.base_height;
  p.map_resolution = scene.options.resolution;
  p.surf.inlier_threshold = std::max(SurfPlaneOptions{}.inlier_threshold, scene.options.resolution);
  return p;
}

void writeScene(const Scene& scene, const std::string& dir_name, const SceneWriteOptions& options) {
  if (!(options.truth_resolution > 0.0))
    throw InputError("truth resolution must be > 0, got " + formatShortest(options.truth_resolution));
  const fs::path dir(dir_name);
  std::error_code ec;
  fs::create_directories(dir / "truth", ec);
  if (ec) throw InputError("cannot create scene directory '" + (dir / "truth").string() + "': " + ec.message());

  const Eigen::Vector3d& o = options.origin;
  if (!o.allFinite()) throw InputError("scene origin must be finite");
  const bool shifted = !o.isZero(0.0);
  if (shifted) {
    std::vector<Eigen::Vector3d> points(scene.points);
    for (auto& p : points) p += o;
    writeCloudFile((dir / "map.pcd").string(), points, CloudFileEncoding::kPcdBinary, CloudScalar::kFloat64);
    std::vector<Pose> poses(scene.trajectory);
    for (auto& p : poses) p.position += o;
    writeTumFile((dir / "trajectory.tum").string(), poses);
  } else {
    writeCloudFile((dir / "map.pcd").string(), scene.points, CloudFileEncoding::kPcdBinary, CloudScalar::kFloat32);
    writeTumFile((dir / "trajectory.tum").string(), scene.trajectory);
  }
  writeTruthGrids(scene, dir, options.truth_resolution, o);
  writeTextFileAtomically((dir / "obstacles.json").string(), obstaclesJson(scene.terrain, o).dump(2) + "\n");
  json description = {{"generator_version", kSceneGeneratorVersion},
                      {"seed", scene.seed},
                      {"resolution", scene.options.resolution},
                      {"truth_resolution", options.truth_resolution},
                      {"dense_vegetation", scene.options.dense_vegetation},
                      {"origin", {o.x(), o.y(), o.z()}},
                      {"bounds", {{scene.lower.x() + o.x(), scene.lower.y() + o.y()},
                                  {scene.upper.x() + o.x(), scene.upper.y() + o.y()}}},
                      {"start", {scene.start.x() + o.x(), scene.start.y() + o.y()}},
                      {"goal", {scene.goal.x() + o.x(), scene.goal.y() + o.y()}},
                      {"preset", specJson(scene.spec)},
                      {"statistics", statsJson(scene.stats)}};
  writeTextFileAtomically((dir / "scene.json").string(), description.dump(2) + "\n");
  writeTextFileAtomically((dir / "scene.cfg").string(), sceneConfig(scene, options));
}

}  // namespace pe_rrtstar
