#include "pe_rrtstar/report/plan_picture.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/report/colour_scheme.h"
#include "test_clouds.h"

#include <cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>

namespace pe_rrtstar {
namespace {

struct Rgb8 {
  int r, g, b;
};

/// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian).
std::pair<std::uint32_t, std::uint32_t> pngSize(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  unsigned char header[24] = {};
  in.read(reinterpret_cast<char*>(header), sizeof header);
  EXPECT_TRUE(in) << path;
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(header + 12), 4), "IHDR");
  const auto be32 = [&](int at) {
    return (std::uint32_t(header[at]) << 24) | (std::uint32_t(header[at + 1]) << 16) |
           (std::uint32_t(header[at + 2]) << 8) | std::uint32_t(header[at + 3]);
  };
  return {be32(16), be32(20)};
}

/// A PNG read back with cairo; pixel() gives the (opaque) colour at integer pixel (x, y).
class PngImage {
 public:
  explicit PngImage(const std::string& path) : surface_(cairo_image_surface_create_from_png(path.c_str())) {
    EXPECT_EQ(cairo_surface_status(surface_.get()), CAIRO_STATUS_SUCCESS) << path;
  }
  Rgb8 pixel(const Eigen::Vector2d& at) const {
    const int x = static_cast<int>(std::floor(at.x()));
    const int y = static_cast<int>(std::floor(at.y()));
    const unsigned char* data = cairo_image_surface_get_data(surface_.get());
    const int stride = cairo_image_surface_get_stride(surface_.get());
    const auto v = *reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x);
    return {int((v >> 16) & 0xff), int((v >> 8) & 0xff), int(v & 0xff)};
  }

 private:
  struct Deleter {
    void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
  };
  std::unique_ptr<cairo_surface_t, Deleter> surface_;
};

/// A 20 m × 10 m scene at UTM-scale coordinates: a gentle hill, a vegetated eastern
/// strip, one obstacle, a straight path along y = 2 m with τ rising from 0 to 1.
PlanPicture scene() {
  PlanPicture p;
  p.lower = {500000.0, 5000000.0};
  p.upper = p.lower + Eigen::Vector2d(20.0, 10.0);
  const auto raster = [&](auto value) {
    RasterField f;
    f.origin = p.lower;
    f.cell = 0.1;
    f.cols = 200;
    f.rows = 100;
    for (std::size_t j = 0; j < f.rows; ++j)
      for (std::size_t i = 0; i < f.cols; ++i) f.values.push_back(value(0.1 * (i + 0.5), 0.1 * (j + 0.5)));
    return f;
  };
  p.ground_height = raster([](double x, double y) {
    return 100.0 + 0.5 * std::exp(-((x - 10) * (x - 10) + (y - 8) * (y - 8)) / 4.0);
  });
  p.vegetation_height = raster([](double x, double y) { return (x > 12.0 && y > 4.0) ? 0.3 : 0.0; });
  p.obstacles = {{p.lower + Eigen::Vector2d(5.0, 7.0), 0.5}};
  p.inflation_radius = 0.3;
  p.tree_edges = {{p.lower + Eigen::Vector2d(2.0, 2.0), p.lower + Eigen::Vector2d(4.0, 5.0)}};
  for (int k = 0; k <= 8; ++k) p.path.push_back({p.lower + Eigen::Vector2d(2.0 + 2.0 * k, 2.0), k / 8.0});
  p.start = p.path.front().position;
  p.goal = p.path.back().position;
  p.goal_radius = 0.8;
  p.title = "test scene";
  return p;
}

TEST(report_PlanPng, ImageHasTheLayoutSizeAndTheMapScale) {
  test::TempDir dir;
  const std::string file = dir.path("plan.png");
  const PlanPicture p = scene();
  renderPlanPng(p, file);
  const PlanImageLayout l = planImageLayout(p, PlanImageOptions{});
  EXPECT_EQ(l.map_width, 400);   // 20 m at 20 px/m
  EXPECT_EQ(l.map_height, 200);  // 10 m
  EXPECT_GT(l.width, l.map_width);
  EXPECT_GT(l.height, l.map_height);
  const auto [w, h] = pngSize(file);
  EXPECT_EQ(w, std::uint32_t(l.width));
  EXPECT_EQ(h, std::uint32_t(l.height));
  EXPECT_FALSE(std::filesystem::exists(file + ".partial"));
}

TEST(report_PlanPng, LargeAreasAreScaledDownToTheMaximumSize) {
  PlanPicture p;
  p.upper = {1000.0, 250.0};
  PlanImageOptions o;
  o.max_size = 2000;
  const PlanImageLayout l = planImageLayout(p, o);
  EXPECT_LE(l.width, 2000);
  EXPECT_LE(l.height, 2000);
  EXPECT_LT(l.pixels_per_metre, o.pixels_per_metre);
  EXPECT_NEAR(double(l.map_width) / l.map_height, 4.0, 0.05);
}

TEST(report_PlanPng, MarkersObstaclesAndPathHaveTheirColours) {
  test::TempDir dir;
  const std::string file = dir.path("plan.png");
  const PlanPicture p = scene();
  renderPlanPng(p, file);
  const PlanImageLayout l = planImageLayout(p, PlanImageOptions{});
  const PngImage image(file);
  const Eigen::Vector2d o = p.lower;

  const Rgb8 start = image.pixel(l.toPixel(p.start));
  EXPECT_GT(start.g, 150);
  EXPECT_LT(start.r, 80);
  EXPECT_LT(start.b, 80);

  const Rgb8 obstacle = image.pixel(l.toPixel(p.obstacles[0].center));
  EXPECT_LT(obstacle.r, 60);
  EXPECT_LT(obstacle.g, 60);
  EXPECT_LT(obstacle.b, 60);

  const Rgb8 early = image.pixel(l.toPixel(o + Eigen::Vector2d(6.0, 2.0)));  // τ = 0.25
  const Rgb8 late = image.pixel(l.toPixel(o + Eigen::Vector2d(14.0, 2.0)));  // τ = 0.75
  EXPECT_GT(early.b, early.r);
  EXPECT_GT(late.r, late.b);
  EXPECT_GT(late.r, early.r);
  EXPECT_LT(late.b, early.b);
  const Rgba expected = traversabilityColour(0.25);
  EXPECT_NEAR(early.r, 255 * expected.r, 12);
  EXPECT_NEAR(early.b, 255 * expected.b, 12);

  const Rgb8 bare = image.pixel(l.toPixel(o + Eigen::Vector2d(16.0, 1.0)));  // flat, no vegetation
  EXPECT_NEAR(bare.r, bare.g, 10);
  EXPECT_GT(bare.r, 150);
  const Rgb8 grass = image.pixel(l.toPixel(o + Eigen::Vector2d(16.0, 6.0)));
  EXPECT_GT(grass.g, grass.r + 20);
  EXPECT_GT(grass.g, grass.b + 20);
}

TEST(report_PlanPng, UnknownGroundIsHatchedNotBlack) {
  test::TempDir dir;
  const std::string file = dir.path("plan.png");
  PlanPicture p = scene();
  for (double& v : p.ground_height.values) v = std::nan("");
  p.vegetation_height = {};
  renderPlanPng(p, file);
  const PlanImageLayout l = planImageLayout(p, PlanImageOptions{});
  const Rgb8 c = PngImage(file).pixel(l.toPixel(p.lower + Eigen::Vector2d(15.0, 5.0)));
  EXPECT_GT(c.r, 180);
  EXPECT_GT(c.g, 180);
}

TEST(report_PlanPng, HillShadingIsLitFromTheNorthWest) {
  test::TempDir dir;
  const auto greyAtCentre = [&](double sign) {
    PlanPicture p;
    p.upper = {10.0, 10.0};
    p.goal = {9.0, 9.0};
    RasterField& f = p.ground_height;
    f.cell = 0.5;
    f.cols = f.rows = 20;
    for (std::size_t j = 0; j < f.rows; ++j)
      for (std::size_t i = 0; i < f.cols; ++i) f.values.push_back(sign * 0.3 * (double(i) - double(j)) * f.cell);
    const std::string file = dir.path("hill.png");
    renderPlanPng(p, file);
    const Rgb8 c = PngImage(file).pixel(planImageLayout(p, PlanImageOptions{}).toPixel({5.0, 5.0}));
    EXPECT_NEAR(c.r, c.g, 6);  // grey
    return c.r;
  };
  // z = x − y rises to the south-east: its slope faces the north-west light.
  EXPECT_GT(greyAtCentre(1.0), greyAtCentre(-1.0) + 60);
}

TEST(report_PlanPng, RejectsBadPictures) {
  test::TempDir dir;
  const std::string file = dir.path("plan.png");
  EXPECT_THROW(renderPlanPng(PlanPicture{}, file), InputError);  // empty bounds
  PlanPicture p = scene();
  p.upper.y() = p.lower.y();
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  p = scene();
  p.path[3].position.x() = std::numeric_limits<double>::infinity();
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  p = scene();
  p.path[3].tau = 1.5;
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  p = scene();
  p.ground_height.values.pop_back();
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  p = scene();
  p.vegetation_height.values[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  p = scene();
  p.obstacles[0].radius = -1.0;
  EXPECT_THROW(renderPlanPng(p, file), InputError);
  PlanImageOptions o;
  o.pixels_per_metre = 0.0;
  EXPECT_THROW(renderPlanPng(scene(), file, o), InputError);
  EXPECT_FALSE(std::filesystem::exists(file));
}

TEST(report_PlanPng, UnwritablePathIsAnInputErrorNamingTheFile) {
  test::TempDir dir;
  const std::string file = dir.path("missing-dir/plan.png");
  try {
    renderPlanPng(scene(), file);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(file), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pe_rrtstar
