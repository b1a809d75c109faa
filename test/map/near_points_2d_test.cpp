#include "pe_rrtstar/map/near_points_2d.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace pe_rrtstar {
namespace {

std::vector<Eigen::Vector2f> randomPoints(std::size_t n, float x0, float extent, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Eigen::Vector2f> pts(n);
  for (auto& p : pts)
    p = {x0 + static_cast<float>(rng.uniform() * extent), x0 + static_cast<float>(rng.uniform() * extent)};
  return pts;
}

bool bruteNear(const std::vector<Eigen::Vector2f>& pts, float x, float y, float reach) {
  for (const auto& p : pts) {
    const float dx = p.x() - x, dy = p.y() - y;
    if (dx * dx + dy * dy <= reach * reach) return true;
  }
  return false;
}

// The distance from a box to a point, 0 inside.
double boxDistance(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, const Eigen::Vector2f& p) {
  const Eigen::Vector2d q = p.cast<double>();
  return (q.cwiseMax(lower).cwiseMin(upper) - q).norm();
}

// Random points, random reaches (down to far below the points' extent, which widens the
// buckets), queries inside, around and far outside the points' box, and in a frame far
// from the origin (where float rounding is coarse): the same answers as testing every point.
TEST(NearPoints2D, NearEqualsTestingEveryPoint) {
  SplitMix64 rng(5);
  for (const float x0 : {-3.0f, 2000.0f}) {
    for (const std::size_t n : {std::size_t{1}, std::size_t{7}, std::size_t{300}}) {
      const auto pts = randomPoints(n, x0, 2.0f, n + 11);
      for (const float reach : {0.001f, 0.05f, 0.2f, 5.0f}) {
        const NearPoints2D near(pts, reach);
        int hits = 0;
        for (int q = 0; q < 2000; ++q) {
          const float x = x0 + static_cast<float>(rng.uniform() * 4.0 - 1.0);
          const float y = x0 + static_cast<float>(rng.uniform() * 4.0 - 1.0);
          const bool want = bruteNear(pts, x, y, reach);
          ASSERT_EQ(near.near(x, y), want) << "n " << n << " reach " << reach << " at " << x << ", " << y;
          hits += want ? 1 : 0;
        }
        // Each point is near itself, exactly on the distance's edge too.
        for (const auto& p : pts) {
          ASSERT_TRUE(near.near(p.x(), p.y()));
        }
        ASSERT_EQ(near.near(pts[0].x() + reach, pts[0].y()), bruteNear(pts, pts[0].x() + reach, pts[0].y(), reach));
        if (reach >= 0.2f && n == 300) {
          EXPECT_GT(hits, 100);  // the queries do reach points
        }
      }
    }
  }
}

// mayReach never says false for a box some point lies within reach of, and says false for
// most boxes that lie far from every point.
TEST(NearPoints2D, MayReachIsConservativeAndSelective) {
  const auto pts = randomPoints(20, 0.0f, 0.3f, 3);  // a cluster, as a trunk's tops
  const float reach = 0.2f;
  const NearPoints2D near(pts, reach);
  SplitMix64 rng(8);
  int far = 0, far_false = 0;
  for (int q = 0; q < 5000; ++q) {
    const Eigen::Vector2d lower(rng.uniform() * 3.0 - 1.5, rng.uniform() * 3.0 - 1.5);
    const Eigen::Vector2d upper = lower + Eigen::Vector2d(0.08, 0.08);
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& p : pts) nearest = std::min(nearest, boxDistance(lower, upper, p));
    const bool may = near.mayReach(lower, upper);
    if (nearest <= reach) {
      ASSERT_TRUE(may) << lower.transpose() << " at " << nearest;
    }
    if (nearest > 3.0 * reach) {
      ++far;
      far_false += may ? 0 : 1;
    }
  }
  ASSERT_GT(far, 1000);
  EXPECT_EQ(far_false, far);  // past two buckets nothing is reached
  // A border cell's box, reaching 1e30 outwards: beside the points, and over them.
  EXPECT_FALSE(near.mayReach(Eigen::Vector2d(-1e30, -1e30), Eigen::Vector2d(-5.0, 1e30)));
  EXPECT_TRUE(near.mayReach(Eigen::Vector2d(-1e30, -1e30), Eigen::Vector2d(0.0, 1e30)));
}

TEST(NearPoints2D, EmptySetsAndNonFiniteQueriesHaveNothingNear) {
  const NearPoints2D none({}, 0.2f);
  EXPECT_FALSE(none.near(0.0f, 0.0f));
  EXPECT_FALSE(none.mayReach(Eigen::Vector2d(-1e30, -1e30), Eigen::Vector2d(1e30, 1e30)));
  const NearPoints2D one({Eigen::Vector2f(1.0f, 1.0f)}, 0.2f);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_FALSE(one.near(nan, 1.0f));
  EXPECT_FALSE(one.near(1.0f, inf));
  EXPECT_TRUE(one.near(1.1f, 1.1f));
}

TEST(NearPoints2D, RejectsABadReachOrPoint) {
  const std::vector<Eigen::Vector2f> pts = {{0.0f, 0.0f}};
  for (const float reach : {0.0f, -1.0f, std::numeric_limits<float>::quiet_NaN(), std::numeric_limits<float>::infinity()})
    EXPECT_THROW(NearPoints2D(pts, reach), InputError) << reach;
  const std::vector<Eigen::Vector2f> bad = {{0.0f, 0.0f}, {std::numeric_limits<float>::quiet_NaN(), 1.0f}};
  EXPECT_THROW(NearPoints2D(bad, 0.2f), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
