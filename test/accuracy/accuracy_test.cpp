// The estimator against the scene generator's truth, one seed a preset (docs/accuracy.md
// has five). The obstacle and height targets of issue 5 hold and are asserted as such; the
// roll/pitch RMSE target (2°) is not met (docs/accuracy.md says why), so the angle
// assertions are regression bounds at the measured level, not the target.
#include "accuracy_study.h"

#include "pe_rrtstar/common/angles.h"
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <tuple>

namespace pe_rrtstar::study {
namespace {

class AccuracyOnPreset : public ::testing::TestWithParam<const char*> {};

TEST_P(AccuracyOnPreset, ObstacleAndHeightTargetsAngleBounds) {
  const SceneAccuracy a = runScene(GetParam(), 1, EstimatorParameters{});
  ASSERT_GT(a.pe_far.points, 100u);
  ASSERT_GT(a.trunk_queries, 0u);
  EXPECT_GE(static_cast<double>(a.trunk_flagged), 0.99 * static_cast<double>(a.trunk_queries));
  EXPECT_EQ(a.grass_flagged, 0u) << "of " << a.grass_queries;
  EXPECT_LT(a.pe_far.rmse_z, a.pf_far.rmse_z) << "the fusion beats the surface under vegetation";
  EXPECT_LT(a.pe_far.rmse_z, a.pro_far.rmse_z) << "the fusion beats proprioception away from the drive";
  EXPECT_LE(a.pe_far.rmse_z, 0.03);
  EXPECT_LE(3.0 * a.pe_far.rmse_z, a.pf_far.rmse_z);
  EXPECT_LE(a.pe_near.rmse_z, a.pro_near.rmse_z) << "near the drive no worse than proprioception";
  EXPECT_LE(a.pe_far.rmse_roll, radians(5.0));  // seed 1 measures 2.1-3.1 deg
  EXPECT_LE(a.pe_far.rmse_pitch, radians(5.0));
}

// The vegetation height h = z_Surf − z_S that ObsCheck and τ read, against the truth. The
// Surf-Plane lies on the returns, a penetration depth below the grass's true top (the
// generator's sensor model, docs/scenes.md), so h reads that visible top; its error there is
// the two planes' height errors, held to issue 5's height target (3 cm) like the support's.
TEST_P(AccuracyOnPreset, VegetationHeightReadsTheVisibleTop) {
  const SceneAccuracy a = runScene(GetParam(), 1, EstimatorParameters{});
  const VegetationErrors& g = a.grass_height;
  ASSERT_GT(g.points, 100u);
  std::cout << "  " << GetParam() << ": grass " << g.mean_true << " m, h − true height " << g.bias_true
            << " m, h − visible top " << g.bias_visible << " m (RMSE " << g.rmse_visible << " m)\n";
  EXPECT_LE(std::abs(g.bias_visible), 0.03);
  EXPECT_LE(g.rmse_visible, 0.03);
  EXPECT_LT(g.bias_true, 0.0) << "the true top is above the returns";
}

// Seed 1 of the preset with the default parameters and with one switch flipped.
struct Flipped {
  SceneAccuracy defaults, flipped;
};

Flipped withAndWithout(const char* preset, bool EstimatorParameters::*flag, const EstimatorParameters& base = {},
                       const SceneOptions& scene = {}) {
  EstimatorParameters changed = base;
  changed.*flag = !(changed.*flag);
  Flipped f{runScene(preset, 1, base, scene), runScene(preset, 1, changed, scene)};
  EXPECT_EQ(f.defaults.pe_far.points, f.flipped.pe_far.points);
  return f;
}

// depth_trend (on by default) against the truth: far from the drive the depth's constant
// mean knows nothing of the vegetation there; the line in the point count does.
TEST_P(AccuracyOnPreset, DepthTrendLowersTheHeightError) {
  const Flipped f = withAndWithout(GetParam(), &EstimatorParameters::depth_trend);
  EXPECT_LT(f.defaults.pe_far.rmse_z, f.flipped.pe_far.rmse_z);
  EXPECT_LT(f.defaults.pe_near.rmse_z, f.flipped.pe_near.rmse_z);
}

// support_floor_rank (on by default) against the truth: bringing the support down to the
// ground's own returns, where it sat above them, lowers the height error, near the drive and
// far from it (garden most: its bushes are deeper than the drive's vegetation).
TEST_P(AccuracyOnPreset, SupportFloorDoesNotRaiseTheHeightError) {
  EstimatorParameters off;
  off.support_floor_rank = 0;
  const SceneAccuracy on = runScene(GetParam(), 1, EstimatorParameters{}), without = runScene(GetParam(), 1, off);
  ASSERT_EQ(on.pe_far.points, without.pe_far.points);
  std::cout << "  " << GetParam() << ": pe z RMSE far " << on.pe_far.rmse_z << " (without " << without.pe_far.rmse_z
            << "), near " << on.pe_near.rmse_z << " (without " << without.pe_near.rmse_z << ") m\n";
  EXPECT_LE(on.pe_far.rmse_z, without.pe_far.rmse_z);
  EXPECT_LE(on.pe_near.rmse_z, without.pe_near.rmse_z);
  EXPECT_EQ(on.pe_far.rmse_roll, without.pe_far.rmse_roll) << "the tilt is kept";
}

// tilt_trend (on by default) against the truth: the Surf-Plane's angles less the tilt its
// density gradient predicts are closer to the true ground's far from the drive
// (roll and pitch squared errors summed). The ground bound (support_floor_rank) measures
// heights across the fused plane's tilt, which alone lets the angles move a height: it is
// off here, and it keeps the angles, so they are the defaults' either way.
TEST_P(AccuracyOnPreset, TiltTrendLowersTheAngleError) {
  EstimatorParameters no_bound;
  no_bound.support_floor_rank = 0;
  const Flipped f = withAndWithout(GetParam(), &EstimatorParameters::tilt_trend, no_bound);
  const auto sq = [](double v) { return v * v; };
  EXPECT_LT(sq(f.defaults.pe_far.rmse_roll) + sq(f.defaults.pe_far.rmse_pitch),
            sq(f.flipped.pe_far.rmse_roll) + sq(f.flipped.pe_far.rmse_pitch));
  EXPECT_EQ(f.flipped.pe_far.rmse_z, f.defaults.pe_far.rmse_z) << "the tilt moves the angles only";
}

// Where the map ends, a disc holds points on one side only. That is not a density gradient:
// within 0.1 m of the edge the tilt trend may cost a little (its ∇K is noisier where half
// the disc is empty), never twice the error without it. Seed 1 measures 1.04 / 1.07 / 1.53
// times (hillside / garden / park; 1.14-1.37 before the vertical least squares, which
// lowered the error without the trend most); the plain first moment of the points, an
// earlier version, 3.1-4.8 times.
TEST_P(AccuracyOnPreset, TiltTrendDoesNotReadTheMapEdgeAsATilt) {
  EstimatorParameters without;
  without.tilt_trend = false;
  const std::vector<double> e = mapEdgeAngleErrors(GetParam(), 1, {EstimatorParameters{}, without});
  ASSERT_EQ(e.size(), 2u);
  ASSERT_TRUE(std::isfinite(e[0]) && std::isfinite(e[1]));
  std::cout << "  " << GetParam() << ", within 0.1 m of the map's edge: fused angle RMSE " << degrees(e[0])
            << " deg with the tilt trend, " << degrees(e[1]) << " deg without\n";
  EXPECT_LT(e[0], 2.0 * e[1]) << "with " << degrees(e[0]) << " deg, without " << degrees(e[1]) << " deg";
}

// calibrate_angles (off by default) against the truth, on the Surf-Plane as the paper fits
// it (one-cell band over its own disc, no tilt trend, no ring), whose residuals understate its tilt
// error most: the fused angles away from the drive get closer to the true ground's (roll
// and pitch squared errors summed). With the defaults it no longer does on every seed
// (docs/accuracy.md).
TEST_P(AccuracyOnPreset, CalibratedAngleVariancesLowerTheAngleError) {
  EstimatorParameters paper_surf;
  paper_surf.surf.refine_sigmas = 0.0;
  paper_surf.surf.tilt_radius_factor = 1.0;
  paper_surf.tilt_trend = false;
  paper_surf.ring_tilt = false;
  paper_surf.support_floor_rank = 0;  // it measures heights across the fused tilt (above)
  const Flipped f = withAndWithout(GetParam(), &EstimatorParameters::calibrate_angles, paper_surf);
  const auto sq = [](double v) { return v * v; };
  EXPECT_LT(sq(f.flipped.pe_far.rmse_roll) + sq(f.flipped.pe_far.rmse_pitch),
            sq(f.defaults.pe_far.rmse_roll) + sq(f.defaults.pe_far.rmse_pitch));
  EXPECT_EQ(f.flipped.pe_far.rmse_z, f.defaults.pe_far.rmse_z) << "heights are fused independently of the angles";
}

// ring_tilt (on by default) against the truth at bush rims, where the Surf-Plane follows the
// dome's flank. On the soak's 16 m scenes at 5 cm (three map cells a plane radius) that
// tilt is steep and wrong at a fifth to a third of the rim points; the support heights
// around read the ground: fewer rim normals more than 10 deg off (seed 1: 44 / 15 / 36
// against 66 / 18 / 59), a smaller angle error at rims, and none larger within 10 m of the
// drive (roll and pitch squared errors summed).
TEST_P(AccuracyOnPreset, RingTiltReadsTheGroundAtBushRims) {
  SceneOptions coarse;
  coarse.size_x = coarse.size_y = 16.0;
  coarse.resolution = 0.05;
  const Flipped f = withAndWithout(GetParam(), &EstimatorParameters::ring_tilt, {}, coarse);
  const ModeErrors &on = f.defaults.pe_bush_rim, &off = f.flipped.pe_bush_rim;
  ASSERT_GT(on.points, 50u);
  std::cout << "  " << GetParam() << ", 16 m at 5 cm: rim normals > 10 deg off " << on.tilted << " of " << on.points
            << " (without ring_tilt " << off.tilted << "); rim roll / pitch RMSE " << degrees(on.rmse_roll) << " / "
            << degrees(on.rmse_pitch) << " deg (without " << degrees(off.rmse_roll) << " / "
            << degrees(off.rmse_pitch) << ")\n";
  EXPECT_LT(on.tilted, off.tilted);
  const auto sq = [](double v) { return v * v; };
  EXPECT_LT(sq(on.rmse_roll) + sq(on.rmse_pitch), sq(off.rmse_roll) + sq(off.rmse_pitch));
  EXPECT_LE(sq(f.defaults.pe_far.rmse_roll) + sq(f.defaults.pe_far.rmse_pitch),
            sq(f.flipped.pe_far.rmse_roll) + sq(f.flipped.pe_far.rmse_pitch));
}

// angle_gate (on by default) against the truth. Beside the drive the GP predicts the
// drive's own tilt, sure of it to a degree or so; where the ground the drive did not cross
// is steeper (a bank beside garden seed 1's drive), the smooth layer's measured tilt and
// the support heights around are right. Within 2 m and within 10 m of the drive: no more
// normals more than 10 deg off, and no larger angle error (roll and pitch squared errors
// summed); heights are fused apart from the angles, so the bound alone moves them.
TEST_P(AccuracyOnPreset, AngleGateReadsTheGroundBesideTheDrive) {
  EstimatorParameters off;
  off.angle_gate = 0.0;
  const SceneAccuracy on = runScene(GetParam(), 1, EstimatorParameters{}), without = runScene(GetParam(), 1, off);
  ASSERT_EQ(on.pe_far.points, without.pe_far.points);
  const auto sq = [](double v) { return v * v; };
  for (const auto& [name, with, plain] : {std::tuple{"within 2 m", on.pe_near, without.pe_near},
                                          std::tuple{"within 10 m", on.pe_far, without.pe_far}}) {
    std::cout << "  " << GetParam() << ", " << name << ": normals > 10 deg off " << with.tilted << " of "
              << with.points << " (without angle_gate " << plain.tilted << "); roll / pitch RMSE "
              << degrees(with.rmse_roll) << " / " << degrees(with.rmse_pitch) << " deg (without "
              << degrees(plain.rmse_roll) << " / " << degrees(plain.rmse_pitch) << ")\n";
    EXPECT_LE(with.tilted, plain.tilted) << name;
    EXPECT_LE(sq(with.rmse_roll) + sq(with.rmse_pitch), sq(plain.rmse_roll) + sq(plain.rmse_pitch)) << name;
  }
}

// coarse_map_tilt_radius (on by default) against the truth on a 16 m scene at 5 cm, where
// the default tilt disc spans 4.5 cells and follows each patch of taller grass: within 10 m
// of the drive a smaller angle error (roll and pitch squared errors summed). The tail is
// printed, not asserted: seed 1's normals more than 10 deg off fall 120 -> 9 (hillside) and
// 87 -> 23 (park), while garden's, mostly bush rims on a bank, stay (15 -> 16). The points
// are the same in both (the rim band, the tilt disc's radius, is not compared).
TEST_P(AccuracyOnPreset, ACoarseMapsWiderTiltDiscReadsTheGround) {
  SceneOptions coarse;
  coarse.size_x = coarse.size_y = 16.0;
  coarse.resolution = 0.05;
  EstimatorParameters off;
  off.coarse_map_tilt_radius = 0.0;
  const SceneAccuracy on = runScene(GetParam(), 1, EstimatorParameters{}, coarse),
                      without = runScene(GetParam(), 1, off, coarse);
  ASSERT_EQ(on.pe_far.points, without.pe_far.points);
  const ModeErrors &with = on.pe_far, &plain = without.pe_far;
  std::cout << "  " << GetParam() << ", 16 m at 5 cm, within 10 m: normals > 10 deg off " << with.tilted << " of "
            << with.points << " (without the floor " << plain.tilted << "); roll / pitch RMSE "
            << degrees(with.rmse_roll) << " / " << degrees(with.rmse_pitch) << " deg (without "
            << degrees(plain.rmse_roll) << " / " << degrees(plain.rmse_pitch) << ")\n";
  const auto sq = [](double v) { return v * v; };
  EXPECT_LT(sq(with.rmse_roll) + sq(with.rmse_pitch), sq(plain.rmse_roll) + sq(plain.rmse_pitch));
}

INSTANTIATE_TEST_SUITE_P(Presets, AccuracyOnPreset, ::testing::Values("hillside", "garden", "park"));

}  // namespace
}  // namespace pe_rrtstar::study
