#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/plane/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <thread>
#include <utility>
#include <vector>

namespace pe_rrtstar {
namespace {

// The plane z = 0.3 x − 0.2 y + 1, exactly, with a τ and an obstacle flag that vary with
// the location, so that a test can tell which location an estimate was made at. It
// records every location it is asked about.
class TiltedPlane : public TerrainEstimator {
 public:
  static double height(double x, double y) { return 0.3 * x - 0.2 * y + 1.0; }

  TerrainEstimate estimate(double x, double y) const override {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      asked_.insert({x, y});
    }
    TerrainEstimate e;
    e.x = x;
    e.y = y;
    if (!std::isfinite(x) || !std::isfinite(y)) return e;  // no surface
    e.has_surface = true;
    e.support.z = height(x, y);
    const RollPitch rp = rollPitchFromGradient(Eigen::Vector2d(0.3, -0.2));
    e.support.roll = rp.roll;
    e.support.pitch = rp.pitch;
    e.traversability = 0.5 + 0.01 * std::sin(x) * std::cos(y);
    e.obstacle = std::sin(7.0 * x) > 0.9;
    return e;
  }
  std::set<std::pair<double, double>> asked() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return asked_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::set<std::pair<double, double>> asked_;
};

TEST(LatticeTerrainEstimator, AnswersWithTheNodesEstimateMovedAlongItsPlane) {
  const auto plane = std::make_shared<TiltedPlane>();
  const double side = LatticeTerrainEstimator::sideForResolution(0.15);
  EXPECT_DOUBLE_EQ(side, 0.15 * std::sqrt(2.0));  // cells' corners 0.15 m from their node
  const LatticeTerrainEstimator lattice(plane, side);
  SplitMix64 rng(3);
  for (int i = 0; i < 500; ++i) {
    const double x = 40.0 * rng.uniform() - 20.0, y = 40.0 * rng.uniform() - 20.0;
    const Eigen::Vector2d node = lattice.nodeOf(x, y);
    ASSERT_LE(std::abs(node.x() - x), 0.5 * side + 1e-12);
    ASSERT_LE(std::abs(node.y() - y), 0.5 * side + 1e-12);
    const TerrainEstimate at_node = plane->estimate(node.x(), node.y());
    const TerrainEstimate e = lattice.estimate(x, y);
    EXPECT_EQ(e.x, x);
    EXPECT_EQ(e.y, y);
    EXPECT_TRUE(e.has_surface);
    // The node's judgement, its plane's height at the query: on a plane, the truth.
    EXPECT_EQ(e.traversability, at_node.traversability);
    EXPECT_EQ(e.obstacle, at_node.obstacle);
    EXPECT_EQ(e.support.roll, at_node.support.roll);
    EXPECT_EQ(e.support.pitch, at_node.support.pitch);
    EXPECT_NEAR(e.support.z, TiltedPlane::height(x, y), 1e-12);
  }
}

TEST(LatticeTerrainEstimator, OneInnerEstimatePerCellAndNodesMapToThemselves) {
  const auto plane = std::make_shared<TiltedPlane>();
  const double side = 0.2;
  const LatticeTerrainEstimator lattice(plane, side);
  for (int i = -50; i <= 50; ++i) {
    const double v = i * side;  // as TerrainMotionValidator places node i
    EXPECT_EQ(lattice.nodeOf(v, -v), Eigen::Vector2d(v, -v)) << "node " << i;
  }
  // Every query inside the cell of node (3, −2) asks the inner estimator about that node.
  SplitMix64 rng(5);
  const auto before = plane->asked().size();
  for (int i = 0; i < 200; ++i) {
    const double x = 3 * side + (rng.uniform() - 0.5) * 0.999 * side;
    const double y = -2 * side + (rng.uniform() - 0.5) * 0.999 * side;
    lattice.estimate(x, y);
  }
  const auto asked = plane->asked();
  EXPECT_EQ(asked.size(), before + 1);
  EXPECT_EQ(asked.count({3 * side, -2 * side}), 1u);
}

TEST(LatticeTerrainEstimator, NonFiniteQueriesGoToTheInnerEstimatorAsTheyAre) {
  const auto plane = std::make_shared<TiltedPlane>();
  const LatticeTerrainEstimator lattice(plane, 0.2);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    const TerrainEstimate e = lattice.estimate(bad, 1.0);
    EXPECT_FALSE(e.has_surface);
    EXPECT_FALSE(e.traversable());
  }
}

TEST(LatticeTerrainEstimator, MovedAlongSupportKeepsAnEstimateWithoutSurface) {
  TerrainEstimate none;
  none.support.roll = 0.3;  // meaningless without a surface: not applied
  none.support.z = 2.0;
  const TerrainEstimate moved = movedAlongSupport(none, 5.0, -1.0);
  EXPECT_EQ(moved.x, 5.0);
  EXPECT_EQ(moved.y, -1.0);
  EXPECT_EQ(moved.support.z, 2.0);
  EXPECT_FALSE(moved.has_surface);
}

TEST(LatticeTerrainEstimator, BadConstructionNamesTheProblem) {
  const auto plane = std::make_shared<TiltedPlane>();
  EXPECT_THROW(LatticeTerrainEstimator(nullptr, 0.2), InputError);
  for (const double side : {0.0, -0.2, std::numeric_limits<double>::infinity(), std::nan("")}) {
    try {
      LatticeTerrainEstimator lattice(plane, side);
      ADD_FAILURE() << "no error for side " << side;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("side must be finite and > 0 m"), std::string::npos) << e.what();
    }
  }
}

TEST(LatticeTerrainEstimator, TwoThreadsGetTheSameAnswers) {
  const auto plane = std::make_shared<TiltedPlane>();
  const LatticeTerrainEstimator lattice(plane, 0.15);
  std::vector<Eigen::Vector2d> queries;
  SplitMix64 rng(9);
  for (int i = 0; i < 2000; ++i) queries.emplace_back(10.0 * rng.uniform(), 10.0 * rng.uniform());
  std::vector<double> a(queries.size()), b(queries.size());
  const auto run = [&](std::vector<double>& out) {
    for (std::size_t i = 0; i < queries.size(); ++i) out[i] = lattice.estimate(queries[i].x(), queries[i].y()).support.z;
  };
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  EXPECT_EQ(a, b);
}

}  // namespace
}  // namespace pe_rrtstar
