#include "planning.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/scene/scene.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_problem.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace perrt {
namespace {

using pe_rrtstar::InputError;

// The planning box: [problem] bounds, else the map's shrunk by the Surf-Plane radius (so
// that a plane around any sampled state lies inside the map).
std::pair<Eigen::Vector2d, Eigen::Vector2d> planningBounds(const pe_rrtstar::PlanConfig& c,
                                                           const pe_rrtstar::PointCloudMap* map) {
  Eigen::Vector2d lo, hi;
  if (c.problem.bounds_low) {
    lo = *c.problem.bounds_low;
    hi = *c.problem.bounds_high;
  } else if (map) {
    const double margin = c.estimator.surf.radius;
    lo = map->lowerBound().array() + margin;
    hi = map->upperBound().array() - margin;
  } else {
    throw InputError(c.file.source() + ": [problem] bounds are required without a map (pro mode)");
  }
  return {lo, hi};  // makeTerrainProblem rejects a box without area, naming the file
}

}  // namespace

pe_rrtstar::EstimatorMode modeOfPlanner(const std::string& planner) {
  if (planner == "PFRRTstar") return pe_rrtstar::EstimatorMode::kPf;
  if (planner == "ProRRTstar") return pe_rrtstar::EstimatorMode::kPro;
  return pe_rrtstar::EstimatorMode::kPe;
}

namespace {

// A configuration whose [scene] names a preset and seed describes a synthetic scene
// completely: when its map is missing, the scene is generated where [problem] expects it.
void generateMissingScene(const pe_rrtstar::PlanConfig& config) {
  namespace fs = std::filesystem;
  const auto* preset = config.file.find("scene", "preset");
  const auto* seed = config.file.find("scene", "seed");
  if (fs::exists(config.problem.map) || !preset || !seed) return;
  // Only where [problem] names the scene's own files: a mistyped or other map path must be a
  // "no such file" error, not a scene written over whatever lives in that directory.
  const fs::path map_path(config.problem.map);
  if (map_path.filename() != "map.pcd" ||
      fs::path(config.problem.trajectory).lexically_normal() != (map_path.parent_path() / "trajectory.tum").lexically_normal())
    return;
  pe_rrtstar::SceneOptions options;
  if (const auto* r = config.file.find("scene", "resolution")) {
    if (!pe_rrtstar::parseDouble(r->value, options.resolution)) pe_rrtstar::throwEntryError(*r, "not a number");
  }
  double seed_value = 0.0;
  if (!pe_rrtstar::parseDouble(seed->value, seed_value) || seed_value < 0) pe_rrtstar::throwEntryError(*seed, "not a seed");
  const fs::path dir = fs::path(config.problem.map).parent_path();
  std::cerr << "perrt: generating the " << preset->value << " scene (seed " << seed->value << ") into " << dir.string()
            << "\n";
  const auto scene = pe_rrtstar::generateScene(pe_rrtstar::presetSpec(preset->value),
                                               static_cast<std::uint64_t>(seed_value), options);
  pe_rrtstar::writeScene(scene, dir.string());
}

}  // namespace

PlanningInputs loadInputs(const pe_rrtstar::PlanConfig& config) {
  generateMissingScene(config);
  PlanningInputs in;
  in.map = std::make_shared<const pe_rrtstar::PointCloudMap>(pe_rrtstar::PointCloudMap::load(config.problem.map));
  pe_rrtstar::TumReadOptions tum;
  tum.min_poses = 2;
  in.trajectory = pe_rrtstar::readTumFile(config.problem.trajectory, tum);
  return in;
}

pe_rrtstar::ompl_layer::PlannerRegistry loadRegistry(const pe_rrtstar::PlanConfig& config) {
  pe_rrtstar::ompl_layer::PlannerRegistry registry;
  registry.loadSearchPath(config.plugin_paths);
  if (registry.plugins().empty())
    throw InputError("no planner plugin found (searched: PE_RRTSTAR_PLUGIN_PATH, [planner] plugin_path and the "
                     "program's lib/pe_rrtstar/plugins)");
  return registry;
}

PlanningProblem makeProblem(const pe_rrtstar::PlanConfig& config, const PlanningInputs& inputs,
                            const pe_rrtstar::ompl_layer::PlannerRegistry& registry, const std::string& planner_name,
                            UndeclaredParameters undeclared) {
  PlanningProblem p;
  pe_rrtstar::EstimatorParameters params = config.estimator;
  params.mode = modeOfPlanner(planner_name);
  const auto t0 = std::chrono::steady_clock::now();
  p.estimator = std::make_shared<pe_rrtstar::SPlaneEstimator>(
      params.mode == pe_rrtstar::EstimatorMode::kPro ? nullptr : inputs.map, inputs.trajectory, params);
  p.estimator_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  pe_rrtstar::ompl_layer::TerrainProblemInputs in;
  in.estimator = p.estimator;
  in.map = params.mode == pe_rrtstar::EstimatorMode::kPro ? nullptr : inputs.map;
  std::tie(in.lower, in.upper) = planningBounds(config, inputs.map.get());
  in.body = pe_rrtstar::ompl_layer::robotBody(config.robot, params);
  in.motion_resolution = params.surf.radius;
  in.start = config.problem.start;
  in.goal = config.problem.goal;
  in.threshold = config.problem.threshold;
  in.start_escape = config.problem.start_escape;
  in.start_retrace = config.problem.start_retrace;
  in.drive = pe_rrtstar::ompl_layer::drivePositions(inputs.trajectory);
  in.terrain_on_lattice = config.problem.terrain_lattice;
  in.origin = config.file.source();
  pe_rrtstar::ompl_layer::TerrainProblem problem = pe_rrtstar::ompl_layer::makeTerrainProblem(in);
  p.obstacles = problem.obstacles;
  p.si = problem.si;
  p.pdef = problem.pdef;
  p.start_escape = problem.start_escape;
  p.planner = registry.allocate(planner_name, p.si, problem.planner_context);
  if (undeclared == UndeclaredParameters::kSkip)
    p.undeclared_parameters = pe_rrtstar::ompl_layer::setDeclaredPlannerParameters(*p.planner, config.planner.parameters);
  else
    pe_rrtstar::ompl_layer::setPlannerParameters(*p.planner, config.planner.parameters);
  p.planner->setProblemDefinition(p.pdef);
  p.planner->setup();
  return p;
}

}  // namespace perrt
