#pragma once
// Private: the parts of the plan picture, each drawn by one function (plan_png_map.cpp,
// plan_png_legend.cpp); renderPlanPng() (plan_png.cpp) calls them in painting order.

#include "pe_rrtstar/report/plan_picture.h"

#include <cairo.h>

namespace pe_rrtstar::report_detail {

/// Fixed sizes of the frame around the map, pixels.
struct FrameMetrics {
  static constexpr int kMargin = 16;        ///< Around the map and the legend.
  static constexpr int kTitleBand = 56;     ///< Above the map: title and coordinate line.
  static constexpr int kLegendWidth = 230;  ///< Right of the map.
  static constexpr int kLegendHeight = 450; ///< The image is at least this tall below the band.
};

// Map contents, in painting order. Each draws within the current clip (the map rectangle).
void drawGround(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o);
void drawVegetation(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o);
void drawTree(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);
void drawObstacles(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);
void drawGoalRegion(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);
void drawPath(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);
void drawStartGoalMarkers(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);

// Symbols shared by the map and the legend, centred at (x, y) pixels.
void drawStartSymbol(cairo_t* cr, double x, double y);
void drawGoalCross(cairo_t* cr, double x, double y);

// Outside the map (nothing is drawn over the map's data).
/// A scale bar with its left end at (x, y), of a nice round length at most `max_length` pixels.
void drawScaleBar(cairo_t* cr, const PlanImageLayout& l, double x, double y, double max_length);
/// A north arrow with its tip at (x, y), pointing up the image, labelled "N" on its left.
void drawNorthArrow(cairo_t* cr, double x, double y);
void drawTitle(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l);
void drawLegend(cairo_t* cr, const PlanPicture& p, const PlanImageLayout& l, const PlanImageOptions& o);

/// The largest 1, 2 or 5 × 10^k not above `limit` (> 0).
double niceLength(double limit);

}  // namespace pe_rrtstar::report_detail
