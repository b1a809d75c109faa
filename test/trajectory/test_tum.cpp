#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pe_rrtstar {
namespace {

std::vector<Pose> parse(const std::string& text, std::size_t min_poses = 1) {
  std::istringstream in(text);
  TumReadOptions options;
  options.min_poses = min_poses;
  return parseTum(in, "test.tum", options);
}

/// The InputError message of parsing `text`, or "" if it parses.
std::string errorOf(const std::string& text, std::size_t min_poses = 1) {
  try {
    parse(text, min_poses);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

TEST(trajectoryTum, ParsesPosesCommentsAndBlankLines) {
  const auto poses = parse("# header\n\n1.0 1 2 3 0 0 0 1\n   \n\t# indented comment\n2.5\t4 5 6 0 0 0.7071067811865476 0.7071067811865476\r\n");
  ASSERT_EQ(poses.size(), 2u);
  EXPECT_DOUBLE_EQ(poses[0].t, 1.0);
  EXPECT_EQ(poses[0].position, Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(poses[1].t, 2.5);
  // A 90° yaw maps body x onto map y.
  EXPECT_TRUE((poses[1].orientation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-12));
}

TEST(trajectoryTum, WrongFieldCountNamesFileLineAndCount) {
  const std::string e = errorOf("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(e, "test.tum")) << e;
  EXPECT_TRUE(contains(e, "line 2")) << e;
  EXPECT_TRUE(contains(e, "found 7")) << e;
  EXPECT_TRUE(contains(errorOf("0 0 0 0 0 0 0 1 9\n"), "found 9"));
}

TEST(trajectoryTum, MalformedNumberNamesTheField) {
  const std::string e = errorOf("0 0 0 0 0 0 0 1\n\n1 0 abc 0 0 0 0 1\n");
  EXPECT_TRUE(contains(e, "line 3")) << e;
  EXPECT_TRUE(contains(e, "ty")) << e;
  EXPECT_TRUE(contains(e, "'abc'")) << e;
  EXPECT_TRUE(contains(errorOf("0 1,5 0 0 0 0 0 1\n"), "tx"));
}

TEST(trajectoryTum, RejectsNanAndInfinity) {
  EXPECT_TRUE(contains(errorOf("0 nan 0 0 0 0 0 1\n"), "not finite"));
  EXPECT_TRUE(contains(errorOf("0 0 0 inf 0 0 0 1\n"), "tz"));
  EXPECT_TRUE(contains(errorOf("0 0 0 0 0 0 0 -inf\n"), "qw"));
}

TEST(trajectoryTum, RenormalisesNearUnitQuaternionsAndRejectsOthers) {
  const auto poses = parse("0 0 0 0 0 0 0 1.0005\n");
  EXPECT_NEAR(poses[0].orientation.norm(), 1.0, 1e-15);
  const std::string e = errorOf("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1.01\n");
  EXPECT_TRUE(contains(e, "line 2")) << e;
  EXPECT_TRUE(contains(e, "has norm 1.0")) << e;
  EXPECT_TRUE(contains(errorOf("0 0 0 0 0 0 0 0\n"), "norm 0"));
}

TEST(trajectoryTum, RejectsDuplicateAndDecreasingTimestamps) {
  const std::string dup = errorOf("1 0 0 0 0 0 0 1\n# c\n1 0 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(dup, "line 3")) << dup;
  EXPECT_TRUE(contains(dup, "repeats")) << dup;
  EXPECT_TRUE(contains(dup, "line 1")) << dup;
  const std::string dec = errorOf("1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n");
  EXPECT_TRUE(contains(dec, "is before")) << dec;
}

TEST(trajectoryTum, EnforcesTheCallersMinimum) {
  EXPECT_EQ(parse("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", 2).size(), 2u);
  const std::string e = errorOf("0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", 3);
  EXPECT_TRUE(contains(e, "2 poses, at least 3")) << e;
  EXPECT_TRUE(contains(errorOf("# only a comment\n"), "0 poses"));
}

TEST(trajectoryTum, MissingFileIsAnInputError) {
  EXPECT_THROW(readTumFile("/nonexistent/dir/traj.tum"), InputError);
}

TEST(trajectoryTum, WriteReadRoundTripKeepsUtmPrecisionExactly) {
  const auto dir = std::filesystem::temp_directory_path() / "pe_rrtstar_test_tum";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "utm.tum").string();
  std::vector<Pose> poses;
  for (int i = 0; i < 50; ++i) {
    Pose p;
    p.t = 1.7e9 + i * 0.1;
    p.position = {512345.123456789 + i * 0.0137, 5403210.987654321 - i * 0.011, 287.654321 + 1e-9 * i};
    p.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d(0.2, -0.3, 1).normalized()));
    poses.push_back(p);
  }
  writeTumFile(path, poses);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  const auto back = readTumFile(path, {50, 1e-3});
  ASSERT_EQ(back.size(), poses.size());
  for (std::size_t i = 0; i < poses.size(); ++i) {
    EXPECT_EQ(back[i].t, poses[i].t);
    EXPECT_EQ(back[i].position, poses[i].position);
    EXPECT_NEAR(back[i].orientation.angularDistance(poses[i].orientation), 0.0, 1e-15);
  }
  std::filesystem::remove_all(dir);
}

TEST(trajectoryTum, WriterRejectsNonFiniteValues) {
  Pose p;
  p.position.x() = std::nan("");
  EXPECT_THROW(writeTumFile((std::filesystem::temp_directory_path() / "never.tum").string(), {p}), InputError);
  EXPECT_FALSE(std::filesystem::exists(std::filesystem::temp_directory_path() / "never.tum"));
}

}  // namespace
}  // namespace pe_rrtstar
