#include "pe_rrtstar/ompl/terrain_problem.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/estimation/estimator_parameters.h"
#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/terrain_setup.h"
#include "pe_rrtstar/scene/scene.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>

#include <cmath>
#include <sstream>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

std::string point(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os.precision(12);
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

// The checks that need no space: each names the input and its value.
void validateInputs(const TerrainProblemInputs& in) {
  if (!in.estimator) throw InputError(in.origin + ": no terrain estimator (null)");
  if (!in.lower.allFinite() || !in.upper.allFinite() || !(in.lower.array() < in.upper.array()).all())
    throw InputError(in.origin + ": the planning bounds " + point(in.lower) + " – " + point(in.upper) +
                     " have no area");
  if (!std::isfinite(in.motion_resolution) || !(in.motion_resolution > 0.0))
    throw InputError(in.origin + ": the motion resolution must be finite and > 0 m (got " +
                     formatShortest(in.motion_resolution) + ")");
  if (!std::isfinite(in.threshold) || !(in.threshold > 0.0))
    throw InputError(in.origin + ": the goal threshold must be finite and > 0 m (got " + formatShortest(in.threshold) +
                     ")");
}

// The estimator the checker, objective and terrain planners read.
std::shared_ptr<const TerrainEstimator> problemEstimator(const TerrainProblemInputs& in) {
  if (!in.terrain_on_lattice) return in.estimator;
  return std::make_shared<LatticeTerrainEstimator>(in.estimator,
                                                   LatticeTerrainEstimator::sideForResolution(in.motion_resolution));
}

// Start and goal must lie in the bounds and be traversable there, as `estimator` reads
// them: a clear error beats a planner that silently finds nothing.
void checkEndpoint(const char* what, const Eigen::Vector2d& p, const TerrainProblemInputs& in,
                   const TerrainEstimator& estimator) {
  std::string where = in.origin + ": the " + what + " " + point(p);
  if (!p.allFinite() || (p.array() < in.lower.array()).any() || (p.array() > in.upper.array()).any())
    throw InputError(where + " lies outside the planning bounds " + point(in.lower) + " – " + point(in.upper));
  if (!in.check_endpoint_terrain) return;
  if (const auto* lattice = dynamic_cast<const LatticeTerrainEstimator*>(&estimator)) {
    const Eigen::Vector2d node = lattice->nodeOf(p.x(), p.y());
    where += " (read at its terrain lattice node " + point(node) + ")";
  }
  const TerrainEstimate e = estimator.estimate(p.x(), p.y());
  if (!e.has_surface) throw InputError(where + " has no surface in the map");
  if (e.obstacle) throw InputError(where + " is on an obstacle");
  if (e.traversability >= 1.0)
    throw InputError(where + " is not traversable (tau = " + std::to_string(e.traversability) + ")");
}

ompl::base::ProblemDefinitionPtr makeDefinition(const TerrainProblemInputs& in,
                                                const ompl::base::SpaceInformationPtr& si,
                                                const ompl::base::OptimizationObjectivePtr& objective) {
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  for (int i = 0; i < 2; ++i) {
    start[i] = in.start[i];
    goal[i] = in.goal[i];
  }
  pdef->addStartState(start);
  auto goal_state = std::make_shared<ompl::base::GoalState>(si);
  goal_state->setState(goal);
  goal_state->setThreshold(in.threshold);
  pdef->setGoal(goal_state);
  pdef->setOptimizationObjective(objective);
  return pdef;
}

}  // namespace

TerrainProblem makeTerrainProblem(const TerrainProblemInputs& in) {
  validateInputs(in);
  TerrainProblem p;
  p.si = std::make_shared<ompl::base::SpaceInformation>(makePlanarStateSpace(in.lower, in.upper));
  p.obstacles = std::make_shared<ObstacleSet>();
  const std::shared_ptr<const TerrainEstimator> estimator = problemEstimator(in);
  installTerrainChecking(p.si, estimator, p.obstacles, in.body, in.map, in.motion_resolution);
  p.si->setup();
  checkEndpoint("start", in.start, in, *estimator);
  checkEndpoint("goal", in.goal, in, *estimator);
  p.objective = std::make_shared<TraversabilityObjective>(p.si, estimator);
  p.pdef = makeDefinition(in, p.si, p.objective);
  p.planner_context.estimator = estimator;
  p.planner_context.obstacles = p.obstacles;
  p.planner_context.prev_map.map = in.map;
  p.planner_context.prev_map.body = in.body;
  p.planner_context.prev_map.motion_resolution = in.motion_resolution;
  return p;
}

RobotBodyOptions robotBody(const RobotConfig& robot, const EstimatorParameters& parameters) {
  RobotBodyOptions body;
  body.length = robot.length;
  body.width = robot.width;
  body.height = robot.height;
  body.padding = robot.padding;
  body.rise_across = robot.rise_across;
  body.h_crit = parameters.traversability.h_crit;
  body.s_crit = parameters.traversability.s_crit;
  return body;
}

TerrainProblemInputs sceneProblemInputs(const Scene& scene, std::shared_ptr<const TerrainEstimator> estimator,
                                        std::shared_ptr<const PointCloudMap> map,
                                        const EstimatorParameters& parameters) {
  TerrainProblemInputs in;
  in.estimator = std::move(estimator);
  in.map = std::move(map);
  in.lower = scene.lower;
  in.upper = scene.upper;
  in.body = robotBody(RobotConfig{}, parameters);
  in.motion_resolution = parameters.surf.radius;
  in.start = scene.start;
  in.goal = scene.goal;
  in.threshold = ProblemConfig{}.threshold;
  return in;
}

}  // namespace pe_rrtstar::ompl_layer
