#include "pe_rrtstar/report/colour_scheme.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace pe_rrtstar {
namespace {

struct Stop {
  double at;
  double r, g, b;
};

/// Piecewise-linear interpolation between stops sorted by `at`; t is clamped to the ends.
template <std::size_t N>
Rgba interpolate(const std::array<Stop, N>& stops, double t) {
  if (t <= stops.front().at) return {stops.front().r, stops.front().g, stops.front().b, 1.0};
  for (std::size_t k = 1; k < N; ++k) {
    if (t <= stops[k].at) {
      const Stop& a = stops[k - 1];
      const Stop& b = stops[k];
      const double w = (t - a.at) / (b.at - a.at);
      return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b), 1.0};
    }
  }
  return {stops.back().r, stops.back().g, stops.back().b, 1.0};
}

}  // namespace

Rgba traversabilityColour(double tau) {
  if (std::isnan(tau)) return {0.5, 0.5, 0.5, 1.0};
  // Saturated blue → violet → red: red rises and blue falls monotonically.
  static constexpr std::array<Stop, 3> kStops{{
      {0.0, 0.10, 0.35, 0.95},
      {0.5, 0.62, 0.18, 0.72},
      {1.0, 0.92, 0.10, 0.08},
  }};
  return interpolate(kStops, std::clamp(tau, 0.0, 1.0));
}

Rgba vegetationColour(double height, double full_scale) {
  constexpr double kBareGround = 0.01;  // m: at or below this, no vegetation is drawn
  constexpr double kOpacity = 0.6;
  if (std::isnan(height) || height <= kBareGround || !(full_scale > 0.0)) return {0.0, 0.0, 0.0, 0.0};
  static constexpr std::array<Stop, 4> kStops{{
      {0.0, 0.78, 0.91, 0.55},   // light green: short grass
      {0.45, 0.27, 0.62, 0.22},  // green
      {0.75, 0.10, 0.38, 0.12},  // dark green: dense tall vegetation
      {1.0, 0.50, 0.33, 0.14},   // brown: shrubs at and above full scale
  }};
  const double t = std::clamp(height / full_scale, 0.0, 1.0);
  Rgba c = interpolate(kStops, t);
  c.a = kOpacity * std::min(1.0, t / 0.1);
  return c;
}

}  // namespace pe_rrtstar
