// Recovery of known hyperparameters from data drawn from the prior (n = 300, seeded).
// Each case fits nine independent draws and checks the median estimate; single-draw
// estimates are printed. Tolerances were set from the statistics, not from these draws:
// ±25% for l, Ω_jj and sf2 (the brief's), ±30% for noise variances, ±0.1 for correlations
// (Ω̂ is Wishart-like with n dof: sd(corr) ≈ (1−ρ²)/√n ≈ 0.04 a draw). Observed single-draw
// ranges: l within −17%…+9%, sf2 (univariate, the widest) −20%…+34% — its median of nine
// has an sd of roughly 8%, so ±25% is about 3 sd; correlations within 0.05 of truth.

#include "pe_rrtstar/gp/fit.h"

#include "gp_test_utils.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

namespace pe_rrtstar {
namespace {

constexpr int kDraws = 9;
constexpr Eigen::Index kN = 300;

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void report(const char* what, const std::vector<double>& v) {
  std::cout << what << ":";
  for (const double x : v) std::cout << ' ' << x;
  std::cout << '\n';
}

TEST(MvgprRecovery, MultivariateLengthNoiseAndCorrelatedOmega) {
  Eigen::Matrix3d c;
  c << 1.0, 0.6, -0.4, 0.6, 1.0, 0.3, -0.4, 0.3, 1.0;
  const Eigen::Vector3d sd(0.5, 0.1, 0.1);
  const Eigen::Matrix3d omega = sd.asDiagonal() * c * sd.asDiagonal();
  const double l = 1.0, ratio = 0.01;
  std::vector<double> ls, ratios, corr01, corr02, corr12, var0, var1;
  for (int s = 0; s < kDraws; ++s) {
    const Eigen::MatrixXd x = gp_test::uniformInputs(kN, 15.0, 1000 + 10 * s);
    const Eigen::MatrixXd y = gp_test::drawPrior(x, l, 1.0, ratio, omega, 1001 + 10 * s);
    const GpHyperparameters h = fitMvGpr(x, y, GpFitOptions{}).model.hyperparameters();
    const Eigen::MatrixXd& w = h.omega;
    ls.push_back(h.length_scale);
    ratios.push_back(h.noise_variance);
    corr01.push_back(w(0, 1) / std::sqrt(w(0, 0) * w(1, 1)));
    corr02.push_back(w(0, 2) / std::sqrt(w(0, 0) * w(2, 2)));
    corr12.push_back(w(1, 2) / std::sqrt(w(1, 1) * w(2, 2)));
    var0.push_back(w(0, 0));
    var1.push_back(w(1, 1));
  }
  report("l", ls);
  report("sn2/sf2", ratios);
  report("corr01", corr01);
  report("corr02", corr02);
  report("omega00", var0);
  EXPECT_NEAR(median(ls), l, 0.25 * l);
  EXPECT_NEAR(median(ratios), ratio, 0.3 * ratio);
  EXPECT_NEAR(median(corr01), 0.6, 0.1);
  EXPECT_NEAR(median(corr02), -0.4, 0.1);
  EXPECT_NEAR(median(corr12), 0.3, 0.1);
  EXPECT_NEAR(median(var0), omega(0, 0), 0.25 * omega(0, 0));
  EXPECT_NEAR(median(var1), omega(1, 1), 0.25 * omega(1, 1));
}

TEST(MvgprRecovery, UnivariateHomoscedastic) {
  const double l = 1.5, sf2 = 0.04, sn2 = 0.0004;
  std::vector<double> ls, sf2s, sn2s;
  for (int s = 0; s < kDraws; ++s) {
    const Eigen::MatrixXd x = gp_test::uniformInputs(kN, 20.0, 2000 + 10 * s);
    const Eigen::MatrixXd y = gp_test::drawPrior(x, l, sf2, sn2, Eigen::MatrixXd::Identity(1, 1), 2001 + 10 * s);
    const GpHyperparameters h = fitMvGpr(x, y, GpFitOptions{}).model.hyperparameters();
    ls.push_back(h.length_scale);
    sf2s.push_back(h.omega(0, 0) * h.signal_variance);
    sn2s.push_back(h.omega(0, 0) * h.noise_variance);
  }
  report("l", ls);
  report("sf2", sf2s);
  report("sn2", sn2s);
  EXPECT_NEAR(median(ls), l, 0.25 * l);
  EXPECT_NEAR(median(sf2s), sf2, 0.25 * sf2);
  EXPECT_NEAR(median(sn2s), sn2, 0.3 * sn2);
}

TEST(MvgprRecovery, HeteroscedasticLengthAndSignal) {
  const double l = 1.0, sf2 = 0.02;
  std::vector<double> ls, sf2s;
  for (int s = 0; s < kDraws; ++s) {
    const Eigen::MatrixXd x = gp_test::uniformInputs(kN, 15.0, 3000 + 10 * s);
    gp_test::Normal rng(3002 + 10 * s);
    Eigen::VectorXd noise(kN);
    for (Eigen::Index i = 0; i < kN; ++i) noise(i) = rng.uniform(0.001, 0.01);
    const Eigen::VectorXd y =
        gp_test::drawPrior(x, l, sf2, 0.0, Eigen::MatrixXd::Identity(1, 1), 3001 + 10 * s, noise).col(0);
    const GpHyperparameters h = fitHeteroscedasticGp(x, y, noise, GpFitOptions{}).model.hyperparameters();
    ls.push_back(h.length_scale);
    sf2s.push_back(h.signal_variance);
  }
  report("l", ls);
  report("sf2", sf2s);
  EXPECT_NEAR(median(ls), l, 0.25 * l);
  EXPECT_NEAR(median(sf2s), sf2, 0.25 * sf2);
}

}  // namespace
}  // namespace pe_rrtstar
