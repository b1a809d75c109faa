#include "pe_rrtstar/map/return_shape.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

namespace pe_rrtstar {
namespace {

constexpr double kCell = 0.02;  // the map's grid, metres

// Flat ground z = 0 with one return at the centre of every 2 cm column over 3 m × 3 m, and
// a stone: the columns within 0.2 m of (0.61, 0.61) raised to 0.2 m (still one a column).
std::vector<Eigen::Vector3d> groundWithStone() {
  std::vector<Eigen::Vector3d> pts = test::tiltedPlane(0.01, 0.01, 1.5, kCell, 0.0, 0.0, 0.0);
  for (auto& p : pts)
    if (std::hypot(p.x() - 0.61, p.y() - 0.61) <= 0.2) p.z() = 0.2;
  return pts;
}

// Grass over the ground's columns at x < 0: two more returns a column at 0.1–0.18 m.
std::vector<Eigen::Vector3d> withGrass(std::vector<Eigen::Vector3d> pts) {
  const std::size_t ground = pts.size();
  for (std::size_t i = 0; i < ground; ++i) {
    const Eigen::Vector3d p = pts[i];
    if (p.x() >= 0.0) continue;
    const double phase = std::fmod(13.0 * p.x() + 7.0 * p.y() + 10.0, 1.0);
    pts.emplace_back(p.x(), p.y(), 0.1 + 0.08 * phase);
    pts.emplace_back(p.x(), p.y(), 0.1 + 0.08 * (1.0 - phase));
  }
  return pts;
}

// The local index of the map's point nearest to input-frame (x, y, z).
std::size_t nearest(const PointCloudMap& map, const Eigen::Vector3d& p) {
  const Eigen::Vector3f q = map.toLocal(p);
  std::size_t best = 0;
  float best_d = std::numeric_limits<float>::infinity();
  for (std::size_t i = 0; i < map.size(); ++i) {
    const float d = (map.local().points()[i] - q).squaredNorm();
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

std::shared_ptr<const PointCloudMap> mapOf(const std::vector<Eigen::Vector3d>& pts) {
  return std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(pts));
}

TEST(ReturnShape, AStoneIsOneSolidLayerAndItsEdgeIsNotSolid) {
  const auto map = mapOf(groundWithStone());
  const ReturnShape shape(map, kCell);
  const std::size_t top = nearest(*map, {0.61, 0.61, 0.2});
  EXPECT_TRUE(shape.singleLayer(top));
  EXPECT_TRUE(shape.solid(top)) << "the ground lies 0.2 m from the cap's centre";
  const std::size_t edge = nearest(*map, {0.79, 0.61, 0.2});
  EXPECT_FALSE(shape.solid(edge)) << "the ground 0.2 m below lies within 0.1 m";
  const std::size_t ground = nearest(*map, {-0.59, -0.59, 0.0});
  EXPECT_TRUE(shape.singleLayer(ground));
  EXPECT_TRUE(shape.solid(ground));
}

TEST(ReturnShape, GrassOfThreeReturnsAColumnIsNoSingleLayer) {
  const auto map = mapOf(withGrass(groundWithStone()));
  const ReturnShape shape(map, kCell);
  const std::size_t blade = nearest(*map, {-0.59, -0.59, 0.14});
  EXPECT_FALSE(shape.singleLayer(blade));
  const auto& index = map->local();
  const Eigen::Vector3f& b = index.points()[blade];
  EXPECT_FALSE(shape.singleLayerCell(index.cellOf(b.x(), b.y())));
  EXPECT_TRUE(shape.singleLayer(nearest(*map, {0.61, 0.61, 0.2}))) << "the stone beside the grass";
}

TEST(ReturnShape, AStrayReturnCoversNoLayer) {
  std::vector<Eigen::Vector3d> pts = test::tiltedPlane(0.01, 0.01, 1.0, kCell, 0.0, 0.0, 0.0);
  pts.emplace_back(0.31, 0.31, 0.2);
  const auto map = mapOf(pts);
  const ReturnShape shape(map, kCell);
  const std::size_t stray = nearest(*map, {0.31, 0.31, 0.2});
  EXPECT_FALSE(shape.singleLayer(stray));
  EXPECT_FALSE(shape.solid(stray));
}

TEST(ReturnShape, AMapSparserThanItsResolutionHasNoLayer) {
  // The rule counts columns of map_resolution: returns 4 cm apart cover a quarter of them.
  const auto map = mapOf(test::tiltedPlane(0.01, 0.01, 1.0, 2.0 * kCell, 0.0, 0.0, 0.0));
  EXPECT_FALSE(ReturnShape(map, kCell).singleLayer(nearest(*map, {0.01, 0.01, 0.0})));
  EXPECT_TRUE(ReturnShape(map, 2.0 * kCell).singleLayer(nearest(*map, {0.01, 0.01, 0.0})));
}

// A voxel grid laid out in another frame, shifted against the input frame's: the grid
// follows the returns (their centroids cluster at one phase of the columns), so that a
// lattice at the columns' corners, whose float coordinates would straddle two columns, is
// read as the surface it is.
TEST(ReturnShape, TheGridFollowsReturnsShiftedAgainstTheInputFrame) {
  for (const Eigen::Vector2d& shift : {Eigen::Vector2d(0.007, -0.004), Eigen::Vector2d(-0.01, -0.01)}) {
    std::vector<Eigen::Vector3d> pts = groundWithStone();
    for (auto& p : pts) p.head<2>() += shift;
    const auto map = mapOf(pts);
    const ReturnShape shape(map, kCell);
    // The same grid: the offset is known up to whole columns.
    const Eigen::Vector2d d = (shape.gridOffset() - shift) / kCell;
    EXPECT_NEAR(d.x(), std::round(d.x()), 1e-3) << shape.gridOffset().transpose();
    EXPECT_NEAR(d.y(), std::round(d.y()), 1e-3) << shape.gridOffset().transpose();
    EXPECT_GT(shape.columnOccupancy(), 0.99);
    EXPECT_TRUE(shape.singleLayer(nearest(*map, {0.61 + shift.x(), 0.61 + shift.y(), 0.2})));
  }
}

// Returns anywhere in their columns (a map resampled at random): the input frame's grid.
TEST(ReturnShape, ReturnsSpreadOverTheirColumnsKeepTheInputFramesGrid) {
  SplitMix64 random(7);
  std::vector<Eigen::Vector3d> pts;
  for (int i = -50; i < 50; ++i)
    for (int j = -50; j < 50; ++j)
      pts.emplace_back((i + random.uniform()) * kCell, (j + random.uniform()) * kCell, 0.0);
  const auto map = mapOf(pts);
  const ReturnShape shape(map, kCell);
  EXPECT_EQ(shape.gridOffset(), Eigen::Vector2d::Zero());
  EXPECT_GT(shape.columnOccupancy(), 0.99);
  EXPECT_TRUE(shape.singleLayer(nearest(*map, {0.01, 0.01, 0.0})));
}

// A grid a twentieth of the returns' spacing: more tiles than index cells (each cell then
// reads its own window), nearly every column empty, no layer.
TEST(ReturnShape, AGridFarFinerThanTheMapReadsNoLayer) {
  const auto map = mapOf(groundWithStone());
  const ReturnShape shape(map, 0.001);
  EXPECT_LT(shape.columnOccupancy(), 0.05);
  EXPECT_FALSE(shape.singleLayer(nearest(*map, {0.61, 0.61, 0.2})));
  EXPECT_FALSE(shape.singleLayer(nearest(*map, {-0.59, -0.59, 0.0})));
}

TEST(ReturnShape, TwoThreadsAskingFindWhatOneFinds) {
  const auto map = mapOf(withGrass(groundWithStone()));
  const ReturnShape alone(map, kCell);
  std::vector<char> layer(map->size()), solid(map->size());
  for (std::size_t i = 0; i < map->size(); ++i) layer[i] = alone.singleLayer(i), solid[i] = alone.solid(i);
  const ReturnShape shared(map, kCell);
  std::vector<char> a_layer(map->size()), b_layer(map->size()), a_solid(map->size()), b_solid(map->size());
  const auto ask = [&](std::vector<char>& l, std::vector<char>& s, bool backwards) {
    for (std::size_t k = 0; k < map->size(); ++k) {
      const std::size_t i = backwards ? map->size() - 1 - k : k;
      l[i] = shared.singleLayer(i), s[i] = shared.solid(i);
    }
  };
  std::thread a(ask, std::ref(a_layer), std::ref(a_solid), false), b(ask, std::ref(b_layer), std::ref(b_solid), true);
  a.join();
  b.join();
  EXPECT_EQ(a_layer, layer);
  EXPECT_EQ(b_layer, layer);
  EXPECT_EQ(a_solid, solid);
  EXPECT_EQ(b_solid, solid);
}

TEST(ReturnShape, BadArgumentsAreRejectedByName) {
  const auto map = mapOf(groundWithStone());
  for (const double bad : {0.0, -0.02, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    try {
      const ReturnShape shape(map, bad);
      ADD_FAILURE() << "accepted map_resolution " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("map_resolution"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(ReturnShape(nullptr, kCell), InputError);
  try {
    const ReturnShape shape(map, 1e-13);  // 3e13 columns across the map
    ADD_FAILURE() << "accepted map_resolution 1e-13 m";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("too small for a map"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pe_rrtstar
