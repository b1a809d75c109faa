#include "pe_rrtstar/gp/likelihood.h"

#include "gp_test_utils.h"
#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

namespace pe_rrtstar {
namespace {

using gp_test::Normal;
using Fn = std::function<double(const Eigen::VectorXd&, Eigen::VectorXd*)>;

// Central differences with step h in each (log-)parameter.
Eigen::VectorXd finiteDifference(const Fn& f, const Eigen::VectorXd& x, double h = 1e-5) {
  Eigen::VectorXd g(x.size());
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    Eigen::VectorXd a = x, b = x;
    a(k) += h;
    b(k) -= h;
    g(k) = (f(a, nullptr) - f(b, nullptr)) / (2.0 * h);
  }
  return g;
}

// Each component's relative error |analytic − fd| / max(|analytic|, |fd|, 1e-3·‖analytic‖∞)
// must be ≤ 1e-5 (the floor keeps components that are ~0 from dividing by ~0).
void expectGradientMatches(const Fn& f, const Eigen::VectorXd& x) {
  Eigen::VectorXd g;
  const double value = f(x, &g);
  ASSERT_TRUE(std::isfinite(value));
  ASSERT_EQ(g.size(), x.size());
  const Eigen::VectorXd fd = finiteDifference(f, x);
  const double floor = 1e-3 * g.cwiseAbs().maxCoeff();
  for (Eigen::Index k = 0; k < x.size(); ++k) {
    const double denom = std::max({std::abs(g(k)), std::abs(fd(k)), floor});
    EXPECT_LE(std::abs(g(k) - fd(k)) / denom, 1e-5)
        << "parameter " << k << ": analytic " << g(k) << ", finite difference " << fd(k) << " at x = "
        << x.transpose();
  }
  // Value-only evaluation agrees with the one that also computes the gradient.
  EXPECT_DOUBLE_EQ(f(x, nullptr), value);
}

struct Dataset {
  Eigen::MatrixXd x, y;
};

Dataset correlatedData(Eigen::Index n, Eigen::Index d, std::uint64_t seed) {
  Dataset data;
  data.x = gp_test::uniformInputs(n, 5.0, seed);
  Eigen::MatrixXd omega = Eigen::MatrixXd::Identity(d, d);
  for (Eigen::Index i = 1; i < d; ++i) omega(i, i - 1) = omega(i - 1, i) = 0.5;
  data.y = gp_test::drawPrior(data.x, 1.2, 1.0, 0.05, omega, seed + 1);
  data.y = data.y.rowwise() - data.y.colwise().mean();
  return data;
}

TEST(MvgprLikelihood, FullMultivariateGradientMatchesFiniteDifferences) {
  for (const Eigen::Index d : {1, 2, 3}) {
    const Dataset data = correlatedData(40, d, 100 + static_cast<std::uint64_t>(d));
    const Fn f = [&](const Eigen::VectorXd& p, Eigen::VectorXd* g) {
      return mvgprNegLogLikelihood(data.x, data.y, p, g);
    };
    Normal rng(7 + static_cast<std::uint64_t>(d));
    for (int trial = 0; trial < 5; ++trial) {
      Eigen::VectorXd p(3 + phiParameterCount(d));
      p(0) = std::log(rng.uniform(0.3, 3.0));
      p(1) = rng.uniform(-1.0, 1.0);
      p(2) = std::log(rng.uniform(1e-3, 0.5));
      for (Eigen::Index k = 3; k < p.size(); ++k) p(k) = rng.uniform(-1.0, 1.0);
      SCOPED_TRACE("d = " + std::to_string(d) + ", trial " + std::to_string(trial));
      expectGradientMatches(f, p);
    }
  }
}

TEST(MvgprLikelihood, ProfiledGradientMatchesFiniteDifferences) {
  for (const Eigen::Index d : {1, 3}) {
    const Dataset data = correlatedData(40, d, 200 + static_cast<std::uint64_t>(d));
    for (const double reg_scale : {0.0, 0.1}) {
      const Eigen::MatrixXd reg = reg_scale * Eigen::MatrixXd::Identity(d, d);
      const Fn f = [&](const Eigen::VectorXd& p, Eigen::VectorXd* g) {
        return mvgprProfiledNegLogLikelihood(data.x, data.y, reg, p, g);
      };
      Normal rng(11 + static_cast<std::uint64_t>(d));
      for (int trial = 0; trial < 5; ++trial) {
        const Eigen::Vector2d p(std::log(rng.uniform(0.3, 3.0)), std::log(rng.uniform(1e-3, 0.5)));
        SCOPED_TRACE("d = " + std::to_string(d) + ", R = " + std::to_string(reg_scale) + " I");
        expectGradientMatches(f, p);
      }
    }
  }
}

TEST(MvgprLikelihood, HeteroscedasticGradientMatchesFiniteDifferences) {
  const Eigen::MatrixXd x = gp_test::uniformInputs(40, 5.0, 300);
  Normal rng(301);
  Eigen::VectorXd noise(40);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = rng.uniform(0.0, 0.05);
  Eigen::VectorXd y = gp_test::drawPrior(x, 1.0, 0.04, 0.0, Eigen::MatrixXd::Identity(1, 1), 302, noise).col(0);
  y.array() -= y.mean();
  const Fn f = [&](const Eigen::VectorXd& p, Eigen::VectorXd* g) {
    return heteroscedasticNegLogLikelihood(x, y, noise, p, g);
  };
  for (int trial = 0; trial < 6; ++trial) {
    const Eigen::Vector3d p(std::log(rng.uniform(0.3, 3.0)), std::log(rng.uniform(0.005, 0.2)),
                            std::log(rng.uniform(1e-5, 0.5)));
    SCOPED_TRACE("trial " + std::to_string(trial));
    expectGradientMatches(f, p);
  }
}

// The profiled likelihood equals the full one at Ω = Ω̂ (sf2 = 1), and there ∂L/∂Φ = 0.
TEST(MvgprLikelihood, ProfileIsTheFullLikelihoodAtItsOmegaOptimum) {
  const Dataset data = correlatedData(50, 3, 400);
  const Eigen::Vector2d kernel(std::log(0.9), std::log(0.03));
  Eigen::MatrixXd omega_hat;
  const double profiled =
      mvgprProfiledNegLogLikelihood(data.x, data.y, Eigen::MatrixXd::Zero(3, 3), kernel, nullptr, &omega_hat);
  Eigen::VectorXd full(3 + 6);
  full << kernel(0), 0.0, kernel(1), phiParametersFromOmega(omega_hat);
  Eigen::VectorXd g;
  EXPECT_NEAR(mvgprNegLogLikelihood(data.x, data.y, full, &g), profiled, 1e-9 * std::abs(profiled));
  EXPECT_LT(g.tail(6).cwiseAbs().maxCoeff(), 1e-8 * data.x.rows());
  // Any other Ω is worse.
  full.tail(6)(0) += 0.1;
  EXPECT_GT(mvgprNegLogLikelihood(data.x, data.y, full, nullptr), profiled);
}

TEST(MvgprLikelihood, PhiParametrisationRoundTrips) {
  Eigen::VectorXd p(6);
  p << 0.3, -0.7, -0.2, 0.4, 1.1, 0.05;
  const Eigen::MatrixXd phi = phiFromParameters(p, 3);
  EXPECT_NEAR(phi(0, 0), std::exp(0.3), 1e-15);
  EXPECT_EQ(phi(1, 0), -0.7);
  EXPECT_EQ(phi(0, 1), 0.0);
  EXPECT_NEAR(phi(2, 2), std::exp(0.05), 1e-15);
  EXPECT_LT((phiParametersFromOmega(phi * phi.transpose()) - p).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_THROW(phiParametersFromOmega(-Eigen::MatrixXd::Identity(2, 2)), InputError);
}

TEST(MvgprLikelihood, RejectsMismatchedSizes) {
  const Eigen::MatrixXd x = gp_test::uniformInputs(5, 1.0, 1);
  EXPECT_THROW(mvgprNegLogLikelihood(x, Eigen::MatrixXd::Zero(4, 1), Eigen::VectorXd::Zero(4), nullptr), InputError);
  EXPECT_THROW(mvgprNegLogLikelihood(x, Eigen::MatrixXd::Zero(5, 2), Eigen::VectorXd::Zero(4), nullptr), InputError);
  EXPECT_THROW(heteroscedasticNegLogLikelihood(x, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(3),
                                               Eigen::VectorXd::Zero(3), nullptr),
               InputError);
  EXPECT_THROW(mvgprProfiledNegLogLikelihood(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 1), Eigen::MatrixXd::Zero(1, 1),
                                             Eigen::VectorXd::Zero(2), nullptr),
               InputError);
}

}  // namespace
}  // namespace pe_rrtstar
