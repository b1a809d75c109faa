#include "pe_rrtstar/estimation/traversability.h"

#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

TerrainEstimate withPlanes(double surf_z, const PlaneEstimate& support) {
  TerrainEstimate e;
  e.has_surface = true;
  e.surf.status = SurfPlaneStatus::kOk;
  e.surf.center.z() = surf_z;
  e.support = support;
  return e;
}

TEST(Traversability, FormulaOfThePaper) {
  TraversabilityModel m;
  TerrainEstimate e = withPlanes(0.1, {0.0, 0.1, 0.2, 0.001, 0.002, 0.003});
  m.evaluate(e);
  const double s = std::acos(std::cos(0.1) * std::cos(0.2));
  const double eps = 0.001 + m.mu * 0.005;
  EXPECT_NEAR(e.slope, s, 1e-12);
  EXPECT_NEAR(e.uncertainty, eps, 1e-15);
  EXPECT_NEAR(e.vegetation_height, 0.1, 1e-15);
  EXPECT_NEAR(e.traversability,
              m.alpha_slope * s / m.s_crit + m.alpha_uncertainty * eps / m.eps_crit + m.alpha_height * 0.1 / m.h_crit,
              1e-12);
  EXPECT_FALSE(e.obstacle);
  EXPECT_TRUE(e.traversable());
}

// s_crit is the steepest slope the robot climbs: at or above it τ is at least 1 whatever the
// other terms (their weighted sum alone would stay at about α1 = 0.5 there); just below it
// the paper's formula stands. A steep slope is not an obstacle: nothing to inflate.
TEST(Traversability, SlopeAtOrAboveSCritIsNotTraversable) {
  const TraversabilityModel m;
  for (const double pitch : {m.s_crit + 1e-6, m.s_crit + 0.01, 0.9}) {  // acos rounds s_crit itself
    TerrainEstimate e = withPlanes(0.0, {0.0, 0.0, pitch, 0.0, 0.0, 0.0});
    m.evaluate(e);
    EXPECT_GE(e.traversability, 1.0) << "pitch " << pitch;
    EXPECT_FALSE(e.obstacle);
    EXPECT_FALSE(e.traversable());
  }
  TerrainEstimate below = withPlanes(0.0, {0.0, 0.0, m.s_crit - 0.01, 0.0, 0.0, 0.0});
  m.evaluate(below);
  EXPECT_NEAR(below.traversability, m.alpha_slope * (m.s_crit - 0.01) / m.s_crit, 1e-12);
  EXPECT_TRUE(below.traversable());
}

TEST(Traversability, LimitedKeepsLargerSumsAndRejectsNonFinite) {
  const TraversabilityModel m;
  EXPECT_DOUBLE_EQ(m.limited(0.4, 0.1), 0.4);
  EXPECT_DOUBLE_EQ(m.limited(0.4, m.s_crit), 1.0);
  EXPECT_DOUBLE_EQ(m.limited(1.3, m.s_crit + 0.2), 1.3);
  EXPECT_DOUBLE_EQ(m.limited(NAN, 0.1), 1.0);
  EXPECT_DOUBLE_EQ(m.limited(0.4, NAN), 1.0);
}

TEST(Traversability, TallVegetationIsAnObstacle) {
  TraversabilityModel m;
  TerrainEstimate e = withPlanes(m.h_crit + 0.01, {0.0, 0, 0, 0, 0, 0});
  m.evaluate(e);
  EXPECT_TRUE(e.obstacle);
  EXPECT_FALSE(e.traversable());
}

TEST(Traversability, SurfaceBelowTheSupportCountsAsNoVegetation) {
  TraversabilityModel m;
  TerrainEstimate e = withPlanes(-0.05, {0.0, 0, 0, 0, 0, 0});
  m.evaluate(e);
  EXPECT_DOUBLE_EQ(e.traversability, 0.0);
  EXPECT_LT(e.vegetation_height, 0.0);
}

TEST(Traversability, InvalidParametersAreNamed) {
  auto expectInvalid = [](TraversabilityModel m, const std::string& fragment) {
    try {
      m.validate();
      FAIL() << fragment;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  TraversabilityModel m;
  m.alpha_slope = 0.6;
  expectInvalid(m, "sum to 1");
  m = {};
  m.h_crit = -0.1;
  expectInvalid(m, "'h_crit'");
  m = {};
  m.eps_crit = 0.0;
  expectInvalid(m, "'eps_crit'");
  m = {};
  m.mu = NAN;
  expectInvalid(m, "'mu'");
  EXPECT_NO_THROW(TraversabilityModel{}.validate());
}

}  // namespace
}  // namespace pe_rrtstar
