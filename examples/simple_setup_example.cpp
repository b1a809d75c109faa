// PE-RRT* in a plain OMPL pipeline: what an ompl::geometric::SimpleSetup user writes.
//
// The scene is analytic and in memory so that the example runs standalone: a gentle slope
// with a row of "trees" that a TerrainEstimator reports as obstacles. With a real map, use
// the library's estimator instead of FlatWithTrees; nothing else changes.

#include "pe_rrtstar/ompl/perrtstar.h"
#include "pe_rrtstar/ompl/terrain_setup.h"
#include "pe_rrtstar/ompl/traversability_objective.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cmath>
#include <iostream>
#include <memory>

namespace {

// A slope z = 0.05 x with trees of radius 0.3 m at x = 3 every 0.5 m for y <= 3.
class FlatWithTrees : public pe_rrtstar::TerrainEstimator {
 public:
  pe_rrtstar::TerrainEstimate estimate(double x, double y) const override {
    pe_rrtstar::TerrainEstimate e;
    e.x = x;
    e.y = y;
    e.has_surface = x >= 0.0 && x <= 6.0 && y >= 0.0 && y <= 5.0;
    e.support.z = 0.05 * x;
    e.support.pitch = -std::atan(0.05);  // REP-103: ground rising along +x
    e.traversability = 0.1;
    for (double ty = 0.0; ty <= 3.0 + 1e-9; ty += 0.5)
      if (std::hypot(x - 3.0, y - ty) < 0.3) {
        e.obstacle = true;
        e.traversability = 1.0;
      }
    return e;
  }
};

}  // namespace

int main() {
  namespace ob = ompl::base;
  namespace og = ompl::geometric;
  using namespace pe_rrtstar::ompl_layer;

  // 1. The state space: planar (x, y) in metres.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, 6.0);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, 5.0);
  space->setBounds(bounds);
  og::SimpleSetup ss(space);

  // 2. The terrain: estimator, shared obstacle set, checker and edge validator.
  const auto estimator = std::make_shared<const FlatWithTrees>();
  const auto obstacles = std::make_shared<ObstacleSet>(0.25);
  installTerrainChecking(ss.getSpaceInformation(), estimator, obstacles, RobotBodyOptions{}, nullptr, 0.1);

  // 3. Start, goal (0.2 m radius) and the d/(1-tau) objective.
  ob::ScopedState<> start(space), goal(space);
  start[0] = 0.5;
  start[1] = 1.0;
  goal[0] = 5.5;
  goal[1] = 1.0;
  ss.setStartAndGoalStates(start, goal, 0.2);
  ss.setOptimizationObjective(std::make_shared<TraversabilityObjective>(ss.getSpaceInformation(), estimator));

  // 4. The planner.
  auto planner = std::make_shared<PERRTstar>(ss.getSpaceInformation(), estimator, obstacles);
  planner->setRange(0.4);
  planner->setInflationRadius(0.25);
  ss.setPlanner(planner);

  // 5. Solve. SimpleSetup::solve does not simplify. Do not call ss.simplifySolution(): its
  //    simplifier has no objective and shortens geometric length, not d/(1-tau). To simplify,
  //    give a PathSimplifier the objective and keep the result only if it is cheaper and
  //    valid: the shortcuts start and end at points picked anywhere along the path's edges,
  //    which were checked only at their check points, so such a point can be invalid.
  //    Each further solve() call continues from the tree already grown.
  ob::PlannerStatus status = ss.solve(1.0);
  for (int attempt = 1; attempt < 10 && status != ob::PlannerStatus::EXACT_SOLUTION; ++attempt) status = ss.solve(1.0);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    std::cerr << "no exact solution: " << status.asString() << "\n";
    return 1;
  }
  og::PathGeometric& path = ss.getSolutionPath();
  const auto objective = ss.getOptimizationObjective();
  std::cout << "PE-RRT*: " << path.getStateCount() << " states, length " << path.length() << " m, cost "
            << path.cost(objective).value() << ", obstacles found " << obstacles->size() << "\n";

  if (!path.check()) {  // every state and edge valid, with the obstacles found while planning
    std::cerr << "the planner's path fails check()\n";
    return 1;
  }

  og::PathSimplifier simplifier(ss.getSpaceInformation(), ss.getGoal(), objective);
  og::PathGeometric shortcut(path);
  simplifier.shortcutPath(shortcut);
  if (objective->isCostBetterThan(shortcut.cost(objective), path.cost(objective)) && shortcut.check()) path = shortcut;
  std::cout << "after cost-aware shortcutting: " << path.getStateCount() << " states, cost "
            << path.cost(objective).value() << "\n";
  return 0;  // both the planner's path and a kept shortcut passed check()
}
