#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/metrics/reachability.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pe_rrtstar {
namespace {

// Ground z = h(x) on [−5, 5]² with exact normals, vegetation `veg` and `obstacles`.
GroundTruth scene(std::function<double(double)> h, std::function<double(double)> dh,
                  std::function<double(double, double)> veg = {}, std::vector<Obstacle> obstacles = {}) {
  return GroundTruth::sample(
      {-5, -5}, {5, 5}, 0.05, [=](double x, double) { return h(x); },
      [=](double x, double) { return Eigen::Vector3d(-dh(x), 0.0, 1.0); }, std::move(veg), std::move(obstacles));
}

GroundTruth level(std::function<double(double, double)> veg = {}, std::vector<Obstacle> obstacles = {}) {
  return scene([](double) { return 0.0; }, [](double) { return 0.0; }, std::move(veg), std::move(obstacles));
}

const Eigen::Vector2d kStart(-4.0, 0.0), kGoal(4.0, 0.0);

TEST(Reachability, OpenLevelGround) {
  const Reachability r = trueReachability(level(), kStart, kGoal, 0.3);
  EXPECT_TRUE(r.reachable);
  EXPECT_TRUE(r.start_passes);
  EXPECT_TRUE(r.goal_region_passes);
  EXPECT_EQ(r.passing, r.cells);
  EXPECT_EQ(r.reached, r.cells);
  EXPECT_NEAR(r.bottleneck_slope, 0.0, 1e-12);
}

// A hedge 0.5 m tall across the whole map closes it; a gap of 0.4 m at one end opens it.
// (Its edge is blurred over one truth cell by the bilinear lookup.)
TEST(Reachability, TallVegetationAcrossClosesTheWayAndAGapOpensIt) {
  const auto hedge = [](double top) {  // the hedge ends at y = top
    return [top](double x, double y) { return std::abs(x) < 0.3 && y < top ? 0.5 : 0.1; };
  };
  const Reachability closed = trueReachability(level(hedge(6.0)), kStart, kGoal, 0.3);
  EXPECT_FALSE(closed.reachable);
  EXPECT_TRUE(closed.goal_region_passes);
  EXPECT_EQ(closed.bottleneck_slope, std::numeric_limits<double>::infinity());
  EXPECT_LT(closed.reached, closed.passing);
  EXPECT_TRUE(trueReachability(level(hedge(4.6)), kStart, kGoal, 0.3).reachable);
  ReachabilityOptions taller;
  taller.max_vegetation = 0.6;
  EXPECT_TRUE(trueReachability(level(hedge(6.0)), kStart, kGoal, 0.3, taller).reachable);
}

// A band of ground at 35° across the map: closed at s_crit = 30°, open at 36°, and the
// gentlest walk's steepest slope is the band's.
TEST(Reachability, ASteepBandGivesItsSlopeAsTheBottleneck) {
  const double k = std::tan(radians(35.0));
  const GroundTruth t = scene([k](double x) { return k * std::clamp(x, -0.5, 0.5); },
                              [k](double x) { return std::abs(x) < 0.5 ? k : 0.0; });
  const Reachability r = trueReachability(t, kStart, kGoal, 0.3);
  EXPECT_FALSE(r.reachable);
  EXPECT_NEAR(degrees(r.bottleneck_slope), 35.0, 1e-6);
  ReachabilityOptions steeper;
  steeper.max_slope = radians(36.0);
  EXPECT_TRUE(trueReachability(t, kStart, kGoal, 0.3, steeper).reachable);
}

// A row of trunks across x = 0, their surfaces 0.5 m apart: a robot needing 0.2 m either
// side passes between them, one needing 0.3 m does not.
TEST(Reachability, ClearanceDecidesBetweenTrunks) {
  std::vector<Obstacle> row;
  for (int i = -7; i <= 7; ++i) row.push_back({"tree", 0.0, 0.75 * i, 0.125, 5.0});
  const GroundTruth t = level({}, row);
  EXPECT_TRUE(trueReachability(t, kStart, kGoal, 0.3).reachable);
  ReachabilityOptions wide;
  wide.clearance = 0.3;
  EXPECT_FALSE(trueReachability(t, kStart, kGoal, 0.3, wide).reachable);
}

// The robot may stand where it may not drive: the start's own cell is entered regardless.
// The tuft covers the four truth nodes around that cell's centre, [−4, −3.95] × [0, 0.05].
TEST(Reachability, AStartInTallGrassIsLeft) {
  const auto tuft = [](double x, double y) {
    constexpr double kTol = 1e-9;
    return x >= -4.0 - kTol && x <= -3.95 + kTol && y >= -kTol && y <= 0.05 + kTol ? 0.5 : 0.0;
  };
  const Reachability r = trueReachability(level(tuft), kStart, kGoal, 0.3);
  EXPECT_FALSE(r.start_passes);
  EXPECT_TRUE(r.reachable);
}

// A goal radius below a cell still finds the goal's own cell.
TEST(Reachability, AGoalRadiusOfZeroIsTheGoalsCell) {
  EXPECT_TRUE(trueReachability(level(), kStart, {4.01, 0.02}, 0.0).reachable);
}

TEST(Reachability, BadInputNamesTheProblem) {
  const GroundTruth t = level();
  const auto message = [&](const Eigen::Vector2d& s, const Eigen::Vector2d& g, double radius,
                           const ReachabilityOptions& o) {
    try {
      trueReachability(t, s, g, radius, o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const ReachabilityOptions o;
  EXPECT_NE(message({-9, 0}, kGoal, 0.3, o).find("the start at (-9, 0) lies outside the ground truth's area [-5, 5]"),
            std::string::npos);
  EXPECT_NE(message(kStart, {0, std::nan("")}, 0.3, o).find("the goal has a non-finite coordinate"), std::string::npos);
  EXPECT_NE(message(kStart, kGoal, -1.0, o).find("goal radius"), std::string::npos);
  ReachabilityOptions bad = o;
  bad.cell = 0.0;
  EXPECT_NE(message(kStart, kGoal, 0.3, bad).find("cell"), std::string::npos);
  bad = o;
  bad.cell = 1e-6;
  EXPECT_NE(message(kStart, kGoal, 0.3, bad).find("10^8 cells"), std::string::npos);
  bad = o;
  bad.max_slope = std::nan("");
  EXPECT_NE(message(kStart, kGoal, 0.3, bad).find("max_slope"), std::string::npos);
  bad = o;
  bad.clearance = -0.1;
  EXPECT_NE(message(kStart, kGoal, 0.3, bad).find("clearance"), std::string::npos);
}

}  // namespace
}  // namespace pe_rrtstar
