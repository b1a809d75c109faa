#include "planning.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/scene/scene.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_setup.h"
#include "pe_rrtstar/ompl/traversability_objective.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace perrt {
namespace {

using pe_rrtstar::InputError;

std::string point(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os.precision(12);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

std::shared_ptr<ompl::base::RealVectorStateSpace> makeSpace(const pe_rrtstar::PlanConfig& c,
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
  if (!(lo.array() < hi.array()).all()) throw InputError(c.file.source() + ": the planning bounds are empty");
  return pe_rrtstar::ompl_layer::makePlanarStateSpace(lo, hi);
}

// Start and goal must lie in the bounds and be traversable there: a clear error beats a
// planner that silently finds nothing.
void checkEndpoint(const char* what, const Eigen::Vector2d& p, const ompl::base::RealVectorStateSpace& space,
                   const pe_rrtstar::TerrainEstimator& estimator, const std::string& source) {
  const auto& b = space.getBounds();
  if (!p.allFinite() || p.x() < b.low[0] || p.x() > b.high[0] || p.y() < b.low[1] || p.y() > b.high[1])
    throw InputError(source + ": the " + what + " " + point(p) + " lies outside the planning bounds " +
                     point({b.low[0], b.low[1]}) + " – " + point({b.high[0], b.high[1]}));
  const pe_rrtstar::TerrainEstimate e = estimator.estimate(p.x(), p.y());
  if (!e.has_surface) throw InputError(source + ": the " + what + " " + point(p) + " has no surface in the map");
  if (e.obstacle) throw InputError(source + ": the " + what + " " + point(p) + " is on an obstacle");
  if (e.traversability >= 1.0)
    throw InputError(source + ": the " + what + " " + point(p) + " is not traversable (tau = " +
                     std::to_string(e.traversability) + ")");
}

void setPlannerParameters(ompl::base::Planner& planner, const std::vector<pe_rrtstar::IniEntry>& entries) {
  auto& params = planner.params();
  for (const auto& e : entries) {
    if (!params.hasParam(e.key)) {
      std::vector<std::string> names;
      params.getParamNames(names);
      std::string known;
      for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
      pe_rrtstar::throwEntryError(e, "unknown parameter of planner '" + planner.getName() + "' (known: " + known + ")");
    }
    if (!params.setParam(e.key, e.value))
      pe_rrtstar::throwEntryError(e, "rejected by planner '" + planner.getName() + "' (range " +
                                         params[e.key].getRangeSuggestion() + ")");
  }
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
                            const pe_rrtstar::ompl_layer::PlannerRegistry& registry, const std::string& planner_name) {
  PlanningProblem p;
  pe_rrtstar::EstimatorParameters params = config.estimator;
  params.mode = modeOfPlanner(planner_name);
  const auto t0 = std::chrono::steady_clock::now();
  p.estimator = std::make_shared<pe_rrtstar::SPlaneEstimator>(
      params.mode == pe_rrtstar::EstimatorMode::kPro ? nullptr : inputs.map, inputs.trajectory, params);
  p.estimator_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  auto space = makeSpace(config, inputs.map.get());
  p.si = std::make_shared<ompl::base::SpaceInformation>(space);
  pe_rrtstar::ompl_layer::RobotBodyOptions body;
  body.length = config.robot.length;
  body.width = config.robot.width;
  body.height = config.robot.height;
  body.h_crit = params.traversability.h_crit;
  p.obstacles = std::make_shared<pe_rrtstar::ompl_layer::ObstacleSet>();
  pe_rrtstar::ompl_layer::installTerrainChecking(p.si, p.estimator, p.obstacles, body,
                                                 params.mode == pe_rrtstar::EstimatorMode::kPro ? nullptr : inputs.map,
                                                 params.surf.radius);
  p.si->setup();
  checkEndpoint("start", config.problem.start, *space, *p.estimator, config.file.source());
  checkEndpoint("goal", config.problem.goal, *space, *p.estimator, config.file.source());

  p.pdef = std::make_shared<ompl::base::ProblemDefinition>(p.si);
  ompl::base::ScopedState<> start(space), goal(space);
  start[0] = config.problem.start.x();
  start[1] = config.problem.start.y();
  goal[0] = config.problem.goal.x();
  goal[1] = config.problem.goal.y();
  p.pdef->addStartState(start);
  auto goal_state = std::make_shared<ompl::base::GoalState>(p.si);
  goal_state->setState(goal);
  goal_state->setThreshold(config.problem.threshold);
  p.pdef->setGoal(goal_state);
  auto objective = std::make_shared<pe_rrtstar::ompl_layer::TraversabilityObjective>(p.si, p.estimator);
  p.pdef->setOptimizationObjective(objective);

  pe_rrtstar::ompl_layer::PlannerContext ctx;
  ctx.estimator = p.estimator;
  ctx.obstacles = p.obstacles;
  ctx.prev_map.map = params.mode == pe_rrtstar::EstimatorMode::kPro ? nullptr : inputs.map;
  ctx.prev_map.body = body;
  ctx.prev_map.motion_resolution = params.surf.radius;
  p.planner = registry.allocate(planner_name, p.si, ctx);
  setPlannerParameters(*p.planner, config.planner.parameters);
  p.planner->setProblemDefinition(p.pdef);
  p.planner->setup();
  return p;
}

}  // namespace perrt
