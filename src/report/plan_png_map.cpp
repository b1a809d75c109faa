// The map part of the plan picture: rasters, geometry, markers, scale bar.

#include "cairo_handle.h"
#include "plan_png_parts.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/report/colour_scheme.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <cstddef>

namespace pe_rrtstar::report_detail {
namespace {

const Rgba kObstacleColour{0.16, 0.14, 0.13, 1.0};
const Rgba kRingColour{0.86, 0.08, 0.08, 1.0};
const Rgba kStartColour{0.10, 0.72, 0.18, 1.0};
const Rgba kGoalColour{0.86, 0.08, 0.08, 1.0};
const Rgba kWhite{1.0, 1.0, 1.0, 1.0};

/// Height difference per metre along one axis at cell k of a line of n cells, from the
/// neighbours (central where both are known, one-sided otherwise); 0 if neither is.
template <typename Get>
double derivative(Get z, std::size_t k, std::size_t n, double cell) {
  const double c = z(k);
  const double prev = k > 0 ? z(k - 1) : std::nan("");
  const double next = k + 1 < n ? z(k + 1) : std::nan("");
  if (!std::isnan(prev) && !std::isnan(next)) return (next - prev) / (2.0 * cell);
  if (!std::isnan(next)) return (next - c) / cell;
  if (!std::isnan(prev)) return (c - prev) / cell;
  return 0.0;
}

/// Lambertian shading of the surface with gradient (gx, gy) lit from the north-west
/// (azimuth 315°) at 45° elevation, as a grey level in [0.30, 1]: flat ground is a light
/// grey (0.87), slopes facing the light brighter, slopes facing away darker.
double hillshadeGrey(double gx, double gy) {
  const Eigen::Vector3d light(-0.5, 0.5, std::sqrt(0.5));  // unit vector towards the light
  const Eigen::Vector3d n = Eigen::Vector3d(-gx, -gy, 1.0).normalized();
  const double lambert = std::max(0.0, n.dot(light));
  return 0.30 + 0.70 * std::min(1.0, 1.16 * lambert);
}

/// Image of a raster (one pixel a cell, north row first), coloured by `colour(i, j)`.
template <typename ColourOf>
SurfacePtr rasterImage(const RasterField& f, ColourOf colour) {
  SurfacePtr image = makeImageSurface(static_cast<int>(f.cols), static_cast<int>(f.rows));
  cairo_surface_flush(image.get());
  unsigned char* data = cairo_image_surface_get_data(image.get());
  const int stride = cairo_image_surface_get_stride(image.get());
  for (std::size_t r = 0; r < f.rows; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    const std::size_t j = f.rows - 1 - r;
    for (std::size_t i = 0; i < f.cols; ++i) row[i] = premultipliedArgb(colour(i, j));
  }
  cairo_surface_mark_dirty(image.get());
  return image;
}

/// Paints a raster image over the field's cells, smoothly interpolated when enlarged.
void paintRaster(cairo_t* cr, const RasterField& f, cairo_surface_t* image, const PlanImageLayout& l) {
  const double scale = f.cell * l.pixels_per_metre;
  const Eigen::Vector2d top_left = l.toPixel(f.origin + Eigen::Vector2d(0.0, f.cell * double(f.rows)));
  cairo_save(cr);
  cairo_translate(cr, top_left.x(), top_left.y());
  cairo_scale(cr, scale, scale);
  cairo_rectangle(cr, 0.0, 0.0, double(f.cols), double(f.rows));
  cairo_clip(cr);
  cairo_set_source_surface(cr, image, 0.0, 0.0);
  cairo_pattern_t* pattern = cairo_get_source(cr);  // owned by cr
  cairo_pattern_set_extend(pattern, CAIRO_EXTEND_PAD);
  cairo_pattern_set_filter(pattern, scale > 1.0 ? CAIRO_FILTER_BILINEAR : CAIRO_FILTER_GOOD);
  cairo_paint(cr);
  cairo_restore(cr);
}

void circlePath(cairo_t* cr, const Eigen::Vector2d& c, double radius_px) {
  cairo_new_sub_path(cr);
  cairo_arc(cr, c.x(), c.y(), radius_px, 0.0, 2.0 * kPi);
}

}  // namespace

void drawGround(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o) {
  fillNoDataHatch(cr, l.map_left, l.map_top, l.map_width, l.map_height);
  const RasterField& f = p.ground_height;
  if (f.empty()) return;
  const double ex = o.hillshade_exaggeration;
  SurfacePtr image = rasterImage(f, [&](std::size_t i, std::size_t j) {
    if (std::isnan(f.at(i, j))) return Rgba{0.0, 0.0, 0.0, 0.0};
    const double gx = derivative([&](std::size_t k) { return f.at(k, j); }, i, f.cols, f.cell);
    const double gy = derivative([&](std::size_t k) { return f.at(i, k); }, j, f.rows, f.cell);
    const double grey = hillshadeGrey(ex * gx, ex * gy);
    return Rgba{grey, grey, grey * 0.97, 1.0};
  });
  paintRaster(cr, f, image.get(), l);
}

void drawVegetation(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o) {
  const RasterField& f = p.vegetation_height;
  if (f.empty()) return;
  SurfacePtr image = rasterImage(f, [&](std::size_t i, std::size_t j) {
    return vegetationColour(f.at(i, j), o.vegetation_full_scale);
  });
  paintRaster(cr, f, image.get(), l);
}

void drawTree(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  if (p.tree_edges.empty()) return;
  cairo_save(cr);
  cairo_set_line_width(cr, 0.7);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_source_rgba(cr, 0.35, 0.35, 0.38, 0.55);
  for (const auto& [a, b] : p.tree_edges) {
    const Eigen::Vector2d pa = l.toPixel(a);
    const Eigen::Vector2d pb = l.toPixel(b);
    cairo_move_to(cr, pa.x(), pa.y());
    cairo_line_to(cr, pb.x(), pb.y());
  }
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawObstacles(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  cairo_save(cr);
  for (const CircleObstacle& o : p.obstacles) circlePath(cr, l.toPixel(o.center), std::max(1.5, o.radius * l.pixels_per_metre));
  setColour(cr, kObstacleColour);
  cairo_fill(cr);
  if (p.inflation_radius > 0.0) {
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 1.6);
    setColour(cr, kRingColour);
    for (const CircleObstacle& o : p.obstacles) {
      circlePath(cr, l.toPixel(o.center), (o.radius + p.inflation_radius) * l.pixels_per_metre);
      cairo_stroke(cr);  // one ring at a time, so each starts its own dash pattern
    }
  }
  cairo_restore(cr);
}

void drawGoalRegion(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  const double r = p.goal_radius * l.pixels_per_metre;
  if (r <= 0.0) return;
  cairo_save(cr);
  circlePath(cr, l.toPixel(p.goal), r);
  setColour(cr, Rgba{kGoalColour.r, kGoalColour.g, kGoalColour.b, 0.15});
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 1.8);
  setColour(cr, kGoalColour);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawPath(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  if (p.path.empty()) return;
  cairo_save(cr);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const PathPoint& q : p.path) {  // dark casing under the whole line
    const Eigen::Vector2d px = l.toPixel(q.position);
    cairo_line_to(cr, px.x(), px.y());
  }
  if (p.path.size() == 1) cairo_rel_line_to(cr, 0.0, 0.0);
  cairo_set_line_width(cr, 7.5);
  cairo_set_source_rgba(cr, 0.05, 0.05, 0.08, 0.85);
  cairo_stroke(cr);
  cairo_set_line_width(cr, 4.5);
  for (std::size_t k = 0; k + 1 < p.path.size(); ++k) {  // each segment a gradient between its ends
    const Eigen::Vector2d a = l.toPixel(p.path[k].position);
    const Eigen::Vector2d b = l.toPixel(p.path[k + 1].position);
    PatternPtr gradient(cairo_pattern_create_linear(a.x(), a.y(), b.x(), b.y()));
    const Rgba ca = traversabilityColour(p.path[k].tau);
    const Rgba cb = traversabilityColour(p.path[k + 1].tau);
    cairo_pattern_add_color_stop_rgb(gradient.get(), 0.0, ca.r, ca.g, ca.b);
    cairo_pattern_add_color_stop_rgb(gradient.get(), 1.0, cb.r, cb.g, cb.b);
    cairo_set_source(cr, gradient.get());
    cairo_move_to(cr, a.x(), a.y());
    cairo_line_to(cr, b.x(), b.y());
    cairo_stroke(cr);
  }
  cairo_restore(cr);
}

void drawStartSymbol(cairo_t* cr, double x, double y) {
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 7.0, 0.0, 2.0 * kPi);
  setColour(cr, kStartColour);
  cairo_fill_preserve(cr);
  cairo_set_line_width(cr, 2.0);
  setColour(cr, kWhite);
  cairo_stroke_preserve(cr);
  cairo_new_path(cr);
  cairo_arc(cr, x, y, 8.0, 0.0, 2.0 * kPi);
  cairo_set_line_width(cr, 1.0);
  cairo_set_source_rgba(cr, 0.0, 0.0, 0.0, 0.8);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawGoalCross(cairo_t* cr, double x, double y) {
  constexpr double kArm = 7.0;
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, x - kArm, y - kArm);
  cairo_line_to(cr, x + kArm, y + kArm);
  cairo_move_to(cr, x - kArm, y + kArm);
  cairo_line_to(cr, x + kArm, y - kArm);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_width(cr, 6.0);
  setColour(cr, kWhite);
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, 3.0);
  setColour(cr, kGoalColour);
  cairo_stroke(cr);
  cairo_restore(cr);
}

void drawStartGoalMarkers(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  const Eigen::Vector2d goal = l.toPixel(p.goal);
  drawGoalCross(cr, goal.x(), goal.y());
  const Eigen::Vector2d start = l.toPixel(p.start);
  drawStartSymbol(cr, start.x(), start.y());
}

double niceLength(double limit) {
  const double decade = std::pow(10.0, std::floor(std::log10(limit)));
  for (const double m : {5.0, 2.0, 1.0})
    if (m * decade <= limit * (1.0 + 1e-9)) return m * decade;
  return decade;
}

void drawScaleBar(cairo_t* cr, const PlanImageLayout& l, double x, double y, double max_length) {
  const double metres = niceLength(std::min(max_length, double(l.map_width)) / l.pixels_per_metre);
  const double len = metres * l.pixels_per_metre;
  char label[32];
  if (metres >= 1000.0) std::snprintf(label, sizeof label, "%g km", metres / 1000.0);
  else std::snprintf(label, sizeof label, "%g m", metres);
  cairo_save(cr);
  cairo_set_line_width(cr, 1.0);
  for (int quarter = 0; quarter < 4; ++quarter) {  // alternating dark and light quarters
    cairo_rectangle(cr, x + quarter * len / 4.0 + 0.5, y + 0.5, len / 4.0, 6.0);
    const double shade = quarter % 2 == 0 ? 0.1 : 1.0;
    cairo_set_source_rgb(cr, shade, shade, shade);
    cairo_fill_preserve(cr);
    cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
    cairo_stroke(cr);
  }
  drawText(cr, x, y + 20.0, "0", 11.0, false, Align::kCenter);
  drawText(cr, x + len, y + 20.0, label, 11.0, false, Align::kCenter);
  cairo_restore(cr);
}

void drawNorthArrow(cairo_t* cr, double x, double y) {
  cairo_save(cr);
  cairo_new_path(cr);
  cairo_move_to(cr, x, y);
  cairo_line_to(cr, x + 7.0, y + 22.0);
  cairo_line_to(cr, x, y + 16.0);
  cairo_line_to(cr, x - 7.0, y + 22.0);
  cairo_close_path(cr);
  cairo_set_source_rgb(cr, 0.1, 0.1, 0.1);
  cairo_fill(cr);
  drawText(cr, x - 11.0, y + 19.0, "N", 13.0, true, Align::kRight);
  cairo_restore(cr);
}

}  // namespace pe_rrtstar::report_detail
