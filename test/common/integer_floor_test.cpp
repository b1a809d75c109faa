#include "pe_rrtstar/common/integer_floor.h"

#include "pe_rrtstar/common/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pe_rrtstar {
namespace {

// The same as std::floor at integers, next to them, at ±0, across many magnitudes, and
// at the largest doubles below 2^63.
TEST(FloorToInt, EqualsStdFloor) {
  const auto same = [](double v) {
    ASSERT_EQ(floorToInt(v), static_cast<std::int64_t>(std::floor(v))) << std::hexfloat << v;
  };
  for (double k = -5.0; k <= 5.0; k += 1.0) {
    same(k);
    same(std::nextafter(k, -1e300));
    same(std::nextafter(k, 1e300));
    same(k + 0.5);
  }
  same(0.0);
  same(-0.0);
  same(std::numeric_limits<double>::denorm_min());
  same(-std::numeric_limits<double>::denorm_min());
  for (const double big : {0x1p52, 0x1p53, 0x1p62}) {
    same(big);
    same(-big);
    same(std::nextafter(big, 0.0));
    same(-std::nextafter(big, 0.0));
  }
  same(std::nextafter(0x1p63, 0.0));
  same(-0x1p63);
  SplitMix64 rng(3);
  for (int i = 0; i < 100000; ++i) {
    const double magnitude = std::pow(10.0, rng.uniform() * 18.0 - 6.0);
    same((rng.uniform() - 0.5) * magnitude);
  }
}

}  // namespace
}  // namespace pe_rrtstar
