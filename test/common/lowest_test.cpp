#include "pe_rrtstar/common/lowest.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "pe_rrtstar/common/random.h"

namespace pe_rrtstar {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OfferLowest, KeepsTheKLowestAscendingAgainstASort) {
  SplitMix64 rng(7);
  for (std::size_t k : {1u, 3u, 5u}) {
    std::array<double, 5> lowest;
    lowest.fill(kInf);
    std::vector<double> seen;
    for (int i = 0; i < 200; ++i) {
      const double v = std::floor(100.0 * rng.uniform());  // ties too
      seen.push_back(v);
      offerLowest(lowest.data(), k, v);
      std::vector<double> sorted = seen;
      std::sort(sorted.begin(), sorted.end());
      for (std::size_t j = 0; j < k; ++j) ASSERT_EQ(lowest[j], j < sorted.size() ? sorted[j] : kInf) << k << " " << i;
    }
  }
}

TEST(OfferLowest, PaddedUntilKValuesAndNaNNeverEnters) {
  std::array<float, 3> lowest;
  lowest.fill(std::numeric_limits<float>::infinity());
  offerLowest(lowest.data(), lowest.size(), 2.0f);
  offerLowest(lowest.data(), lowest.size(), std::numeric_limits<float>::quiet_NaN());
  offerLowest(lowest.data(), lowest.size(), -1.0f);
  EXPECT_EQ(lowest[0], -1.0f);
  EXPECT_EQ(lowest[1], 2.0f);
  EXPECT_TRUE(std::isinf(lowest[2]));
  offerLowest(lowest.data(), lowest.size(), 5.0f);
  offerLowest(lowest.data(), lowest.size(), 9.0f);  // above the third: stays out
  EXPECT_EQ(lowest[2], 5.0f);
}

}  // namespace
}  // namespace pe_rrtstar
