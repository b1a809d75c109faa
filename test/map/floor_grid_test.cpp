#include "pe_rrtstar/map/floor_grid.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace pe_rrtstar {
namespace {

// Ground z = 0.1 x on a 4 m square at 2 cm, with no returns inside a trunk of radius 0.35 m
// at the centre, and a canopy 4 m up over 1 m around it.
std::vector<Eigen::Vector3d> groundTrunkCanopy() {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, 0.1, 0.0))
    if (p.head<2>().norm() > 0.35) pts.push_back(p);
  for (const auto& p : test::tiltedPlane(0.0, 0.0, 1.0, 0.04, 4.0, 0.0, 0.0)) pts.push_back(p);
  return pts;
}

TEST(FloorGrid, TheLowestReturnNearbyLiesOutsideTheTrunk) {
  const auto map = PointCloudMap::fromPoints(groundTrunkCanopy());
  const FloorGrid floor(map.local(), 0.5);
  // The lowest return near (x, y), input frame: the block reaches 0.5–0.75 m downhill.
  const auto lowest = [&](double x, double y) {
    const Eigen::Vector3f q = map.toLocal(Eigen::Vector3d(x, y, 0.0));
    return map.toInput(Eigen::Vector3f(q.x(), q.y(), floor.lowestNear(q.x(), q.y()))).z();
  };
  EXPECT_GE(lowest(0.0, 0.0), 0.1 * -0.75 - 1e-6) << "inside the trunk: the ground outside it, not the canopy";
  EXPECT_LE(lowest(0.0, 0.0), 0.1 * -0.5 + 1e-6);
  EXPECT_GE(lowest(1.5, 1.5), 0.1 * 0.75 - 1e-6);
  EXPECT_LE(lowest(1.5, 1.5), 0.1 * 1.0 + 1e-6);
  const Eigen::Vector3f outside = map.toLocal(Eigen::Vector3d(10.0, 0.0, 0.0));
  EXPECT_EQ(floor.lowestNear(outside.x(), outside.y()), std::numeric_limits<float>::infinity());
}

// Up to four stray returns below the ground in a block (multipath, noise) do not set the
// floor; five do, as ground would. A block with fewer than five returns has none.
TEST(FloorGrid, StrayLowReturnsDoNotSetTheFloor) {
  const auto floorAt = [](const std::vector<Eigen::Vector3d>& pts, double x, double y) {
    const auto map = PointCloudMap::fromPoints(pts);
    const FloorGrid floor(map.local(), 0.5);
    const Eigen::Vector3f q = map.toLocal(Eigen::Vector3d(x, y, 0.0));
    return map.toInput(Eigen::Vector3f(q.x(), q.y(), floor.lowestNear(q.x(), q.y()))).z();
  };
  std::vector<Eigen::Vector3d> pts = test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, 0.0, 0.0);  // z = 0
  EXPECT_NEAR(floorAt(pts, 0.0, 0.0), 0.0, 1e-6);
  for (int k = 0; k < 4; ++k) pts.emplace_back(0.1 * k, 0.05, -2.0 - 0.1 * k);
  EXPECT_NEAR(floorAt(pts, 0.0, 0.0), 0.0, 1e-6) << "four stray returns 2 m down";
  pts.emplace_back(0.0, 0.1, -2.5);
  EXPECT_NEAR(floorAt(pts, 0.0, 0.0), -2.0, 1e-6) << "a fifth: the fifth lowest of the block";
  EXPECT_EQ(floorAt({{0.0, 0.0, 0.0}, {0.1, 0.0, 0.0}, {0.0, 0.1, 0.0}, {0.1, 0.1, 0.0}}, 0.0, 0.0),
            std::numeric_limits<float>::infinity());
}

// A 10 km map of a hundred returns: 0.25 m cells would be 1.6e9 (32 GB while built); the
// cells grow instead, and the floor near the returns is still theirs.
TEST(FloorGrid, AHugeSparseMapGetsCoarserCellsNotAHugeGrid) {
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 100; ++k) pts.emplace_back(0.1 * (k % 10), 0.1 * (k / 10), 0.01 * k);
  pts.emplace_back(10000.0, 10000.0, 0.0);
  const auto map = PointCloudMap::fromPoints(pts);
  const FloorGrid floor(map.local(), 0.5);
  const Eigen::Vector3f q = map.toLocal(Eigen::Vector3d(0.5, 0.5, 0.0));
  EXPECT_NEAR(map.toInput(Eigen::Vector3f(q.x(), q.y(), floor.lowestNear(q.x(), q.y()))).z(), 0.04, 1e-3);
}

// The floor near every cell centre is the fifth lowest z of the returns in the 5 × 5 block
// of cells around it, as a brute force over the returns finds it: clustered returns with
// ties (z on a 1 cm step), empty stretches, the map's edges. Cells of window/2 = 0.25 m,
// placed as the grid places them (from the index's lower corner, in float).
TEST(FloorGrid, IsTheFifthLowestOfItsBlockAsBruteForceFindsIt) {
  SplitMix64 rng(5);
  std::vector<Eigen::Vector3d> pts;
  for (int k = 0; k < 3000; ++k) {
    const double x = rng.uniform() * 6.0, y = rng.uniform() * 4.0;
    if (x > 2.0 && x < 3.5) continue;  // an empty band, wider than a block
    pts.emplace_back(x, y, 0.01 * std::floor(rng.uniform() * 50.0));
  }
  const auto map = PointCloudMap::fromPoints(pts);
  const FloorGrid floor(map.local(), 0.5);
  const float cell = 0.25f, inverse = 1.0f / cell;
  const Eigen::Vector2f lower = map.local().lower();
  const auto cellOf = [&](float v, float origin) { return static_cast<std::int64_t>((v - origin) * inverse); };
  const std::int64_t nx = cellOf(map.local().upper().x(), lower.x()) + 1;
  const std::int64_t ny = cellOf(map.local().upper().y(), lower.y()) + 1;
  std::size_t finite = 0;
  for (std::int64_t iy = 0; iy < ny; ++iy) {
    for (std::int64_t ix = 0; ix < nx; ++ix) {
      std::vector<float> block;
      for (const Eigen::Vector3f& p : map.local().points())
        if (std::abs(cellOf(p.x(), lower.x()) - ix) <= 2 && std::abs(cellOf(p.y(), lower.y()) - iy) <= 2)
          block.push_back(p.z());
      std::sort(block.begin(), block.end());
      const float want = block.size() >= 5 ? block[4] : std::numeric_limits<float>::infinity();
      const float x = lower.x() + (static_cast<float>(ix) + 0.5f) * cell;
      const float y = lower.y() + (static_cast<float>(iy) + 0.5f) * cell;
      ASSERT_EQ(floor.lowestNear(x, y), want) << "cell (" << ix << ", " << iy << ")";
      finite += std::isfinite(want);
    }
  }
  EXPECT_GT(finite, 100u);
  EXPECT_LT(finite, static_cast<std::size_t>(nx * ny)) << "the empty band has blocks without a floor";
}

TEST(FloorGrid, BadWindowAndEmptyMap) {
  const auto map = PointCloudMap::fromPoints({{0, 0, 0}});
  EXPECT_THROW(FloorGrid(map.local(), 0.0), InputError);
  EXPECT_THROW(FloorGrid(map.local(), -1.0), InputError);
  EXPECT_THROW(FloorGrid(map.local(), std::nan("")), InputError);
  const FloorGrid empty(GridIndex2D{}, 0.5);
  EXPECT_EQ(empty.lowestNear(0.0f, 0.0f), std::numeric_limits<float>::infinity());
}

}  // namespace
}  // namespace pe_rrtstar
