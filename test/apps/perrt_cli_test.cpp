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

}  // namespace
}  // namespace pe_rrtstar
