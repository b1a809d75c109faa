#include "analytic_terrain.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/ompl/path_cost.h"

#include <gtest/gtest.h>

#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

class TraversabilityObjectiveTest : public ::testing::Test {
 protected:
  TraversabilityObjectiveTest() {
    terrain->grass_lo = {2.0, 0.0};
    terrain->grass_hi = {3.0, 6.0};
  }
  std::shared_ptr<test::AnalyticTerrain> terrain = test::wallTerrain();
  test::Scene scene{terrain, {1.0, 1.0}, {9.0, 1.0}};
};

TEST_F(TraversabilityObjectiveTest, CostIsDistanceOverOneMinusChildTau) {
  const auto& opt = *scene.objective;
  const auto a = scene.state(1.0, 1.0);
  const auto b = scene.state(1.5, 1.5);
  const TerrainEstimate eb = terrain->estimate(1.5, 1.5);
  const double dz = terrain->estimate(1.5, 1.5).support.z - terrain->estimate(1.0, 1.0).support.z;
  const double d = std::sqrt(0.5 * 0.5 + 0.5 * 0.5 + dz * dz);
  EXPECT_NEAR(opt.motionCost(a.get(), b.get()).value(), d / (1.0 - eb.traversability), 1e-12);
  EXPECT_EQ(opt.stateCost(a.get()).value(), opt.identityCost().value());
  EXPECT_FALSE(opt.isSymmetric());
}

TEST_F(TraversabilityObjectiveTest, AsymmetricAcrossTheGrassEdge) {
  const auto& opt = *scene.objective;
  const auto out = scene.state(1.8, 1.0);
  const auto in = scene.state(2.2, 1.0);
  const double into = opt.motionCost(out.get(), in.get()).value();
  const double outof = opt.motionCost(in.get(), out.get()).value();
  EXPECT_GT(into, outof * 1.3);
}

TEST_F(TraversabilityObjectiveTest, ObstacleChildIsInfiniteAndHeuristicIsAdmissible) {
  const auto& opt = *scene.objective;
  const auto a = scene.state(4.5, 1.0);
  const auto wall = scene.state(5.0, 1.0);
  EXPECT_FALSE(opt.isFinite(opt.motionCost(a.get(), wall.get())));
  EXPECT_TRUE(opt.isFinite(opt.motionCost(wall.get(), a.get())));
  ompl::RNG rng(3);
  for (int i = 0; i < 500; ++i) {
    const auto p = scene.state(rng.uniformReal(0, 10), rng.uniformReal(0, 6));
    const auto q = scene.state(rng.uniformReal(0, 10), rng.uniformReal(0, 6));
    EXPECT_LE(opt.motionCostHeuristic(p.get(), q.get()).value(), opt.motionCost(p.get(), q.get()).value() + 1e-12);
  }
  auto sampler = opt.allocInformedStateSampler(scene.pdef, 100);
  EXPECT_NE(std::dynamic_pointer_cast<ompl::base::PathLengthDirectInfSampler>(sampler), nullptr);
  EXPECT_THROW(ompl_layer::TraversabilityObjective(scene.si, nullptr), InputError);
}

// PERRTstar costs edges from Supports it remembers: they must give motionCost's own value,
// bit for bit, also into the wall (infinite) and from outside the map (no surface).
TEST_F(TraversabilityObjectiveTest, CostFromSupportsEqualsCostFromStates) {
  const auto& opt = *scene.objective;
  ompl::RNG rng(4);
  int infinite = 0, no_surface = 0;
  for (int i = 0; i < 2000; ++i) {
    const auto p = scene.state(rng.uniformReal(-1, 11), rng.uniformReal(-1, 7));
    const auto q = scene.state(rng.uniformReal(-1, 11), rng.uniformReal(-1, 7));
    const double from_states = opt.motionCost(p.get(), q.get()).value();
    EXPECT_EQ(opt.motionCost(opt.support(p.get()), opt.support(q.get())).value(), from_states) << i;
    infinite += std::isinf(from_states) ? 1 : 0;
    no_surface += opt.support(p.get()).has_surface ? 0 : 1;
  }
  EXPECT_GT(infinite, 0);
  EXPECT_GT(no_surface, 0);
}

TEST_F(TraversabilityObjectiveTest, RecomputedPathCostEqualsObjectiveSum) {
  ompl::geometric::PathGeometric path(scene.si);
  for (const auto& p : {Eigen::Vector2d(1, 1), Eigen::Vector2d(2.5, 2), Eigen::Vector2d(4, 5), Eigen::Vector2d(6, 5)})
    path.append(scene.state(p.x(), p.y()).get());
  const double expected = path.cost(scene.objective).value();
  EXPECT_NEAR(ompl_layer::recomputePathCost(*terrain, path), expected, 1e-9 * expected);
  EXPECT_EQ(ompl_layer::recomputePathCost(*terrain, std::vector<Eigen::Vector2d>{{1, 1}}), 0.0);
  EXPECT_TRUE(std::isinf(ompl_layer::recomputePathCost(*terrain, std::vector<Eigen::Vector2d>{{4, 1}, {5, 1}})));
}

}  // namespace
}  // namespace pe_rrtstar
