#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/scene/grid.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

class sceneGridFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pe_rrtstar_test_grid_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (dir_ / name).string();
    std::ofstream(p) << text;
    return p;
  }
  std::string errorOf(const std::string& text) const {
    try {
      readAsciiGrid(write("bad.asc", text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST(sceneGrid2D, BilinearIsExactOnBilinearFunctionsAndClampsOutside) {
  Grid2D g(11, 6, -1.0, 2.0, 0.5);
  auto f = [](double x, double y) { return 0.3 * x - 1.2 * y + 0.1 * x * y + 4.0; };
  for (std::size_t j = 0; j < g.rows(); ++j)
    for (std::size_t i = 0; i < g.cols(); ++i) {
      const auto p = g.nodePosition(i, j);
      g.at(i, j) = f(p.x(), p.y());
    }
  EXPECT_EQ(g.upper(), Eigen::Vector2d(4.0, 4.5));
  for (double y = 2.0; y <= 4.5; y += 0.137)
    for (double x = -1.0; x <= 4.0; x += 0.173) EXPECT_NEAR(g.bilinear(x, y), f(x, y), 1e-12);
  EXPECT_TRUE(g.contains(4.0, 4.5));
  EXPECT_FALSE(g.contains(4.01, 3.0));
  EXPECT_NEAR(g.bilinear(10.0, 3.0), f(4.0, 3.0), 1e-12);
}

TEST(sceneGrid2D, RejectsDegenerateLayouts) {
  EXPECT_THROW(Grid2D(1, 5, 0, 0, 1), InputError);
  EXPECT_THROW(Grid2D(5, 5, 0, 0, 0), InputError);
}

TEST_F(sceneGridFiles, AsciiRoundTripNorthFirst) {
  Grid2D g(3, 2, 10.0, 20.0, 0.25);
  g.at(0, 0) = 1;  // south-west
  g.at(2, 1) = -2.5;  // north-east
  const std::string p = (dir_ / "g.asc").string();
  writeAsciiGrid(p, g, 3);
  EXPECT_FALSE(fs::exists(p + ".partial"));
  std::ifstream in(p);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("xllcenter 10\nyllcenter 20\ncellsize 0.25\n"), std::string::npos) << text;
  EXPECT_NE(text.find("0.000 0.000 -2.500\n1.000 0.000 0.000\n"), std::string::npos) << text;
  const Grid2D back = readAsciiGrid(p);
  EXPECT_TRUE(back.sameLayout(g));
  EXPECT_EQ(back.at(0, 0), 1.0);
  EXPECT_EQ(back.at(2, 1), -2.5);
}

TEST_F(sceneGridFiles, ReadsCornerRegisteredGrids) {
  const Grid2D g = readAsciiGrid(write("c.asc", "NCOLS 2\nNROWS 2\nXLLCORNER 0\nYLLCORNER 0\nCELLSIZE 1\nNODATA_VALUE -1\n1 2\n3 4\n"));
  EXPECT_EQ(g.lower(), Eigen::Vector2d(0.5, 0.5));
  EXPECT_EQ(g.at(0, 0), 3.0);
  EXPECT_EQ(g.at(1, 1), 2.0);
}

TEST_F(sceneGridFiles, ErrorsNameFileLineAndProblem) {
  const std::string hdr = "ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize 1\nNODATA_value -9999\n";
  std::string e = errorOf(hdr + "1 2\n3 x\n");
  EXPECT_NE(e.find("bad.asc' line 8"), std::string::npos) << e;
  EXPECT_NE(e.find("'x'"), std::string::npos) << e;
  e = errorOf(hdr + "1 2\n3\n");
  EXPECT_NE(e.find("ends after 3 of 4"), std::string::npos) << e;
  e = errorOf(hdr + "1 2\n3 -9999\n");
  EXPECT_NE(e.find("NODATA"), std::string::npos) << e;
  e = errorOf("ncols 2\nnrows 2\nxllcenter 0\nyllcenter 0\ncellsize abc\nNODATA_value -9999\n1 2\n3 4\n");
  EXPECT_NE(e.find("cellsize"), std::string::npos) << e;
  e = errorOf("ncols 2\nwidth 2\n");
  EXPECT_NE(e.find("unknown header key 'width'"), std::string::npos) << e;
  e = errorOf(hdr + "1 2\n3 4 5\n");
  EXPECT_NE(e.find("extra value"), std::string::npos) << e;
  EXPECT_THROW(readAsciiGrid((dir_ / "missing.asc").string()), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
