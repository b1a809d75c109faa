#include "pe_rrtstar/map/cloud_file.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

namespace pe_rrtstar {
namespace {

struct Case {
  CloudFileEncoding encoding;
  CloudScalar scalar;
  const char* name;
};

class CloudFileRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(CloudFileRoundTrip, PreservesPoints) {
  const Case c = GetParam();
  const bool utm = c.scalar == CloudScalar::kFloat64;
  const double e0 = utm ? 512000.0 : 0.0, n0 = utm ? 5403000.0 : 0.0;
  const auto pts = test::tiltedPlane(e0 + 0.123, n0 + 0.456, 1.0, 0.1, 10.0, 0.2, 0.1, 0.01, 5);
  test::TempDir dir;
  const std::string path = dir.path(c.name);
  writeCloudFile(path, pts, c.encoding, c.scalar);
  EXPECT_FALSE(std::filesystem::exists(path + ".partial"));
  const auto map = PointCloudMap::load(path);
  ASSERT_EQ(map.size(), pts.size());
  // Grid order is lost in the index; compare sums and extents instead.
  Eigen::Vector3d sum_in = Eigen::Vector3d::Zero(), sum_out = Eigen::Vector3d::Zero();
  for (const auto& p : pts) sum_in += p;
  for (const auto& p : map.local().points()) sum_out += map.toInput(p);
  const double tolerance = (utm ? 1e-4 : 1e-5) * static_cast<double>(pts.size());
  EXPECT_NEAR(sum_in.x(), sum_out.x(), tolerance);
  EXPECT_NEAR(sum_in.y(), sum_out.y(), tolerance);
  EXPECT_NEAR(sum_in.z(), sum_out.z(), tolerance);
  EXPECT_NEAR(map.lowerBound().x(), e0 + 0.123 - 1.0, 1e-4);
}

INSTANTIATE_TEST_SUITE_P(
    AllEncodings, CloudFileRoundTrip,
    ::testing::Values(Case{CloudFileEncoding::kPcdAscii, CloudScalar::kFloat32, "a.pcd"},
                      Case{CloudFileEncoding::kPcdBinary, CloudScalar::kFloat32, "b.pcd"},
                      Case{CloudFileEncoding::kPcdBinaryCompressed, CloudScalar::kFloat32, "c.pcd"},
                      Case{CloudFileEncoding::kPcdAscii, CloudScalar::kFloat64, "a64.pcd"},
                      Case{CloudFileEncoding::kPcdBinary, CloudScalar::kFloat64, "b64.pcd"},
                      Case{CloudFileEncoding::kPcdBinaryCompressed, CloudScalar::kFloat64, "c64.pcd"},
                      Case{CloudFileEncoding::kPlyAscii, CloudScalar::kFloat32, "a.ply"},
                      Case{CloudFileEncoding::kPlyBinary, CloudScalar::kFloat32, "b.ply"},
                      Case{CloudFileEncoding::kPlyBinary, CloudScalar::kFloat64, "b64.ply"}),
    [](const ::testing::TestParamInfo<Case>& info) {
      std::string n = info.param.name;
      for (char& ch : n) ch = ch == '.' ? '_' : ch;
      return n;
    });

TEST(CloudFile, TruncatedBinaryPcdGivesAnError) {
  test::TempDir dir;
  const std::string path = dir.path("t.pcd");
  const auto pts = test::tiltedPlane(0, 0, 1.0, 0.05, 0, 0, 0);
  writeCloudFile(path, pts, CloudFileEncoding::kPcdBinary);
  // PCL pads binary files; cut inside the point data itself.
  std::ifstream in(path, std::ios::binary);
  const std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t data_start = content.find("DATA binary\n") + 12;
  std::filesystem::resize_file(path, data_start + 12 * pts.size() / 2);
  try {
    PointCloudMap::load(path);
    FAIL() << "truncated file accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("truncated"), std::string::npos) << e.what();
  }
}

TEST(CloudFile, CorruptCompressedPcdIsRejectedOrDecodedNeverCrashes) {
  test::TempDir dir;
  const std::string path = dir.path("c.pcd");
  writeCloudFile(path, test::tiltedPlane(0, 0, 1.0, 0.05, 0, 0, 0), CloudFileEncoding::kPcdBinaryCompressed);
  {
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(-64, std::ios::end);
    const std::string junk(32, '\xff');
    f.write(junk.data(), static_cast<std::streamsize>(junk.size()));
  }
  // Either rejected with a clear error, or decoded into something finite: never a crash.
  try {
    const auto map = PointCloudMap::load(path);
    SUCCEED() << map.size() << " points decoded";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

TEST(CloudFile, UnwritableDirectoryGivesAnError) {
  EXPECT_THROW(writeCloudFile("/nonexistent-dir/x.pcd", {{0, 0, 0}}, CloudFileEncoding::kPcdBinary), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
