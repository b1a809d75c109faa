#include "pe_rrtstar/map/cloud_file.h"
#include "run_command.h"
#include "test_clouds.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace pe_rrtstar {
namespace {

const std::string kPerrt = PERRT_EXECUTABLE;

test::CommandResult perrt(const std::string& args) { return test::runCommand("'" + kPerrt + "' " + args); }

TEST(PerrtCli, HelpAndVersion) {
  auto r = perrt("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("surf"), std::string::npos);
  r = perrt("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("perrt ", 0), 0u);
  r = perrt("surf --help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--radius"), std::string::npos);
}

TEST(PerrtCli, UsageErrorsExitWithTwo) {
  EXPECT_EQ(perrt("").exit_code, 2);
  auto r = perrt("frobnicate");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos);
  r = perrt("surf --x 1 --y 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("map"), std::string::npos) << r.err;
  r = perrt("surf --map m.pcd --x one --y 2");
  EXPECT_EQ(r.exit_code, 2);
  r = perrt("surf --map m.pcd --x 1 --y 2 --bogus 3");
  EXPECT_EQ(r.exit_code, 2);
}

TEST(PerrtCli, SurfPrintsThePlaneAsJsonInTheInputFrame) {
  test::TempDir dir;
  const std::string map = dir.path("plane.pcd");
  const double e0 = 512000.0, n0 = 5403000.0;
  writeCloudFile(map, test::tiltedPlane(e0, n0, 1.0, 0.02, 100.0, 0.0, 0.2), CloudFileEncoding::kPcdBinary,
                 CloudScalar::kFloat64);
  const auto r = perrt("surf --map '" + map + "' --x 512000.05 --y 5403000.1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["surface"].get<bool>());
  EXPECT_NEAR(j["z"].get<double>(), 100.0 + 0.2 * 0.1, 1e-3);
  EXPECT_NEAR(j["roll"].get<double>(), std::atan(0.2), 1e-3);
  EXPECT_NEAR(j["pitch"].get<double>(), 0.0, 1e-3);
  EXPECT_NEAR(j["x"].get<double>(), 512000.05, 1e-9);
  for (const char* key : {"var_z", "var_roll", "var_pitch", "points"}) EXPECT_TRUE(j.contains(key)) << key;
}

TEST(PerrtCli, SurfOutsideTheMapSaysNoSurfaceAndAcceptsNegativeNumbers) {
  test::TempDir dir;
  const std::string map = dir.path("plane.ply");
  writeCloudFile(map, test::tiltedPlane(0, 0, 1.0, 0.05, 0.0, 0.0, 0.0), CloudFileEncoding::kPlyBinary);
  const auto r = perrt("surf --map '" + map + "' --x -30 --y -0.5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["surface"].get<bool>());
  EXPECT_EQ(j["reason"], "too_few_points");
}

TEST(PerrtCli, BadMapOrRadiusExitsWithOneAndNamesTheProblem) {
  auto r = perrt("surf --map /nonexistent/map.pcd --x 0 --y 0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/map.pcd"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
  test::TempDir dir;
  const std::string map = dir.path("p.pcd");
  writeCloudFile(map, test::tiltedPlane(0, 0, 1.0, 0.05, 0.0, 0.0, 0.0), CloudFileEncoding::kPcdAscii);
  r = perrt("surf --map '" + map + "' --x 0 --y 0 --radius -1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("'radius'"), std::string::npos) << r.err;
}

// perrt reachable on a generated flat_grass scene (level, dense grass 0.10-0.20 m, nothing
// rigid): open by the scene's own limits, closed when no vegetation over 5 cm may be crossed;
// bad input exits 1 (or 2 for the command line) and names the problem.
TEST(PerrtCli, ReachableJudgesTheScenesTruth) {
  test::TempDir dir;
  const auto g = perrt("scene --preset flat_grass --seed 3 --size 8 8 --resolution 0.05 --out '" + dir.path("s") + "'");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  auto r = perrt("reachable --scene '" + dir.path("s") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_LT(j["bottleneck_slope_deg"].get<double>(), 1.0);
  EXPECT_NEAR(j["limits"]["max_vegetation"].get<double>(), 0.3, 1e-12);  // the scene's h_crit
  EXPECT_NEAR(j["limits"]["clearance"].get<double>(), 0.2, 1e-12);       // half the robot's width
  r = perrt("reachable --scene '" + dir.path("s/scene.cfg") + "' --max-vegetation 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["reachable"].get<bool>());
  EXPECT_TRUE(j["bottleneck_slope_deg"].is_null());
  r = perrt("reachable --scene '" + dir.path("s") + "' --cell -1");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cell must be finite and > 0, got -1"), std::string::npos) << r.err;
  r = perrt("reachable --scene '" + dir.path("none") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(dir.path("none")), std::string::npos) << r.err;
  EXPECT_EQ(perrt("reachable --scene '" + dir.path("s") + "' --max-slope-deg steep").exit_code, 2);
  EXPECT_EQ(perrt("reachable").exit_code, 2);
}

}  // namespace
}  // namespace pe_rrtstar
