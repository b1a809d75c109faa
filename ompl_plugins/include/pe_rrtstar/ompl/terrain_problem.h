#pragma once
/// \file
/// One builder for a terrain planning problem: space, checking, start, goal and objective.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"
#include "pe_rrtstar/ompl/traversability_objective.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <Eigen/Core>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace pe_rrtstar {
struct Scene;
struct EstimatorParameters;
struct RobotConfig;
}  // namespace pe_rrtstar

namespace pe_rrtstar::ompl_layer {

/// What makeTerrainProblem() needs (lengths in metres, input frame).
struct TerrainProblemInputs {
  std::shared_ptr<const TerrainEstimator> estimator;  ///< Required; the planner's mode.
  /// The map of the robot-body check and of PrevMapRRTstar's grid; null (pro mode) skips
  /// the body check.
  std::shared_ptr<const PointCloudMap> map;
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  ///< Planning box, lower corner.
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();  ///< Planning box, upper corner.
  RobotBodyOptions body;
  double motion_resolution = 0.15;  ///< TerrainMotionValidator's resolution, m (the Surf-Plane radius in perrt).
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double threshold = 0.3;  ///< Goal radius: a state this close to `goal` solves.
  /// True: a start or goal that fails the checks (its terrain: no surface, an obstacle,
  /// τ >= 1; the body; its lattice cell) with no passing point near it (within start_escape
  /// or back along the drive, or within the goal threshold) is an InputError.
  /// False leaves it to the planner, which then finds nothing: for comparing baselines
  /// whose view of the terrain may reject an endpoint (a failed run, not bad input).
  bool check_endpoint_terrain = true;
  /// False (the default): each tree vertex is estimated where it is, as the edge cost
  /// d/(1−τ) of the child state asks. True: the checker, the objective and the planner read
  /// the terrain on the motion validator's lattice (LatticeTerrainEstimator over
  /// `estimator`), so a vertex takes the estimate of its cell's node as its edges' points
  /// do: no estimate of its own, but a coarser τ to optimise (docs/benchmarks.md measures
  /// both). PrevMapRRTstar's grid is built from `estimator` either way.
  bool terrain_on_lattice = false;
  /// The robot stands at the start, so the ground under it is passable whatever the
  /// checks say of it (its padded body over a bush's edge, its cell read as an obstacle).
  /// A start that fails them is replaced by the nearest point within start_escape metres
  /// that passes (TerrainProblem::start_escape); the move there is not checked. The
  /// default, 0.3 m, keeps it under the default body's padded footprint (0.6 × 0.6 m);
  /// ProblemConfig's default is equal (by test). 0: no escape; at most 1 m.
  double start_escape = 0.3;
  /// The robot's previous positions, oldest first (input frame, metres): the drive that
  /// brought it to the start. Empty: none known.
  std::vector<Eigen::Vector2d> drive;
  /// A start that fails the checks with no passing point within start_escape, where the
  /// drive ends under the robot (its last position within half the body's length of the
  /// start), is moved back along the drive, walked every 5 cm from the start, to the first
  /// point that passes, at most start_retrace metres along: ground the robot has just
  /// crossed, so the move needs no check (a drive that ended on a bush's rim, say).
  /// ProblemConfig's default is equal (by test). 0: no retrace; at most 10 m.
  double start_retrace = 2.0;
  /// Prefixes every error about the inputs (e.g. the configuration file naming them).
  std::string origin = "terrain problem";
};

/// A start moved off the ground the checks reject (TerrainProblemInputs::start_escape, or
/// start_retrace back along the drive).
struct StartEscape {
  Eigen::Vector2d from;  ///< The input start, metres.
  Eigen::Vector2d to;    ///< The start of the problem definition.
  std::string reason;    ///< What `from` fails, e.g. "is on an obstacle".
  /// The drive's positions the move passes between `from` and `to`, in the order driven
  /// back (newest first); empty for the straight move within start_escape.
  std::vector<Eigen::Vector2d> via;

  /// The move's length from `from` through `via` to `to`, metres.
  double length() const;
};

/// A problem ready for a planner: allocate one with `planner_context`, then
/// setProblemDefinition(pdef) and setup().
struct TerrainProblem {
  ompl::base::SpaceInformationPtr si;  ///< Set up, with the terrain checker and motion validator.
  ompl::base::ProblemDefinitionPtr pdef;  ///< Start, GoalState with threshold, objective.
  std::shared_ptr<ObstacleSet> obstacles;  ///< Shared by the checker and the planner.
  /// d/(1−τ) with the problem's estimator: the inputs' one, on the lattice if
  /// terrain_on_lattice (the checker's and planner_context's too).
  std::shared_ptr<TraversabilityObjective> objective;
  PlannerContext planner_context;  ///< Estimator, obstacles and PrevMap's map/body/resolution.
  /// Set when the input start failed the checks and pdef plans from a point near it; a
  /// path for the robot is then the move from `from` through `via` to `to` and the
  /// planner's path.
  std::optional<StartEscape> start_escape;
};

/// Builds the bounded planar space, installs terrain checking (installTerrainChecking),
/// sets the space up, checks the endpoints (as the problem's estimator reads them) and
/// builds the problem definition.
/// \throws InputError (message starting with `origin`) for a null estimator, a box without
///         area, a non-positive or non-finite threshold or motion resolution, a
///         start_escape outside [0, 1] m, start_retrace outside [0, 10] m, a drive position
///         that is not finite, a start or goal outside the box, a goal that fails its
///         checks (terrain: no surface, an obstacle, τ >= 1; or the body, or its lattice
///         cell) with no point of its region that passes (checkGoalRegion's points), or a
///         start that fails them with no point within start_escape, nor back along the
///         drive within start_retrace, that passes (the last two with
///         check_endpoint_terrain: a planner would silently find nothing);
///         installTerrainChecking's errors for invalid body options.
TerrainProblem makeTerrainProblem(const TerrainProblemInputs& inputs);

/// What the checks leave of a problem's goal region: its centre and the points of rings
/// out to the goal threshold, each walked at the rings' spacing or less (5 cm, or a tenth
/// of a threshold above 0.5 m: 136 points at 0.3 m, at most about 350), tried as a path's
/// end (terrain, the inflation discs of the obstacles found so far, the state check at one
/// heading at least, as PERRTstar's end-only goal motions ask, the motion check of its own
/// lattice cell).
struct GoalRegionCheck {
  std::size_t points = 0;   ///< Points tried, the centre among them.
  std::size_t passing = 0;  ///< Of them, those a path could end at.
  std::string goal_problem;  ///< What the centre fails, e.g. "is on an obstacle"; "" if nothing.
};

/// Tries the goal region of `pdef` (makeTerrainProblem's: a GoalState over a space checked
/// by a TerrainValidityChecker) against the checks as they stand now. After a run without
/// an exact path, no passing point means the region is closed to every path as the planner
/// now sees it (the goal inside a bush, say); some means the planner did not reach them
/// (the way there closed, or longer than its time allowed). Estimates each point: about a
/// cold estimate and a body check a point.
/// \throws std::invalid_argument for a definition not of that kind.
GoalRegionCheck checkGoalRegion(const ompl::base::ProblemDefinition& pdef);

/// Whether `path` passes the checks as its planner judged it: PathGeometric::check(),
/// except for a first state inside the inflation disc of one of `obstacles` (a start, near
/// which an obstacle was found after the tree grew from it: PurnBranch never removes a
/// start, and keeps a start's edge whose end lies outside the disc,
/// PERRTstar::motionsThroughInflation); such a path passes when the rest of it, from its
/// second state on, passes check(). The first motion, which leaves the disc, is the planner's
/// own (checked when it was added).
bool solutionPassesChecks(const ompl::geometric::PathGeometric& path, const ObstacleSet& obstacles);

/// The body options of a [robot] section: its box and padding, with the estimator's h_crit
/// as the rigid-point height (the two must agree: vegetation lower than h_crit is neither
/// an obstacle to the estimator nor rigid to the body).
RobotBodyOptions robotBody(const RobotConfig& robot, const EstimatorParameters& parameters);

/// The inputs `perrt plan` uses on a generated scene's scene.cfg: the scene's box, start and
/// goal, [problem]'s default goal threshold, [robot]'s default body (RobotConfig) with the
/// estimator's h_crit, the plane radius as the edge check step and the scene's trajectory
/// as the drive. `map` may be null (pro mode: no body check).
TerrainProblemInputs sceneProblemInputs(const Scene& scene, std::shared_ptr<const TerrainEstimator> estimator,
                                        std::shared_ptr<const PointCloudMap> map,
                                        const EstimatorParameters& parameters);

/// The (x, y) of each pose, in order: TerrainProblemInputs::drive from a trajectory.
std::vector<Eigen::Vector2d> drivePositions(const std::vector<Pose>& trajectory);

}  // namespace pe_rrtstar::ompl_layer
