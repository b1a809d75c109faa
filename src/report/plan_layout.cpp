// Validation of plan pictures and options, and the image layout.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/report/plan_picture.h"

#include "plan_png_parts.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace pe_rrtstar {
namespace {

std::string str(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

std::string str(const Eigen::Vector2d& v) { return "(" + str(v.x()) + ", " + str(v.y()) + ")"; }

void requireFinite(const Eigen::Vector2d& v, const std::string& what) {
  if (!v.allFinite()) throw InputError("plan picture: " + what + " is not finite: " + str(v));
}

void requireRadius(double r, const std::string& what) {
  if (!std::isfinite(r) || r < 0.0) throw InputError("plan picture: " + what + " must be finite and >= 0, got " + str(r));
}

void validateRaster(const RasterField& f, const std::string& name) {
  if (f.cols == 0 && f.rows == 0 && f.values.empty()) return;
  if (f.cols == 0 || f.rows == 0)
    throw InputError("plan picture: " + name + " has " + std::to_string(f.cols) + " x " +
                     std::to_string(f.rows) + " cells (both must be > 0, or both 0 for none)");
  constexpr std::size_t kMaxCells = 32767;  // cairo's largest image side
  if (f.cols > kMaxCells || f.rows > kMaxCells)
    throw InputError("plan picture: " + name + " has " + std::to_string(f.cols) + " x " + std::to_string(f.rows) +
                     " cells; at most " + std::to_string(kMaxCells) + " a side can be drawn (resample it)");
  if (!std::isfinite(f.cell) || f.cell <= 0.0)
    throw InputError("plan picture: " + name + ".cell must be finite and > 0, got " + str(f.cell));
  requireFinite(f.origin, name + ".origin");
  if (f.values.size() != f.cols * f.rows)
    throw InputError("plan picture: " + name + " has " + std::to_string(f.values.size()) + " values for " +
                     std::to_string(f.cols) + " x " + std::to_string(f.rows) + " cells");
  const auto bad = std::find_if(f.values.begin(), f.values.end(), [](double v) { return std::isinf(v); });
  if (bad != f.values.end())
    throw InputError("plan picture: " + name + " value " + std::to_string(bad - f.values.begin()) +
                     " is infinite (use NaN for unknown)");
}

void validateBounds(const PlanPicture& p) {
  requireFinite(p.lower, "lower");
  requireFinite(p.upper, "upper");
  if (!(p.upper.x() > p.lower.x()) || !(p.upper.y() > p.lower.y()))
    throw InputError("plan picture: empty bounds, lower " + str(p.lower) + " upper " + str(p.upper) +
                     " (need upper > lower in x and y)");
}

void validateGeometry(const PlanPicture& p) {
  for (std::size_t k = 0; k < p.obstacles.size(); ++k) {
    requireFinite(p.obstacles[k].center, "obstacles[" + std::to_string(k) + "].center");
    requireRadius(p.obstacles[k].radius, "obstacles[" + std::to_string(k) + "].radius");
  }
  requireRadius(p.inflation_radius, "inflation_radius");
  for (std::size_t k = 0; k < p.tree_edges.size(); ++k) {
    requireFinite(p.tree_edges[k].first, "tree_edges[" + std::to_string(k) + "].first");
    requireFinite(p.tree_edges[k].second, "tree_edges[" + std::to_string(k) + "].second");
  }
  for (std::size_t k = 0; k < p.path.size(); ++k) {
    requireFinite(p.path[k].position, "path[" + std::to_string(k) + "].position");
    const double tau = p.path[k].tau;
    if (!(tau >= 0.0 && tau <= 1.0))
      throw InputError("plan picture: path[" + std::to_string(k) + "].tau must be in [0, 1], got " + str(tau));
  }
  requireFinite(p.start, "start");
  requireFinite(p.goal, "goal");
  requireRadius(p.goal_radius, "goal_radius");
}

}  // namespace

void PlanImageOptions::validate() const {
  if (!std::isfinite(pixels_per_metre) || pixels_per_metre <= 0.0)
    throw InputError("plan image options: pixels_per_metre must be finite and > 0, got " + str(pixels_per_metre));
  if (max_size < 600 || max_size > 20000)
    throw InputError("plan image options: max_size must be in [600, 20000] pixels, got " + std::to_string(max_size));
  if (!std::isfinite(vegetation_full_scale) || vegetation_full_scale <= 0.0)
    throw InputError("plan image options: vegetation_full_scale must be finite and > 0 m, got " +
                     str(vegetation_full_scale));
  if (!std::isfinite(hillshade_exaggeration) || hillshade_exaggeration <= 0.0)
    throw InputError("plan image options: hillshade_exaggeration must be finite and > 0, got " +
                     str(hillshade_exaggeration));
}

void validatePlanPicture(const PlanPicture& picture) {
  validateBounds(picture);
  validateRaster(picture.ground_height, "ground_height");
  validateRaster(picture.vegetation_height, "vegetation_height");
  validateGeometry(picture);
}

PlanImageLayout planImageLayout(const PlanPicture& picture, const PlanImageOptions& options) {
  using F = report_detail::FrameMetrics;
  validatePlanPicture(picture);
  options.validate();
  const Eigen::Vector2d extent = picture.upper - picture.lower;
  const double room_w = options.max_size - 3 * F::kMargin - F::kLegendWidth;
  const double room_h = options.max_size - F::kTitleBand - F::kMargin;
  const double ppm = std::min({options.pixels_per_metre, room_w / extent.x(), room_h / extent.y()});

  PlanImageLayout l;
  l.pixels_per_metre = ppm;
  l.lower = picture.lower;
  l.map_width = std::max(1, static_cast<int>(std::lround(extent.x() * ppm)));
  l.map_height = std::max(1, static_cast<int>(std::lround(extent.y() * ppm)));
  l.map_left = F::kMargin;
  l.map_top = F::kTitleBand;
  l.width = l.map_left + l.map_width + 2 * F::kMargin + F::kLegendWidth;
  l.height = l.map_top + std::max(l.map_height, F::kLegendHeight) + F::kMargin;
  return l;
}

}  // namespace pe_rrtstar
