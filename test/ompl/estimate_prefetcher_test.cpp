#include "pe_rrtstar/ompl/estimate_prefetcher.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/geometry.h"
#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace pe_rrtstar::ompl_layer {
namespace {

EstimatePrefetcher::Region region() {
  EstimatePrefetcher::Region r;
  r.low = {-10.0, -5.0};
  r.high = {10.0, 5.0};
  r.start = {-4.0, 0.0};
  r.goal = Eigen::Vector2d(4.0, 0.0);
  r.corridor_radius = 0.5;
  return r;
}

void idle(const Eigen::Vector2d&) {}

// Waits (at most a few seconds) until `done` holds; the helper thread may start late on a
// loaded machine.
template <class Done>
bool eventually(const Done& done) {
  for (int i = 0; i < 5000 && !done(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return done();
}

bool inside(const Eigen::Vector2d& p, const EstimatePrefetcher::Region& r) {
  return (p.array() >= r.low.array()).all() && (p.array() <= r.high.array()).all();
}

TEST(EstimatePrefetcher, DrawsFromTheInformedEllipseClippedToTheBounds) {
  const auto r = region();
  const EstimatePrefetcher prefetcher(r, 1, idle);
  SplitMix64 rng(5);
  const auto uniform01 = [&rng] { return rng.uniform(); };
  // Foci 8 m apart, bound 10 m: semi-axes 5 and 3 m; the ellipse reaches x = ±5, y = ±3.
  double max_x = 0.0, max_y = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p = prefetcher.draw(10.0, uniform01);
    ASSERT_LE((p - r.start).norm() + (p - *r.goal).norm(), 10.0 + 1e-9) << p.transpose();
    max_x = std::max(max_x, std::abs(p.x()));
    max_y = std::max(max_y, std::abs(p.y()));
  }
  EXPECT_GT(max_x, 4.8);
  EXPECT_GT(max_y, 2.8);
  // A bound wider than the bounds: the ellipse is clipped to them.
  for (int i = 0; i < 2000; ++i) ASSERT_TRUE(inside(prefetcher.draw(40.0, uniform01), r));
}

TEST(EstimatePrefetcher, DrawsFromTheBoundsWithoutAFiniteBoundOrAGoal) {
  auto r = region();
  const EstimatePrefetcher with_goal(r, 1, idle);
  r.goal.reset();
  const EstimatePrefetcher without_goal(r, 1, idle);
  SplitMix64 rng(6);
  const auto uniform01 = [&rng] { return rng.uniform(); };
  const auto reachesTheBounds = [&](const EstimatePrefetcher& p, double bound) {
    Eigen::Vector2d extent = Eigen::Vector2d::Zero();
    for (int i = 0; i < 5000; ++i) {
      const Eigen::Vector2d q = p.draw(bound, uniform01);
      if (!inside(q, r)) return false;
      extent = extent.cwiseMax(q.cwiseAbs());
    }
    return extent.x() > 9.5 && extent.y() > 4.5;
  };
  // 3 m is below the foci's 8 m: no point lies in such an ellipse, so the bounds are the set.
  for (const double bound : {std::numeric_limits<double>::infinity(), std::nan(""), 3.0})
    EXPECT_TRUE(reachesTheBounds(with_goal, bound)) << bound;
  EXPECT_TRUE(reachesTheBounds(without_goal, 10.0));
}

TEST(EstimatePrefetcher, CorridorPointsLieWithinItsRadiusOfThePath) {
  const auto r = region();
  const EstimatePrefetcher prefetcher(r, 1, idle);
  SplitMix64 rng(7);
  const auto uniform01 = [&rng] { return rng.uniform(); };
  const std::vector<Eigen::Vector2d> path = {{-4.0, 0.0}, {0.0, 4.8}, {4.0, 0.0}};
  double farthest = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d p = prefetcher.drawNearPath(path, uniform01);
    ASSERT_TRUE(inside(p, r)) << p.transpose();  // clamped: the path runs 0.2 m from y = 5
    const double d = std::min(distanceToSegment(p, path[0], path[1]), distanceToSegment(p, path[1], path[2]));
    ASSERT_LE(d, r.corridor_radius + 1e-9) << p.transpose();
    farthest = std::max(farthest, d);
  }
  EXPECT_GT(farthest, 0.45);
}

TEST(EstimatePrefetcher, VisitsUntilStoppedAndTakesTheLatestPath) {
  auto r = region();
  r.corridor_share = 1.0;
  r.wait_for_bound = true;  // no draw from the whole bounds, which hold the path below, before setBound
  std::atomic<int> near_path{0}, visits{0};
  const std::vector<Eigen::Vector2d> path = {{8.0, 4.0}, {9.0, 4.0}};  // outside the ellipse below
  EstimatePrefetcher prefetcher(r, 3, [&](const Eigen::Vector2d& p) {
    ++visits;
    if (distanceToSegment(p, path[0], path[1]) <= r.corridor_radius + 1e-9) ++near_path;
  });
  prefetcher.setBound(9.0);
  ASSERT_TRUE(eventually([&] { return visits.load() > 100; }));
  EXPECT_EQ(near_path.load(), 0);  // no path yet: the ellipse alone
  prefetcher.setPath(path);
  ASSERT_TRUE(eventually([&] { return near_path.load() > 100; }));
  prefetcher.stop();
  const int after = visits.load();
  EXPECT_EQ(prefetcher.visits(), static_cast<std::uint64_t>(after));
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(visits.load(), after);
  prefetcher.stop();  // idempotent
  EXPECT_EQ(prefetcher.error(), "");
}

TEST(EstimatePrefetcher, WaitsForAFiniteBoundWhenAskedTo) {
  auto r = region();
  r.wait_for_bound = true;
  std::atomic<int> visits{0};
  EstimatePrefetcher prefetcher(r, 2, [&](const Eigen::Vector2d&) { ++visits; });
  prefetcher.setBound(std::numeric_limits<double>::infinity());
  prefetcher.setPath({{-4.0, 0.0}, {4.0, 0.0}});  // a path alone does not start it
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_EQ(visits.load(), 0);
  prefetcher.setBound(12.0);
  EXPECT_TRUE(eventually([&] { return visits.load() > 100; }));
  // Stopped while waiting, it returns at once.
  EstimatePrefetcher waiting(r, 2, [&](const Eigen::Vector2d&) { ++visits; });
  const auto before = std::chrono::steady_clock::now();
  waiting.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - before, std::chrono::seconds(1));
  EXPECT_EQ(waiting.visits(), 0u);
}

TEST(EstimatePrefetcher, AnExceptionInAVisitEndsTheThreadWithItsMessage) {
  std::atomic<int> visits{0};
  EstimatePrefetcher prefetcher(region(), 1, [&](const Eigen::Vector2d&) {
    ++visits;
    throw std::runtime_error("estimator failed at the third cell");
  });
  ASSERT_TRUE(eventually([&] { return !prefetcher.error().empty(); }));
  EXPECT_EQ(prefetcher.error(), "estimator failed at the third cell");
  EXPECT_EQ(visits.load(), 1);
  EXPECT_EQ(prefetcher.visits(), 0u);  // the visit did not complete
}

TEST(EstimatePrefetcher, BadRegionsAreClearErrors) {
  const auto rejects = [](EstimatePrefetcher::Region r, const std::string& what) {
    try {
      EstimatePrefetcher p(r, 1, idle);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  auto r = region();
  r.high.x() = r.low.x();
  rejects(r, "bounds");
  r = region();
  r.low.y() = std::nan("");
  rejects(r, "bounds");
  r = region();
  r.start.x() = std::numeric_limits<double>::infinity();
  rejects(r, "start");
  r = region();
  r.goal = Eigen::Vector2d(std::nan(""), 0.0);
  rejects(r, "goal");
  for (const double radius : {0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    r = region();
    r.corridor_radius = radius;
    rejects(r, "corridor_radius");
  }
  for (const double share : {-0.1, 1.5, std::nan("")}) {
    r = region();
    r.corridor_share = share;
    rejects(r, "corridor_share");
  }
  EXPECT_THROW(EstimatePrefetcher(region(), 1, nullptr), InputError);
}

}  // namespace
}  // namespace pe_rrtstar::ompl_layer
