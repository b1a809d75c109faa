#include "pe_rrtstar/ompl/terrain_problem.h"

#include "pe_rrtstar/common/angles.h"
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

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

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
  if (!(in.start_escape >= 0.0 && in.start_escape <= 1.0))
    throw InputError(in.origin + ": start_escape must lie in [0, 1] m, a move under the robot (got " +
                     formatShortest(in.start_escape) + ")");
  if (!(in.start_retrace >= 0.0 && in.start_retrace <= 10.0))
    throw InputError(in.origin + ": start_retrace must lie in [0, 10] m of the drive (got " +
                     formatShortest(in.start_retrace) + ")");
  for (std::size_t i = 0; i < in.drive.size(); ++i)
    if (!in.drive[i].allFinite())
      throw InputError(in.origin + ": drive position " + std::to_string(i) + " " + point(in.drive[i]) +
                       " is not finite");
}

// The estimator the checker, objective and terrain planners read.
std::shared_ptr<const TerrainEstimator> problemEstimator(const TerrainProblemInputs& in) {
  if (!in.terrain_on_lattice) return in.estimator;
  return std::make_shared<LatticeTerrainEstimator>(in.estimator,
                                                   LatticeTerrainEstimator::sideForResolution(in.motion_resolution));
}

void checkInBounds(const std::string& where, const Eigen::Vector2d& p, const TerrainProblemInputs& in) {
  if (!p.allFinite() || (p.array() < in.lower.array()).any() || (p.array() > in.upper.array()).any())
    throw InputError(where + " lies outside the planning bounds " + point(in.lower) + " – " + point(in.upper));
}

// " (read at its terrain lattice node (x, y))" when `estimator` reads `p` there, else "".
std::string latticeNote(const Eigen::Vector2d& p, const TerrainEstimator& estimator) {
  const auto* lattice = dynamic_cast<const LatticeTerrainEstimator*>(&estimator);
  return lattice ? " (read at its terrain lattice node " + point(lattice->nodeOf(p.x(), p.y())) + ")" : "";
}

// Why the Surf-Plane fit found no surface, for the messages about an endpoint: a sparse map
// or a hole shows as too few points. The fit's points leave out those overhead (a canopy).
std::string surfaceShortfall(const SurfPlane& s) {
  const std::string within = " within the plane radius, not counting any canopy";
  if (s.status == SurfPlaneStatus::kDegenerate)
    return std::to_string(s.points) + " map points" + within + ", which span no plane";
  if (s.points == 0) return "no map point" + within;
  return "only " + std::to_string(s.points) + " map points" + within + ": fewer than the fit's min_points";
}

// What makes the terrain at `p` unfit for an endpoint, as `estimator` reads it ("" if
// nothing): a clear error beats a planner that silently finds nothing.
std::string terrainProblem(const Eigen::Vector2d& p, const TerrainEstimator& estimator) {
  const TerrainEstimate e = estimator.estimate(p.x(), p.y());
  if (!e.has_surface) return "has no surface in the map (" + surfaceShortfall(e.surf) + ")";
  if (e.obstacle) return "is on an obstacle";
  if (e.traversability >= 1.0) return "is not traversable (tau = " + std::to_string(e.traversability) + ")";
  return "";
}

// A path's two ends: the robot leaves a start at any heading, so the body must be free at
// every one there (the state check); it arrives at a goal at one heading and stops, so
// one will do (validAsAnEnd), as PERRTstar's end-only goal motions ask.
enum class Endpoint { kStart, kGoal };

// What keeps a path from starting or ending at `p` ("" if nothing): its terrain, the
// inflation disc of an obstacle found so far (none before planning), the state check
// (for a goal, at one heading at least) and the motion check of the state's own lattice
// cell, which every motion out of it crosses first (a zero-length motion checks just that
// cell: its node's terrain and the rises beside it). The state check also rejects a point
// outside the bounds; for the input start plannedStart() has ruled that out, so there it
// fails only on the body.
std::string endpointProblem(const Eigen::Vector2d& p, Endpoint end, const ompl::base::SpaceInformation& si,
                            const TerrainEstimator& estimator, const ObstacleSet& obstacles) {
  std::string terrain = terrainProblem(p, estimator);
  if (!terrain.empty()) return terrain;
  if (obstacles.inInflation(p.x(), p.y()))
    return "lies within inflation_radius = " + formatShortest(obstacles.inflationRadius()) +
           " m of an obstacle the planner found";
  ompl::base::ScopedState<> s(si.getStateSpace());
  s[0] = p.x();
  s[1] = p.y();
  if (end == Endpoint::kStart && !si.isValid(s.get()))
    return "fails the state check (the robot body meets a rigid map point at some heading)";
  if (end == Endpoint::kGoal && !validAsAnEnd(si, s.get()))
    return "fails the state check (the robot body meets a rigid map point at every heading)";
  if (!si.checkMotion(s.get(), s.get())) return "fails the motion check of its own terrain lattice cell";
  return "";
}

// Calls visit(p) for the points of rings about `centre` at most `step` apart out to
// `radius` (radius / ring count exactly), each walked every `step` of arc or less from
// angle 0 counter-clockwise, nearest ring first; stops where visit returns true. The
// centre itself is not visited.
template <class Visit>
void forEachRingPoint(const Eigen::Vector2d& centre, double radius, double step, const Visit& visit) {
  const int rings = static_cast<int>(std::ceil(radius / step - 1e-9));
  for (int k = 1; k <= rings; ++k) {
    const double r = radius * k / rings;
    const int around = std::max(6, static_cast<int>(std::ceil(2.0 * kPi * r / step)));
    for (int j = 0; j < around; ++j) {
      const double a = 2.0 * kPi * j / around;
      if (visit(Eigen::Vector2d(centre + r * Eigen::Vector2d(std::cos(a), std::sin(a))))) return;
    }
  }
}

// The spacing of the points tried for a start and, at most, of a goal region's, metres.
constexpr double kPointStep = 0.05;

// The ring spacing of a goal region's points: 5 cm, or ten rings beyond a 0.5 m threshold
// (about 350 points at most).
double goalRingStep(double threshold) { return std::max(kPointStep, threshold / 10.0); }

// "`where` `problem`", with the lattice note where `problem` is p's terrain's.
std::string problemAt(const std::string& where, const Eigen::Vector2d& p, const TerrainEstimator& estimator,
                      const std::string& problem) {
  const bool terrain = !terrainProblem(p, estimator).empty();
  return where + (terrain ? latticeNote(p, estimator) : "") + " " + problem;
}

// The nearest point within `radius` of `centre` that endpointProblem() passes, on rings
// `step` apart (forEachRingPoint); none when no such point exists.
std::optional<Eigen::Vector2d> nearestPassingPoint(const Eigen::Vector2d& centre, double radius, double step,
                                                   Endpoint end, const ompl::base::SpaceInformation& si,
                                                   const TerrainEstimator& estimator, const ObstacleSet& obstacles) {
  std::optional<Eigen::Vector2d> found;
  forEachRingPoint(centre, radius, step, [&](const Eigen::Vector2d& p) {
    if (endpointProblem(p, end, si, estimator, obstacles).empty()) found = p;
    return found.has_value();
  });
  return found;
}

// Whether the start may retrace the drive: a retrace allowed, and the drive's last position
// under the robot at the start (within half the body's length).
bool retraceApplies(const TerrainProblemInputs& in) {
  return in.start_retrace > 0.0 && !in.drive.empty() && (in.drive.back() - in.start).norm() <= 0.5 * in.body.length;
}

// The first point that endpointProblem() passes on the way back along the drive from the
// start (TerrainProblemInputs::start_retrace), walked every 5 cm or less of each segment;
// none when retraceApplies() does not or no point within reach passes.
std::optional<StartEscape> retracedStart(const TerrainProblemInputs& in, const std::string& reason,
                                         const ompl::base::SpaceInformation& si, const TerrainEstimator& estimator,
                                         const ObstacleSet& obstacles) {
  if (!retraceApplies(in)) return std::nullopt;
  StartEscape escape{in.start, in.start, reason, {}};
  double walked = 0.0;
  Eigen::Vector2d from = in.start;
  for (auto next = in.drive.rbegin(); next != in.drive.rend(); ++next) {
    const double segment = (*next - from).norm();
    if (segment == 0.0) continue;  // a pose where the last one was (or the start itself)
    const int steps = std::max(1, static_cast<int>(std::ceil(segment / kPointStep)));
    for (int k = 1; k <= steps; ++k) {
      const double along = segment * k / steps;
      if (walked + along > in.start_retrace) return std::nullopt;
      const Eigen::Vector2d p = from + (*next - from) * (static_cast<double>(k) / steps);
      if (endpointProblem(p, Endpoint::kStart, si, estimator, obstacles).empty()) {
        escape.to = p;
        return escape;
      }
    }
    walked += segment;
    from = *next;
    escape.via.push_back(from);
  }
  return std::nullopt;
}

// The start the planners plan from: `in.start` when endpointProblem() passes it; else, with
// in.start_escape > 0, the nearest point within it that passes, or else the first back
// along the drive within in.start_retrace (recorded in `escape`); else an InputError naming
// the problem, unless !in.check_endpoint_terrain: then the planner gets the start as it is.
Eigen::Vector2d plannedStart(const TerrainProblemInputs& in, const ompl::base::SpaceInformation& si,
                             const TerrainEstimator& estimator, const ObstacleSet& obstacles,
                             std::optional<StartEscape>& escape) {
  const std::string where = in.origin + ": the start " + point(in.start);
  checkInBounds(where, in.start, in);
  const std::string problem = endpointProblem(in.start, Endpoint::kStart, si, estimator, obstacles);
  if (problem.empty()) return in.start;
  if (in.start_escape > 0.0) {
    if (const auto to =
            nearestPassingPoint(in.start, in.start_escape, kPointStep, Endpoint::kStart, si, estimator, obstacles)) {
      escape = StartEscape{in.start, *to, problem, {}};
      return *to;
    }
  }
  if ((escape = retracedStart(in, problem, si, estimator, obstacles))) return escape->to;
  if (!in.check_endpoint_terrain) return in.start;
  const std::string message = problemAt(where, in.start, estimator, problem);
  std::vector<std::string> tried;
  if (in.start_escape > 0.0) tried.push_back("within start_escape = " + formatShortest(in.start_escape) + " m of it");
  if (retraceApplies(in))
    tried.push_back("within start_retrace = " + formatShortest(in.start_retrace) + " m back along the drive");
  if (tried.empty()) throw InputError(message);
  throw InputError(message + ", and no point " + (tried.size() == 2 ? tried[0] + " or " + tried[1] : tried[0]) +
                   " passes the checks");
}

// Some point of the goal's region must pass what a path's end must. The goal itself may
// fail, its terrain as well as its body check (the padded body over a bush's edge, its disc
// taking in enough of the bush to read as an obstacle), while a path ends beside it: any
// state within the threshold solves.
void checkGoal(const TerrainProblemInputs& in, const ompl::base::SpaceInformation& si,
               const TerrainEstimator& estimator, const ObstacleSet& obstacles) {
  const std::string where = in.origin + ": the goal " + point(in.goal);
  checkInBounds(where, in.goal, in);
  if (!in.check_endpoint_terrain) return;
  const std::string problem = endpointProblem(in.goal, Endpoint::kGoal, si, estimator, obstacles);
  if (problem.empty() ||
      nearestPassingPoint(in.goal, in.threshold, goalRingStep(in.threshold), Endpoint::kGoal, si, estimator, obstacles))
    return;
  throw InputError(problemAt(where, in.goal, estimator, problem) + ", and no point tried within the goal threshold (" +
                   formatShortest(in.threshold) + " m) of it passes the checks: no path can end there");
}

ompl::base::ProblemDefinitionPtr makeDefinition(const TerrainProblemInputs& in, const Eigen::Vector2d& from,
                                                const ompl::base::SpaceInformationPtr& si,
                                                const ompl::base::OptimizationObjectivePtr& objective) {
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  ompl::base::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
  for (int i = 0; i < 2; ++i) {
    start[i] = from[i];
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

double StartEscape::length() const {
  double total = 0.0;
  Eigen::Vector2d at = from;
  for (const Eigen::Vector2d& p : via) {
    total += (p - at).norm();
    at = p;
  }
  return total + (to - at).norm();
}

TerrainProblem makeTerrainProblem(const TerrainProblemInputs& in) {
  validateInputs(in);
  TerrainProblem p;
  p.si = std::make_shared<ompl::base::SpaceInformation>(makePlanarStateSpace(in.lower, in.upper));
  p.obstacles = std::make_shared<ObstacleSet>();
  const std::shared_ptr<const TerrainEstimator> estimator = problemEstimator(in);
  installTerrainChecking(p.si, estimator, p.obstacles, in.body, in.map, in.motion_resolution);
  p.si->setup();
  const Eigen::Vector2d from = plannedStart(in, *p.si, *estimator, *p.obstacles, p.start_escape);
  checkGoal(in, *p.si, *estimator, *p.obstacles);
  p.objective = std::make_shared<TraversabilityObjective>(p.si, estimator);
  p.pdef = makeDefinition(in, from, p.si, p.objective);
  p.planner_context.estimator = estimator;
  p.planner_context.obstacles = p.obstacles;
  p.planner_context.prev_map.map = in.map;
  p.planner_context.prev_map.body = in.body;
  p.planner_context.prev_map.motion_resolution = in.motion_resolution;
  return p;
}

GoalRegionCheck checkGoalRegion(const ompl::base::ProblemDefinition& pdef) {
  const ompl::base::SpaceInformationPtr& si = pdef.getSpaceInformation();
  const auto checker = std::dynamic_pointer_cast<const TerrainValidityChecker>(si->getStateValidityChecker());
  const auto* goal = dynamic_cast<const ompl::base::GoalState*>(pdef.getGoal().get());
  if (!checker || !checker->obstacles() || !goal)
    throw std::invalid_argument("checkGoalRegion: needs a GoalState over a space checked by a TerrainValidityChecker "
                                "with an obstacle set (makeTerrainProblem's problem)");
  const Eigen::Vector2d centre = positionOf(goal->getState());
  GoalRegionCheck check;
  const auto tally = [&](const Eigen::Vector2d& p) {
    std::string problem = endpointProblem(p, Endpoint::kGoal, *si, *checker->estimator(), *checker->obstacles());
    ++check.points;
    check.passing += problem.empty() ? 1 : 0;
    return problem;
  };
  check.goal_problem = tally(centre);
  forEachRingPoint(centre, goal->getThreshold(), goalRingStep(goal->getThreshold()), [&](const Eigen::Vector2d& p) {
    tally(p);
    return false;
  });
  return check;
}

bool solutionPassesChecks(const ompl::geometric::PathGeometric& path, const ObstacleSet& obstacles) {
  if (path.check()) return true;
  if (path.getStateCount() < 2) return false;
  const Eigen::Vector2d first = positionOf(path.getState(0));
  if (!obstacles.inInflation(first.x(), first.y())) return false;
  ompl::geometric::PathGeometric rest(path.getSpaceInformation());
  for (std::size_t i = 1; i < path.getStateCount(); ++i) rest.append(path.getState(i));
  return rest.check();
}

RobotBodyOptions robotBody(const RobotConfig& robot, const EstimatorParameters& parameters) {
  RobotBodyOptions body;
  body.length = robot.length;
  body.width = robot.width;
  body.height = robot.height;
  body.padding = robot.padding;
  body.rise_across = robot.rise_across;
  body.flank_reach = robot.flank_reach;
  body.flank_height = robot.flank_height;
  body.step_height = robot.step_height;
  body.solid_height = robot.solid_height.value_or(parameters.surf.overhead_clearance);
  body.map_resolution = parameters.map_resolution;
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
  in.drive = drivePositions(scene.trajectory);
  return in;
}

std::vector<Eigen::Vector2d> drivePositions(const std::vector<Pose>& trajectory) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(trajectory.size());
  for (const Pose& p : trajectory) out.push_back(p.position.head<2>());
  return out;
}

}  // namespace pe_rrtstar::ompl_layer
