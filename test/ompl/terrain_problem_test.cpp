// makeTerrainProblem: the one wiring of a terrain planning problem, and its input errors.

#include "pe_rrtstar/ompl/terrain_problem.h"

#include "analytic_terrain.h"
#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/prev_map_rrtstar.h"
#include "pe_rrtstar/ompl/terrain_motion_validator.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace pe_rrtstar {
namespace {

using ompl_layer::makeTerrainProblem;
using ompl_layer::TerrainProblemInputs;

TerrainProblemInputs inputsOn(const std::shared_ptr<const test::AnalyticTerrain>& t) {
  TerrainProblemInputs in;
  in.estimator = t;
  in.lower = t->lo;
  in.upper = t->hi;
  in.start = {1.0, 1.0};
  in.goal = {9.0, 5.5};
  in.threshold = 0.3;
  in.motion_resolution = 0.05;
  in.origin = "test.cfg";
  return in;
}

// The InputError's message, or "" if none is thrown.
std::string errorOf(const TerrainProblemInputs& in) {
  try {
    makeTerrainProblem(in);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expectError(const TerrainProblemInputs& in, const std::vector<std::string>& parts) {
  const std::string e = errorOf(in);
  ASSERT_FALSE(e.empty()) << "no error";
  EXPECT_EQ(e.rfind("test.cfg: ", 0), 0u) << e;
  for (const auto& p : parts) EXPECT_NE(e.find(p), std::string::npos) << "want '" << p << "' in: " << e;
}

// A PE-RRT* allocated from the problem's context finds an exact path within 6000
// termination checks.
void expectPERRTstarSolves(const ompl_layer::TerrainProblem& p) {
  const auto planner = ompl_layer::allocatePlanner("PERRTstar", p.si, p.planner_context);
  planner->setProblemDefinition(p.pdef);
  planner->setup();
  unsigned n = 0;
  const ompl::base::PlannerTerminationCondition ptc([&n] { return ++n > 6000; });
  EXPECT_EQ(planner->solve(ptc), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

// The [robot] section over the estimator's parameters: solid_height falls back to the
// estimator's overhead_clearance, as h_crit and s_crit come from its traversability model.
TEST(TerrainProblem, RobotBodyTakesTheRobotSectionAndTheEstimatorsLimits) {
  EstimatorParameters params;
  params.surf.overhead_clearance = 2.5;
  params.traversability.h_crit = 0.25;
  RobotConfig robot;
  robot.padding = 0.05;
  const ompl_layer::RobotBodyOptions body = ompl_layer::robotBody(robot, params);
  EXPECT_EQ(body.solid_height, 2.5);
  EXPECT_EQ(body.h_crit, 0.25);
  EXPECT_EQ(body.padding, 0.05);
  robot.solid_height = 0.0;
  EXPECT_EQ(ompl_layer::robotBody(robot, params).solid_height, 0.0);
}

TEST(TerrainProblem, WiresSpaceCheckerGoalObjectiveAndContext) {
  const auto terrain = test::wallTerrain();
  const auto in = inputsOn(terrain);
  const auto p = makeTerrainProblem(in);
  ASSERT_TRUE(p.si && p.pdef && p.obstacles && p.objective);
  EXPECT_TRUE(p.si->isSetup());
  const auto* space = p.si->getStateSpace()->as<ompl::base::RealVectorStateSpace>();
  EXPECT_DOUBLE_EQ(space->getBounds().high[0], 10.0);
  EXPECT_DOUBLE_EQ(space->getBounds().high[1], 6.0);
  const auto checker =
      std::dynamic_pointer_cast<const ompl_layer::TerrainValidityChecker>(p.si->getStateValidityChecker());
  ASSERT_TRUE(checker);
  EXPECT_EQ(checker->obstacles(), p.obstacles);  // shared with the planner through the context
  EXPECT_EQ(checker->estimator(), in.estimator);
  EXPECT_EQ(p.objective->estimator(), in.estimator);
  ASSERT_EQ(p.pdef->getStartStateCount(), 1u);
  EXPECT_DOUBLE_EQ(p.pdef->getStartState(0)->as<ompl::base::RealVectorStateSpace::StateType>()->values[0], 1.0);
  const auto* goal = p.pdef->getGoal()->as<ompl::base::GoalState>();
  EXPECT_DOUBLE_EQ(goal->getThreshold(), 0.3);
  EXPECT_DOUBLE_EQ(goal->getState()->as<ompl::base::RealVectorStateSpace::StateType>()->values[1], 5.5);
  EXPECT_EQ(p.pdef->getOptimizationObjective(), p.objective);
  EXPECT_EQ(p.planner_context.estimator, checker->estimator());
  EXPECT_EQ(p.planner_context.obstacles, p.obstacles);
  EXPECT_DOUBLE_EQ(p.planner_context.prev_map.motion_resolution, 0.05);

}

// terrain_on_lattice: one LatticeTerrainEstimator on the motion validator's lattice for
// the checker, the objective and the planner.
TEST(TerrainProblem, TerrainOnTheLatticeWiresOneLatticeEstimator) {
  auto in = inputsOn(test::wallTerrain());
  in.terrain_on_lattice = true;
  const auto p = makeTerrainProblem(in);
  const auto checker =
      std::dynamic_pointer_cast<const ompl_layer::TerrainValidityChecker>(p.si->getStateValidityChecker());
  ASSERT_TRUE(checker);
  const auto* lattice = dynamic_cast<const LatticeTerrainEstimator*>(checker->estimator().get());
  ASSERT_NE(lattice, nullptr);
  EXPECT_EQ(lattice->inner(), in.estimator);
  EXPECT_DOUBLE_EQ(lattice->side(), 0.05 * std::sqrt(2.0));
  const auto* validator = dynamic_cast<const ompl_layer::TerrainMotionValidator*>(p.si->getMotionValidator().get());
  ASSERT_NE(validator, nullptr);
  EXPECT_EQ(lattice->side(), validator->latticeSide());
  EXPECT_EQ(p.objective->estimator(), checker->estimator());
  EXPECT_EQ(p.planner_context.estimator, checker->estimator());
  // PrevMap builds its grid from the inner estimator, and a PE-RRT* solves on the lattice.
  const auto prev_map = std::dynamic_pointer_cast<ompl_layer::PrevMapRRTstar>(
      ompl_layer::allocatePlanner("PrevMapRRTstar", p.si, p.planner_context));
  ASSERT_TRUE(prev_map);
  EXPECT_EQ(prev_map->estimator(), in.estimator);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(1);
  expectPERRTstarSolves(p);
}

TEST(TerrainProblem, APlannerSolvesTheBuiltProblem) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // Seeded: unseeded, one full ctest run ended without a path (0 of 25 repeats alone did).
  ompl::RNG::setSeed(1);
  const auto p = makeTerrainProblem(inputsOn(test::wallTerrain()));
  expectPERRTstarSolves(p);
}

// A start on the edge of a wall disc (an obstacle to the estimator): the robot stands there,
// so the problem plans from the nearest point within start_escape that passes the checks,
// and says so; without the escape, or too far in, it is the error it was.
TEST(TerrainProblem, AStartThatFailsTheChecksEscapesToTheNearestPointThatPasses) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto in = inputsOn(test::wallTerrain());
  in.start = {5.2, 2.0};  // 0.1 m inside the disc at (5, 2), radius 0.3
  in.goal = {9.0, 2.0};
  const auto p = makeTerrainProblem(in);
  ASSERT_TRUE(p.start_escape.has_value());
  EXPECT_EQ(p.start_escape->from, in.start);
  EXPECT_EQ(p.start_escape->reason, "is on an obstacle");
  const Eigen::Vector2d to = p.start_escape->to;
  const double moved = (to - in.start).norm();
  EXPECT_GE(moved, 0.1 - 1e-9);  // the disc's edge is 0.1 m away
  EXPECT_LE(moved, in.start_escape + 1e-9);
  ASSERT_EQ(p.pdef->getStartStateCount(), 1u);
  const ompl::base::State* s = p.pdef->getStartState(0);
  EXPECT_EQ(ompl_layer::positionOf(s), to);
  EXPECT_TRUE(p.si->isValid(s));
  EXPECT_TRUE(p.si->checkMotion(s, s));  // its own lattice cell passes: motions can leave it
  // Nearest: no point of the disc of half that distance passes (every 1 cm on 8 rays).
  for (int k = 1; 0.01 * k < 0.5 * moved; ++k)
    for (int a = 0; a < 8; ++a) {
      const Eigen::Vector2d q = in.start + 0.01 * k * Eigen::Vector2d(std::cos(a * kPi / 4), std::sin(a * kPi / 4));
      EXPECT_TRUE(in.estimator->estimate(q.x(), q.y()).obstacle) << q.transpose();
    }
  ompl::RNG::setSeed(1);
  expectPERRTstarSolves(p);

  in.start_escape = 0.0;
  expectError(in, {"the start (5.2, 2) is on an obstacle"});
  EXPECT_EQ(errorOf(in).find("start_escape"), std::string::npos) << errorOf(in);
  in.start = {5.0, 2.0};  // the disc's centre: 0.3 m from its edge
  in.start_escape = 0.2;
  expectError(in, {"the start (5, 2) is on an obstacle, and no point within start_escape = 0.2 m of it passes"});
  in.check_endpoint_terrain = false;  // left to the planner, from where it is
  const auto left = makeTerrainProblem(in);
  EXPECT_FALSE(left.start_escape.has_value());
  EXPECT_EQ(ompl_layer::positionOf(left.pdef->getStartState(0)), in.start);

  in = inputsOn(test::wallTerrain());
  const auto plain = makeTerrainProblem(in);  // a start that passes is kept
  EXPECT_FALSE(plain.start_escape.has_value());
  EXPECT_EQ(ompl_layer::positionOf(plain.pdef->getStartState(0)), in.start);
  for (const double r : {-0.1, 1.5, std::numeric_limits<double>::infinity(), std::nan("")}) {
    in.start_escape = r;
    expectError(in, {"start_escape must lie in [0, 1] m"});
  }
  EXPECT_EQ(TerrainProblemInputs{}.start_escape, ProblemConfig{}.start_escape);  // perrt's default
}

// A start deep in the wall disc, where the drive ended (it came from the west, along
// y = 2): no point within start_escape passes, so the start moves back along the drive to
// the first point that passes, and the move is the drive's own; without the drive, beyond
// start_retrace, or with a drive that ended elsewhere, it is the error it was.
TEST(TerrainProblem, AStartWithNoPassingPointNearItRetracesTheDrive) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto in = inputsOn(test::wallTerrain());
  in.start = {5.0, 2.0};  // the disc's centre: 0.3 m from its edge
  in.goal = {9.0, 2.0};
  in.start_escape = 0.2;
  for (int i = 0; i <= 40; ++i) in.drive.emplace_back(3.0 + 0.05 * i, 2.0);  // ends at the start
  const auto p = makeTerrainProblem(in);
  ASSERT_TRUE(p.start_escape.has_value());
  const ompl_layer::StartEscape& e = *p.start_escape;
  EXPECT_EQ(e.from, in.start);
  EXPECT_EQ(e.reason, "is on an obstacle");
  ASSERT_FALSE(e.via.empty());
  for (const Eigen::Vector2d& v : e.via) EXPECT_NE(std::find(in.drive.begin(), in.drive.end(), v), in.drive.end());
  EXPECT_DOUBLE_EQ(e.to.y(), 2.0);
  EXPECT_LT(e.to.x(), 4.7 + 1e-9) << "out of the disc (radius 0.3 at x = 5)";
  EXPECT_NEAR(e.length(), 5.0 - e.to.x(), 1e-9);
  EXPECT_LE(e.length(), in.start_retrace);
  const ompl::base::State* s = p.pdef->getStartState(0);
  EXPECT_EQ(ompl_layer::positionOf(s), e.to);
  EXPECT_TRUE(p.si->isValid(s));
  ompl::RNG::setSeed(1);
  expectPERRTstarSolves(p);

  auto shorter = in;  // the first passing point lies beyond a shorter retrace
  shorter.start_retrace = e.length() - 0.01;
  expectError(shorter, {"is on an obstacle, and no point within start_escape = 0.2 m of it or within start_retrace = ",
                        " m back along the drive passes the checks"});
  auto elsewhere = in;  // the drive ended 0.5 m away: not under the robot, not retraced
  for (Eigen::Vector2d& d : elsewhere.drive) d.y() += 0.5;
  expectError(elsewhere, {"is on an obstacle, and no point within start_escape = 0.2 m of it passes the checks"});
  EXPECT_EQ(errorOf(elsewhere).find("start_retrace"), std::string::npos) << errorOf(elsewhere);
  auto none = in;
  none.start_retrace = 0.0;
  expectError(none, {"is on an obstacle, and no point within start_escape = 0.2 m of it passes the checks"});
  EXPECT_EQ(errorOf(none).find("start_retrace"), std::string::npos) << errorOf(none);
  none.drive.clear();
  none.start_retrace = 2.0;
  EXPECT_EQ(errorOf(none).find("start_retrace"), std::string::npos) << errorOf(none);

  for (const double r : {-0.1, 10.5, std::numeric_limits<double>::infinity(), std::nan("")}) {
    auto bad = in;
    bad.start_retrace = r;
    expectError(bad, {"start_retrace must lie in [0, 10] m"});
  }
  auto bad = in;
  bad.drive[1].x() = std::nan("");
  expectError(bad, {"drive position 1 (nan, 2) is not finite"});
  EXPECT_EQ(TerrainProblemInputs{}.start_retrace, ProblemConfig{}.start_retrace);  // perrt's default
}

// The goal region after a run: its centre and rings 5 cm apart out to the threshold, each
// point tried as a start is, the obstacles found so far among the checks.
// A start that an obstacle found later puts inside its inflation disc fails check() but not
// the path as the planner judged it (PurnBranch keeps a start and its edges out of the
// disc); an obstacle anywhere else on the path fails both.
TEST(TerrainProblem, ASolutionStartingInsideALaterDiscPassesAsThePlannerJudgedIt) {
  const auto p = makeTerrainProblem(inputsOn(test::wallTerrain()));  // open, level ground for x < 4.7
  const auto pathThrough = [&](const std::vector<Eigen::Vector2d>& points) {
    ompl::geometric::PathGeometric path(p.si);
    ompl::base::ScopedState<> state(p.si->getStateSpace());
    for (const Eigen::Vector2d& q : points) {
      state[0] = q.x();
      state[1] = q.y();
      path.append(state.get());
    }
    return path;
  };
  const auto path = pathThrough({{1.0, 1.0}, {1.5, 1.0}, {2.0, 1.2}});
  ASSERT_TRUE(path.check());
  EXPECT_TRUE(ompl_layer::solutionPassesChecks(path, *p.obstacles));

  p.obstacles->add(0.9, 1.0);  // 0.1 m from the start, 0.6 m from the next state (r = 0.25 m)
  EXPECT_FALSE(path.check());
  EXPECT_TRUE(ompl_layer::solutionPassesChecks(path, *p.obstacles));
  EXPECT_FALSE(ompl_layer::solutionPassesChecks(pathThrough({{1.0, 1.0}}), *p.obstacles)) << "nothing leaves the disc";
  EXPECT_FALSE(ompl_layer::solutionPassesChecks(pathThrough({{1.0, 1.0}, {1.1, 1.0}, {2.0, 1.2}}), *p.obstacles))
      << "the second state is in the disc too";

  p.obstacles->add(1.9, 1.2);  // beside the last state
  EXPECT_FALSE(ompl_layer::solutionPassesChecks(path, *p.obstacles));
  p.obstacles->clear();
  p.obstacles->add(1.5, 1.1);  // on the way, with the start clear
  EXPECT_FALSE(ompl_layer::solutionPassesChecks(path, *p.obstacles));
}

// The problem of `in` builds; its goal fails with `goal_problem` while some point of its
// region passes, and PE-RRT* (seed 1) reaches the region.
ompl_layer::TerrainProblem expectOpenRegionSolved(const TerrainProblemInputs& in, const std::string& goal_problem) {
  auto p = makeTerrainProblem(in);
  const auto region = ompl_layer::checkGoalRegion(*p.pdef);
  EXPECT_EQ(region.goal_problem, goal_problem);
  EXPECT_GT(region.passing, 0u);
  ompl::RNG::setSeed(1);
  expectPERRTstarSolves(p);
  return p;
}

TEST(TerrainProblem, TheGoalRegionCheckCountsThePointsAPathCouldEndAt) {
  auto in = inputsOn(test::wallTerrain());
  // Rings at 0.05 ... 0.3 m with ceil(2 pi r / 0.05 m) points each (7, 13, 19, 26, 32, 38),
  // and the centre.
  constexpr std::size_t kPointsWithin30cm = 136;
  auto open = ompl_layer::checkGoalRegion(*makeTerrainProblem(in).pdef);  // (9, 5.5): level, no obstacle
  EXPECT_EQ(open.points, kPointsWithin30cm);
  EXPECT_EQ(open.passing, open.points);
  EXPECT_EQ(open.goal_problem, "");

  in.goal = {5.0, 4.45};  // 0.15 m beyond the edge of the wall's last disc (centre (5, 4), radius 0.3)
  const auto p = makeTerrainProblem(in);
  const auto part = ompl_layer::checkGoalRegion(*p.pdef);
  EXPECT_EQ(part.points, kPointsWithin30cm);
  EXPECT_EQ(part.goal_problem, "");
  EXPECT_GT(part.passing, 0u);
  EXPECT_LT(part.passing, part.points);  // the ring points on the disc fail
  const Eigen::Vector2d on_disc(5.0, 4.2);  // tried: ring 5 (0.25 m), at 270 degrees
  EXPECT_TRUE(in.estimator->estimate(on_disc.x(), on_disc.y()).obstacle);

  p.obstacles->add(5.0, 4.45);  // as a planner finds one there
  const auto found = ompl_layer::checkGoalRegion(*p.pdef);
  EXPECT_EQ(found.goal_problem, "lies within inflation_radius = 0.25 m of an obstacle the planner found");
  EXPECT_LT(found.passing, part.passing);  // the points within 0.25 m of it fail too
  EXPECT_GT(found.passing, 0u);            // not those of the outer ring above the wall

  in.threshold = 0.2;  // the region inside that obstacle's inflation disc
  const auto closed_problem = makeTerrainProblem(in);
  closed_problem.obstacles->add(5.0, 4.45);
  const auto closed = ompl_layer::checkGoalRegion(*closed_problem.pdef);
  EXPECT_EQ(closed.points, 1u + 7u + 13u + 19u + 26u);
  EXPECT_EQ(closed.passing, 0u);

  // A wide region is tried on ten rings, not every 5 cm: 1 + sum of ceil(2 pi k) for k = 1..10.
  in = inputsOn(test::wallTerrain());
  in.threshold = 4.0;
  std::size_t ten_rings = 1;
  for (int k = 1; k <= 10; ++k) ten_rings += static_cast<std::size_t>(std::ceil(2.0 * kPi * k));
  EXPECT_EQ(ompl_layer::checkGoalRegion(*makeTerrainProblem(in).pdef).points, ten_rings);

  // Not a terrain problem's definition: no terrain checker to ask.
  const auto si = std::make_shared<ompl::base::SpaceInformation>(p.si->getStateSpace());
  si->setup();
  auto plain = std::make_shared<ompl::base::ProblemDefinition>(si);
  plain->setGoalState(p.pdef->getGoal()->as<ompl::base::GoalState>()->getState(), 0.3);
  EXPECT_THROW(ompl_layer::checkGoalRegion(*plain), std::invalid_argument);
}

// A goal on the edge of a 0.5 m step: its own lattice cell's motion check fails (the rise),
// and so does every point within a 5 cm threshold: no path can end there, an InputError
// that names the check. The default 0.3 m threshold reaches the level ground beside it,
// where a path may end, and a planner gets there; so does a 0.1 m one.
TEST(TerrainProblem, AGoalRegionWithNoPointThatPassesIsAnError) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto step = std::make_shared<test::AnalyticTerrain>();
  step->terrace_x = 5.0;
  step->terrace_height = 0.5;
  auto in = inputsOn(step);
  in.goal = {5.0, 3.0};
  in.threshold = 0.05;
  expectError(in, {"the goal (5, 3) fails the motion check of its own terrain lattice cell, and no point tried "
                   "within the goal threshold (0.05 m) of it passes the checks: no path can end there"});
  in.check_endpoint_terrain = false;  // left to the planner
  EXPECT_EQ(errorOf(in), "");

  in.check_endpoint_terrain = true;
  for (const double threshold : {0.3, 0.1}) {
    in.threshold = threshold;
    // At 0.1 m the open part is a sliver no uniform sample finds in time: PE-RRT*'s goal
    // samples aim at the region when no motion can end at the goal state.
    expectOpenRegionSolved(in, "fails the motion check of its own terrain lattice cell");
  }
}

// A goal whose own disc reads as an obstacle (inside the wall's last disc, 0.25 m from its
// centre) while its region reaches open ground beyond the disc: any state within the
// threshold solves, so it is no input error; the region check names what the goal fails,
// and PE-RRT* ends its path on a point of the region that passes.
TEST(TerrainProblem, AGoalOnAnObstacleWithAnOpenRegionIsPlannedTo) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto in = inputsOn(test::wallTerrain());
  in.goal = {5.0, 4.25};
  ASSERT_TRUE(in.estimator->estimate(in.goal.x(), in.goal.y()).obstacle);
  const auto p = expectOpenRegionSolved(in, "is on an obstacle");
  const auto path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  const ompl::base::State* end = path->getState(path->getStateCount() - 1);
  EXPECT_LE((ompl_layer::positionOf(end) - in.goal).norm(), in.threshold + 1e-9);
  EXPECT_TRUE(p.si->isValid(end));
}

// A goal where the robot fits at its arrival heading but cannot turn (test::deadEndCorridor)
// is no input error: a path ends there at one heading. The region check counts its points
// as PE-RRT*'s end-only goal motions take them; the start, which the robot leaves at any
// heading, still needs them all.
TEST(TerrainProblem, AGoalTheRobotCannotTurnAtIsNoError) {
  const test::DeadEndCorridor corridor = test::deadEndCorridor();
  auto in = inputsOn(corridor.terrain);
  in.map = corridor.map;
  in.body = corridor.body;
  in.start = {1.0, 2.0};
  in.goal = corridor.goal;
  const auto p = makeTerrainProblem(in);
  const auto region = ompl_layer::checkGoalRegion(*p.pdef);
  EXPECT_EQ(region.goal_problem, "");
  EXPECT_GT(region.passing, 0u);
  ompl::base::ScopedState<> goal(p.si->getStateSpace());
  goal[0] = corridor.goal.x();
  goal[1] = corridor.goal.y();
  EXPECT_FALSE(p.si->isValid(goal.get()));

  in.start = corridor.goal;  // a start there is refused: no point within start_escape passes
  in.goal = {1.0, 2.0};
  expectError(in, {"the start (8.6, 2) fails the state check (the robot body meets a rigid map point at some "
                   "heading), and no point within start_escape = 0.3 m of it passes"});
}

TEST(TerrainProblem, BadInputsNameTheProblemAndValue) {
  const auto terrain = test::wallTerrain();
  auto in = inputsOn(terrain);
  in.estimator = nullptr;
  expectError(in, {"no terrain estimator"});

  in = inputsOn(terrain);
  in.start = {11.0, 1.0};
  expectError(in, {"the start (11, 1) lies outside the planning bounds (0, 0) – (10, 6)"});
  in = inputsOn(terrain);
  in.goal = {std::nan(""), 1.0};
  expectError(in, {"the goal (nan, 1)", "outside the planning bounds"});

  for (const double t : {0.0, -0.3, std::numeric_limits<double>::infinity(), std::nan("")}) {
    in = inputsOn(terrain);
    in.threshold = t;
    expectError(in, {"goal threshold must be finite and > 0 m (got "});
  }
  in = inputsOn(terrain);
  in.threshold = -0.3;
  expectError(in, {"(got -0.3)"});

  in = inputsOn(terrain);
  in.upper = in.lower;
  expectError(in, {"the planning bounds (0, 0) – (0, 0) have no area"});

  in = inputsOn(terrain);
  in.goal = {5.0, 2.0};  // inside a disc of the wall, the whole region too
  in.threshold = 0.1;
  expectError(in, {"the goal (5, 2) is on an obstacle, and no point tried within the goal threshold (0.1 m) of it "
                   "passes the checks"});
  in.terrain_on_lattice = true;
  expectError(in, {"the goal (5, 2) (read at its terrain lattice node (", ")) is on an obstacle, and no point"});
  in.check_endpoint_terrain = false;  // left to the planner
  EXPECT_EQ(errorOf(in), "");

  for (const double r : {0.0, -0.1, std::numeric_limits<double>::infinity(), std::nan("")}) {
    in = inputsOn(terrain);
    in.motion_resolution = r;
    expectError(in, {"the motion resolution must be finite and > 0 m (got "});
  }

  in = inputsOn(terrain);
  in.body.length = -1.0;
  EXPECT_THROW(makeTerrainProblem(in), InputError);  // installTerrainChecking's own message
}

}  // namespace
}  // namespace pe_rrtstar
