#include "pe_rrtstar/report/colour_scheme.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

TEST(report_Colours, TraversabilityGoesFromBlueToRedMonotonically) {
  const Rgba easy = traversabilityColour(0.0);
  const Rgba hard = traversabilityColour(1.0);
  EXPECT_GT(easy.b, 0.8);
  EXPECT_LT(easy.r, 0.2);
  EXPECT_GT(hard.r, 0.8);
  EXPECT_LT(hard.b, 0.2);
  Rgba previous = easy;
  for (int k = 1; k <= 100; ++k) {
    const Rgba c = traversabilityColour(k / 100.0);
    EXPECT_GE(c.r, previous.r);
    EXPECT_LE(c.b, previous.b);
    EXPECT_DOUBLE_EQ(c.a, 1.0);
    previous = c;
  }
  EXPECT_DOUBLE_EQ(traversabilityColour(-1.0).b, easy.b);  // clamped
  EXPECT_DOUBLE_EQ(traversabilityColour(2.0).r, hard.r);
}

TEST(report_Colours, VegetationIsTransparentOnBareOrUnknownGroundAndBrownAtFullScale) {
  EXPECT_DOUBLE_EQ(vegetationColour(0.0, 0.6).a, 0.0);
  EXPECT_DOUBLE_EQ(vegetationColour(-0.2, 0.6).a, 0.0);
  EXPECT_DOUBLE_EQ(vegetationColour(std::nan(""), 0.6).a, 0.0);
  const Rgba grass = vegetationColour(0.1, 0.6);
  EXPECT_GT(grass.g, grass.r);
  EXPECT_GT(grass.a, 0.5);
  const Rgba shrub = vegetationColour(0.9, 0.6);
  EXPECT_GT(shrub.r, shrub.g);  // brown
  EXPECT_GT(shrub.g, shrub.b);
}

}  // namespace
}  // namespace pe_rrtstar
