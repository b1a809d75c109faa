#include "analytic_terrain.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/estimation/estimator_parameters.h"
#include "pe_rrtstar/estimation/traversability.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/terrain_motion_validator.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>
#include <thread>
#include <utility>
#include <set>
#include <mutex>
#include <vector>

namespace pe_rrtstar {
namespace {

using ompl_layer::ObstacleSet;
using ompl_layer::TerrainValidityChecker;

TEST(CheckerObstacleSet, InflationAndNearestDistance) {
  ObstacleSet set(0.25, 0.1);
  EXPECT_FALSE(set.inInflation(0.0, 0.0));
  EXPECT_TRUE(std::isinf(set.nearestDistance(0.0, 0.0)));
  set.add(1.0, 1.0);
  set.add(-3.0, 2.0);
  EXPECT_EQ(set.size(), 2u);
  EXPECT_TRUE(set.inInflation(1.2, 1.0));
  EXPECT_FALSE(set.inInflation(1.3, 1.0));
  EXPECT_TRUE(set.inInflation(-3.0, 2.25));
  EXPECT_NEAR(set.nearestDistance(1.0, 0.0), 1.0, 1e-12);
  set.setInflationRadius(0.5);
  EXPECT_TRUE(set.inInflation(1.3, 1.3));
  set.clear();
  EXPECT_EQ(set.size(), 0u);
  EXPECT_FALSE(set.inInflation(1.0, 1.0));
  EXPECT_THROW(ObstacleSet(-1.0), InputError);
  EXPECT_THROW(ObstacleSet(0.25, 0.0), InputError);
  EXPECT_THROW(set.setInflationRadius(-0.1), InputError);
}

TEST(CheckerObstacleSet, GridQueryAgreesWithLinearScan) {
  ObstacleSet set(0.3, 0.2);
  ompl::RNG rng(11);
  std::vector<Eigen::Vector2d> pts;
  for (int i = 0; i < 300; ++i) {
    pts.emplace_back(rng.uniformReal(-5, 5), rng.uniformReal(-5, 5));
    set.add(pts.back().x(), pts.back().y());
  }
  for (int q = 0; q < 2000; ++q) {
    const Eigen::Vector2d p(rng.uniformReal(-6, 6), rng.uniformReal(-6, 6));
    bool expected = false;
    for (const auto& o : pts) expected = expected || (o - p).norm() <= 0.3;
    ASSERT_EQ(set.inInflation(p.x(), p.y()), expected) << p.transpose();
  }
}

class TerrainChecker : public ::testing::Test {
 protected:
  std::shared_ptr<test::AnalyticTerrain> terrain = test::wallTerrain();
  test::Scene scene{terrain, {1.0, 1.0}, {9.0, 1.0}};
};

TEST_F(TerrainChecker, TerrainRules) {
  const auto& c = *scene.checker;
  EXPECT_TRUE(c.isValid(scene.state(1.0, 1.0).get()));
  EXPECT_FALSE(c.isValid(scene.state(5.0, 1.0).get()));   // obstacle
  EXPECT_FALSE(c.isValid(scene.state(10.5, 1.0).get()));  // outside the bounds / no surface
  terrain->grass_lo = {2.0, 2.0};
  terrain->grass_hi = {3.0, 3.0};
  terrain->grass_tau = 0.97;  // τ = slope part (0.048) + 0.97 >= 1
  EXPECT_FALSE(c.isValid(scene.state(2.5, 2.5).get()));
  terrain->grass_tau = 0.3;
  EXPECT_TRUE(c.isValid(scene.state(2.5, 2.5).get()));
  scene.obstacles->add(1.5, 1.0);  // InflationCheck against known obstacles only
  EXPECT_FALSE(c.isValid(scene.state(1.3, 1.0).get()));
  EXPECT_TRUE(c.isValid(scene.state(1.2, 1.0).get()));
}

TEST_F(TerrainChecker, ClearanceIsDistanceToNearestKnownObstacle) {
  const auto& c = *scene.checker;
  EXPECT_EQ(c.clearance(scene.state(1.0, 1.0).get()), TerrainValidityChecker::kNoObstacleClearance);
  scene.obstacles->add(4.0, 1.0);
  scene.obstacles->add(1.0, 4.0);
  EXPECT_NEAR(c.clearance(scene.state(1.0, 1.0).get()), 3.0, 1e-12);
  EXPECT_NEAR(c.clearance(scene.state(3.0, 1.0).get()), 1.0, 1e-12);
}

TEST_F(TerrainChecker, MotionValidatorStopsAtTheWall) {
  const auto mv = scene.si->getMotionValidator();
  auto a = scene.state(4.0, 1.0);
  auto b = scene.state(6.0, 1.0);
  auto c = scene.state(4.0, 5.0);
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get()));
  EXPECT_TRUE(mv->checkMotion(a.get(), c.get()));
  ompl::base::ScopedState<> last(scene.si->getStateSpace());
  std::pair<ompl::base::State*, double> lv{last.get(), 0.0};
  EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), lv));
  EXPECT_GT(lv.second, 0.0);
  // The discs at y = 0.8 and 1.2 (r = 0.3) close the line y = 1 from x = 5 − √0.05 ≈ 4.776.
  EXPECT_GT(last[0], 4.7);
  EXPECT_LT(last[0], 4.7764);
  EXPECT_THROW(ompl_layer::TerrainMotionValidator(scene.si, scene.checker, 0.0), InputError);
}

// A motion with an end that is not finite or lies outside the bounds is invalid, in both
// checks: the lattice walk never sees a NaN or a 1e300 (UBSan would see its casts).
TEST_F(TerrainChecker, MotionValidatorRejectsEndsOutsideTheSpace) {
  const auto mv = scene.si->getMotionValidator();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto inside = scene.state(4.0, 1.0);
  ompl::base::ScopedState<> last(scene.si->getStateSpace());
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{nan, 1.0}, {4.0, nan}, {inf, 1.0}, {1e300, 1.0},
                                                                    {-1e300, -1e300}, {4.0, -0.5}}) {
    SCOPED_TRACE(std::to_string(x) + ", " + std::to_string(y));
    const auto outside = scene.state(x, y);
    for (const bool forward : {true, false}) {
      const ompl::base::State* s1 = forward ? inside.get() : outside.get();
      const ompl::base::State* s2 = forward ? outside.get() : inside.get();
      EXPECT_FALSE(mv->checkMotion(s1, s2));
      std::pair<ompl::base::State*, double> lv{last.get(), -1.0};
      EXPECT_FALSE(mv->checkMotion(s1, s2, lv));
      EXPECT_GE(lv.second, 0.0);
      EXPECT_LT(lv.second, 1.0);
    }
  }
}

// The analytic terrain, recording every location it is asked about.
class RecordingTerrain : public test::AnalyticTerrain {
 public:
  TerrainEstimate estimate(double x, double y) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      asked_.insert({x, y});
      ++requests_;
    }
    return AnalyticTerrain::estimate(x, y);
  }
  std::set<std::pair<double, double>> takeAsked() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(asked_, {});
  }
  std::size_t takeRequests() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return std::exchange(requests_, 0);
  }

 private:
  mutable std::mutex mutex_;
  mutable std::set<std::pair<double, double>> asked_;
  mutable std::size_t requests_ = 0;
};

// The body limits of the tests of the walk's own nodes: rise_across off, so that a motion
// asks for nothing beside its cells (RiseAcrossBoundsTheRiseToTheNodesBesideTheMotion
// counts those).
ompl_layer::RobotBodyOptions alongOnly() {
  ompl_layer::RobotBodyOptions body;
  body.rise_across = false;
  return body;
}

// A motion asks about its end and the node of each lattice cell it crosses, each once
// (its body checks reuse their cell's estimate): along an axis one location per
// √2·resolution, on random segments about half as many as the resolution/2 check points of
// the quick checks (0.48; about 0.6 on the lattice of side `resolution` before).
TEST(TerrainMotionValidator, AMotionAsksEachCellItCrossesOnce) {
  const double resolution = 0.15;
  const auto terrain = std::make_shared<RecordingTerrain>();
  const test::Scene scene{terrain, {1.0, 1.0}, {9.0, 1.0}, 0.3, resolution, alongOnly()};
  const auto mv = std::dynamic_pointer_cast<ompl_layer::TerrainMotionValidator>(scene.si->getMotionValidator());
  ASSERT_NE(mv, nullptr);
  const auto stepsOf = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return static_cast<std::size_t>(std::ceil((b - a).norm() / (0.5 * resolution)));
  };
  ASSERT_TRUE(mv->checkMotion(scene.state(1.0, 1.0).get(), scene.state(4.0, 1.0).get()));
  const std::size_t axis_requests = terrain->takeRequests();
  EXPECT_EQ(axis_requests, terrain->takeAsked().size());
  EXPECT_LE(axis_requests, static_cast<std::size_t>(3.0 / mv->latticeSide()) + 3);
  ompl::RNG rng(9);
  std::size_t requests = 0, points = 0;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector2d a(rng.uniformReal(0.5, 9.5), rng.uniformReal(0.5, 5.5));
    const Eigen::Vector2d b(rng.uniformReal(0.5, 9.5), rng.uniformReal(0.5, 5.5));
    ASSERT_TRUE(mv->checkMotion(scene.state(a.x(), a.y()).get(), scene.state(b.x(), b.y()).get()));
    const std::size_t asked = terrain->takeRequests();
    EXPECT_EQ(asked, terrain->takeAsked().size()) << "segment " << k;
    EXPECT_EQ(asked, mv->cellsCrossed(a, b).size() + 1) << "segment " << k;
    requests += asked;
    points += stepsOf(a, b);
  }
  std::cout << "random motions: " << requests << " estimate requests for " << points << " check points\n";
  EXPECT_LT(static_cast<double>(requests), 0.55 * static_cast<double>(points));
}

// A terrace: level ground, raised by a step at x = 5 m. Every node's plane is level, so
// only the rise between neighbouring nodes tells the step: a step higher than the lattice
// side times tan(s_crit) (0.212 m × tan 30° = 0.122 m) fails a motion across it, in both
// checkMotion forms and at the step (its last valid point before x = 5); a lower one, a
// motion along the terrace and, with the limit off (s_crit >= π/2), any step pass.
TEST(TerrainMotionValidator, AMotionMayNotRiseBetweenNodesMoreSteeplyThanSCrit) {
  const auto terraceScene = [](double height, double s_crit) {
    auto terrain = std::make_shared<test::AnalyticTerrain>();
    terrain->gx = 0.0;
    terrain->terrace_x = 5.0;
    terrain->terrace_height = height;
    ompl_layer::RobotBodyOptions body;
    body.s_crit = s_crit;
    return std::make_unique<test::Scene>(terrain, Eigen::Vector2d(1.0, 1.0), Eigen::Vector2d(9.0, 1.0), 0.3, 0.15,
                                         body);
  };
  const double s_crit = ompl_layer::RobotBodyOptions{}.s_crit;
  const auto across = [](const test::Scene& scene, double* last_valid_x) {
    const auto a = scene.state(3.0, 2.0), b = scene.state(7.0, 3.0);
    ompl::base::ScopedState<> last(scene.si->getStateSpace());
    std::pair<ompl::base::State*, double> lastValid{last.get(), 0.0};
    const bool verdict = scene.si->getMotionValidator()->checkMotion(a.get(), b.get());
    EXPECT_EQ(scene.si->getMotionValidator()->checkMotion(a.get(), b.get(), lastValid), verdict);
    if (last_valid_x != nullptr) *last_valid_x = last[0];
    return verdict;
  };
  const auto high = terraceScene(0.2, s_crit);
  double last_valid_x = 0.0;
  EXPECT_FALSE(across(*high, &last_valid_x)) << "a 0.2 m step passed";
  EXPECT_LT(last_valid_x, 5.0);
  EXPECT_GT(last_valid_x, 5.0 - 2.0 * 0.15 * std::sqrt(2.0)) << "the motion stopped short of the step";
  EXPECT_TRUE(high->si->checkMotion(high->state(5.5, 1.0).get(), high->state(5.5, 5.0).get()))
      << "a motion along the terrace failed";
  EXPECT_TRUE(high->si->checkMotion(high->state(1.0, 1.0).get(), high->state(4.5, 5.0).get()))
      << "a motion below the terrace failed";
  EXPECT_TRUE(across(*terraceScene(0.1, s_crit), nullptr)) << "a 0.1 m step failed";
  EXPECT_TRUE(across(*terraceScene(0.2, 0.5 * kPi), nullptr)) << "the limit is off, yet a 0.2 m step failed";
}

// With rise_across (the default) the walked nodes' side neighbours count too: a motion along
// the foot of the terrace's 0.2 m step, its nodes one lattice column below it (x = 4.88 m
// against the step at 5 m), fails with it and passes without; a motion away from the step
// passes, having asked for its end, its cells and their four lattice neighbours, no more.
TEST(TerrainMotionValidator, RiseAcrossBoundsTheRiseToTheNodesBesideTheMotion) {
  auto terrain = std::make_shared<RecordingTerrain>();
  terrain->gx = 0.0;
  terrain->terrace_x = 5.0;
  terrain->terrace_height = 0.2;
  const test::Scene with(terrain, {1.0, 1.0}, {9.0, 1.0}, 0.3, 0.15);  // the default: on
  const test::Scene without(terrain, {1.0, 1.0}, {9.0, 1.0}, 0.3, 0.15, alongOnly());
  const auto along = [](const test::Scene& scene, double x) {
    return scene.si->checkMotion(scene.state(x, 1.0).get(), scene.state(x, 5.0).get());
  };
  EXPECT_FALSE(along(with, 4.85)) << "a motion beside the step passed with rise_across";
  EXPECT_TRUE(along(without, 4.85)) << "a motion beside the step failed without rise_across";
  terrain->takeAsked();
  const auto mv = std::dynamic_pointer_cast<ompl_layer::TerrainMotionValidator>(with.si->getMotionValidator());
  ASSERT_NE(mv, nullptr);
  const Eigen::Vector2d a(2.0, 1.1), b(3.3, 4.2);
  ASSERT_TRUE(with.si->checkMotion(with.state(a.x(), a.y()).get(), with.state(b.x(), b.y()).get()))
      << "a motion away from the step failed with rise_across";
  std::set<std::pair<double, double>> expected = {{b.x(), b.y()}};
  const double side = mv->latticeSide();
  for (const auto& cell : mv->cellsCrossed(a, b)) {
    const double i = std::round(cell.node.x() / side), j = std::round(cell.node.y() / side);
    for (const auto& [di, dj] : {std::pair{0, 0}, {1, 0}, {-1, 0}, {0, 1}, {0, -1}})
      expected.insert({(i + di) * side, (j + dj) * side});
  }
  EXPECT_EQ(terrain->takeAsked(), expected);
  // Both checkMotion forms agree on motions across, along and beside the step.
  ompl::RNG rng(3);
  int failed = 0;
  for (int k = 0; k < 300; ++k) {
    const auto p = with.state(rng.uniformReal(3.5, 6.5), rng.uniformReal(0.5, 5.5));
    const auto q = with.state(rng.uniformReal(3.5, 6.5), rng.uniformReal(0.5, 5.5));
    std::pair<ompl::base::State*, double> lv{nullptr, 0.0};
    const bool verdict = mv->checkMotion(p.get(), q.get());
    EXPECT_EQ(mv->checkMotion(p.get(), q.get(), lv), verdict) << "motion " << k;
    failed += !verdict;
  }
  EXPECT_GT(failed, 30);
  EXPECT_LT(failed, 270);
  ompl::base::ScopedState<> last(with.si->getStateSpace());
  std::pair<ompl::base::State*, double> lastValid{last.get(), 0.0};
  EXPECT_FALSE(with.si->getMotionValidator()->checkMotion(with.state(4.85, 1.0).get(), with.state(4.85, 5.0).get(),
                                                          lastValid));
}

// cellsCrossed against a dense walk of the segment: the cells are 4-neighbours in a row,
// from a's to b's, entered at non-decreasing times, and every cell a point of the segment
// lies in is among them, also through lattice corners and in a UTM-sized frame.
TEST(TerrainMotionValidator, CellsCrossedAreTheCellsTheSegmentPassesThrough) {
  const auto terrain = std::make_shared<test::AnalyticTerrain>();
  const test::Scene scene{terrain, {1.0, 1.0}, {9.0, 1.0}, 0.3, 0.15};
  const auto mv = std::dynamic_pointer_cast<ompl_layer::TerrainMotionValidator>(scene.si->getMotionValidator());
  ASSERT_NE(mv, nullptr);
  const double side = mv->latticeSide();
  const auto indexOf = [&](const Eigen::Vector2d& p) {
    return std::make_pair(static_cast<long>(std::floor(p.x() / side + 0.5)), static_cast<long>(std::floor(p.y() / side + 0.5)));
  };
  ompl::RNG rng(4);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments = {
      {{0.0, 0.0}, {10 * side, 10 * side}},                     // node to node through cell corners
      {{0.5 * side, 0.5 * side}, {6.5 * side, 3.5 * side}},    // from a corner through corners
      {{1.0, 1.0}, {1.0, 1.0}},                                 // a point
      {{2.0, 1.0}, {-3.0, 1.0}},                                // along an axis, backwards
      {{512000.3, 5403000.7}, {512003.1, 5402998.2}}};          // UTM
  for (int k = 0; k < 200; ++k)
    segments.push_back({{rng.uniformReal(-5.0, 5.0), rng.uniformReal(-5.0, 5.0)},
                        {rng.uniformReal(-5.0, 5.0), rng.uniformReal(-5.0, 5.0)}});
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const auto& [a, b] = segments[k];
    const auto cells = mv->cellsCrossed(a, b);
    ASSERT_FALSE(cells.empty()) << "segment " << k;
    std::set<std::pair<long, long>> listed;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const auto ij = indexOf(cells[c].node);
      EXPECT_NEAR(cells[c].node.x(), ij.first * side, 1e-9 * std::max(1.0, std::abs(cells[c].node.x())));
      listed.insert(ij);
      if (c == 0) continue;
      const auto prev = indexOf(cells[c - 1].node);
      EXPECT_EQ(std::abs(ij.first - prev.first) + std::abs(ij.second - prev.second), 1) << "segment " << k;
      EXPECT_GE(cells[c].entry, cells[c - 1].entry) << "segment " << k;
      EXPECT_LE(cells[c].entry, 1.0) << "segment " << k;
    }
    EXPECT_EQ(indexOf(cells.front().node), indexOf(a)) << "segment " << k;
    EXPECT_EQ(indexOf(cells.back().node), indexOf(b)) << "segment " << k;
    EXPECT_EQ(listed.size(), cells.size()) << "segment " << k;  // each cell once
    for (int i = 0; i <= 4000; ++i) {
      const Eigen::Vector2d p = a + (b - a) * (i / 4000.0);
      // A point within a nanometre of a cell boundary may be in either cell.
      const auto ij = indexOf(p);
      const Eigen::Vector2d off = p / side + Eigen::Vector2d::Constant(0.5);
      const bool on_boundary = std::abs(off.x() - std::round(off.x())) < 1e-9 || std::abs(off.y() - std::round(off.y())) < 1e-9;
      if (!on_boundary) {
        EXPECT_EQ(listed.count(ij), 1u) << "segment " << k << " point " << i;
      }
    }
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(mv->cellsCrossed({nan, 0.0}, {1.0, 1.0}), InputError);
  EXPECT_THROW(mv->cellsCrossed({0.0, 0.0}, {1e300, 1.0}), InputError);
  EXPECT_THROW(mv->cellsCrossed({-2e7, 0.0}, {2e7, 0.0}), InputError);  // 1.9e8 cells
}

// The terrain is judged at nodes of the lattice of side √2·resolution, so a motion next to
// one already checked asks for no new location but its own end and a node or two; and
// every point of a valid motion lies within one resolution (a cell's half-diagonal) of a
// node judged for it. Near the origin and in a UTM-sized frame.
TEST(TerrainMotionValidator, MotionsThroughTheSameGroundShareTheirEstimates) {
  const double resolution = 0.15;
  for (const Eigen::Vector2d& origin : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(512000.3, 5403000.7)}) {
    SCOPED_TRACE("origin " + std::to_string(origin.x()) + ", " + std::to_string(origin.y()));
    const auto terrain = std::make_shared<RecordingTerrain>();
    terrain->lo += origin;
    terrain->hi += origin;
    const test::Scene scene{terrain, origin + Eigen::Vector2d(1.0, 1.0), origin + Eigen::Vector2d(9.0, 1.0), 0.3,
                            resolution, alongOnly()};
    const auto at = [&](double x, double y) { return scene.state(origin.x() + x, origin.y() + y); };
    const auto mv = scene.si->getMotionValidator();
    ASSERT_TRUE(mv->checkMotion(at(1.0, 1.0).get(), at(4.0, 2.0).get()));
    const auto first = terrain->takeAsked();
    const auto end = at(4.02, 1.99);
    ASSERT_TRUE(mv->checkMotion(at(1.01, 1.02).get(), end.get()));
    const auto second = terrain->takeAsked();
    const std::pair<double, double> end_xy{end[0], end[1]};
    std::vector<std::pair<double, double>> fresh;
    for (const auto& q : second)
      if (first.count(q) == 0) fresh.push_back(q);
    for (const auto& [x, y] : second) {
      if (std::make_pair(x, y) == end_xy) continue;  // its end is judged where it is
      const double side = std::sqrt(2.0) * resolution;
      EXPECT_NEAR(x / side, std::round(x / side), 1e-6) << x << ", " << y;
      EXPECT_NEAR(y / side, std::round(y / side), 1e-6) << x << ", " << y;
    }
    std::cout << "a motion beside one checked before: " << fresh.size() << " of its " << second.size()
              << " locations new\n";
    EXPECT_GE(second.size(), 20u);
    EXPECT_LE(fresh.size(), 3u);
    EXPECT_EQ(std::count(fresh.begin(), fresh.end(), end_xy), 1);

    ompl::RNG rng(3);
    for (int k = 0; k < 50; ++k) {
      const auto s1 = at(rng.uniformReal(0.5, 9.5), rng.uniformReal(0.5, 5.5));
      const auto s2 = at(rng.uniformReal(0.5, 9.5), rng.uniformReal(0.5, 5.5));
      ASSERT_TRUE(mv->checkMotion(s1.get(), s2.get())) << "segment " << k;
      const auto asked = terrain->takeAsked();
      const Eigen::Vector2d p1(s1[0], s1[1]), p2(s2[0], s2[1]);
      double worst = 0.0;
      for (int i = 0; i <= 2000; ++i) {
        const Eigen::Vector2d p = p1 + (p2 - p1) * (i / 2000.0);
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& [x, y] : asked) nearest = std::min(nearest, (p - Eigen::Vector2d(x, y)).norm());
        worst = std::max(worst, nearest);
      }
      EXPECT_LE(worst, resolution * (1.0 + 1e-9)) << "segment " << k;  // the bound: a cell's half-diagonal
      EXPECT_GT(worst, 0.5 * resolution) << "segment " << k;  // the lattice is that coarse
    }
  }
}

// The verdict-only check (coarse to fine) and the one that reports the last valid state
// (in order) ask the same points, so they agree on every segment; near-misses of the wall
// and of a known obstacle's inflation included.
TEST_F(TerrainChecker, BothMotionChecksGiveTheSameVerdict) {
  // Check points 0.25 m apart and a strip of impassable grass 0.3 m wide: every point must
  // be asked, or a segment across the strip can slip between two of them.
  const test::Scene coarse{terrain, {1.0, 1.0}, {9.0, 1.0}, 0.3, 0.25};
  coarse.obstacles->add(3.0, 3.0);
  terrain->grass_lo = {6.0, 0.0};
  terrain->grass_hi = {6.3, 4.0};
  terrain->grass_tau = 0.97;
  const auto mv = coarse.si->getMotionValidator();
  ompl::RNG rng(5);
  ompl::base::ScopedState<> last(coarse.si->getStateSpace());
  int invalid = 0;
  for (int k = 0; k < 400; ++k) {
    auto a = coarse.state(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 4.0));
    auto b = coarse.state(rng.uniformReal(0.0, 10.0), rng.uniformReal(0.0, 4.0));
    std::pair<ompl::base::State*, double> lv{last.get(), 0.0};
    const bool verdict = mv->checkMotion(a.get(), b.get());
    ASSERT_EQ(verdict, mv->checkMotion(a.get(), b.get(), lv)) << "segment " << k;
    invalid += !verdict;
  }
  EXPECT_GT(invalid, 40);  // the segments do meet the wall, the grass and the obstacle
  EXPECT_LT(invalid, 360);
}

// Points of a half-ellipsoid dome (a rock) of `radius` and `height` at (cx, cy) on the
// ground z = `ground`, on a square grid `spacing` apart.
std::vector<Eigen::Vector3d> dome(double cx, double cy, double radius, double height, double spacing,
                                  double ground = 0.0) {
  std::vector<Eigen::Vector3d> pts;
  for (double x = cx - radius; x <= cx + radius; x += spacing)
    for (double y = cy - radius; y <= cy + radius; y += spacing) {
      const double q = 1.0 - ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / (radius * radius);
      if (q > 0.0) pts.emplace_back(x, y, ground + height * std::sqrt(q));
    }
  return pts;
}

// A 4 m × 4 m map of the plane z = gx·x + gy·y (points `spacing` apart) with vertical
// cylinders of points on it (trunks, rocks: {x, y, radius, height}) and domes (rocks,
// {x, y, radius, height}), its analytic terrain and the space over it.
struct SlopeScene {
  std::shared_ptr<PointCloudMap> map;
  std::shared_ptr<test::AnalyticTerrain> terrain = std::make_shared<test::AnalyticTerrain>();
  ompl::base::SpaceInformationPtr si;
};
SlopeScene slopeScene(double gx, double gy, double spacing, const std::vector<std::array<double, 4>>& cylinders,
                      const std::vector<std::array<double, 4>>& domes = {}) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : test::tiltedPlane(2.0, 2.0, 2.0, spacing, 0.0, gx, gy)) {
    const auto under = [&](const std::array<double, 4>& d) { return std::hypot(p.x() - d[0], p.y() - d[1]) < d[2]; };
    if (std::none_of(domes.begin(), domes.end(), under)) pts.push_back(p);  // no return under a rock
  }
  for (const auto& [x, y, radius, height] : cylinders) {
    const double ground = gx * x + gy * y;
    const auto c = test::trunk(x, y, radius, ground, ground + height, 0.02);
    pts.insert(pts.end(), c.begin(), c.end());
  }
  for (const auto& [x, y, radius, height] : domes) {
    const auto d = dome(x, y, radius, height, 0.02, gx * x + gy * y);
    pts.insert(pts.end(), d.begin(), d.end());
  }
  SlopeScene scene;
  scene.map = std::make_shared<PointCloudMap>(PointCloudMap::fromPoints(pts));
  scene.terrain->lo = {0.0, 0.0};
  scene.terrain->hi = {4.0, 4.0};
  scene.terrain->gx = gx;
  scene.terrain->gy = gy;
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 4.0);
  scene.si = std::make_shared<ompl::base::SpaceInformation>(space);
  return scene;
}

// A flat map with a trunk at (2, 2): rigid points higher than h_crit within the body.
class BodyChecker : public ::testing::Test {
 protected:
  BodyChecker() {
    const SlopeScene scene = slopeScene(0.0, 0.0, 0.05, {{2.0, 2.0, 0.05, 1.0}});
    map = scene.map;
    terrain = scene.terrain;
    si = scene.si;
    body.padding = 0.0;  // the bare box; PaddingWidensTheBoxAcrossTheHeading tests the margin
    body.map_resolution = 0.05;  // the map's spacing
    checker = std::make_shared<TerrainValidityChecker>(si, terrain, std::make_shared<ObstacleSet>(), body, map);
  }
  ompl::base::ScopedState<> state(double x, double y) const {
    ompl::base::ScopedState<> s(si->getStateSpace());
    s[0] = x;
    s[1] = y;
    return s;
  }
  std::shared_ptr<test::AnalyticTerrain> terrain;
  std::shared_ptr<PointCloudMap> map;
  ompl_layer::RobotBodyOptions body;  // 0.6 × 0.4 × 0.4 m, h_crit 0.3 m, no padding
  ompl::base::SpaceInformationPtr si;
  std::shared_ptr<TerrainValidityChecker> checker;
};

// Along a motion the box is posed at the check points themselves: a motion passing the
// trunk closer than the box's half-width is invalid, one passing clear of it valid, with
// both ends far from the trunk and the terrain clean (only the body check can object).
TEST_F(BodyChecker, AMotionPastTheTrunkIsCheckedWithTheBodyAtItsCheckPoints) {
  const ompl_layer::TerrainMotionValidator mv(si, checker, 0.15);
  for (const double y : {2.1, 2.15, 1.85}) {
    const auto a = state(1.0, y), b = state(3.0, y + 0.02);
    ASSERT_TRUE(checker->isValid(a.get()) && checker->isValid(b.get()));
    EXPECT_FALSE(mv.checkMotion(a.get(), b.get())) << "past the trunk at y = " << y;
  }
  const auto a = state(1.0, 2.5), b = state(3.0, 2.52);
  EXPECT_TRUE(mv.checkMotion(a.get(), b.get()));
}

TEST_F(BodyChecker, RigidPointsInsideTheBodyMakeTheStateInvalid) {
  EXPECT_TRUE(checker->isValid(state(0.8, 0.8).get()));
  EXPECT_FALSE(checker->isValid(state(2.1, 2.0).get()));
  // 0.3 m away along x: the box touches the trunk at yaw 0 but not at yaw 90°.
  EXPECT_FALSE(checker->isValid(state(2.3, 2.0).get(), 0.0));
  EXPECT_TRUE(checker->isValid(state(2.3, 2.0).get(), 1.5707963267948966));
  EXPECT_FALSE(checker->isValid(state(2.3, 2.0).get()));  // some yaw collides
  EXPECT_TRUE(checker->isValid(state(2.5, 2.0).get()));   // beyond the circumscribed footprint
  // The body check alone, on the estimates isValid judges: the same verdicts, and no pose
  // without a yaw.
  const double side_on = 1.5707963267948966;
  const auto at = [&](double x, double y) { return terrain->estimate(x, y); };
  EXPECT_TRUE(checker->bodyCollides(at(2.3, 2.0), std::vector<double>{0.0}));
  EXPECT_FALSE(checker->bodyCollides(at(2.3, 2.0), std::vector<double>{side_on}));
  EXPECT_TRUE(checker->bodyCollides(at(2.3, 2.0), std::vector<double>{side_on, 0.0}));
  EXPECT_FALSE(checker->bodyCollides(at(2.3, 2.0), std::vector<double>{}));
  EXPECT_FALSE(checker->bodyCollides(at(0.8, 0.8), std::vector<double>{0.0, side_on}));
}

TEST_F(BodyChecker, PaddingWidensTheBoxAcrossTheHeading) {
  ompl_layer::RobotBodyOptions padded = body;
  padded.padding = 0.1;
  const TerrainValidityChecker with_margin(si, terrain, std::make_shared<ObstacleSet>(), padded, map);
  // The trunk's surface is at x = 2.05. Side-on at 2.3 the bare half-width 0.2 clears it,
  // the padded 0.3 does not; head-on at 2.42 both half-lengths are 0.3: no collision.
  const double side_on = 1.5707963267948966;
  EXPECT_TRUE(checker->isValid(state(2.3, 2.0).get(), side_on));
  EXPECT_FALSE(with_margin.isValid(state(2.3, 2.0).get(), side_on));
  EXPECT_TRUE(checker->isValid(state(2.42, 2.0).get(), 0.0));
  EXPECT_TRUE(with_margin.isValid(state(2.42, 2.0).get(), 0.0));
  // A state alone turns in place: 0.4 m from the surface is outside the bare box's
  // circumscribed circle (0.36 m) but inside the padded one's (0.6 × 0.6 m: 0.42 m).
  EXPECT_TRUE(checker->isValid(state(2.45, 2.0).get()));
  EXPECT_FALSE(with_margin.isValid(state(2.45, 2.0).get()));
  EXPECT_TRUE(with_margin.isValid(state(2.55, 2.0).get()));
  padded.padding = -0.01;
  EXPECT_THROW(TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), padded, map), InputError);
  padded.padding = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), padded, map), InputError);
}

// On a 25° slope the box leans downhill, and its uphill face rises away from a trunk uphill:
// a bare box 0.18 m beside the trunk's surface misses every trunk point above h_crit (the
// face is there only 0.13 m above the ground) but hits the trunk's base, which the rigid
// points above stand for.
TEST(BodyCheckerOnASlope, ATrunkUphillBlocksTheBoxDownToTheGround) {
  const SlopeScene scene = slopeScene(std::tan(radians(25.0)), 0.0, 0.05, {{2.0, 2.0, 0.05, 1.0}});
  ompl_layer::RobotBodyOptions body;
  body.padding = 0.0;
  body.map_resolution = 0.05;  // the map's spacing
  const TerrainValidityChecker checker(scene.si, scene.terrain, std::make_shared<ObstacleSet>(), body, scene.map);
  ompl::base::ScopedState<> s(scene.si->getStateSpace());
  const double side_on = 1.5707963267948966;  // the box's width along the slope
  s[1] = 2.0;
  s[0] = 2.0 - 0.05 - 0.18;  // uphill face's foot at 0.2·cos 25° = 0.181 m: touches the base
  EXPECT_FALSE(checker.isValid(s.get(), side_on));
  s[0] = 2.0 - 0.05 - 0.2;  // beyond the foot
  EXPECT_TRUE(checker.isValid(s.get(), side_on));
}

// The rigid-point cache changes no verdict. Around a trunk, a low rock and a dome whose rim
// is rigid as its flank, on ground tilted in x and y, a checker with the cache and one
// without answer the same for states within `reach` of their lattice node (each asked
// twice: the cache filled, then hit), beyond it (not cached), and for the states on their
// own estimates at one heading and at all. The slope is gentle: on a steep one the
// footprint's allowance for the box's lean covers for a fetch radius without `reach`
// (which fails this test here: 40 disagreements).
TEST(BodyCheckerOnASlope, TheRigidPointCacheChangesNoVerdict) {
  const SlopeScene scene =
      slopeScene(0.05, -0.03, 0.02, {{2.0, 2.0, 0.08, 1.5}, {2.6, 1.5, 0.2, 0.35}}, {{1.4, 2.5, 0.4, 0.38}});
  ompl_layer::RobotBodyOptions cached_body;
  cached_body.flank_reach = 0.2;  // the dome's rim and the low rock's wall below h_crit
  ompl_layer::RobotBodyOptions uncached_body = cached_body;
  uncached_body.rigid_cache_capacity = 0;
  const TerrainValidityChecker cached(scene.si, scene.terrain, std::make_shared<ObstacleSet>(), cached_body,
                                      scene.map);
  const TerrainValidityChecker uncached(scene.si, scene.terrain, std::make_shared<ObstacleSet>(), uncached_body,
                                        scene.map);
  const double r = 0.15, reach = r;  // TerrainMotionValidator's: a cell's half-diagonal
  ompl::RNG rng(11);
  ompl::base::ScopedState<> s(scene.si->getStateSpace());
  int valid = 0, invalid = 0, disagreements = 0;
  for (int i = 0; i < 4000; ++i) {
    // States where the box's ends and corners reach the obstacle, nodes up to `reach` away
    // (every tenth beyond it): a node's footprint alone would miss some of their points.
    const Eigen::Vector2d obstacle =
        i % 3 == 0 ? Eigen::Vector2d(2.0, 2.0) : (i % 3 == 1 ? Eigen::Vector2d(2.6, 1.5) : Eigen::Vector2d(1.4, 2.5));
    const double angle = rng.uniformReal(-kPi, kPi), distance = rng.uniformReal(0.3, 0.7);
    s[0] = obstacle.x() + distance * std::cos(angle);
    s[1] = obstacle.y() + distance * std::sin(angle);
    const double spread = i % 10 == 0 ? 2.0 * r : 0.5 * r;
    const Eigen::Vector2d node(s[0] + rng.uniformReal(-spread, spread), s[1] + rng.uniformReal(-spread, spread));
    const double yaw = rng.uniformReal(-kPi, kPi);
    const bool expected = uncached.isValidAlongMotion(s.get(), yaw, node, true, reach);
    const bool at_yaw = uncached.isValid(s.get(), yaw), alone = uncached.isValid(s.get());
    for (int ask = 0; ask < 2; ++ask) {
      disagreements += cached.isValidAlongMotion(s.get(), yaw, node, true, reach) != expected;
      disagreements += cached.isValid(s.get(), yaw) != at_yaw;
      disagreements += cached.isValid(s.get()) != alone;
    }
    (expected ? valid : invalid) += 1;
    (alone ? valid : invalid) += 1;
  }
  EXPECT_EQ(disagreements, 0);
  EXPECT_GT(valid, 500);
  EXPECT_GT(invalid, 300);  // the body does meet the trunk and the rock
}

TEST_F(BodyChecker, LowVegetationAndDisabledBodyPass) {
  ompl_layer::RobotBodyOptions off = body;
  off.enabled = false;
  const TerrainValidityChecker no_body(si, terrain, std::make_shared<ObstacleSet>(), off, map);
  EXPECT_TRUE(no_body.isValid(state(2.1, 2.0).get()));
  ompl_layer::RobotBodyOptions tall = body;
  tall.h_crit = 2.0;  // the whole trunk counts as penetrable
  tall.height = 2.5;
  const TerrainValidityChecker tall_crit(si, terrain, std::make_shared<ObstacleSet>(), tall, map);
  EXPECT_TRUE(tall_crit.isValid(state(2.1, 2.0).get()));
  ompl_layer::RobotBodyOptions bad = body;
  bad.length = 0.0;
  EXPECT_THROW(TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), bad, map), InputError);
  for (const double s_crit : {0.0, -0.1, std::nan("")}) {
    ompl_layer::RobotBodyOptions no_slope = body;
    no_slope.s_crit = s_crit;
    EXPECT_THROW(TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), no_slope, map), InputError)
        << "s_crit " << s_crit;
  }
  EXPECT_THROW(TerrainValidityChecker(si, nullptr, std::make_shared<ObstacleSet>()), InputError);
  EXPECT_THROW(TerrainValidityChecker(si, terrain, nullptr), InputError);
}

// Points on a ring of `radius` about (cx, cy) at height z, 64 of them.
void addRing(std::vector<Eigen::Vector3d>& pts, double cx, double cy, double radius, double z) {
  for (int k = 0; k < 64; ++k) {
    const double a = 2.0 * kPi * k / 64.0;
    pts.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), z);
  }
}

// A flat map (no ground returns under the solid objects: the LiDAR cannot see there) with
// - a 0.4 m dome of radius 0.5 m at (2, 2): its part above h_crit (0.3 m) ends 0.33 m from
//   the centre, its rim below that reaches 0.5 m;
// - a flat 0.35 m slab of radius 0.3 m at (0.8, 0.8), ringed by 0.1 m returns at 0.4 m
//   and 0.03 m returns at 0.35 m from its centre; its solid part (no return within 0.1 m
//   lies 0.1 m lower) ends 0.2 m from the centre, where the ground returns beside the
//   slab come within 0.1 m;
// - the same at (3.2, 0.8) as vegetation: under every top return another 0.2 m deeper.
// A checker fixture over a level 4 m × 4 m map of `pts` and its analytic terrain.
class LevelMapChecker : public ::testing::Test {
 protected:
  void setMap(const std::vector<Eigen::Vector3d>& pts) {
    map = std::make_shared<PointCloudMap>(PointCloudMap::fromPoints(pts));
    terrain->lo = {0.0, 0.0};
    terrain->hi = {4.0, 4.0};
    terrain->gx = 0.0;  // level, as the map
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 4.0);
    si = std::make_shared<ompl::base::SpaceInformation>(space);
  }
  TerrainValidityChecker checkerWith(const ompl_layer::RobotBodyOptions& body) const {
    return TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), body, map);
  }
  ompl::base::ScopedState<> state(double x, double y) const {
    ompl::base::ScopedState<> s(si->getStateSpace());
    s[0] = x;
    s[1] = y;
    return s;
  }
  // Side-on at x = 2 (the box's width along y): `without` passes over a rim at y = rim
  // where `with` does not, `with` clears the structure at y = clear, and both meet its
  // rigid part at y = core.
  void expectRimRigidOnlyWith(const TerrainValidityChecker& without, const TerrainValidityChecker& with, double rim,
                              double clear, double core) const {
    const double side_on = 0.0;
    EXPECT_TRUE(without.isValid(state(2.0, rim).get(), side_on));
    EXPECT_FALSE(with.isValid(state(2.0, rim).get(), side_on));
    EXPECT_TRUE(with.isValid(state(2.0, clear).get(), side_on));
    EXPECT_FALSE(without.isValid(state(2.0, core).get(), side_on));
  }
  std::shared_ptr<test::AnalyticTerrain> terrain = std::make_shared<test::AnalyticTerrain>();
  std::shared_ptr<PointCloudMap> map;
  ompl::base::SpaceInformationPtr si;
};

class FlankChecker : public LevelMapChecker {
 protected:
  FlankChecker() {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : test::tiltedPlane(2.0, 2.0, 2.0, 0.02, 0.0, 0.0, 0.0))
      if ((p.head<2>() - Eigen::Vector2d(2.0, 2.0)).norm() > 0.5 && (p.head<2>() - Eigen::Vector2d(0.8, 0.8)).norm() > 0.3)
        pts.push_back(p);
    const auto rock = dome(2.0, 2.0, 0.5, 0.4, 0.02);
    pts.insert(pts.end(), rock.begin(), rock.end());
    for (const double cx : {0.8, 3.2}) {
      for (double x = -0.3; x <= 0.3; x += 0.02)
        for (double y = -0.3; y <= 0.3; y += 0.02) {
          if (x * x + y * y > 0.3 * 0.3) continue;
          pts.emplace_back(cx + x, 0.8 + y, 0.35);
          if (cx > 2.0) pts.emplace_back(cx + x, 0.8 + y, 0.15);
        }
      addRing(pts, cx, 0.8, 0.4, 0.1);
      addRing(pts, cx, 0.8, 0.35, 0.03);
    }
    setMap(pts);
  }
  TerrainValidityChecker checker(double reach) const {
    ompl_layer::RobotBodyOptions body;  // padded: the tested half-width is 0.3 m
    body.flank_reach = reach;
    body.flank_height = 0.05;
    body.step_height = body.h_crit;  // flanks of what stands above h_crit only (steps: StepChecker)
    return checkerWith(body);
  }
};

// Side-on 0.7 m from the dome's centre the padded box (half-width 0.3 m) reaches 0.4 m,
// over the rim where the dome is 0.24 m high: passable as grass without the flank, rigid
// with it (0.07 m from the rigid part). At 0.85 m the box clears the whole dome.
TEST_F(FlankChecker, ARocksRimBelowHCritIsRigidWithinFlankReach) {
  expectRimRigidOnlyWith(checker(0.0), checker(0.2), 2.7, 2.85, 2.6);  // the core: above h_crit
}

// Side-on at y = 1.48 the box's edge, y = 1.18, is 0.38 m from the slab's centre: over the
// 0.1 m ring (0.4 m), short of the 0.03 m ring and the slab. The ring is rigid only within
// reach of the slab's solid part (0.2 m from it); at y = 1.43 the box covers the 0.03 m
// ring as well, which stands below flank_height. Around the vegetation no return is a
// flank: its tops are not solid.
TEST_F(FlankChecker, ReturnsNearASolidTopCountOnlyAboveFlankHeightAndWithinReach) {
  const double side_on = 0.0;
  for (const double x : {0.8, 3.2}) {
    const bool solid = x < 2.0;
    const auto at = state(x, 1.48), nearer = state(x, 1.43);
    EXPECT_TRUE(checker(0.0).isValid(at.get(), side_on)) << x;
    EXPECT_EQ(checker(0.25).isValid(at.get(), side_on), !solid) << x;  // the 0.1 m ring, 0.2 m out
    EXPECT_TRUE(checker(0.15).isValid(at.get(), side_on)) << x;       // beyond reach
    // The longest reach allowed: the dome's and the slab's solid tops reach both rings.
    EXPECT_FALSE(checker(1000.0).isValid(at.get(), side_on)) << x;
    EXPECT_TRUE(checker(0.0).isValid(nearer.get(), side_on)) << x;
    EXPECT_TRUE(checker(0.15).isValid(nearer.get(), side_on)) << x;  // the 0.03 m ring: below flank_height
  }
}

// That a checker with `body` over `map` is refused with an InputError naming `field`.
void expectRejected(const ompl::base::SpaceInformationPtr& si, const std::shared_ptr<test::AnalyticTerrain>& terrain,
                    const std::shared_ptr<PointCloudMap>& map, const ompl_layer::RobotBodyOptions& body,
                    const std::string& field, const std::string& what) {
  try {
    TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), body, map);
    ADD_FAILURE() << "accepted " << field << " (" << what << ")";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST_F(FlankChecker, BadFlankOptionsAreRejectedByName) {
  const auto rejects = [&](double reach, double height, const std::string& field) {
    ompl_layer::RobotBodyOptions body;
    body.flank_reach = reach;
    body.flank_height = height;
    expectRejected(si, terrain, map, body, field,
                   "reach " + std::to_string(reach) + ", height " + std::to_string(height));
  };
  rejects(-0.1, 0.05, "flank_reach");
  rejects(std::nan(""), 0.05, "flank_reach");
  rejects(std::numeric_limits<double>::infinity(), 0.05, "flank_reach");
  rejects(1e39, 0.05, "flank_reach");  // no float
  rejects(0.2, -0.01, "flank_height");
  rejects(0.2, 0.3, "flank_height");  // h_crit: no point would lie between the two
  rejects(0.2, std::nan(""), "flank_height");
}

// A level 5 cm map (the soak's scenes) with
// - a tall, narrow rock at (2, 2): a half-ellipsoid of radius 0.3 m and height 0.5 m. Above
//   the body's top (0.41 m) its cap is solid; its shoulder between h_crit and the top is
//   not (within 0.1 m some return lies 0.1 m lower), and its rim below h_crit reaches
//   0.24–0.3 m from the centre;
// - a flat slab 1 m up over the square [0.7, 1.3] × [2.7, 3.3] with the ground's returns
//   under it (a canopy or an overhang), and the same at x 2.7–3.3 without them.
class SolidCapChecker : public LevelMapChecker {
 protected:
  SolidCapChecker() {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : test::tiltedPlane(2.0, 2.0, 2.0, 0.05, 0.0, 0.0, 0.0)) {
      const bool under_rock = (p.head<2>() - Eigen::Vector2d(2.0, 2.0)).norm() < 0.3;
      const bool under_roof = p.x() > 2.65 && p.x() < 3.35 && p.y() > 2.65 && p.y() < 3.35;
      if (!under_rock && !under_roof) pts.push_back(p);
    }
    const auto rock = dome(2.0, 2.0, 0.3, 0.5, 0.05);
    pts.insert(pts.end(), rock.begin(), rock.end());
    for (const double cx : {1.0, 3.0})
      for (const auto& p : test::tiltedPlane(cx, 3.0, 0.3, 0.05, 1.0, 0.0, 0.0)) pts.push_back(p);
    setMap(pts);
  }
  TerrainValidityChecker checker(double solid_height) const {
    ompl_layer::RobotBodyOptions body;  // padded: the tested half-width is 0.3 m
    body.solid_height = solid_height;
    body.step_height = body.h_crit;  // no steps: the cap and its flank alone
    return checkerWith(body);
  }
};

// Side-on at y = 2.54 the padded box's edge is 0.24 m from the rock's centre, over its rim
// (0.12–0.28 m high): without the cap no return the box meets is rigid or solid, so the
// rim passed as grass does; the cap's solid returns make it a flank. At y = 2.65 the box
// clears the rock.
TEST_F(SolidCapChecker, ATallRocksSolidCapMakesItsRimAFlank) {
  expectRimRigidOnlyWith(checker(0.0), checker(1.5), 2.54, 2.65, 2.45);  // the core: its shoulder
}

// Under the slab with the ground beneath it the body passes (its returns are not solid);
// the slab seen only from above is a structure's cap, rigid down to the ground, but only
// up to solid_height.
TEST_F(SolidCapChecker, ASolidCapIsRigidUpToSolidHeightAndAnOverhangIsNot) {
  const TerrainValidityChecker with = checker(1.5), without = checker(0.0), lower = checker(0.9);
  for (const double yaw : {0.0, 0.7}) {
    EXPECT_TRUE(with.isValid(state(1.0, 3.0).get(), yaw)) << yaw;
    EXPECT_FALSE(with.isValid(state(3.0, 3.0).get(), yaw)) << yaw;
    EXPECT_TRUE(without.isValid(state(3.0, 3.0).get(), yaw)) << yaw;
    EXPECT_TRUE(lower.isValid(state(3.0, 3.0).get(), yaw)) << yaw;
  }
}

TEST_F(SolidCapChecker, BadSolidHeightIsRejectedByName) {
  for (const double h : {-0.1, std::nan("")}) {
    ompl_layer::RobotBodyOptions body;
    body.solid_height = h;
    expectRejected(si, terrain, map, body, "solid_height", std::to_string(h));
  }
  ompl_layer::RobotBodyOptions unbounded;
  unbounded.solid_height = std::numeric_limits<double>::infinity();  // every height
  unbounded.step_height = unbounded.h_crit;
  const TerrainValidityChecker every = checkerWith(unbounded);
  EXPECT_FALSE(every.isValid(state(3.0, 3.0).get(), 0.0));
  EXPECT_TRUE(every.isValid(state(1.0, 3.0).get(), 0.0));
}

TEST(RobotBodyOptions, DefaultsAreTheConfigurationsAndTheEstimators) {
  const ompl_layer::RobotBodyOptions body;
  const RobotConfig robot;
  EXPECT_EQ(body.length, robot.length);
  EXPECT_EQ(body.width, robot.width);
  EXPECT_EQ(body.height, robot.height);
  EXPECT_EQ(body.padding, robot.padding);
  EXPECT_EQ(body.h_crit, TraversabilityModel{}.h_crit);
  EXPECT_EQ(body.s_crit, TraversabilityModel{}.s_crit);
  EXPECT_EQ(body.rise_across, robot.rise_across);
  EXPECT_EQ(body.flank_reach, robot.flank_reach);
  EXPECT_EQ(body.flank_height, robot.flank_height);
  EXPECT_EQ(body.step_height, robot.step_height);
  EXPECT_EQ(body.map_resolution, EstimatorParameters{}.map_resolution);
  EXPECT_EQ(body.solid_height, EstimatorParameters{}.surf.overhead_clearance);
}

// A level 2 cm map, points at the cells' centres, with
// - a low rock at (1.2, 2): a dome of radius 0.35 m and height 0.22 m (below h_crit), one
//   return a column and none under it, as the LiDAR sees a stone;
// - grass as tall at (2.8, 2): a disc of radius 0.35 m whose columns hold three returns,
//   at 0.22, 0.20 and 0.16 m, as vegetation scatters them through its depth.
class StepChecker : public ::testing::Test {
 protected:
  StepChecker() {
    std::vector<Eigen::Vector3d> pts;
    const double res = 0.02;
    for (int i = 0; i < 200; ++i)
      for (int j = 0; j < 200; ++j) {
        const double x = (i + 0.5) * res, y = (j + 0.5) * res;
        const double rock = std::hypot(x - 1.2, y - 2.0), grass = std::hypot(x - 2.8, y - 2.0);
        if (rock < kRadius) {
          pts.emplace_back(x, y, kHeight * std::sqrt(1.0 - rock * rock / (kRadius * kRadius)));
        } else if (grass < kRadius) {
          for (const double z : {kHeight, 0.20, 0.16}) pts.emplace_back(x, y, z);
        } else {
          pts.emplace_back(x, y, 0.0);
        }
      }
    map = std::make_shared<PointCloudMap>(PointCloudMap::fromPoints(pts));
    terrain->lo = {0.0, 0.0};
    terrain->hi = {4.0, 4.0};
    terrain->gx = 0.0;
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 4.0);
    si = std::make_shared<ompl::base::SpaceInformation>(space);
  }
  TerrainValidityChecker checker(double step_height, double flank_reach = 0.2) const {
    ompl_layer::RobotBodyOptions body;  // padded: the tested half-width is 0.3 m
    body.step_height = step_height;
    body.flank_reach = flank_reach;
    return TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), body, map);
  }
  bool valid(const TerrainValidityChecker& c, double x, double y) const {
    ompl::base::ScopedState<> s(si->getStateSpace());
    s[0] = x;
    s[1] = y;
    return c.isValid(s.get(), 0.0);  // heading along x: the box's width along y
  }
  static constexpr double kRadius = 0.35, kHeight = 0.22;
  std::shared_ptr<test::AnalyticTerrain> terrain = std::make_shared<test::AnalyticTerrain>();
  std::shared_ptr<PointCloudMap> map;
  ompl::base::SpaceInformationPtr si;
};

// Side-on 0.5 m from the centre the padded box's edge is 0.2 m from it, where the rock
// stands 0.18 m high: rigid with steps (with or without its flank), passable as grass
// without them; the grass is passable either way. At 0.66 m the box clears the rock and its
// rim (0.05 m high 0.34 m out).
TEST_F(StepChecker, ALowRockIsRigidAndGrassAsTallIsNot) {
  const TerrainValidityChecker steps = checker(0.15), bare_steps = checker(0.15, 0.0), off = checker(0.3);
  EXPECT_FALSE(valid(steps, 1.2, 2.5));
  EXPECT_FALSE(valid(bare_steps, 1.2, 2.5));
  EXPECT_TRUE(valid(off, 1.2, 2.5));
  EXPECT_TRUE(valid(steps, 1.2, 2.66));
  for (const TerrainValidityChecker* c : {&steps, &bare_steps, &off}) {
    EXPECT_TRUE(valid(*c, 2.8, 2.5));
    EXPECT_TRUE(valid(*c, 2.8, 2.0));  // on the grass itself
  }
  // Over the rock's middle every checker sees it: from 0.22 m down to the plane.
  EXPECT_FALSE(valid(steps, 1.2, 2.0));
}

// The rock's rim lower than step_height is not a step, but with flanks it is rigid within
// flank_reach of the step: at 0.6 m the box's edge is 0.3 m out, over the rim 0.11 m high.
TEST_F(StepChecker, AStepsRimIsItsFlank) {
  EXPECT_FALSE(valid(checker(0.15), 1.2, 2.6));
  EXPECT_TRUE(valid(checker(0.15, 0.0), 1.2, 2.6));
}

TEST_F(StepChecker, BadStepOptionsAreRejectedByName) {
  const auto rejects = [&](double step, double resolution, const std::string& field) {
    ompl_layer::RobotBodyOptions body;
    body.step_height = step;
    body.map_resolution = resolution;
    expectRejected(si, terrain, map, body, field,
                   "step " + std::to_string(step) + ", resolution " + std::to_string(resolution));
  };
  rejects(0.0, 0.02, "step_height");
  rejects(-0.1, 0.02, "step_height");
  rejects(std::nan(""), 0.02, "step_height");
  rejects(0.15, 0.0, "map_resolution");
  rejects(0.15, std::numeric_limits<double>::infinity(), "map_resolution");
  rejects(0.15, std::nan(""), "map_resolution");
}

// A 5 cm map read on a 2 cm grid: its returns fill a sixth of the columns, and the step
// test would read vegetation as a surface. Without steps the map is fine.
TEST_F(BodyChecker, AMapSparserThanMapResolutionIsRejectedWithSteps) {
  ompl_layer::RobotBodyOptions fine;
  fine.map_resolution = 0.02;
  expectRejected(si, terrain, map, fine, "map_resolution", "2 cm on a 5 cm map");
  fine.step_height = fine.h_crit;
  EXPECT_NO_THROW(TerrainValidityChecker(si, terrain, std::make_shared<ObstacleSet>(), fine, map));
}

TEST_F(BodyChecker, TwoThreadsGetTheSameAnswers) {
  std::vector<Eigen::Vector2d> queries;
  ompl::RNG rng(5);
  for (int i = 0; i < 3000; ++i) queries.emplace_back(rng.uniformReal(1.0, 3.0), rng.uniformReal(1.0, 3.0));
  auto run = [&](std::vector<char>& out) {
    ompl::base::ScopedState<> s(si->getStateSpace());
    for (const auto& q : queries) {
      s[0] = q.x();
      s[1] = q.y();
      out.push_back(checker->isValid(s.get()) ? 1 : 0);
      // Through the rigid-point cache, which both threads fill and read.
      const Eigen::Vector2d node(std::round(q.x() / 0.15) * 0.15, std::round(q.y() / 0.15) * 0.15);
      out.push_back(checker->isValidAlongMotion(s.get(), q.x(), node, true, 0.15) ? 1 : 0);
    }
  };
  std::vector<char> serial, a, b;
  std::thread ta([&] { run(a); });  // on a cold cache
  std::thread tb([&] { run(b); });
  ta.join();
  tb.join();
  run(serial);
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 0), 0);
  EXPECT_GT(std::count(serial.begin(), serial.end(), 1), 0);
}

}  // namespace
}  // namespace pe_rrtstar
