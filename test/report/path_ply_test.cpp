#include "pe_rrtstar/report/path_ply.h"

#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace pe_rrtstar {
namespace {

/// An ASCII PLY read back: element counts from the header, vertex rows and face rows.
struct PlyFile {
  std::map<std::string, std::size_t> counts;
  std::vector<std::vector<double>> vertices;  // x y z nx ny nz r g b
  std::vector<std::vector<long>> faces;       // n i0 i1 ...
  std::vector<std::vector<long>> edges;
};

PlyFile readPly(const std::string& path) {
  std::ifstream in(path);
  PlyFile ply;
  std::vector<std::string> order;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string word, name;
    std::size_t n = 0;
    if (s >> word && word == "element" && s >> name >> n) {
      ply.counts[name] = n;
      order.push_back(name);
    }
  }
  for (const std::string& element : order) {
    for (std::size_t k = 0; k < ply.counts[element]; ++k) {
      std::getline(in, line);
      std::istringstream s(line);
      if (element == "vertex") {
        std::vector<double> v(9);
        for (double& x : v) s >> x;
        ply.vertices.push_back(v);
      } else {
        std::vector<long> v;
        for (long x; s >> x;) v.push_back(x);
        (element == "face" ? ply.faces : ply.edges).push_back(v);
      }
    }
  }
  return ply;
}

std::vector<PlyPlaneDisc> straightPath(std::size_t n, RollPitch rp = {}) {
  std::vector<PlyPlaneDisc> discs;
  for (std::size_t k = 0; k < n; ++k) {
    PlyPlaneDisc d;
    d.center = {500000.0 + double(k), 5000000.0 + 0.5 * double(k), 120.25};
    d.orientation = rp;
    d.radius = 0.3;
    d.tau = n > 1 ? double(k) / double(n - 1) : 0.0;
    discs.push_back(d);
  }
  return discs;
}

TEST(report_PathPly, HeaderCountsMatchTheDiscsAndTheFileReadsBack) {
  test::TempDir dir;
  const std::string file = dir.path("path.ply");
  const auto discs = straightPath(5);
  writePathPly(discs, file);
  EXPECT_FALSE(std::filesystem::exists(file + ".partial"));
  const PlyFile ply = readPly(file);
  EXPECT_EQ(ply.counts.at("vertex"), 5u * 17u);
  EXPECT_EQ(ply.counts.at("face"), 5u * 16u);
  EXPECT_EQ(ply.counts.at("edge"), 4u);
  ASSERT_EQ(ply.vertices.size(), 85u);
  ASSERT_EQ(ply.faces.size(), 80u);
  ASSERT_EQ(ply.edges.size(), 4u);
  // UTM coordinates survive exactly; edges join consecutive disc centres.
  EXPECT_DOUBLE_EQ(ply.vertices[17 * 3][0], discs[3].center.x());
  EXPECT_DOUBLE_EQ(ply.vertices[17 * 3][1], discs[3].center.y());
  EXPECT_EQ(ply.edges[2], (std::vector<long>{34, 51}));
  for (const auto& f : ply.faces) {
    ASSERT_EQ(f.size(), 4u);
    EXPECT_EQ(f[0], 3);
    for (int i = 1; i <= 3; ++i) EXPECT_LT(f[i], 85);
  }
  // Colour from τ: first disc blue, last red.
  EXPECT_GT(ply.vertices[0][8], ply.vertices[0][6]);
  EXPECT_GT(ply.vertices[84][6], ply.vertices[84][8]);
}

TEST(report_PathPly, FlatDiscsHaveUnitUpwardNormalsAndTheirRadius) {
  test::TempDir dir;
  const std::string file = dir.path("path.ply");
  const auto discs = straightPath(2);
  writePathPly(discs, file);
  const PlyFile ply = readPly(file);
  for (const auto& v : ply.vertices) {
    EXPECT_NEAR(std::hypot(v[3], v[4], v[5]), 1.0, 1e-6);
    EXPECT_NEAR(v[5], 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(v[2], 120.25);
  }
  for (int i = 1; i <= 16; ++i) {
    const auto& rim = ply.vertices[i];
    EXPECT_NEAR(std::hypot(rim[0] - discs[0].center.x(), rim[1] - discs[0].center.y()), 0.3, 1e-9);
  }
  // Triangles wound counter-clockwise seen from above: face normal along +z.
  const auto& f = ply.faces[0];
  const Eigen::Vector3d a(ply.vertices[f[1]][0], ply.vertices[f[1]][1], ply.vertices[f[1]][2]);
  const Eigen::Vector3d b(ply.vertices[f[2]][0], ply.vertices[f[2]][1], ply.vertices[f[2]][2]);
  const Eigen::Vector3d c(ply.vertices[f[3]][0], ply.vertices[f[3]][1], ply.vertices[f[3]][2]);
  EXPECT_GT((b - a).cross(c - a).z(), 0.0);
}

TEST(report_PathPly, TiltedDiscsLieInTheirPlane) {
  test::TempDir dir;
  const std::string file = dir.path("path.ply");
  const RollPitch rp{0.2, -0.3};
  writePathPly(straightPath(1, rp), file);
  const PlyFile ply = readPly(file);
  const Eigen::Vector3d n = normalFromRollPitch(rp);
  EXPECT_EQ(ply.counts.at("edge"), 0u);
  const Eigen::Vector3d c(ply.vertices[0][0], ply.vertices[0][1], ply.vertices[0][2]);
  for (const auto& v : ply.vertices) {
    EXPECT_NEAR(Eigen::Vector3d(v[3], v[4], v[5]).dot(n), 1.0, 1e-6);
    EXPECT_NEAR((Eigen::Vector3d(v[0], v[1], v[2]) - c).dot(n), 0.0, 1e-6);
  }
}

TEST(report_PathPly, RejectsBadInput) {
  test::TempDir dir;
  const std::string file = dir.path("path.ply");
  EXPECT_THROW(writePathPly({}, file), InputError);
  auto discs = straightPath(3);
  discs[1].radius = 0.0;
  EXPECT_THROW(writePathPly(discs, file), InputError);
  discs = straightPath(3);
  discs[1].center.z() = std::nan("");
  EXPECT_THROW(writePathPly(discs, file), InputError);
  discs = straightPath(3);
  discs[2].tau = 1.2;
  EXPECT_THROW(writePathPly(discs, file), InputError);
  EXPECT_FALSE(std::filesystem::exists(file));
  const std::string unwritable = dir.path("missing-dir/path.ply");
  try {
    writePathPly(straightPath(2), unwritable);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(unwritable), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pe_rrtstar
