#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/estimation/external_perception.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

namespace pe_rrtstar {
namespace {

// A depth that is a line in the point count plus N(0, sd²): K from 150 (bare) to 1000 (bush).
struct LineData {
  Eigen::VectorXd points, depth;
};

LineData lineData(Eigen::Index n, double intercept, double slope, double sd, std::uint64_t seed) {
  LineData d{Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) {
    d.points(i) = 150.0 + 850.0 * (0.5 + 0.5 * std::tanh(test::gaussian(seed)));
    d.depth(i) = intercept + slope * d.points(i) + sd * test::gaussian(seed);
  }
  return d;
}

TEST(DepthTrend, RecoversTheLineAndItsResidualVariance) {
  const LineData d = lineData(400, -0.09, 5e-4, 0.01, 3);
  const DepthTrend t = fitDepthTrend(d.points, d.depth);
  ASSERT_EQ(t.contacts, 400u);
  EXPECT_NEAR(t.slope, 5e-4, 0.03 * 5e-4);
  EXPECT_NEAR(t.intercept, -0.09, 0.005);
  EXPECT_NEAR(t.residual_variance, 1e-4, 0.2e-4);
  EXPECT_NEAR(t.mean(600.0), -0.09 + 5e-4 * 600.0, 0.003);
}

TEST(DepthTrend, VarianceIsTheCoefficientsUncertaintyAtTheFeature) {
  const LineData d = lineData(50, 0.02, 2e-4, 0.02, 8);
  const DepthTrend t = fitDepthTrend(d.points, d.depth);
  const double mean = d.points.mean();
  const double spread = (d.points.array() - mean).square().sum();
  for (const double k : {mean, 200.0, 900.0, 3000.0}) {
    const double expected = t.residual_variance * (1.0 / 50.0 + (k - mean) * (k - mean) / spread);
    EXPECT_NEAR(t.variance(k), expected, 1e-9 * expected) << k;
  }
  EXPECT_GT(t.variance(3000.0), t.variance(900.0));  // extrapolating costs certainty
  EXPECT_LT(t.variance(mean), t.variance(200.0));
}

TEST(DepthTrend, NoTrendWithoutEvidence) {
  const LineData d = lineData(50, 0.02, 2e-4, 0.02, 8);
  EXPECT_EQ(fitDepthTrend(d.points.head(9), d.depth.head(9)).contacts, 0u);  // below min_contacts
  const Eigen::VectorXd same = Eigen::VectorXd::Constant(50, 400.0);
  const DepthTrend flat = fitDepthTrend(same, d.depth);  // the feature says nothing
  EXPECT_EQ(flat.contacts, 0u);
  EXPECT_EQ(flat.mean(700.0), 0.0);
  EXPECT_EQ(flat.variance(700.0), 0.0);
  EXPECT_THROW(fitDepthTrend(d.points.head(10), d.depth), InputError);
  // A feature unrelated to the depth: whatever slope the noise gives is not significant.
  int fitted = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const LineData noise = lineData(60, 0.1, 0.0, 0.05, seed);
    fitted += fitDepthTrend(noise.points, noise.depth).contacts > 0;
  }
  EXPECT_LE(fitted, 1) << "|t| >= 3 by chance: about 0.3% of the seeds";
  EXPECT_GT(fitDepthTrend(d.points, d.depth, 10, 0.0).contacts, 0u);  // min_t 0 keeps any line
}

// Contacts along a line y = 0 whose depth follows the point count; a query 20 m away (where
// the GP knows nothing) with a feature the contacts rarely showed: with the trend the
// prediction is the line's, without it the depth's mean.
TEST(VegetationDepthTrend, PredictsFarFromTheContactsFromTheFeature) {
  const Eigen::Index n = 120;
  const LineData d = lineData(n, -0.09, 5e-4, 0.005, 11);
  Eigen::MatrixXd xy(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) xy.row(i) << 0.1 * static_cast<double>(i), 0.0;
  const Eigen::VectorXd noise = Eigen::VectorXd::Constant(n, 1e-4);
  const VegetationDepth with(xy, d.depth, noise, GpFitOptions{}, nullptr, {}, d.points);
  const VegetationDepth without(xy, d.depth, noise, GpFitOptions{});
  ASSERT_GT(with.trend().contacts, 0u);
  EXPECT_EQ(without.trend().contacts, 0u);
  const double truth = -0.09 + 5e-4 * 950.0;
  const auto [h_with, var_with] = with.predict(6.0, 20.0, 950.0);
  const auto [h_without, var_without] = without.predict(6.0, 20.0, 950.0);
  EXPECT_NEAR(h_with, truth, 0.01);
  EXPECT_GT(std::abs(h_without - truth), 0.1);
  EXPECT_LT(var_with, var_without);
  EXPECT_TRUE(std::isfinite(var_with));
  // The GP saw the depths less the line.
  EXPECT_NEAR(with.gpTargets()(5), d.depth(5) - with.trend().mean(d.points(5)), 1e-15);
  EXPECT_EQ(without.gpTargets(), d.depth);
}

TEST(VegetationDepthTrend, BadFeaturesAreErrors) {
  const Eigen::MatrixXd xy = Eigen::MatrixXd::Zero(3, 2);
  const Eigen::VectorXd depth = Eigen::VectorXd::Constant(3, 0.1), noise = Eigen::VectorXd::Constant(3, 1e-4);
  EXPECT_THROW(VegetationDepth(xy, depth, noise, GpFitOptions{}, nullptr, {}, Eigen::VectorXd::Zero(2)), InputError);
  Eigen::VectorXd nan_feature = Eigen::VectorXd::Constant(3, 200.0);
  nan_feature(1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(VegetationDepth(xy, depth, noise, GpFitOptions{}, nullptr, {}, nan_feature), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
