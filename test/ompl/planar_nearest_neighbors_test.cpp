#include "pe_rrtstar/ompl/planar_nearest_neighbors.h"

#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <ompl/datastructures/NearestNeighborsLinear.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

namespace pe_rrtstar {
namespace {

using ompl_layer::PlanarNearestNeighbors;

struct Item {
  Eigen::Vector2d p;
};

double distance(const Item* a, const Item* b) { return (a->p - b->p).norm(); }

PlanarNearestNeighbors<const Item*> makeGrid() {
  return PlanarNearestNeighbors<const Item*>([](const Item* const& i) { return i->p; });
}

// The distances of a result, which must equal brute force's (the order of ties is free).
std::vector<double> distancesTo(const Item* q, const std::vector<const Item*>& found) {
  std::vector<double> d;
  for (const Item* f : found) d.push_back(distance(q, f));
  return d;
}

// Random items in a box, some clustered and some on a line, so cells are uneven.
std::vector<std::unique_ptr<Item>> randomItems(std::size_t n, std::uint64_t seed) {
  SplitMix64 rng(seed);
  std::vector<std::unique_ptr<Item>> items;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector2d p(rng.uniform() * 30.0 - 15.0, rng.uniform() * 20.0 - 3.0);
    if (i % 5 == 0) p = Eigen::Vector2d(2.0, 1.0) + 0.01 * Eigen::Vector2d(rng.uniform(), rng.uniform());
    if (i % 7 == 0) p = Eigen::Vector2d(rng.uniform() * 8.0, -1.0);
    items.push_back(std::make_unique<Item>(Item{p}));
  }
  return items;
}

// Every query agrees with brute force while elements are added and removed.
TEST(PlanarNearestNeighbors, AgreesWithBruteForceUnderAddAndRemove) {
  const auto items = randomItems(3000, 7);
  auto grid = makeGrid();
  ompl::NearestNeighborsLinear<const Item*> linear;
  linear.setDistanceFunction(distance);
  SplitMix64 rng(11);
  std::size_t checked = 0;
  for (std::size_t i = 0; i < items.size(); ++i) {
    grid.add(items[i].get());
    linear.add(items[i].get());
    if (i % 3 == 2) {  // remove an earlier element now and then
      const Item* gone = items[rng.below(static_cast<std::uint32_t>(i))].get();
      ASSERT_EQ(grid.remove(gone), linear.remove(gone));
    }
    ASSERT_EQ(grid.size(), linear.size());
    if (i % 37 != 0) continue;
    // Queries inside, at the edge of and far outside the elements' box.
    for (const Eigen::Vector2d& at : {Eigen::Vector2d(rng.uniform() * 30.0 - 15.0, rng.uniform() * 20.0 - 3.0),
                                      Eigen::Vector2d(2.0, 1.0), Eigen::Vector2d(400.0, -250.0)}) {
      const Item q{at};
      for (std::size_t k : {std::size_t{1}, std::size_t{7}, std::size_t{40}, std::size_t{350}}) {  // 350: RRT*'s k
        std::vector<const Item*> got, want;
        grid.nearestK(&q, k, got);
        linear.nearestK(&q, k, want);
        ASSERT_EQ(distancesTo(&q, got), distancesTo(&q, want)) << "k " << k << " at " << at.transpose();
      }
      const double r = rng.uniform() * 3.0;
      std::vector<const Item*> got, want;
      grid.nearestR(&q, r, got);
      linear.nearestR(&q, r, want);
      ASSERT_EQ(distancesTo(&q, got), distancesTo(&q, want)) << "r " << r << " at " << at.transpose();
      EXPECT_EQ(distance(&q, grid.nearest(&q)), distance(&q, linear.nearest(&q)));
      ++checked;
    }
  }
  EXPECT_GT(checked, 200u);
  std::vector<const Item*> all_grid, all_linear;
  grid.list(all_grid);
  linear.list(all_linear);
  std::sort(all_grid.begin(), all_grid.end());
  std::sort(all_linear.begin(), all_linear.end());
  EXPECT_EQ(all_grid, all_linear);
}

TEST(PlanarNearestNeighbors, EmptyAndDegenerateCases) {
  auto grid = makeGrid();
  const Item a{{1.0, 1.0}}, b{{1.0, 1.0}}, c{{1.0, 1.0 + 1e-9}};
  std::vector<const Item*> out{&a};
  grid.nearestK(&a, 3, out);
  EXPECT_TRUE(out.empty());
  EXPECT_THROW(grid.nearest(&a), ompl::Exception);
  EXPECT_FALSE(grid.remove(&a));
  // Coincident and nearly coincident elements: one cell, all found.
  grid.add(&a);
  grid.add(&b);
  grid.add(&c);
  grid.nearestK(&a, 10, out);
  EXPECT_EQ(out.size(), 3u);
  grid.nearestR(&a, 0.0, out);
  EXPECT_EQ(out.size(), 2u);
  grid.nearestK(&a, 0, out);
  EXPECT_TRUE(out.empty());
  // A query that is not finite finds nothing; an element that is not finite is refused.
  const Item nan_item{{std::numeric_limits<double>::quiet_NaN(), 0.0}};
  grid.nearestK(&nan_item, 2, out);
  EXPECT_TRUE(out.empty());
  EXPECT_THROW(grid.nearest(&nan_item), ompl::Exception);
  EXPECT_THROW(grid.add(&nan_item), ompl::Exception);
  EXPECT_EQ(grid.size(), 3u);
  EXPECT_TRUE(grid.remove(&b));
  EXPECT_FALSE(grid.remove(&b));
  grid.clear();
  EXPECT_EQ(grid.size(), 0u);
  grid.list(out);
  EXPECT_TRUE(out.empty());
}

}  // namespace
}  // namespace pe_rrtstar
