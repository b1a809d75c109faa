#include "analytic_terrain.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/ompl/grid_terrain_estimator.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/ompl/perrtstar.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/prev_map_rrtstar.h"

#include <gtest/gtest.h>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include <sstream>

namespace pe_rrtstar {
namespace {

using ompl_layer::allocatePlanner;
using ompl_layer::PlannerContext;

TEST(PlannerFactory, UnknownNameListsTheKnownOnes) {
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  const PlannerContext context{terrain, scene.obstacles, {}};
  try {
    allocatePlanner("RRTsharp", scene.si, context);
    FAIL() << "no exception";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("RRTsharp"), std::string::npos);
    for (const auto& name : ompl_layer::knownPlannerNames()) EXPECT_NE(what.find(name), std::string::npos) << name;
  }
  EXPECT_THROW(allocatePlanner("PERRTstar", scene.si, PlannerContext{}), InputError);
}

// RRTstar's solutionHeuristic bounds the cost-to-come with motionCost, not admissible for
// d/(1−τ): every RRT*-based planner handed out must have tree pruning off.
TEST(PlannerFactory, TreePruningIsOffWhereSolutionHeuristicWouldPruneWrongly) {
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  const PlannerContext context{terrain, scene.obstacles, {}};
  for (const char* name : {"PERRTstar", "PFRRTstar", "ProRRTstar", "InformedRRTstar", "RRTstar"}) {
    const auto planner = allocatePlanner(name, scene.si, context);
    const auto* rrt = dynamic_cast<const ompl::geometric::RRTstar*>(planner.get());
    ASSERT_NE(rrt, nullptr) << name;
    EXPECT_FALSE(rrt->getTreePruning()) << name;
    EXPECT_FALSE(rrt->getNewStateRejection()) << name;
  }
}

TEST(PlannerFactory, EveryKnownPlannerRunsOnTheSameCheckerAndObjective) {
  auto terrain = test::wallTerrain();
  for (const auto& name : ompl_layer::knownPlannerNames()) {
    test::Scene scene(terrain, {1.0, 1.0}, {4.0, 5.0});  // a short problem off the wall's end
    scene.objective->setCostThreshold(ompl::base::Cost(1e9));  // stop at the first solution
    PlannerContext context{terrain, scene.obstacles, {}};
    context.prev_map.grid_resolution = 0.1;
    const auto planner = allocatePlanner(name, scene.si, context);
    EXPECT_EQ(planner->getName(), name);
    planner->setProblemDefinition(scene.pdef);
    planner->setup();
    const auto status = planner->solve(5.0);
    EXPECT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << name;
    EXPECT_EQ(planner->getName(), name);
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
    const auto* path = scene.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    EXPECT_TRUE(std::isfinite(ompl_layer::recomputePathCost(*terrain, *path))) << name;
    for (std::size_t i = 0; i < path->getStateCount(); ++i)
      EXPECT_TRUE(scene.si->isValid(path->getState(i))) << name << " state " << i;
  }
}

TEST(PlannerGridTerrain, AnswersByNearestCell) {
  test::AnalyticTerrain terrain;
  terrain.obstacles.push_back({2.05, 2.05, 0.01});
  ompl_layer::GridTerrainEstimator grid({0.0, 0.0}, {4.0, 4.0}, 0.1);
  EXPECT_FALSE(grid.estimate(1.0, 1.0).has_surface);  // not built yet
  ASSERT_TRUE(grid.build(terrain));
  EXPECT_EQ(grid.cols(), 40u);
  EXPECT_EQ(grid.rows(), 40u);
  const TerrainEstimate e = grid.estimate(1.01, 2.09);
  EXPECT_TRUE(e.has_surface);
  EXPECT_DOUBLE_EQ(e.x, 1.01);
  EXPECT_NEAR(e.support.z, terrain.estimate(1.05, 2.05).support.z, 1e-12);
  EXPECT_TRUE(grid.estimate(2.01, 2.09).obstacle);   // cell centre (2.05, 2.05)
  EXPECT_FALSE(grid.estimate(2.11, 2.09).obstacle);
  EXPECT_FALSE(grid.estimate(-0.01, 1.0).has_surface);
  EXPECT_FALSE(grid.estimate(4.01, 1.0).has_surface);
  ompl_layer::GridTerrainEstimator other({0.0, 0.0}, {4.0, 4.0}, 0.1);
  EXPECT_FALSE(other.build(terrain, [] { return true; }));
  EXPECT_THROW(ompl_layer::GridTerrainEstimator({0, 0}, {1, 1}, 0.0), InputError);
  EXPECT_THROW(ompl_layer::GridTerrainEstimator({0, 0}, {0, 1}, 0.1), InputError);
  EXPECT_THROW(ompl_layer::GridTerrainEstimator({0, 0}, {1e4, 1e4}, 1e-3), InputError);
}

TEST(PrevMapPlanner, BuildsTheGridInSolveThenPlansAroundTheWall) {
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  scene.objective->setCostThreshold(ompl::base::Cost(1e9));  // stop at the first solution
  ompl_layer::PrevMapRRTstar planner(scene.si, terrain);
  EXPECT_TRUE(planner.params().setParams({{"grid_resolution", "0.1"}, {"range", "0.5"}, {"inflation_radius", "0.25"}}));
  EXPECT_FALSE(planner.params().setParams({{"bogus", "1"}}));
  planner.setProblemDefinition(scene.pdef);
  planner.setup();
  EXPECT_EQ(planner.grid(), nullptr);
  EXPECT_EQ(planner.solve(0.0), ompl::base::PlannerStatus::TIMEOUT);  // stopped in the build
  const auto status = planner.solve(5.0);
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_NE(planner.grid(), nullptr);
  EXPECT_EQ(planner.grid()->cols() * planner.grid()->rows(), 100u * 60u);
  const auto* path = scene.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  for (const auto& p : ompl_layer::waypoints(*path)) EXPECT_FALSE(terrain->estimate(p.x(), p.y()).obstacle);
  planner.clear();
  EXPECT_EQ(planner.grid(), nullptr);
}

// The hook for planner benchmarks: PE-RRT* and a baseline under ompl::tools::Benchmark,
// with the progress properties logged.
TEST(PlannerBenchmark, RunsUnderOmplBenchmarkWithProgressProperties) {
  auto terrain = test::wallTerrain();
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 6.0);
  ompl::geometric::SimpleSetup ss(space);
  auto obstacles = std::make_shared<ompl_layer::ObstacleSet>(0.25);
  ompl_layer::installTerrainChecking(ss.getSpaceInformation(), terrain, obstacles);
  ompl::base::ScopedState<> start(space), goal(space);
  start[0] = 1.0;
  start[1] = 1.0;
  goal[0] = 4.0;
  goal[1] = 5.0;
  ss.setStartAndGoalStates(start, goal, 0.3);
  ss.setOptimizationObjective(std::make_shared<ompl_layer::TraversabilityObjective>(ss.getSpaceInformation(), terrain));
  ompl::tools::Benchmark benchmark(ss, "wall");
  const PlannerContext context{terrain, obstacles, {}};
  for (const char* name : {"PERRTstar", "PFRRTstar"})
    benchmark.addPlanner(allocatePlanner(name, ss.getSpaceInformation(), context));
  ompl::tools::Benchmark::Request request(0.3, 1000.0, 2);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.timeBetweenUpdates = 0.05;
  benchmark.benchmark(request);
  const auto& experiment = benchmark.getRecordedExperimentData();
  ASSERT_EQ(experiment.planners.size(), 2u);
  for (const auto& planner : experiment.planners) {
    EXPECT_EQ(planner.runs.size(), 2u) << planner.name;
    for (const auto& run : planner.runs) EXPECT_EQ(run.at("solved BOOLEAN"), "1") << planner.name;
    ASSERT_FALSE(planner.runsProgressData.empty());
    ASSERT_FALSE(planner.runsProgressData.front().empty());
    const auto& sample = planner.runsProgressData.front().back();
    for (const char* p : {"best cost REAL", "iterations INTEGER", "obstacles INTEGER", "pruned nodes INTEGER"})
      EXPECT_EQ(sample.count(p), 1u) << planner.name << " " << p;
  }
  std::ostringstream log;
  EXPECT_TRUE(benchmark.saveResultsToStream(log));
  EXPECT_NE(log.str().find("PERRTstar"), std::string::npos);
}

}  // namespace
}  // namespace pe_rrtstar
