#include "analytic_terrain.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/geometry.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/ompl/planar_nearest_neighbors.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/perrtstar.h"
#include "pe_rrtstar/ompl/planner_factory.h"

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>
#include <tuple>
#include <unordered_set>
#include <utility>
#include <vector>

namespace pe_rrtstar {
namespace {

using ompl_layer::PERRTstar;

// Iteration-limited solve: deterministic, unlike a time limit. The condition object must
// outlive the solve (OMPL's PTC refers to it).
ompl::base::PlannerStatus solveIterations(ompl::base::Planner& planner, unsigned int iterations) {
  ompl::base::IterationTerminationCondition itc(iterations);
  return planner.solve(itc);
}

// Exposes PERRTstar's protected tree to build trees by hand and check the invariants.
class TreeHarness : public PERRTstar {
 public:
  using PERRTstar::PERRTstar;
  using PERRTstar::Motion;

  Motion* addStart(double x, double y) {
    Motion* m = newMotion(x, y);
    m->cost = opt_->identityCost();
    nn_->add(m);
    startMotions_.push_back(m);
    return m;
  }
  Motion* addChild(Motion* parent, double x, double y, bool goal = false) {
    Motion* m = newMotion(x, y);
    m->parent = parent;
    m->incCost = opt_->motionCost(parent->state, m->state);
    m->cost = opt_->combineCosts(parent->cost, m->incCost);
    parent->children.push_back(m);
    nn_->add(m);
    if (goal) {
      m->inGoal = true;
      goalMotions_.push_back(m);
    }
    updateBestGoalMotion();
    return m;
  }
  std::size_t purn(double x, double y) { return purnBranch({x, y}); }
  bool sampleNearPath(ompl::base::State* state) { return sampleNearBestPath(state); }
  // The planner's own sampling stream: ompl::RNG::setSeed comes too late once the fixture
  // has built the planner (OMPL warns, and the draws are then the clock's).
  void seedSampling(std::uint32_t seed) { rng_.setLocalSeed(seed); }

  std::vector<Motion*> live() const {
    std::vector<Motion*> out;
    std::vector<Motion*> stack(startMotions_.begin(), startMotions_.end());
    while (!stack.empty()) {
      Motion* m = stack.back();
      stack.pop_back();
      out.push_back(m);
      stack.insert(stack.end(), m->children.begin(), m->children.end());
    }
    return out;
  }
  std::size_t nnSize() const { return nn_->size(); }
  bool planarNeighbours() const {
    return dynamic_cast<const ompl_layer::PlanarNearestNeighbors<Motion*>*>(nn_.get()) != nullptr;
  }
  bool hasStart(const Motion* m) const {
    return std::find(startMotions_.begin(), startMotions_.end(), m) != startMotions_.end();
  }
  const Motion* best() const { return bestGoalMotion_; }

  /// Every invariant PurnBranch must keep; returns the first violation or "".
  std::string violation() const {
    const auto motions = live();
    const std::unordered_set<const Motion*> alive(motions.begin(), motions.end());
    if (nn_->size() != motions.size()) return "nn_ size " + std::to_string(nn_->size()) + " != live motions";
    for (const Motion* m : motions) {
      if (nn_->nearest(const_cast<Motion*>(m)) != m) return "a live motion is not found by nn_";
      if (m->parent != nullptr) {
        const auto& siblings = m->parent->children;
        if (std::count(siblings.begin(), siblings.end(), m) != 1) return "parent/children mismatch";
      }
    }
    for (const Motion* g : goalMotions_)
      if (alive.count(g) == 0) return "dangling goal motion";
    const Motion* expected = nullptr;
    for (const Motion* g : goalMotions_)
      if (expected == nullptr || opt_->isCostBetterThan(g->cost, expected->cost)) expected = g;
    if (bestGoalMotion_ != expected) return "bestGoalMotion_ is not the best remaining goal motion";
    if (expected == nullptr ? opt_->isFinite(bestCost_) : bestCost_.value() != expected->cost.value())
      return "bestCost_ inconsistent";
    return "";
  }

 private:
  Motion* newMotion(double x, double y) {
    auto* m = new Motion(si_);
    auto* s = m->state->as<ompl::base::RealVectorStateSpace::StateType>();
    s->values[0] = x;
    s->values[1] = y;
    return m;
  }
};

class PurnBranch : public ::testing::Test {
 protected:
  PurnBranch() {
    terrain->obstacles.clear();
    planner = std::make_shared<TreeHarness>(scene.si, terrain, scene.obstacles);
    planner->setProblemDefinition(scene.pdef);
    planner->setInflationRadius(0.25);
    planner->setup();
  }
  std::shared_ptr<test::AnalyticTerrain> terrain = std::make_shared<test::AnalyticTerrain>();
  test::Scene scene{terrain, {1.0, 1.0}, {9.0, 1.0}};
  std::shared_ptr<TreeHarness> planner;
};

TEST_F(PurnBranch, RemovesTheSubtreeAndKeepsTheRest) {
  auto* start = planner->addStart(1.0, 1.0);
  auto* a = planner->addChild(start, 2.0, 1.0);
  auto* b = planner->addChild(a, 3.0, 1.0);
  auto* g = planner->addChild(b, 4.0, 1.0, true);  // the best goal motion, under b: dies with b
  auto* d = planner->addChild(a, 2.0, 2.0);
  planner->addChild(d, 2.0, 3.0);
  auto* f = planner->addChild(start, 1.0, 5.0, true);  // a costlier goal motion that survives
  ASSERT_EQ(planner->violation(), "");
  ASSERT_EQ(planner->best(), g);
  EXPECT_EQ(planner->purn(3.1, 1.1), 2u);  // b and its child
  EXPECT_EQ(planner->violation(), "");
  EXPECT_EQ(planner->live().size(), 5u);
  EXPECT_EQ(planner->best(), f);
  EXPECT_EQ(planner->bestCost().value(), f->cost.value());
  EXPECT_EQ(a->children.size(), 1u);
  EXPECT_EQ(a->children.front(), d);
}

TEST_F(PurnBranch, NeverDeletesTheStartAndResetsTheBestCost) {
  auto* start = planner->addStart(1.0, 1.0);
  auto* a = planner->addChild(start, 1.2, 1.0, true);
  planner->addChild(a, 2.0, 1.0);
  planner->addChild(start, 1.0, 2.0);
  EXPECT_EQ(planner->purn(1.0, 1.0), 2u);  // a and its child; the start stays
  EXPECT_EQ(planner->violation(), "");
  EXPECT_EQ(planner->live().size(), 2u);
  EXPECT_TRUE(planner->hasStart(planner->live().front()));
  EXPECT_EQ(planner->best(), nullptr);
  EXPECT_FALSE(scene.objective->isFinite(planner->bestCost()));
  EXPECT_EQ(planner->purn(1.0, 1.0), 0u);  // only the start is near
  EXPECT_EQ(planner->purn(7.0, 5.0), 0u);  // nothing near
  EXPECT_EQ(planner->violation(), "");
}

TEST_F(PurnBranch, RemovesAMotionWhoseEdgeCrossesTheDisc) {
  // Both ends of a->b lie 0.51 m from the obstacle, but the edge passes 0.1 m from it.
  auto* start = planner->addStart(1.0, 1.0);
  auto* a = planner->addChild(start, 2.0, 1.0);
  auto* b = planner->addChild(a, 3.0, 1.0);
  planner->addChild(b, 3.0, 2.0);
  auto* c = planner->addChild(a, 2.0, 1.7);  // its edge passes 0.5 m from the obstacle: stays
  ASSERT_EQ(planner->violation(), "");
  EXPECT_EQ(planner->purn(2.5, 1.1), 2u);  // b and its child
  EXPECT_EQ(planner->violation(), "");
  ASSERT_EQ(a->children.size(), 1u);
  EXPECT_EQ(a->children.front(), c);
  // The edge start->a passes the disc's rim at exactly r: removed too (the check is <= r).
  EXPECT_EQ(planner->purn(1.5, 1.25), 2u);  // a and c
  EXPECT_EQ(planner->live().size(), 1u);
  EXPECT_EQ(planner->violation(), "");
}

// Path-biased samples: within path_bias_radius of the best path, uniform along its length
// (segments of 2 m and 6 m: a quarter of the samples nearest the first), inside the bounds.
TEST_F(PurnBranch, PathBiasedSamplesLieAroundTheBestPathUniformlyAlongIt) {
  planner->seedSampling(11);
  planner->setPathBiasRadius(0.5);
  TreeHarness::Motion* start = planner->addStart(1.0, 0.2);
  TreeHarness::Motion* corner = planner->addChild(start, 3.0, 0.2);
  planner->addChild(corner, 9.0, 0.2, true);
  const Eigen::Vector2d a(1.0, 0.2), b(3.0, 0.2), c(9.0, 0.2);
  ompl::base::ScopedState<> state(scene.si);
  int inside = 0, near_first = 0;
  const int draws = 4000;
  for (int i = 0; i < draws; ++i) {
    const bool ok = planner->sampleNearPath(state.get());
    const Eigen::Vector2d p(state[0], state[1]);
    EXPECT_EQ(ok, scene.si->satisfiesBounds(state.get())) << p.transpose();
    EXPECT_LE(std::min(distanceToSegment(p, a, b), distanceToSegment(p, b, c)), 0.5 + 1e-12) << p.transpose();
    if (!ok) continue;
    ++inside;
    if (p.x() < 3.0) ++near_first;
  }
  // The path runs 0.2 m from the y = 0 bound: some samples fall outside and are refused.
  EXPECT_GT(inside, draws / 2);
  EXPECT_LT(inside, draws);
  // x = 1 + 8u + dx with u uniform and dx symmetric (also given dy, which the bound cuts), so
  // P(x < 3) = E[(2 - dx) / 8] = 1/4 exactly; ± 4 sigma.
  const double expected = 0.25;
  EXPECT_NEAR(static_cast<double>(near_first) / inside, expected, 4.0 * std::sqrt(0.25 * 0.75 / inside));
}

// The planner keeps the best path between samples: once a cheaper goal branch becomes the
// best path, the samples follow it and no longer the old one.
TEST_F(PurnBranch, PathBiasedSamplesFollowTheBestPathWhenItChanges) {
  planner->seedSampling(12);
  planner->setPathBiasRadius(0.5);
  TreeHarness::Motion* start = planner->addStart(1.0, 5.0);
  TreeHarness::Motion* corner = planner->addChild(start, 5.0, 8.0);
  planner->addChild(corner, 9.0, 5.0, true);
  ompl::base::ScopedState<> state(scene.si);
  const auto fartherThanRadius = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    int far = 0;
    for (int i = 0; i < 200; ++i) {
      planner->sampleNearPath(state.get());
      far += distanceToSegment(Eigen::Vector2d(state[0], state[1]), a, b) > 0.5 + 1e-12;
    }
    return far;
  };
  EXPECT_GT(fartherThanRadius({1.0, 5.0}, {9.0, 5.0}), 0) << "samples around the detour via (5, 8)";
  const double detour = planner->bestCost().value();
  planner->addChild(start, 9.0, 5.2, true);
  ASSERT_LT(planner->bestCost().value(), detour) << "the straight branch is not the cheaper one";
  EXPECT_EQ(fartherThanRadius({1.0, 5.0}, {9.0, 5.2}), 0);
}

// A lattice tree, purned five times: every invariant after each.
void purnALatticeTree(TreeHarness& planner) {
  auto* start = planner.addStart(5.0, 3.0);
  std::vector<TreeHarness::Motion*> nodes{start};
  ompl::RNG rng(17);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 20; ++j) {
      if (i == 25 && j == 15) continue;  // (5, 3): the start
      auto* parent = nodes[rng.uniformInt(0, static_cast<int>(nodes.size()) - 1)];
      nodes.push_back(planner.addChild(parent, 2.5 + 0.1 * i, 1.5 + 0.1 * j, rng.uniform01() < 0.1));
    }
  ASSERT_EQ(planner.violation(), "");
  std::size_t removed = 0;
  for (const auto& c : {Eigen::Vector2d(3.0, 2.0), Eigen::Vector2d(4.0, 2.5), Eigen::Vector2d(5.0, 3.0),
                        Eigen::Vector2d(5.3, 2.1), Eigen::Vector2d(3.9, 3.4)}) {
    removed += planner.purn(c.x(), c.y());
    ASSERT_EQ(planner.violation(), "") << "after purning at " << c.transpose();
  }
  EXPECT_GT(removed, 0u);
  EXPECT_EQ(planner.live().size() + removed, 600u);
}

// On the planar space PE-RRT* keeps its tree in the planar grid.
TEST_F(PurnBranch, InvariantsHoldOnALatticeTreeWithEqualDistances) {
  ASSERT_TRUE(planner->planarNeighbours());
  purnALatticeTree(*planner);
}

// Equal distances are where GNAT's remove() can fail (PERRTstar then rebuilds it from the
// live tree); a structure set by the user is kept.
TEST_F(PurnBranch, InvariantsHoldWithOmplsGnat) {
  planner->setNearestNeighbors<ompl::NearestNeighborsGNATNoThreadSafety>();
  ASSERT_FALSE(planner->planarNeighbours());
  purnALatticeTree(*planner);
}

// The wall scene: PE-RRT* must find the gap and keep its path away from every obstacle
// it discovered by at least the inflation radius.
class PERRTstarScene : public ::testing::Test {
 protected:
  std::shared_ptr<PERRTstar> makePlanner(const test::Scene& s) const {
    auto p = std::make_shared<PERRTstar>(s.si, s.terrain, s.obstacles);
    p->setProblemDefinition(s.pdef);
    p->setRange(0.5);
    p->setInflationRadius(0.25);
    p->setup();
    return p;
  }
  static std::vector<Eigen::Vector2d> solvedPath(const test::Scene& s) {
    const auto* path = s.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    return ompl_layer::waypoints(*path);
  }
  std::shared_ptr<test::AnalyticTerrain> terrain = test::wallTerrain();
};

TEST_F(PERRTstarScene, SolvesTheWallAndKeepsTheInflationRadius) {
  ompl::RNG::setSeed(42);
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  auto planner = makePlanner(scene);
  const auto status = solveIterations(*planner, 6000);
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_FALSE(scene.pdef->hasApproximateSolution());
  EXPECT_GT(planner->numObstacles(), 0u);
  const auto path = solvedPath(scene);
  const auto obstacles = scene.obstacles->points();
  ASSERT_GE(path.size(), 2u);
  EXPECT_LE((path.back() - Eigen::Vector2d(9.0, 1.0)).norm(), 0.3 + 1e-9);
  double min_vertex = 1e9, min_dense = 1e9;
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (const auto& o : obstacles) min_vertex = std::min(min_vertex, (path[i] - o).norm());
    if (i + 1 == path.size()) break;
    for (int k = 0; k <= 100; ++k) {
      const Eigen::Vector2d p = path[i] + (path[i + 1] - path[i]) * (k / 100.0);
      ASSERT_FALSE(terrain->estimate(p.x(), p.y()).obstacle) << p.transpose();
      for (const auto& o : obstacles) min_dense = std::min(min_dense, (p - o).norm());
    }
  }
  EXPECT_GT(min_vertex, 0.25);
  EXPECT_GT(min_dense, 0.25 - 0.002);  // motion checks every 0.05 m: chord sagitta ≤ 1.3 mm
  // The reported cost is the path's cost recomputed from the path alone.
  const double recomputed = ompl_layer::recomputePathCost(*terrain, path);
  EXPECT_NEAR(planner->bestCost().value(), recomputed, 1e-9 * recomputed);
  EXPECT_GE(recomputed, (Eigen::Vector2d(9.0, 1.0) - Eigen::Vector2d(1.0, 1.0)).norm() - 0.3);
}

// Edges checked before an obstacle was found may cross its inflation disc later; PurnBranch
// must remove them, so every exact path passes the space's own check() afterwards.
// The goal inside a dead-end corridor where the padded body fits along but cannot turn
// (test::deadEndCorridor): no tree vertex may lie there, but the robot stops at the goal, so
// a goal motion needs only its arrival heading: PE-RRT* ends its path on one edge into the
// corridor. No end-only goal motion is ever a parent.
TEST_F(PERRTstarScene, ReachesAGoalWhereTheRobotCannotTurn) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const test::DeadEndCorridor corridor = test::deadEndCorridor();
  test::Scene scene(corridor.terrain, {1.0, 2.0}, corridor.goal, 0.3, 0.05, corridor.body, corridor.map);
  const auto goal = scene.state(corridor.goal.x(), corridor.goal.y());
  ASSERT_FALSE(scene.checker->isValid(goal.get())) << "the body cannot turn in the corridor";
  ASSERT_TRUE(scene.checker->isValid(goal.get(), 0.0)) << "it fits along it";
  EXPECT_TRUE(scene.checker->isValidAtSomeHeading(goal.get()));
  EXPECT_TRUE(ompl_layer::validAsAnEnd(*scene.si, goal.get()));

  ompl::RNG::setSeed(3);
  auto planner = makePlanner(scene);
  planner->setRange(3.5);  // the edge into the goal spans the corridor from outside it
  ompl::base::IterationTerminationCondition iterations(20000);
  ASSERT_EQ(planner->solve(ompl::base::PlannerTerminationCondition(iterations)),
            ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto* path = scene.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  ASSERT_GE(path->getStateCount(), 2u);
  EXPECT_TRUE(path->check());
  const std::size_t last = path->getStateCount() - 1;
  EXPECT_LE(ompl_layer::positionOf(path->getState(last)).x(), 9.0);
  EXPECT_GE(ompl_layer::positionOf(path->getState(last)).x(), 8.3 - 1e-9);
  for (std::size_t i = 0; i < last; ++i) EXPECT_TRUE(scene.si->isValid(path->getState(i))) << "vertex " << i;

  ompl::base::PlannerData data(scene.si);
  planner->getPlannerData(data);
  std::size_t parents = 0, end_only = 0;
  for (unsigned int v = 0; v < data.numVertices(); ++v) {
    const ompl::base::State* s = data.getVertex(v).getState();
    if (scene.si->isValid(s)) continue;
    ++end_only;
    EXPECT_TRUE(scene.pdef->getGoal()->isSatisfied(s)) << "only goal motions may fail the state check";
    // PlannerData's edges run parent -> child.
    std::vector<unsigned int> children;
    data.getEdges(v, children);
    parents += children.size();
  }
  EXPECT_GT(end_only, 0u);
  EXPECT_EQ(parents, 0u) << "an end-only motion is no parent";
}

TEST_F(PERRTstarScene, EveryExactPathPassesTheSpacesCheck) {
  int exact = 0;
  for (const std::uint32_t seed : {1u, 2u, 3u, 4u, 5u, 6u, 7u, 8u}) {
    ompl::RNG::setSeed(seed);
    test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
    auto planner = makePlanner(scene);
    if (solveIterations(*planner, 3000) != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
    ++exact;
    auto* path = scene.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
    EXPECT_TRUE(path->check()) << "seed " << seed << ", " << planner->numObstacles() << " obstacles";
  }
  EXPECT_GE(exact, 6);
}

TEST_F(PERRTstarScene, SameSeedSamePath) {
  auto run = [&] {
    ompl::RNG::setSeed(7);
    test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
    auto planner = makePlanner(scene);
    solveIterations(*planner, 1500);
    return std::make_pair(solvedPath(scene), planner->numObstacles());
  };
  const auto first = run();
  const auto second = run();
  ASSERT_EQ(first.first.size(), second.first.size());
  for (std::size_t i = 0; i < first.first.size(); ++i) EXPECT_EQ(first.first[i], second.first[i]) << i;
  EXPECT_EQ(first.second, second.second);
}

// Counts the estimates asked for from threads other than the one that made it.
class ThreadCountingTerrain : public test::AnalyticTerrain {
 public:
  TerrainEstimate estimate(double x, double y) const override {
    if (std::this_thread::get_id() != owner_) foreign_.fetch_add(1, std::memory_order_relaxed);
    return AnalyticTerrain::estimate(x, y);
  }
  std::size_t foreign() const { return foreign_.load(); }

 private:
  std::thread::id owner_ = std::this_thread::get_id();
  mutable std::atomic<std::size_t> foreign_{0};
};

// prefetch_estimates runs the motion validator's cell work on a second thread: the same
// tree, iteration for iteration, and the estimates really come from that thread. Without a
// TerrainMotionValidator it warns and plans alone.
TEST_F(PERRTstarScene, PrefetchingEstimatesGrowsTheSameTree) {
  struct Run {
    std::vector<Eigen::Vector2d> path;
    std::size_t obstacles, vertices, foreign;
    double cost;
  };
  auto run = [&](bool prefetch, bool terrain_validator = true) {
    ompl::RNG::setSeed(11);
    auto counting = std::make_shared<ThreadCountingTerrain>();
    counting->obstacles = terrain->obstacles;
    test::Scene scene(counting, {1.0, 1.0}, {9.0, 1.0});
    if (!terrain_validator) {
      scene.si->setMotionValidator(std::make_shared<ompl::base::DiscreteMotionValidator>(scene.si));
      scene.si->setup();
    }
    auto planner = makePlanner(scene);
    planner->setPrefetchEstimates(prefetch);
    EXPECT_EQ(solveIterations(*planner, 2000), ompl::base::PlannerStatus::EXACT_SOLUTION);
    ompl::base::PlannerData data(scene.si);
    planner->getPlannerData(data);
    return Run{solvedPath(scene), planner->numObstacles(), data.numVertices(), counting->foreign(),
               planner->bestCost().value()};
  };
  const Run alone = run(false), prefetched = run(true);
  EXPECT_EQ(alone.foreign, 0u);
  EXPECT_GT(prefetched.foreign, 0u);
  EXPECT_EQ(prefetched.cost, alone.cost);
  EXPECT_EQ(prefetched.obstacles, alone.obstacles);
  EXPECT_EQ(prefetched.vertices, alone.vertices);
  ASSERT_EQ(prefetched.path.size(), alone.path.size());
  for (std::size_t i = 0; i < alone.path.size(); ++i) EXPECT_EQ(prefetched.path[i], alone.path[i]) << i;
  const Run discrete = run(true, false);
  EXPECT_EQ(discrete.foreign, 0u);
}

// Forwards every cost to a TraversabilityObjective without being one, so PERRTstar costs
// its edges through motionCost(state, state) instead of its remembered Supports. With
// weak_heuristic its motionCostHeuristic is 0, admissible but no help.
class ForwardingObjective : public ompl::base::OptimizationObjective {
 public:
  explicit ForwardingObjective(std::shared_ptr<const ompl_layer::TraversabilityObjective> inner,
                               bool weak_heuristic = false)
      : ompl::base::OptimizationObjective(inner->getSpaceInformation()),
        inner_(std::move(inner)),
        weak_heuristic_(weak_heuristic) {
    setCostToGoHeuristic(&ompl::base::goalRegionCostToGo);
  }
  ompl::base::Cost stateCost(const ompl::base::State* s) const override { return inner_->stateCost(s); }
  ompl::base::Cost motionCost(const ompl::base::State* a, const ompl::base::State* b) const override {
    return inner_->motionCost(a, b);
  }
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* a, const ompl::base::State* b) const override {
    return weak_heuristic_ ? identityCost() : inner_->motionCostHeuristic(a, b);
  }
  bool isSymmetric() const override { return false; }
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& pdef,
                                                           unsigned int calls) const override {
    return inner_->allocInformedStateSampler(pdef, calls);
  }

 private:
  std::shared_ptr<const ompl_layer::TraversabilityObjective> inner_;
  bool weak_heuristic_;
};

// The Supports PERRTstar remembers per motion (and forgets with the motions PurnBranch
// frees) must cost every edge exactly as the objective does: same tree, same path. And the
// motion cost heuristic only spares chooseParent and rewire the edges it rules out: with a
// heuristic of 0 they cost every edge, and must build the same tree.
TEST_F(PERRTstarScene, RememberedSupportsCostEdgesAsTheObjectiveDoes) {
  for (const std::uint32_t seed : {5u, 6u}) {
    auto run = [&](bool forward, bool weak_heuristic = false) {
      ompl::RNG::setSeed(seed);
      test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
      if (forward)
        scene.pdef->setOptimizationObjective(std::make_shared<ForwardingObjective>(scene.objective, weak_heuristic));
      auto planner = makePlanner(scene);
      solveIterations(*planner, 1500);
      solveIterations(*planner, 500);  // a second solve on the same tree, with a new probe motion
      ompl::base::PlannerData data(scene.si);
      planner->getPlannerData(data);
      return std::make_tuple(solvedPath(scene), planner->bestCost().value(), data.numVertices(),
                             planner->numPrunedNodes());
    };
    const auto remembered = run(false);
    EXPECT_GT(std::get<3>(remembered), 0u) << "seed " << seed << ": PurnBranch must have freed motions";
    for (const bool weak : {false, true}) {
      const auto asked = run(true, weak);
      EXPECT_EQ(std::get<0>(remembered), std::get<0>(asked)) << "seed " << seed << ", weak heuristic " << weak;
      EXPECT_EQ(std::get<1>(remembered), std::get<1>(asked)) << "seed " << seed << ", weak heuristic " << weak;
      EXPECT_EQ(std::get<2>(remembered), std::get<2>(asked)) << "seed " << seed << ", weak heuristic " << weak;
      EXPECT_EQ(std::get<3>(remembered), std::get<3>(asked)) << "seed " << seed << ", weak heuristic " << weak;
    }
  }
}

TEST_F(PERRTstarScene, ClearForgetsTreeAndObstacles) {
  ompl::RNG::setSeed(3);
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  auto planner = makePlanner(scene);
  solveIterations(*planner, 800);
  EXPECT_GT(planner->numObstacles(), 0u);
  planner->clear();
  EXPECT_EQ(planner->numObstacles(), 0u);
  EXPECT_EQ(scene.obstacles->size(), 0u);
  EXPECT_EQ(planner->numPrunedNodes(), 0u);
  ompl::base::PlannerData data(scene.si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.numVertices(), 0u);
}

TEST_F(PERRTstarScene, BadInputGivesAStatusNotACrash) {
  {
    test::Scene outside(terrain, {-3.0, 1.0}, {9.0, 1.0});  // start outside the bounds
    auto planner = makePlanner(outside);
    EXPECT_EQ(planner->solve(1.0), ompl::base::PlannerStatus::INVALID_START);
  }
  {
    test::Scene in_wall(terrain, {5.0, 1.0}, {9.0, 1.0});  // start on an obstacle
    auto planner = makePlanner(in_wall);
    EXPECT_EQ(planner->solve(1.0), ompl::base::PlannerStatus::INVALID_START);
  }
  {
    test::Scene ok(terrain, {1.0, 1.0}, {9.0, 1.0});
    auto planner = makePlanner(ok);
    EXPECT_EQ(planner->solve(0.0), ompl::base::PlannerStatus::TIMEOUT);
  }
  {
    test::Scene ok(terrain, {1.0, 1.0}, {9.0, 1.0});
    auto planner = std::make_shared<PERRTstar>(ok.si, ok.terrain);  // no setup(), no pdef yet
    EXPECT_EQ(planner->solve(0.1), ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
    planner->setProblemDefinition(ok.pdef);
    const auto status = solveIterations(*planner, 50);
    EXPECT_TRUE(status == ompl::base::PlannerStatus::EXACT_SOLUTION ||
                status == ompl::base::PlannerStatus::APPROXIMATE_SOLUTION ||
                status == ompl::base::PlannerStatus::TIMEOUT)
        << status.asString();  // setup() happens inside solve()
  }
  test::Scene ok(terrain, {1.0, 1.0}, {9.0, 1.0});
  EXPECT_THROW(PERRTstar(ok.si, nullptr), InputError);
}

TEST(PERRTstarParams, SetByNameThroughParamSet) {
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  PERRTstar planner(scene.si, terrain, scene.obstacles);
  EXPECT_EQ(planner.getName(), "PERRTstar");
  auto& params = planner.params();
  for (const char* name : {"range", "goal_bias", "rewire_factor", "inflation_radius", "use_k_nearest",
                           "informed_sampling", "number_sampling_attempts", "path_bias", "path_bias_radius",
                           "prefetch_estimates"})
    EXPECT_TRUE(params.hasParam(name)) << name;
  EXPECT_FALSE(params.hasParam("tree_pruning"));
  EXPECT_FALSE(params.hasParam("delay_collision_checking"));
  // Alphabetical application order (inflation_radius before range) must not matter.
  EXPECT_TRUE(params.setParams({{"range", "0.7"}, {"inflation_radius", "0.4"}, {"goal_bias", "0.1"},
                                {"rewire_factor", "1.5"}}));
  EXPECT_DOUBLE_EQ(planner.getRange(), 0.7);
  EXPECT_DOUBLE_EQ(planner.getInflationRadius(), 0.4);
  EXPECT_DOUBLE_EQ(planner.getGoalBias(), 0.1);
  EXPECT_DOUBLE_EQ(planner.getRewireFactor(), 1.5);
  EXPECT_FALSE(planner.getPrefetchEstimates());  // the default
  EXPECT_TRUE(params.setParam("prefetch_estimates", "1"));
  EXPECT_TRUE(planner.getPrefetchEstimates());
  EXPECT_FALSE(params.setParams({{"no_such_parameter", "1"}}));
  EXPECT_FALSE(params.setParam("no_such_parameter", "1"));
  EXPECT_THROW(params.setParam("inflation_radius", "-1"), InputError);
  EXPECT_DOUBLE_EQ(planner.getInflationRadius(), 0.4);  // a rejected value changes nothing
  planner.setProblemDefinition(scene.pdef);
  planner.setup();
  EXPECT_DOUBLE_EQ(scene.obstacles->inflationRadius(), 0.4);  // pushed to the shared set
  const auto props = planner.getPlannerProgressProperties();
  for (const char* p : {"best cost REAL", "iterations INTEGER", "obstacles INTEGER", "pruned nodes INTEGER"})
    EXPECT_EQ(props.count(p), 1u) << p;
}

// Issue 8: RRTstar's setters accept any value; PE-RRT* and its two estimator baselines
// reject out-of-range ones by name, with planner, parameter and value in the message.
TEST(PERRTstarParams, OutOfRangeValuesAreClearErrors) {
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  ompl_layer::PlannerContext ctx;
  ctx.estimator = terrain;
  ctx.obstacles = scene.obstacles;
  // (OMPL's ParamSet cannot parse "nan" or "inf": it throws a std::runtime_error itself.)
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"goal_bias", "2"},        {"goal_bias", "-0.1"}, {"rewire_factor", "-1"}, {"rewire_factor", "0.5"},
      {"rewire_factor", "0"},    {"range", "-3"},       {"range", "-0.001"},     {"inflation_radius", "-1"},
      {"number_sampling_attempts", "0"}, {"number_sampling_attempts", "1000001"},
      {"path_bias", "1"},        {"path_bias", "-0.1"}, {"path_bias_radius", "0"}, {"path_bias_radius", "-1"}};
  for (const char* name : {"PERRTstar", "PFRRTstar", "ProRRTstar"}) {
    const auto planner = ompl_layer::allocatePlanner(name, scene.si, ctx);
    auto& params = planner->params();
    for (const auto& [key, value] : bad) {
      const std::string before = params[key].getValue();
      try {
        params.setParam(key, value);
        ADD_FAILURE() << name << " accepted " << key << " = " << value;
      } catch (const InputError& e) {
        const std::string what = e.what();
        EXPECT_EQ(what.rfind(std::string(name) + ": " + key + " must be", 0), 0u) << what;
        EXPECT_NE(what.find("(got "), std::string::npos) << what;
      }
      EXPECT_EQ(params[key].getValue(), before) << name << " " << key << " changed by a rejected value";
    }
  }
  PERRTstar planner(scene.si, terrain, scene.obstacles);
  EXPECT_THROW(planner.setRange(-3.0), InputError);  // the C++ setters check too
  EXPECT_THROW(planner.setGoalBias(2.0), InputError);
  EXPECT_THROW(planner.setRewireFactor(-1.0), InputError);
  for (const double v : {std::nan(""), std::numeric_limits<double>::infinity()}) {
    EXPECT_THROW(planner.setRange(v), InputError);
    EXPECT_THROW(planner.setGoalBias(v), InputError);
    EXPECT_THROW(planner.setRewireFactor(v), InputError);
  }
  EXPECT_THROW(planner.params().setParam("range", "nan"), std::runtime_error);
  try {
    planner.setGoalBias(2.0);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "PERRTstar: goal_bias must be in [0, 1] (got 2.000000)");
  }
}

TEST(PERRTstarParams, BoundaryValuesAndTheAutomaticRangeStillWork) {
  // Seeded: with the automatic range, 2 of 400 seeds end on a solution PurnBranch has just
  // pruned (a new obstacle point at the wall's end), with too few iterations left to regain one.
  ompl::RNG::setSeed(1);
  auto terrain = test::wallTerrain();
  test::Scene scene(terrain, {1.0, 1.0}, {9.0, 1.0});
  PERRTstar planner(scene.si, terrain, scene.obstacles);
  auto& params = planner.params();
  EXPECT_TRUE(params.setParams({{"goal_bias", "0"}, {"rewire_factor", "1"}, {"range", "0"}}));
  EXPECT_DOUBLE_EQ(planner.getGoalBias(), 0.0);
  EXPECT_DOUBLE_EQ(planner.getRewireFactor(), 1.0);
  EXPECT_TRUE(params.setParam("goal_bias", "1"));
  EXPECT_DOUBLE_EQ(planner.getGoalBias(), 1.0);
  EXPECT_TRUE(params.setParam("goal_bias", "0.05"));
  EXPECT_TRUE(params.setParam("number_sampling_attempts", "1"));
  EXPECT_EQ(planner.getNumSamplingAttempts(), 1u);
  EXPECT_TRUE(params.setParam("number_sampling_attempts", "1000000"));
  EXPECT_EQ(planner.getNumSamplingAttempts(), 1000000u);
  EXPECT_TRUE(params.setParam("number_sampling_attempts", "100"));
  planner.setProblemDefinition(scene.pdef);
  planner.setup();
  EXPECT_GT(planner.getRange(), 0.0);  // 0 means automatic: setup() chose one from the space
  EXPECT_EQ(solveIterations(planner, 6000), ompl::base::PlannerStatus::EXACT_SOLUTION);
}

}  // namespace
}  // namespace pe_rrtstar
