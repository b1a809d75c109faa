// The estimator against the scene generator's truth, one seed a preset (docs/accuracy.md
// has five). The obstacle targets of issue 5 hold and are asserted as such; the height and
// roll/pitch RMSE targets (3 cm, 2°) are not met on every preset yet (docs/accuracy.md says
// why), so these assertions are regression bounds at the measured level, not the targets.
#include "accuracy_study.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar::study {
namespace {

class AccuracyOnPreset : public ::testing::TestWithParam<const char*> {};

TEST_P(AccuracyOnPreset, ObstaclesAndRegressionBounds) {
  const SceneAccuracy a = runScene(GetParam(), 1, EstimatorParameters{});
  ASSERT_GT(a.pe_far.points, 100u);
  ASSERT_GT(a.trunk_queries, 0u);
  EXPECT_GE(static_cast<double>(a.trunk_flagged), 0.99 * static_cast<double>(a.trunk_queries));
  EXPECT_EQ(a.grass_flagged, 0u) << "of " << a.grass_queries;
  EXPECT_LT(a.pe_far.rmse_z, a.pf_far.rmse_z) << "the fusion beats the surface under vegetation";
  EXPECT_LT(a.pe_far.rmse_z, a.pro_far.rmse_z) << "the fusion beats proprioception away from the drive";
  EXPECT_LE(a.pe_far.rmse_z, 0.08);
  EXPECT_LE(a.pe_far.rmse_roll, 10.0 * M_PI / 180);
  EXPECT_LE(a.pe_far.rmse_pitch, 10.0 * M_PI / 180);
}

// calibrate_angles against the truth: the fused angles away from the drive get closer to
// the true ground's (roll and pitch squared errors summed).
TEST_P(AccuracyOnPreset, CalibratedAngleVariancesLowerTheAngleError) {
  EstimatorParameters calibrated;
  calibrated.calibrate_angles = true;
  const SceneAccuracy plain = runScene(GetParam(), 1, EstimatorParameters{});
  const SceneAccuracy a = runScene(GetParam(), 1, calibrated);
  ASSERT_EQ(a.pe_far.points, plain.pe_far.points);
  const auto sq = [](double v) { return v * v; };
  EXPECT_LT(sq(a.pe_far.rmse_roll) + sq(a.pe_far.rmse_pitch), sq(plain.pe_far.rmse_roll) + sq(plain.pe_far.rmse_pitch));
  EXPECT_EQ(a.pe_far.rmse_z, plain.pe_far.rmse_z) << "heights are fused independently of the angles";
}

INSTANTIATE_TEST_SUITE_P(Presets, AccuracyOnPreset, ::testing::Values("hillside", "garden", "park"));

}  // namespace
}  // namespace pe_rrtstar::study
