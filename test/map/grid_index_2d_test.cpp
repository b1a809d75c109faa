#include "pe_rrtstar/map/grid_index_2d.h"

#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pe_rrtstar {
namespace {

std::vector<Eigen::Vector3f> randomPoints(std::size_t n, float extent, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<Eigen::Vector3f> pts(n);
  for (auto& p : pts)
    p = {static_cast<float>(rng.uniform() * extent), static_cast<float>(rng.uniform() * extent * 0.5),
         static_cast<float>(rng.uniform())};
  return pts;
}

std::vector<Eigen::Vector3f> bruteForce(const std::vector<Eigen::Vector3f>& pts, float x, float y, float r) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : pts) {
    const float dx = p.x() - x, dy = p.y() - y;
    if (dx * dx + dy * dy <= r * r) out.push_back(p);
  }
  return out;
}

void sortPoints(std::vector<Eigen::Vector3f>& v) {
  std::sort(v.begin(), v.end(), [](const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
}

TEST(GridIndex2D, RadiusQueryEqualsBruteForce) {
  const auto pts = randomPoints(20000, 10.0f, 7);
  for (double cell : {0.0, 0.05, 0.3, 2.0}) {
    const GridIndex2D index(pts, cell);
    ASSERT_EQ(index.size(), pts.size());
    SplitMix64 rng(99);
    for (int q = 0; q < 200; ++q) {
      const float x = static_cast<float>(rng.uniform() * 12.0 - 1.0);
      const float y = static_cast<float>(rng.uniform() * 7.0 - 1.0);
      const float r = static_cast<float>(rng.uniform() * 0.8);
      std::vector<Eigen::Vector3f> got;
      index.radiusQuery(x, y, r, got);
      auto want = bruteForce(pts, x, y, r);
      sortPoints(got);
      sortPoints(want);
      ASSERT_EQ(got, want) << "cell " << cell << " query (" << x << ", " << y << ", " << r << ")";
    }
  }
}

// forEachInRadiusIf: keeping every cell is forEachInRadius (same points, same order); a
// cell filter on its box and highest point never loses a point that the filter's bound
// admits (the box holds every point of its cell, max_z bounds their heights).
TEST(GridIndex2D, CellFilteredQueryIsConservative) {
  const auto pts = randomPoints(20000, 10.0f, 11);
  for (double cell : {0.0, 0.05, 0.3}) {
    const GridIndex2D index(pts, cell);
    SplitMix64 rng(5);
    for (int q = 0; q < 200; ++q) {
      const float x = static_cast<float>(rng.uniform() * 12.0 - 1.0);
      const float y = static_cast<float>(rng.uniform() * 7.0 - 1.0);
      const float r = static_cast<float>(rng.uniform() * 0.8);
      const double z_cut = rng.uniform(), x_cut = x + (rng.uniform() - 0.5) * r;
      std::vector<Eigen::Vector3f> all, kept;
      index.radiusQuery(x, y, r, all);
      index.forEachInRadiusIf(x, y, r, [](const Eigen::Vector2d&, const Eigen::Vector2d&, double) { return true; },
                              [&kept](const Eigen::Vector3f& p) { kept.push_back(p); });
      ASSERT_EQ(kept, all);
      kept.clear();
      index.forEachInRadiusIf(
          x, y, r,
          [&](const Eigen::Vector2d&, const Eigen::Vector2d& hi, double max_z) { return max_z > z_cut && hi.x() >= x_cut; },
          [&](const Eigen::Vector3f& p) {
            if (p.z() > z_cut && p.x() >= x_cut) kept.push_back(p);
          });
      std::vector<Eigen::Vector3f> want;
      for (const auto& p : bruteForce(pts, x, y, r))
        if (p.z() > z_cut && p.x() >= x_cut) want.push_back(p);
      sortPoints(kept);
      sortPoints(want);
      ASSERT_EQ(kept, want) << "cell " << cell << " query (" << x << ", " << y << ", " << r << ")";
    }
  }
}

TEST(GridIndex2D, QueryCoveringEverythingReturnsAll) {
  const auto pts = randomPoints(1000, 5.0f, 3);
  const GridIndex2D index(pts, 0.0);
  std::vector<Eigen::Vector3f> got;
  index.radiusQuery(2.5f, 1.25f, 100.0f, got);
  EXPECT_EQ(got.size(), pts.size());
}

TEST(GridIndex2D, DegenerateQueriesReturnNothingAndDoNotCrash) {
  const auto pts = randomPoints(1000, 5.0f, 3);
  const GridIndex2D index(pts, 0.0);
  std::vector<Eigen::Vector3f> got;
  index.radiusQuery(NAN, 1.0f, 1.0f, got);
  index.radiusQuery(1.0f, INFINITY, 1.0f, got);
  index.radiusQuery(1.0f, 1.0f, -1.0f, got);
  index.radiusQuery(1.0f, 1.0f, NAN, got);
  index.radiusQuery(1e30f, -1e30f, 1.0f, got);
  EXPECT_TRUE(got.empty());
}

TEST(GridIndex2D, EmptyAndSinglePointIndexes) {
  const GridIndex2D empty({}, 0.0);
  std::vector<Eigen::Vector3f> got;
  empty.radiusQuery(0.0f, 0.0f, 1.0f, got);
  EXPECT_TRUE(got.empty());
  const GridIndex2D one({Eigen::Vector3f(1.0f, 2.0f, 3.0f)}, 0.0);
  one.radiusQuery(1.0f, 2.0f, 0.0f, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0], Eigen::Vector3f(1.0f, 2.0f, 3.0f));
}

TEST(GridIndex2D, TinyRequestedCellIsBoundedInMemory) {
  // 2 points 1 km apart with a 1 µm cell would need 1e18 cells; the index caps it.
  const GridIndex2D index({Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1000, 1000, 0)}, 1e-6);
  EXPECT_GT(index.cellSize(), 1.0);
  std::vector<Eigen::Vector3f> got;
  index.radiusQuery(1000.0f, 1000.0f, 0.5f, got);
  EXPECT_EQ(got.size(), 1u);
}

}  // namespace
}  // namespace pe_rrtstar
