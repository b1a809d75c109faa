#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/metrics/metrics.h"
#include "pe_rrtstar/metrics/path_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

/// The plane z = a·x + b·y + c on [−5, 5]², with exact normals, vegetation `veg`.
GroundTruth plane(double a, double b, double c, std::function<double(double, double)> veg = {},
                  std::vector<Obstacle> obstacles = {}) {
  return GroundTruth::sample(
      {-5, -5}, {5, 5}, 0.05, [=](double x, double y) { return a * x + b * y + c; },
      [=](double, double) { return Eigen::Vector3d(-a, -b, 1.0); }, std::move(veg), std::move(obstacles));
}

TEST(metricsPath, StraightPathOnATiltedPlane) {
  const double a = 0.2;
  const GroundTruth t = plane(a, 0.0, 1.0);
  const PathMetrics m = evaluatePath(t, {{-4, 0}, {4, 0}});
  EXPECT_EQ(m.waypoints, 2u);
  EXPECT_NEAR(m.length_2d, 8.0, 1e-9);
  EXPECT_NEAR(m.length_3d, 8.0 * std::sqrt(1 + a * a), 1e-9);
  EXPECT_NEAR(m.max_slope, std::atan(a), 1e-9);
  EXPECT_NEAR(m.mean_slope, std::atan(a), 1e-9);
  EXPECT_EQ(m.min_clearance, std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.nearest_obstacle, -1);
  EXPECT_FALSE(m.collision);
  EXPECT_EQ(m.max_vegetation, 0.0);
  EXPECT_EQ(m.vegetation_share, 0.0);
}

TEST(metricsPath, PolylineAcrossTheSlopeAndAlongIt) {
  const GroundTruth t = plane(0.0, 0.5, 0.0);
  // 3 m along x (level), then 2 m up y (rise 1 m).
  const PathMetrics m = evaluatePath(t, {{0, 0}, {3, 0}, {3, 2}});
  EXPECT_NEAR(m.length_2d, 5.0, 1e-9);
  EXPECT_NEAR(m.length_3d, 3.0 + std::sqrt(5.0), 1e-9);
  EXPECT_NEAR(m.max_slope, std::atan(0.5), 1e-9);  // slope is of the ground, not of the path
}

TEST(metricsPath, MeanSlopeIsWeightedByLength) {
  // Level for x < 0, 30° for x > 0 (a kink); the path spends equal 2D length on each.
  const double k = std::tan(radians(30.0));
  const GroundTruth t = GroundTruth::sample(
      {-5, -5}, {5, 5}, 0.05, [=](double x, double) { return x > 0 ? k * x : 0.0; },
      [=](double x, double) { return x > 0 ? Eigen::Vector3d(-k, 0, 1) : Eigen::Vector3d(0, 0, 1); }, {}, {});
  const PathMetrics m = evaluatePath(t, {{-3, 1}, {3, 1}});
  EXPECT_NEAR(m.max_slope, radians(30.0), 1e-9);
  EXPECT_NEAR(m.length_3d, 3.0 + 3.0 / std::cos(radians(30.0)), 1e-3);
  // 3D-length weighted: (3·0 + 3.464·30°) / 6.464, up to the one grid cell of the kink.
  EXPECT_NEAR(m.mean_slope, (3.0 / std::cos(kPi / 6) * kPi / 6) / m.length_3d, 0.01);
}

TEST(metricsPath, ClearanceIsCentreDistanceMinusRadius) {
  const GroundTruth t = plane(0, 0, 0, {}, {{"tree", 0.0, 1.0, 0.5, 6.0}, {"rock", 3.0, -3.0, 0.4, 0.5}});
  PathMetricsOptions o;
  o.robot_radius = 0.3;
  PathMetrics m = evaluatePath(t, {{-4, 0}, {4, 0}}, o);
  EXPECT_NEAR(m.min_clearance, 0.5, 1e-12);  // grazes the tree 1 m from its centre
  EXPECT_EQ(m.nearest_obstacle, 0);
  EXPECT_FALSE(m.collision);
  o.robot_radius = 0.6;
  EXPECT_TRUE(evaluatePath(t, {{-4, 0}, {4, 0}}, o).collision);
  // Exact per segment even when the closest point is between waypoints far apart.
  m = evaluatePath(t, {{-4, 0.9}, {4, 0.9}}, o);
  EXPECT_NEAR(m.min_clearance, -0.4, 1e-12);
  EXPECT_TRUE(m.collision);
  // The rock is nearest for a path by it.
  m = evaluatePath(t, {{3.0, -4.5}, {4.5, -4.5}}, o);
  EXPECT_EQ(m.nearest_obstacle, 1);
  EXPECT_NEAR(m.min_clearance, 1.1, 1e-12);
}

TEST(metricsPath, VegetationShareAndHeight) {
  const GroundTruth t = plane(0, 0, 0, [](double x, double) { return x >= 0 ? 0.2 : 0.0; });
  PathMetricsOptions o;
  o.vegetation_threshold = 0.05;
  const PathMetrics m = evaluatePath(t, {{-4, 2}, {4, 2}}, o);
  EXPECT_NEAR(m.max_vegetation, 0.2, 1e-12);
  // Half the path is in 0.2 m grass, up to the one grid cell over which the truth ramps.
  EXPECT_NEAR(m.vegetation_share, 0.5, 0.05 / 8.0 + 0.02 / 8.0);
  o.vegetation_threshold = 0.25;
  EXPECT_EQ(evaluatePath(t, {{-4, 2}, {4, 2}}, o).vegetation_share, 0.0);
}

TEST(metricsPath, SinglePointAndBadInput) {
  const GroundTruth t = plane(0.1, 0, 0, [](double, double) { return 0.1; });
  const PathMetrics m = evaluatePath(t, {{1, 1}});
  EXPECT_EQ(m.length_3d, 0.0);
  EXPECT_EQ(m.vegetation_share, 1.0);
  EXPECT_NEAR(m.mean_slope, std::atan(0.1), 1e-9);
  EXPECT_THROW(evaluatePath(t, {}), InputError);
  try {
    evaluatePath(t, {{0, 0}, {6, 0}});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("waypoint 1 at (6, 0)"), std::string::npos) << e.what();
  }
  PathMetricsOptions o;
  o.step = 0.0;
  EXPECT_THROW(evaluatePath(t, {{0, 0}}, o), InputError);
}

TEST(metricsSupportErrors, KnownOffsets) {
  const double a = 0.3;  // ground rising along +x: pitch = −atan(a), roll = 0
  const GroundTruth t = plane(a, 0.0, 2.0);
  std::vector<SupportEstimate> est;
  for (int i = 0; i < 10; ++i) {
    const double x = -4 + i * 0.8, y = 0.5 * i - 2;
    const double dz = (i % 2 == 0) ? 0.1 : -0.1;
    est.push_back({x, y, a * x + 2.0 + dz, i == 3 ? 0.05 : 0.0, -std::atan(a) + 0.02});
  }
  const SupportErrors e = supportErrors(t, est);
  EXPECT_EQ(e.z.count, 10u);
  EXPECT_NEAR(e.z.rmse, 0.1, 1e-9);
  EXPECT_NEAR(e.z.max_abs, 0.1, 1e-9);
  EXPECT_NEAR(e.z.mean, 0.0, 1e-9);
  EXPECT_NEAR(e.roll.max_abs, 0.05, 1e-9);
  EXPECT_NEAR(e.roll.rmse, 0.05 / std::sqrt(10.0), 1e-9);
  EXPECT_NEAR(e.pitch.mean, 0.02, 1e-9);
  EXPECT_NEAR(e.pitch.rmse, 0.02, 1e-9);
  const SupportErrors only_z = supportErrors(t, est, true, false);
  EXPECT_EQ(only_z.roll.count, 0u);
  EXPECT_THROW(supportErrors(t, {{7, 0, 0, 0, 0}}), InputError);
}

TEST(metricsSupportErrors, AngleDifferencesWrap) {
  const GroundTruth t = plane(0, 0, 0);
  const SupportErrors e = supportErrors(t, {{0, 0, 0, 2 * kPi + 0.01, -2 * kPi}}, false, true);
  EXPECT_NEAR(e.roll.max_abs, 0.01, 1e-9);
  EXPECT_NEAR(e.pitch.max_abs, 0.0, 1e-9);
}

class metricsPathCsv : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pe_rrtstar_test_csv_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& text) const {
    const std::string p = (dir_ / "path.csv").string();
    std::ofstream(p) << text;
    return p;
  }
  std::string errorOf(const std::string& text) const {
    try {
      readPathCsv(write(text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(metricsPathCsv, ReadsXYAndExtraColumns) {
  const PathTable t = readPathCsv(write("# a path\nx, y,z,roll,pitch,tau\n1,2,3,0.1,0.2,0.5\n\n 4 ,5,6,0,0,0.25\r\n"));
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.columns.size(), 6u);
  EXPECT_EQ(t.xy()[1], Eigen::Vector2d(4, 5));
  EXPECT_EQ(t.values("tau")[1], 0.25);
  EXPECT_EQ(t.column("missing"), -1);
  EXPECT_EQ(readPathCsv(write("y,x\n1,2\n")).xy()[0], Eigen::Vector2d(2, 1));
}

TEST_F(metricsPathCsv, ErrorsNameFileLineAndColumn) {
  std::string e = errorOf("x,z\n1,2\n");
  EXPECT_NE(e.find("path.csv' line 1"), std::string::npos) << e;
  EXPECT_NE(e.find("'x' and 'y'"), std::string::npos) << e;
  e = errorOf("x,y\n1,2\n3\n");
  EXPECT_NE(e.find("line 3: 1 fields, the header has 2"), std::string::npos) << e;
  e = errorOf("x,y\n1,2\n3,abc\n");
  EXPECT_NE(e.find("line 3: column 'y' is not a finite number: 'abc'"), std::string::npos) << e;
  e = errorOf("x,y\nnan,2\n");
  EXPECT_NE(e.find("column 'x'"), std::string::npos) << e;
  EXPECT_NE(errorOf("x,y,x\n1,2,3\n").find("repeats"), std::string::npos);
  EXPECT_NE(errorOf("x,y\n").find("no data row"), std::string::npos);
  EXPECT_NE(errorOf("").find("empty"), std::string::npos);
  EXPECT_NE(errorOf("x,,y\n1,2,3\n").find("empty column name"), std::string::npos);
  EXPECT_THROW(readPathCsv((dir_ / "missing.csv").string()), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
