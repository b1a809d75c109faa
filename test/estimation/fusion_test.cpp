#include "pe_rrtstar/estimation/fusion.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

TEST(Fusion, WeightsAndVariancesFollowThePaper) {
  const PlaneEstimate ep{1.0, 0.1, -0.2, 0.04, 0.01, 0.02};
  const PlaneEstimate pro{0.8, 0.0, 0.0, 0.01, 0.03, 0.02};
  FusionWeights w;
  const PlaneEstimate s = fusePlanes(ep, pro, &w);
  EXPECT_DOUBLE_EQ(w.z, 0.04 / 0.05);
  EXPECT_DOUBLE_EQ(s.z, 0.8 * 0.8 + 0.2 * 1.0);
  EXPECT_DOUBLE_EQ(s.var_z, 0.04 * 0.01 / 0.05);
  EXPECT_DOUBLE_EQ(w.roll, 0.25);
  EXPECT_DOUBLE_EQ(s.roll, 0.75 * 0.1);
  EXPECT_DOUBLE_EQ(w.pitch, 0.5);
  EXPECT_DOUBLE_EQ(s.pitch, -0.1);
  EXPECT_LT(s.var_z, std::min(ep.var_z, pro.var_z));
}

TEST(Fusion, DegenerateVariances) {
  const PlaneEstimate certain{2.0, 0, 0, 0.0, 0.0, 0.0};
  const PlaneEstimate vague{1.0, 0, 0, 0.5, 0.5, 0.5};
  EXPECT_DOUBLE_EQ(fusePlanes(certain, vague).z, 2.0);
  EXPECT_DOUBLE_EQ(fusePlanes(vague, certain).z, 2.0);
  EXPECT_DOUBLE_EQ(fusePlanes(certain, certain).z, 2.0);
  const PlaneEstimate unknown{5.0, 0, 0, INFINITY, INFINITY, INFINITY};
  FusionWeights w;
  const PlaneEstimate s = fusePlanes(unknown, vague, &w);
  EXPECT_DOUBLE_EQ(s.z, 1.0);
  EXPECT_DOUBLE_EQ(s.var_z, 0.5);
  EXPECT_DOUBLE_EQ(w.z, 1.0);
  EXPECT_TRUE(std::isfinite(fusePlanes(vague, unknown).z));
}

}  // namespace
}  // namespace pe_rrtstar
