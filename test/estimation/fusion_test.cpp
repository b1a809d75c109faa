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

// The gate compares each angle against k standard deviations of both planes combined, and
// raises only the Pro-Plane's variance of an angle that differs by more.
TEST(Fusion, AnglesGatedWhereThePlanesDisagree) {
  const PlaneEstimate ep{1.0, 0.30, 0.02, 0.01, 0.0004, 0.0004};
  const PlaneEstimate pro{0.2, 0.00, 0.00, 0.01, 0.0001, 0.0001};  // roll 13 sigmas off, pitch 0.9
  EXPECT_TRUE(anglesDisagree(ep, pro, 3.0));
  EXPECT_TRUE(anglesDisagree(pro, ep, 3.0));
  EXPECT_FALSE(anglesDisagree(ep, pro, 20.0));
  EXPECT_FALSE(anglesDisagree(ep, pro, 0.0)) << "0 compares nothing";
  const PlaneEstimate g = withAnglesGated(pro, ep, 3.0);
  EXPECT_DOUBLE_EQ(g.var_roll, 0.30 * 0.30);
  EXPECT_DOUBLE_EQ(g.var_pitch, pro.var_pitch) << "pitch agrees within 3 sigmas";
  EXPECT_EQ(g.z, pro.z);
  EXPECT_EQ(g.var_z, pro.var_z);
  EXPECT_EQ(g.roll, pro.roll);
  // Fused, the EP-Plane's roll now dominates: weight of the Pro-Plane 0.0004 / (0.0004 + 0.09).
  FusionWeights w;
  fusePlanes(ep, g, &w);
  EXPECT_NEAR(w.roll, 0.0004 / 0.0904, 1e-12);
  // Within the gate nothing changes; a variance already above the square is kept.
  EXPECT_DOUBLE_EQ(withAnglesGated(pro, ep, 20.0).var_roll, pro.var_roll);
  PlaneEstimate wide = pro;
  wide.var_roll = 0.2;
  EXPECT_DOUBLE_EQ(withAnglesGated(wide, ep, 0.5).var_roll, 0.2);
}

TEST(Fusion, TheGateIgnoresUnknownAngles) {
  const PlaneEstimate pro{0.0, 0.0, 0.0, 0.01, 0.0001, 0.0001};
  const PlaneEstimate nan_ep{0.0, NAN, NAN, 0.01, 0.0004, 0.0004};
  const PlaneEstimate vague_ep{0.0, 1.0, 1.0, 0.01, INFINITY, INFINITY};
  for (const PlaneEstimate& ep : {nan_ep, vague_ep}) {
    EXPECT_FALSE(anglesDisagree(ep, pro, 3.0));
    const PlaneEstimate g = withAnglesGated(pro, ep, 3.0);
    EXPECT_EQ(g.var_roll, pro.var_roll);
    EXPECT_EQ(g.var_pitch, pro.var_pitch);
  }
}

}  // namespace
}  // namespace pe_rrtstar
