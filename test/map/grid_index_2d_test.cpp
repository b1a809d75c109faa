#include "pe_rrtstar/map/grid_index_2d.h"

#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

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

// A query disc (x, y, r) around and beyond randomPoints(…, 10, …)'s 10 m × 5 m.
std::tuple<float, float, float> randomDisc(SplitMix64& rng) {
  const float x = static_cast<float>(rng.uniform() * 12.0 - 1.0);
  const float y = static_cast<float>(rng.uniform() * 7.0 - 1.0);
  const float r = static_cast<float>(rng.uniform() * 0.8);
  return {x, y, r};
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
      float x, y, r;
      std::tie(x, y, r) = randomDisc(rng);
      std::vector<Eigen::Vector3f> got;
      index.radiusQuery(x, y, r, got);
      auto want = bruteForce(pts, x, y, r);
      sortPoints(got);
      sortPoints(want);
      ASSERT_EQ(got, want) << "cell " << cell << " query (" << x << ", " << y << ", " << r << ")";
    }
  }
}

// forEachInRadiusAbove: a floor of -infinity is forEachInRadius (same points, same
// order); a floor that bounds a tilted plane from below over each cell's box never loses
// a point above the plane, and touches fewer points than the disc holds.
TEST(GridIndex2D, QueryAboveACellFloorIsConservative) {
  const auto pts = randomPoints(20000, 10.0f, 11);
  for (double cell : {0.0, 0.05, 0.3}) {
    const GridIndex2D index(pts, cell);
    SplitMix64 rng(5);
    std::size_t touched = 0, in_discs = 0;
    for (int q = 0; q < 200; ++q) {
      float x, y, r;
      std::tie(x, y, r) = randomDisc(rng);
      const double z_cut = rng.uniform(), slope = rng.uniform() - 0.5;
      // The plane z = z_cut + slope (px − x); its lowest height over a box is at a corner.
      const auto plane = [&](double px) { return z_cut + slope * (px - x); };
      std::vector<Eigen::Vector3f> all, kept;
      index.radiusQuery(x, y, r, all);
      index.forEachInRadiusAbove(x, y, r,
                                 [](const Eigen::Vector2d&, const Eigen::Vector2d&) {
                                   return -std::numeric_limits<double>::infinity();
                                 },
                                 [&kept](const Eigen::Vector3f& p) { kept.push_back(p); });
      ASSERT_EQ(kept, all);
      kept.clear();
      index.forEachInRadiusAbove(
          x, y, r,
          [&](const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
            return std::min(plane(std::max(lo.x(), -1e6)), plane(std::min(hi.x(), 1e6)));
          },
          [&](const Eigen::Vector3f& p) {
            ++touched;
            if (p.z() > plane(p.x())) kept.push_back(p);
          });
      in_discs += all.size();
      std::vector<Eigen::Vector3f> want;
      for (const auto& p : bruteForce(pts, x, y, r))
        if (p.z() > plane(p.x())) want.push_back(p);
      sortPoints(kept);
      sortPoints(want);
      ASSERT_EQ(kept, want) << "cell " << cell << " query (" << x << ", " << y << ", " << r << ")";
    }
    EXPECT_LT(touched, in_discs) << "cell " << cell;
  }
}

// 12 columns (trunks) 0.1 m across on the slope z = slope·x of a 10 m × 5 m field,
// `per_column` points each, up to `height` above the ground.
void addColumns(std::vector<Eigen::Vector3f>& pts, SplitMix64& rng, double slope, int per_column, double height) {
  for (int t = 0; t < 12; ++t) {
    const double cx = rng.uniform() * 10.0, cy = rng.uniform() * 5.0;
    for (int k = 0; k < per_column; ++k) {
      const double px = cx + 0.1 * (rng.uniform() - 0.5), py = cy + 0.1 * (rng.uniform() - 0.5);
      pts.emplace_back(static_cast<float>(px), static_cast<float>(py), static_cast<float>(slope * px + height * rng.uniform()));
    }
  }
}

// A query disc over that field and 0.5 m beyond it, 0.2–1.7 m in radius.
std::tuple<float, float, float> fieldDisc(SplitMix64& rng) {
  const float x = static_cast<float>(rng.uniform() * 11.0 - 0.5), y = static_cast<float>(rng.uniform() * 6.0 - 0.5);
  const float r = static_cast<float>(0.2 + rng.uniform() * 1.5);
  return {x, y, r};
}

// For each of three cell sizes, body(index, x, y, r) on 300 field discs, then done(cell).
template <class Body, class Done>
void overFieldDiscs(const std::vector<Eigen::Vector3f>& pts, SplitMix64& rng, Body&& body, Done&& done) {
  for (double cell : {0.0, 0.03, 0.1}) {
    const GridIndex2D index(pts, cell);
    for (int q = 0; q < 300; ++q) {
      const auto [x, y, r] = fieldDisc(rng);
      body(index, x, y, r);
    }
    done(cell);
  }
}

// A sloped ground of grass below a height, a few blades above it, and a few tall columns
// (trunks) standing on it: a floor h above the slope passes over the grass, yet the points
// above it are brute force's, in forEachInRadius's order.
TEST(GridIndex2D, QueryAboveASlopeFindsTheColumnsInTheIndexOrder) {
  SplitMix64 rng(21);
  const double slope = 0.25, grass = 0.2, h = 0.3;
  const auto ground = [&](double px) { return slope * px; };
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 40000; ++i) {
    const double px = rng.uniform() * 10.0, py = rng.uniform() * 5.0;
    // One blade in a hundred just above h: a block floor too high would lose it.
    const double top = i % 100 == 0 ? h + 0.05 * rng.uniform() : grass * rng.uniform();
    pts.emplace_back(static_cast<float>(px), static_cast<float>(py), static_cast<float>(ground(px) + top));
  }
  addColumns(pts, rng, slope, 60, 1.5);
  // Floor over a box: the slope's lowest height in it plus h (the box's x ends clamped).
  const auto floor = [&](const Eigen::Vector2d& lo, const Eigen::Vector2d&) { return ground(std::max(lo.x(), -1e6)) + h; };
  const auto above = [&](const Eigen::Vector3f& p) { return p.z() > ground(p.x()) + h; };
  std::size_t found = 0, touched = 0, in_discs = 0;
  overFieldDiscs(
      pts, rng,
      [&](const GridIndex2D& index, float x, float y, float r) {
        std::vector<Eigen::Vector3f> want, got;
        index.forEachInRadius(x, y, r, [&](const Eigen::Vector3f& p) {
          ++in_discs;
          if (above(p)) want.push_back(p);
        });
        index.forEachInRadiusAbove(x, y, r, floor, [&](const Eigen::Vector3f& p) {
          ++touched;
          if (above(p)) got.push_back(p);
        });
        ASSERT_EQ(got, want) << "cell " << index.cellSize() << " query (" << x << ", " << y << ", " << r << ")";
        std::size_t brute = 0;
        for (const auto& p : bruteForce(pts, x, y, r)) brute += above(p);
        ASSERT_EQ(want.size(), brute);
        found += want.size();
      },
      [&](double cell) {
        EXPECT_GT(found, 0u) << "cell " << cell;
        EXPECT_LT(touched * 10, in_discs) << "cell " << cell << ": the grass is passed over";
        found = touched = in_discs = 0;
      });
}

// forEachInRadiusNearPlane: on a sloped field of grass with columns standing on it, the
// points whose height above a tilted plane lies in a band (through the query's centre, as
// the body check's S-Plane) are brute force's, in forEachInRadius's order, while the grass
// below the band and the columns' tops above it are passed over; a plane with n.z <= 0
// keeps the whole disc.
TEST(GridIndex2D, QueryNearAPlaneFindsTheBandInTheIndexOrder) {
  SplitMix64 rng(23);
  std::vector<Eigen::Vector3f> pts;
  const double slope = 0.25;
  for (int i = 0; i < 40000; ++i) {
    const double px = rng.uniform() * 10.0, py = rng.uniform() * 5.0;
    pts.emplace_back(static_cast<float>(px), static_cast<float>(py), static_cast<float>(slope * px + 0.2 * rng.uniform()));
  }
  addColumns(pts, rng, slope, 200, 3.0);
  std::size_t found = 0, touched = 0, in_discs = 0;
  overFieldDiscs(
      pts, rng,
      [&](const GridIndex2D& index, float x, float y, float r) {
        // A plane near the ground's, tilted a little either way, through the ground at (x, y).
        const Eigen::Vector3d n =
            Eigen::Vector3d(-slope + 0.1 * (rng.uniform() - 0.5), 0.1 * (rng.uniform() - 0.5), 1.0).normalized();
        const Eigen::Vector3d c(x, y, slope * x);
        const double lowest = 0.3, highest = 0.8;
        const auto height = [&](const Eigen::Vector3f& p) { return n.dot(p.cast<double>() - c); };
        const auto in_band = [&](const Eigen::Vector3f& p) { return height(p) >= lowest && height(p) < highest; };
        std::vector<Eigen::Vector3f> want, got;
        index.forEachInRadius(x, y, r, [&](const Eigen::Vector3f& p) {
          ++in_discs;
          if (in_band(p)) want.push_back(p);
        });
        index.forEachInRadiusNearPlane(x, y, r, c, n, lowest, highest, [&](const Eigen::Vector3f& p) {
          ++touched;
          if (in_band(p)) got.push_back(p);
        });
        ASSERT_EQ(got, want) << "cell " << index.cellSize() << " query (" << x << ", " << y << ", " << r << ")";
        found += want.size();
      },
      [&](double cell) {
        EXPECT_GT(found, 0u) << "cell " << cell;
        EXPECT_LT(touched * 5, in_discs) << "cell " << cell << ": the grass and the tops are passed over";
        found = touched = in_discs = 0;
      });
  const GridIndex2D index(pts, 0.1);
  std::size_t all = 0, kept = 0;
  index.forEachInRadius(5.0f, 2.5f, 1.0f, [&](const Eigen::Vector3f&) { ++all; });
  index.forEachInRadiusNearPlane(5.0f, 2.5f, 1.0f, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 0.3, 0.8,
                                 [&](const Eigen::Vector3f&) { ++kept; });
  EXPECT_EQ(kept, all);
}

// forEachInRadiusNearPlaneByCell: each cell's band starts at its own height, and cellOf,
// cellBegin and cellEnd name the cells the points were sorted into. Odd cells (by index)
// take the band from 0.1 m, even ones from 0.3 m: the points found are brute force's, and
// on a level plane none below its cell's floor is visited.
TEST(GridIndex2D, QueryNearAPlaneTakesEachCellsOwnFloor) {
  SplitMix64 rng(29);
  std::vector<Eigen::Vector3f> pts;
  for (int i = 0; i < 20000; ++i)
    pts.emplace_back(static_cast<float>(rng.uniform() * 4.0), static_cast<float>(rng.uniform() * 4.0),
                     static_cast<float>(0.5 * rng.uniform()));
  const GridIndex2D index(pts, 0.1);
  std::size_t points_in_cells = 0;
  for (std::size_t c = 0; c < index.cellCount(); ++c)
    for (const Eigen::Vector3f* p = index.cellBegin(c); p != index.cellEnd(c); ++p, ++points_in_cells)
      ASSERT_EQ(index.cellOf(p->x(), p->y()), c);
  EXPECT_EQ(points_in_cells, pts.size());
  const auto lowest = [](std::size_t cell) { return cell % 2 == 1 ? 0.1 : 0.3; };
  const Eigen::Vector3d c(2.0, 2.0, 0.0), n = Eigen::Vector3d::UnitZ();
  for (int q = 0; q < 50; ++q) {
    const float x = static_cast<float>(0.5 + 3.0 * rng.uniform()), y = static_cast<float>(0.5 + 3.0 * rng.uniform());
    std::vector<Eigen::Vector3f> want, got;
    index.forEachInRadius(x, y, 0.4f, [&](const Eigen::Vector3f& p) {
      if (p.z() >= lowest(index.cellOf(p.x(), p.y())) && p.z() < 0.45) want.push_back(p);
    });
    std::size_t below = 0;  // visited under its cell's floor: on a level plane, none
    index.forEachInRadiusNearPlaneByCell(x, y, 0.4f, c, n, 0.1, lowest, 0.45, [&](const Eigen::Vector3f& p) {
      below += p.z() < lowest(index.cellOf(p.x(), p.y())) - 1e-6;
      if (p.z() >= lowest(index.cellOf(p.x(), p.y())) && p.z() < 0.45) got.push_back(p);
    });
    EXPECT_EQ(below, 0u);
    ASSERT_EQ(got, want) << "query (" << x << ", " << y << ")";
    EXPECT_FALSE(want.empty());
  }
}

TEST(GridIndex2D, PointsOfACellAreHighestFirst) {
  const auto pts = randomPoints(5000, 3.0f, 2);
  const GridIndex2D index(pts, 0.3);
  std::size_t descents = 0;
  for (std::size_t i = 0; i + 1 < index.size(); ++i) {
    const auto& a = index.points()[i];
    const auto& b = index.points()[i + 1];
    // Within a cell z never rises; where it rises, a new cell begins.
    if (b.z() > a.z()) {
      const auto cellOf = [&](const Eigen::Vector3f& p) {
        return std::make_pair(std::floor((p.x() - index.lower().x()) / 0.3), std::floor((p.y() - index.lower().y()) / 0.3));
      };
      EXPECT_NE(cellOf(a), cellOf(b)) << "at " << i;
    } else {
      ++descents;
    }
  }
  EXPECT_GT(descents, index.size() / 2);
}

// Points with a NaN height (the map drops them; a direct user may not) sort last in their
// cell: a floor of -infinity still visits every point, and a finite floor finds the same
// points above it as brute force.
TEST(GridIndex2D, NanHeightsDoNotBreakTheCellOrder) {
  auto pts = randomPoints(4000, 2.0f, 9);
  for (std::size_t i = 0; i < pts.size(); i += 3) pts[i].z() = std::numeric_limits<float>::quiet_NaN();
  const GridIndex2D index(pts, 0.2);
  std::size_t all = 0, kept = 0;
  index.forEachInRadius(1.0f, 0.5f, 0.7f, [&](const Eigen::Vector3f&) { ++all; });
  index.forEachInRadiusAbove(
      1.0f, 0.5f, 0.7f, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return -std::numeric_limits<double>::infinity(); },
      [&](const Eigen::Vector3f&) { ++kept; });
  EXPECT_EQ(kept, all);
  std::vector<Eigen::Vector3f> above, want;
  index.forEachInRadiusAbove(1.0f, 0.5f, 0.7f, [](const Eigen::Vector2d&, const Eigen::Vector2d&) { return 0.5; },
                             [&](const Eigen::Vector3f& p) {
                               if (p.z() >= 0.5f) above.push_back(p);
                             });
  for (const auto& p : bruteForce(pts, 1.0f, 0.5f, 0.7f))
    if (p.z() >= 0.5f) want.push_back(p);
  sortPoints(above);
  sortPoints(want);
  EXPECT_EQ(above, want);
  EXPECT_FALSE(want.empty());
}

// forEachRowSpan: each span is a contiguous run of the index's points, in its order, one
// per grid row, none repeated; together they hold every point within r, and only points
// whose cell overlaps the query's square (so within r plus one cell's diagonal).
TEST(GridIndex2D, RowSpansCoverTheDiscInIndexOrder) {
  const auto pts = randomPoints(20000, 10.0f, 13);
  for (double cell : {0.0, 0.05, 0.3}) {
    const GridIndex2D index(pts, cell);
    const Eigen::Vector3f* const first = index.points().data();
    const float slack = static_cast<float>(std::sqrt(2.0) * index.cellSize()) + 1e-4f;
    SplitMix64 rng(17);
    for (int q = 0; q < 200; ++q) {
      float x, y, r;
      std::tie(x, y, r) = randomDisc(rng);
      std::vector<Eigen::Vector3f> in_disc;
      const Eigen::Vector3f* previous_end = first;
      index.forEachRowSpan(x, y, r, [&](const Eigen::Vector3f* begin, const Eigen::Vector3f* end) {
        ASSERT_LE(previous_end, begin) << "spans out of the index's order";
        ASSERT_LE(begin, end);
        ASSERT_LE(end, first + index.size());
        previous_end = end;
        for (const Eigen::Vector3f* p = begin; p != end; ++p) {
          const float dx = p->x() - x, dy = p->y() - y;
          EXPECT_LE(std::max(std::abs(dx), std::abs(dy)), r + slack) << "a point of a cell outside the square";
          if (dx * dx + dy * dy <= r * r) in_disc.push_back(*p);
        }
      });
      auto want = bruteForce(pts, x, y, r);
      sortPoints(in_disc);
      sortPoints(want);
      ASSERT_EQ(in_disc, want) << "cell " << cell << " query (" << x << ", " << y << ", " << r << ")";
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
  int spans = 0;
  const auto count = [&spans](const Eigen::Vector3f*, const Eigen::Vector3f*) { ++spans; };
  index.forEachRowSpan(NAN, 1.0f, 1.0f, count);
  index.forEachRowSpan(1.0f, INFINITY, 1.0f, count);
  index.forEachRowSpan(1.0f, 1.0f, -1.0f, count);
  index.forEachRowSpan(1.0f, 1.0f, NAN, count);
  index.forEachRowSpan(1e30f, -1e30f, 1.0f, count);
  EXPECT_EQ(spans, 0);
}

// Points 0.1 m apart, between the 0.2 m cells' edges: four a cell, 100 per m². A hole
// (cells without points) does not dilute the median; a denser patch in few cells does not
// move it.
TEST(GridIndex2D, MedianOccupiedDensityIsThatOfTheTypicalCellWithPoints) {
  std::vector<Eigen::Vector3f> pts = {{0.0f, 0.0f, 0.0f}};  // the grid's corner: cells from (0, 0)
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 20; ++j)
      if (!(i >= 10 && i < 20)) pts.emplace_back(0.1f * i + 0.05f, 0.1f * j + 0.05f, 0.0f);  // a 1 m hole
  for (int k = 0; k < 64; ++k) pts.emplace_back(0.01f * (k % 8) + 0.41f, 0.01f * (k / 8) + 0.41f, 1.0f);
  const GridIndex2D index(pts, 0.2);
  EXPECT_NEAR(index.medianOccupiedDensity(), 100.0, 1e-9);
  EXPECT_EQ(GridIndex2D().medianOccupiedDensity(), 0.0);
}

// Every cell's box holds its points; an inner cell's is the cell's own square (and the
// margin), the border cells' reach outwards.
TEST(GridIndex2D, CellBoxesHoldTheirPoints) {
  const auto pts = randomPoints(5000, 10.0f, 4);
  const GridIndex2D index(pts, 0.3);
  int inner = 0;
  for (std::size_t c = 0; c < index.cellCount(); ++c) {
    const auto [lower, upper] = index.cellBox(c);
    for (const Eigen::Vector3f* p = index.cellBegin(c); p != index.cellEnd(c); ++p) {
      ASSERT_GE(p->x(), lower.x());
      ASSERT_LE(p->x(), upper.x());
      ASSERT_GE(p->y(), lower.y());
      ASSERT_LE(p->y(), upper.y());
      ASSERT_EQ(index.cellOf(p->x(), p->y()), c);
    }
    if (lower.minCoeff() > -1e29 && upper.maxCoeff() < 1e29) {
      ++inner;
      EXPECT_NEAR(upper.x() - lower.x(), 0.3, 3e-3);
      EXPECT_NEAR(upper.y() - lower.y(), 0.3, 3e-3);
    }
  }
  EXPECT_GT(inner, 400);
  const auto [lower, upper] = index.cellBox(0);
  EXPECT_EQ(lower.x(), -1e30);
  EXPECT_EQ(lower.y(), -1e30);
  EXPECT_LT(upper.x(), 1.0);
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
