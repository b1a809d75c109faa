// renderPlanPng(): sets up the image, paints the parts in order, writes the PNG atomically.

#include "pe_rrtstar/common/text_io.h"

#include <filesystem>
#include "cairo_handle.h"
#include "plan_png_parts.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/report/plan_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace pe_rrtstar {
namespace report_detail {

SurfacePtr makeImageSurface(int width, int height) {
  SurfacePtr s(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height));
  if (cairo_surface_status(s.get()) != CAIRO_STATUS_SUCCESS)
    throw InputError("cannot create a " + std::to_string(width) + " x " + std::to_string(height) +
                     " pixel image: " + cairo_status_to_string(cairo_surface_status(s.get())));
  return s;
}

ContextPtr makeContext(cairo_surface_t* surface) {
  ContextPtr c(cairo_create(surface));
  if (cairo_status(c.get()) != CAIRO_STATUS_SUCCESS)
    throw InputError(std::string("cannot create a drawing context: ") + cairo_status_to_string(cairo_status(c.get())));
  return c;
}

unsigned int premultipliedArgb(const Rgba& c) {
  const auto byte = [](double v) { return static_cast<std::uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  const double a = std::clamp(c.a, 0.0, 1.0);
  return (byte(a) << 24) | (byte(c.r * a) << 16) | (byte(c.g * a) << 8) | byte(c.b * a);
}

void drawText(cairo_t* cr, double x, double y, const std::string& text, double size, bool bold, Align align) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, text.c_str(), &e);
  const double shift = align == Align::kLeft ? 0.0 : (align == Align::kCenter ? e.x_advance / 2.0 : e.x_advance);
  cairo_move_to(cr, x - shift, y);
  cairo_show_text(cr, text.c_str());
  cairo_new_path(cr);
}

void fillNoDataHatch(cairo_t* cr, double x, double y, double w, double h) {
  constexpr double kSpacing = 7.0;
  cairo_save(cr);
  cairo_rectangle(cr, x, y, w, h);
  cairo_clip(cr);
  cairo_set_source_rgb(cr, 0.96, 0.95, 0.93);
  cairo_paint(cr);
  for (double d = -h; d < w; d += kSpacing) {
    cairo_move_to(cr, x + d, y + h);
    cairo_line_to(cr, x + d + h, y);
  }
  cairo_set_source_rgb(cr, 0.80, 0.79, 0.77);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
  cairo_restore(cr);
}

namespace {

void drawMap(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o) {
  cairo_save(cr);
  cairo_rectangle(cr, l.map_left, l.map_top, l.map_width, l.map_height);
  cairo_clip(cr);
  drawGround(cr, p, l, o);
  drawVegetation(cr, p, l, o);
  if (o.draw_tree) drawTree(cr, p, l);
  drawObstacles(cr, p, l);
  drawGoalRegion(cr, p, l);
  drawPath(cr, p, l);
  drawStartGoalMarkers(cr, p, l);
  cairo_restore(cr);
  cairo_rectangle(cr, l.map_left - 0.5, l.map_top - 0.5, l.map_width + 1.0, l.map_height + 1.0);
  cairo_set_source_rgb(cr, 0.2, 0.2, 0.2);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void writePng(cairo_surface_t* surface, const std::string& path) {
  const std::string partial = path + ".partial";
  const cairo_status_t status = cairo_surface_write_to_png(surface, partial.c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    std::error_code ec;
    std::filesystem::remove(partial, ec);
    throw InputError("cannot write PNG '" + path + "': " + cairo_status_to_string(status));
  }
  commitPartialFile(partial, path);
}

}  // namespace
}  // namespace report_detail

void renderPlanPng(const PlanPicture& picture, const std::string& path, const PlanImageOptions& options) {
  using namespace report_detail;
  const PlanImageLayout layout = planImageLayout(picture, options);
  SurfacePtr surface = makeImageSurface(layout.width, layout.height);
  ContextPtr context = makeContext(surface.get());
  cairo_t* cr = context.get();
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  drawTitle(cr, picture, layout);
  drawMap(cr, picture, layout, options);
  drawLegend(cr, picture, layout, options);
  cairo_surface_flush(surface.get());
  writePng(surface.get(), path);
}

}  // namespace pe_rrtstar
