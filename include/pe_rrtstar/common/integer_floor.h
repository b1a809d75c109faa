#pragma once
/// \file
/// floor() as an integer, inline.

#include <cstdint>

namespace pe_rrtstar {

/// ⌊v⌋ as an integer, the same as static_cast<std::int64_t>(std::floor(v)), without the
/// call into libm that std::floor is on baseline x86-64 (no SSE4.1 rounding instruction):
/// the grids' cell computations take it for every point they read.
/// \pre v is finite and |v| < 2^63.
inline std::int64_t floorToInt(double v) {
  const auto t = static_cast<std::int64_t>(v);  // toward zero; exact back in double below 2^53
  return static_cast<double>(t) > v ? t - 1 : t;
}

}  // namespace pe_rrtstar
