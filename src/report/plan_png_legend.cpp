// The parts of the plan picture outside the map: title band and legend.

#include "cairo_handle.h"
#include "plan_png_parts.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/report/colour_scheme.h"

#include <cstdio>
#include <string>

namespace pe_rrtstar::report_detail {
namespace {

constexpr double kBarWidth = 200.0;
constexpr double kBarHeight = 14.0;
constexpr double kFlatGroundGrey = 0.87;  // hill shading of flat ground (see hillshadeGrey)

void textColour(cairo_t* cr) { cairo_set_source_rgb(cr, 0.12, 0.12, 0.12); }

void outlineRect(cairo_t* cr, double x, double y, double w, double h) {
  cairo_rectangle(cr, x + 0.5, y + 0.5, w - 1.0, h - 1.0);
  cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

/// A horizontal colour bar at (x, y) sampling `colour(t)`, t in [0, 1], composited over
/// flat-ground grey (as the overlay appears on the map).
template <typename ColourAt>
void colourBar(cairo_t* cr, double x, double y, ColourAt colour) {
  cairo_rectangle(cr, x, y, kBarWidth, kBarHeight);
  cairo_set_source_rgb(cr, kFlatGroundGrey, kFlatGroundGrey, kFlatGroundGrey * 0.97);
  cairo_fill(cr);
  for (int k = 0; k < static_cast<int>(kBarWidth); ++k) {
    cairo_rectangle(cr, x + k, y, 1.0, kBarHeight);
    setColour(cr, colour((k + 0.5) / kBarWidth));
    cairo_fill(cr);
  }
  outlineRect(cr, x, y, kBarWidth, kBarHeight);
}

/// Tick marks and labels under a bar spanning values [0, full] at k·step.
void barTicks(cairo_t* cr, double x, double y, double full, double step) {
  textColour(cr);
  cairo_set_line_width(cr, 1.0);
  for (int k = 0; k * step <= full * (1.0 + 1e-9); ++k) {
    const double tx = x + kBarWidth * (k * step) / full;
    cairo_move_to(cr, tx, y);
    cairo_line_to(cr, tx, y + 4.0);
    cairo_stroke(cr);
    char label[32];
    std::snprintf(label, sizeof label, "%g", k * step);
    drawText(cr, tx, y + 16.0, label, 11.0, false, Align::kCenter);
  }
}

/// One symbol row: the symbol drawn by `symbol(cx, cy)` in a 30-pixel slot, then the label.
template <typename Symbol>
void symbolRow(cairo_t* cr, double x, double y, const std::string& label, Symbol symbol) {
  cairo_save(cr);
  symbol(x + 15.0, y);
  cairo_restore(cr);
  textColour(cr);
  drawText(cr, x + 38.0, y + 4.0, label, 12.0, false);
}

void pathSymbol(cairo_t* cr, double cx, double cy) {
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_move_to(cr, cx - 12.0, cy);
  cairo_line_to(cr, cx + 12.0, cy);
  cairo_set_line_width(cr, 7.5);
  cairo_set_source_rgba(cr, 0.05, 0.05, 0.08, 0.85);
  cairo_stroke_preserve(cr);
  PatternPtr g(cairo_pattern_create_linear(cx - 12.0, cy, cx + 12.0, cy));
  for (const double t : {0.0, 0.5, 1.0}) {
    const Rgba c = traversabilityColour(t);
    cairo_pattern_add_color_stop_rgb(g.get(), t, c.r, c.g, c.b);
  }
  cairo_set_source(cr, g.get());
  cairo_set_line_width(cr, 4.5);
  cairo_stroke(cr);
}

void treeSymbol(cairo_t* cr, double cx, double cy) {
  cairo_set_source_rgba(cr, 0.35, 0.35, 0.38, 0.8);
  cairo_set_line_width(cr, 0.9);
  cairo_move_to(cr, cx - 12.0, cy + 6.0);
  cairo_line_to(cr, cx - 2.0, cy);
  cairo_line_to(cr, cx + 12.0, cy - 6.0);
  cairo_move_to(cr, cx - 2.0, cy);
  cairo_line_to(cr, cx + 10.0, cy + 7.0);
  cairo_stroke(cr);
}

void obstacleSymbol(cairo_t* cr, double cx, double cy) {
  cairo_arc(cr, cx, cy, 6.0, 0.0, 2.0 * kPi);
  cairo_set_source_rgb(cr, 0.16, 0.14, 0.13);
  cairo_fill(cr);
}

void ringSymbol(cairo_t* cr, double cx, double cy) {
  const double dash[] = {4.0, 3.0};
  cairo_set_dash(cr, dash, 2, 0.0);
  cairo_arc(cr, cx, cy, 9.0, 0.0, 2.0 * kPi);
  cairo_set_source_rgb(cr, 0.86, 0.08, 0.08);
  cairo_set_line_width(cr, 1.6);
  cairo_stroke(cr);
}

void goalSymbol(cairo_t* cr, double cx, double cy) {
  cairo_arc(cr, cx, cy, 10.0, 0.0, 2.0 * kPi);
  cairo_set_source_rgba(cr, 0.86, 0.08, 0.08, 0.15);
  cairo_fill_preserve(cr);
  cairo_set_source_rgb(cr, 0.86, 0.08, 0.08);
  cairo_set_line_width(cr, 1.8);
  cairo_stroke(cr);
  drawGoalCross(cr, cx, cy);
}

}  // namespace

void drawTitle(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l) {
  textColour(cr);
  drawText(cr, l.map_left, 26.0, p.title.empty() ? "PE-RRT* plan" : p.title, 17.0, true);
  char line[256];
  std::snprintf(line, sizeof line, "x %.2f \u2013 %.2f m,  y %.2f \u2013 %.2f m,  %.3g px/m", p.lower.x(), p.upper.x(),
                p.lower.y(), p.upper.y(), l.pixels_per_metre);
  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  drawText(cr, l.map_left, 45.0, line, 11.5, false);
}

void drawLegend(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o) {
  const double x = l.map_left + l.map_width + FrameMetrics::kMargin;
  const double y = l.map_top;
  const double bx = x + 14.0;
  cairo_save(cr);
  cairo_rectangle(cr, x, y, FrameMetrics::kLegendWidth, FrameMetrics::kLegendHeight);
  cairo_set_source_rgb(cr, 0.985, 0.985, 0.98);
  cairo_fill(cr);
  outlineRect(cr, x, y, FrameMetrics::kLegendWidth, FrameMetrics::kLegendHeight);
  textColour(cr);
  drawText(cr, bx, y + 24.0, "Legend", 14.0, true);
  drawNorthArrow(cr, x + FrameMetrics::kLegendWidth - 22.0, y + 9.0);

  drawText(cr, bx, y + 50.0, "Vegetation height (m)", 12.0, false);
  const double full = o.vegetation_full_scale;
  colourBar(cr, bx, y + 57.0, [full](double t) { return vegetationColour(t * full, full); });
  barTicks(cr, bx, y + 57.0 + kBarHeight, full, niceLength(full / 3.0));

  textColour(cr);
  drawText(cr, bx, y + 110.0, "Traversability \u03c4 (path)", 12.0, false);
  colourBar(cr, bx, y + 117.0, [](double t) { return traversabilityColour(t); });
  barTicks(cr, bx, y + 117.0 + kBarHeight, 1.0, 0.25);

  double row = y + 172.0;
  const auto next = [&row]() { return row += 25.0; };
  symbolRow(cr, bx, row, "Start", [cr](double cx, double cy) { drawStartSymbol(cr, cx, cy); });
  symbolRow(cr, bx, next(), "Goal and goal region", [cr](double cx, double cy) { goalSymbol(cr, cx, cy); });
  symbolRow(cr, bx, next(), "Path, coloured by \u03c4", [cr](double cx, double cy) { pathSymbol(cr, cx, cy); });
  symbolRow(cr, bx, next(), "Planner tree", [cr](double cx, double cy) { treeSymbol(cr, cx, cy); });
  symbolRow(cr, bx, next(), "Obstacle", [cr](double cx, double cy) { obstacleSymbol(cr, cx, cy); });
  char ring[64];
  std::snprintf(ring, sizeof ring, "Inflated by %.2f m", p.inflation_radius);
  symbolRow(cr, bx, next(), ring, [cr](double cx, double cy) { ringSymbol(cr, cx, cy); });
  symbolRow(cr, bx, next(), "No ground data", [cr](double cx, double cy) {
    fillNoDataHatch(cr, cx - 12.0, cy - 7.0, 24.0, 14.0);
    outlineRect(cr, cx - 12.0, cy - 7.0, 24.0, 14.0);
  });

  textColour(cr);
  drawText(cr, bx, y + 368.0, "Scale", 12.0, false);
  drawScaleBar(cr, l, bx + 4.0, y + 376.0, kBarWidth - 20.0);

  cairo_set_source_rgb(cr, 0.35, 0.35, 0.35);
  drawText(cr, bx, y + FrameMetrics::kLegendHeight - 30.0, "Ground height hill-shaded,", 11.0, false);
  drawText(cr, bx, y + FrameMetrics::kLegendHeight - 15.0, "lit from the north-west", 11.0, false);
  cairo_restore(cr);
}

}  // namespace pe_rrtstar::report_detail
