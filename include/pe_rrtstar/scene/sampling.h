#pragma once
/// \file
/// Random variates and smooth noise built on SplitMix64 only, so that a scene's bytes are
/// the same on every platform (no std::*_distribution, whose output is unspecified).

#include "pe_rrtstar/common/random.h"

#include <cmath>
#include <cstdint>

namespace pe_rrtstar {

/// A standard normal variate by the Box–Muller transform: two uniforms, one normal (the
/// second variate is discarded so that every call consumes exactly two draws).
inline double standardNormal(SplitMix64& rng) {
  const double u1 = 1.0 - rng.uniform();  // (0, 1]: the logarithm stays finite
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

/// An exponential variate with the given mean (> 0), by inversion.
inline double exponential(SplitMix64& rng, double mean) { return -mean * std::log(1.0 - rng.uniform()); }

/// A uniform variate in [lo, hi).
inline double uniformIn(SplitMix64& rng, double lo, double hi) { return lo + (hi - lo) * rng.uniform(); }

/// Seeded 2D value noise: uniform values in [0, 1) on the integer lattice, blended with a
/// C1 smoothstep, so the field is continuous with continuous first derivatives. Sample it
/// at (x / spacing, y / spacing) for features about `spacing` metres wide.
class ValueNoise2D {
 public:
  explicit ValueNoise2D(std::uint64_t seed) : seed_(seed) {}

  /// Noise at (u, v) in lattice units, in [0, 1).
  double operator()(double u, double v) const {
    const double fu = std::floor(u), fv = std::floor(v);
    const auto iu = static_cast<std::int64_t>(fu), iv = static_cast<std::int64_t>(fv);
    const double su = smooth(u - fu), sv = smooth(v - fv);
    const double a = lattice(iu, iv), b = lattice(iu + 1, iv);
    const double c = lattice(iu, iv + 1), d = lattice(iu + 1, iv + 1);
    return (a + (b - a) * su) * (1.0 - sv) + (c + (d - c) * su) * sv;
  }

 private:
  static double smooth(double t) { return t * t * (3.0 - 2.0 * t); }
  double lattice(std::int64_t i, std::int64_t j) const {
    return SplitMix64(mixSeed(mixSeed(seed_, static_cast<std::uint64_t>(i)), static_cast<std::uint64_t>(j))).uniform();
  }
  std::uint64_t seed_;
};

}  // namespace pe_rrtstar
