#include "pe_rrtstar/map/point_cloud_map.h"

#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace pe_rrtstar {
namespace {

TEST(PointCloudMap, FromPointsDropsNonFiniteAndCountsThem) {
  std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {NAN, 0, 0}, {1, 1, INFINITY}, {2, 2, 2}, {0, -INFINITY, 1}};
  const auto map = PointCloudMap::fromPoints(pts);
  EXPECT_EQ(map.size(), 2u);
  EXPECT_EQ(map.loadReport().points_read, 5u);
  EXPECT_EQ(map.loadReport().dropped_non_finite, 3u);
}

TEST(PointCloudMap, RecentresUtmCoordinatesWithoutLosingPrecision) {
  const double e0 = 512345.678, n0 = 5403456.789;
  const auto pts = test::tiltedPlane(e0, n0, 5.0, 0.5, 250.0, 0.1, -0.2);
  const auto map = PointCloudMap::fromPoints(pts);
  EXPECT_NEAR(map.origin().x(), e0, 1.0);
  EXPECT_NEAR(map.origin().y(), n0, 1.0);
  EXPECT_NEAR(map.lowerBound().x(), e0 - 5.0, 1e-5);
  EXPECT_NEAR(map.upperBound().y(), n0 + 5.0, 1e-5);
  // Every point round-trips through the local float frame to well under a millimetre.
  for (const auto& p : map.local().points()) {
    const Eigen::Vector3d w = map.toInput(p);
    const double gx = std::round((w.x() - e0) / 0.5) * 0.5 + e0;
    const double gy = std::round((w.y() - n0) / 0.5) * 0.5 + n0;
    EXPECT_NEAR(w.x(), gx, 1e-5);
    EXPECT_NEAR(w.y(), gy, 1e-5);
    EXPECT_NEAR(w.z(), 250.0 + 0.1 * (gx - e0) - 0.2 * (gy - n0), 1e-4);
  }
}

TEST(PointCloudMap, CylinderQueryTakesInputFrameCoordinates) {
  const double e0 = 500000.0, n0 = 5400000.0;
  const auto map = PointCloudMap::fromPoints(test::tiltedPlane(e0, n0, 2.0, 0.1, 0.0, 0.0, 0.0));
  std::vector<Eigen::Vector3f> got;
  map.cylinderQuery(e0 + 0.05, n0 + 0.05, 0.0711, got);  // the four grid points around it
  EXPECT_EQ(got.size(), 4u);
  got.clear();
  map.cylinderQuery(e0 + 10.0, n0, 1.0, got);
  EXPECT_TRUE(got.empty());
}

TEST(PointCloudMap, LoadsPcdWithNaNsAndDropsThem) {
  test::TempDir dir;
  const std::string path = dir.path("nans.pcd");
  test::writeText(path,
                  "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                  "WIDTH 5\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 5\nDATA ascii\n"
                  "0 0 0\nnan nan nan\n1 0 0\n0 1 nan\n1 1 0.5\n");
  const auto map = PointCloudMap::load(path);
  EXPECT_EQ(map.size(), 3u);
  EXPECT_EQ(map.loadReport().dropped_non_finite, 2u);
  EXPECT_EQ(map.loadReport().format, "pcd");
}

void expectLoadError(const std::string& path, const std::string& fragment) {
  try {
    PointCloudMap::load(path);
    FAIL() << "no error loading " << path;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

TEST(PointCloudMap, MissingEmptyOrDirectoryGiveClearErrors) {
  test::TempDir dir;
  expectLoadError(dir.path("absent.pcd"), "no such file");
  test::writeText(dir.path("empty.pcd"), "");
  expectLoadError(dir.path("empty.pcd"), "empty");
  std::filesystem::create_directory(dir.path("folder.pcd"));
  expectLoadError(dir.path("folder.pcd"), "directory");
}

TEST(PointCloudMap, CorruptFilesGiveClearErrors) {
  test::TempDir dir;
  test::writeText(dir.path("garbage.pcd"), "this is not a point cloud\n\x01\x02\x03");
  expectLoadError(dir.path("garbage.pcd"), "not a valid PCD");
  test::writeText(dir.path("garbage.ply"), "ply\nformat nonsense\n");
  expectLoadError(dir.path("garbage.ply"), "PLY");
  test::writeText(dir.path("noz.pcd"),
                  "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nHEIGHT 1\n"
                  "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1\nDATA ascii\n1 2\n");
  expectLoadError(dir.path("noz.pcd"), "no field 'z'");
  test::writeText(dir.path("allnan.pcd"),
                  "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                  "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\nnan nan nan\nnan 1 1\n");
  expectLoadError(dir.path("allnan.pcd"), "no finite point");
}

TEST(PointCloudMap, LoadsTheRealIsprsSample) {
  const std::string path = std::string(PE_RRTSTAR_SHARED_DATA_DIR) + "/isprs/samp11-utm.pcd";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data not present: " << path;
  const auto map = PointCloudMap::load(path);
  EXPECT_EQ(map.loadReport().points_read, 38010u);
  EXPECT_GT(map.size(), 38000u);
  EXPECT_GT(map.origin().x(), 4e5);
  EXPECT_GT(map.origin().y(), 5e6);
}

}  // namespace
}  // namespace pe_rrtstar
