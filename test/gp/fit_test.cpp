#include "pe_rrtstar/gp/fit.h"

#include "gp_test_utils.h"
#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

Eigen::MatrixXd correlatedOmega() {
  Eigen::Matrix3d c;
  c << 1.0, 0.6, -0.4, 0.6, 1.0, 0.3, -0.4, 0.3, 1.0;
  const Eigen::Vector3d sd(0.5, 0.1, 0.1);
  return sd.asDiagonal() * c * sd.asDiagonal();
}

struct Data {
  Eigen::MatrixXd x, y;
};

Data multivariate(Eigen::Index n, std::uint64_t seed) {
  Data d;
  d.x = gp_test::uniformInputs(n, 8.0, seed);
  d.y = gp_test::drawPrior(d.x, 1.0, 1.0, 0.01, correlatedOmega(), seed + 1);
  d.y.col(0).array() += 100.0;  // an output offset, removed by the centring
  return d;
}

void expectFinite(const GpFitResult& r, const Eigen::MatrixXd& queries) {
  const GpHyperparameters& h = r.model.hyperparameters();
  EXPECT_TRUE(std::isfinite(h.length_scale) && h.length_scale > 0.0);
  EXPECT_TRUE(std::isfinite(h.noise_variance) && h.noise_variance > 0.0);
  EXPECT_TRUE(h.omega.allFinite());
  EXPECT_TRUE(std::isfinite(r.neg_log_likelihood));
  const GpPredictions p = r.model.predictMany(queries);
  EXPECT_TRUE(p.mean.allFinite());
  EXPECT_TRUE(p.variance.allFinite());
  EXPECT_GE(p.variance.minCoeff(), 0.0);
}

TEST(MvgprFit, JointAndProfiledOmegaReachTheSameOptimum) {
  const Data d = multivariate(80, 10);
  GpFitOptions o;
  o.gradient_tolerance = 1e-6;
  o.relative_tolerance = 1e-13;
  o.max_iterations = 500;
  const GpFitResult profiled = fitMvGpr(d.x, d.y, o);
  o.omega = GpOmegaEstimate::kJoint;
  const GpFitResult joint = fitMvGpr(d.x, d.y, o);
  const GpHyperparameters& a = profiled.model.hyperparameters();
  const GpHyperparameters& b = joint.model.hyperparameters();
  EXPECT_NEAR(joint.neg_log_likelihood, profiled.neg_log_likelihood, 1e-4);
  EXPECT_NEAR(b.length_scale / a.length_scale, 1.0, 1e-3);
  EXPECT_NEAR(b.noise_variance / a.noise_variance, 1.0, 1e-2);
  EXPECT_LT((b.omega - a.omega).cwiseAbs().maxCoeff(), 1e-3 * a.omega.cwiseAbs().maxCoeff());
  EXPECT_EQ(a.signal_variance, 1.0);
}

TEST(MvgprFit, WarmRefitAfterNewPosesMatchesColdFitWithFewerEvaluations) {
  const Data all = multivariate(160, 20);
  const GpFitOptions o;
  const GpFitResult first = fitMvGpr(all.x.topRows(150), all.y.topRows(150), o);
  EXPECT_FALSE(first.warm_started);
  const GpFitResult cold = fitMvGpr(all.x.bottomRows(150), all.y.bottomRows(150), o);
  const GpFitResult warm =
      fitMvGpr(all.x.bottomRows(150), all.y.bottomRows(150), o, &first.model.hyperparameters());
  EXPECT_TRUE(warm.warm_started);
  EXPECT_LT(warm.evaluations, cold.evaluations);
  EXPECT_NEAR(warm.neg_log_likelihood, cold.neg_log_likelihood, 1e-3 * std::abs(cold.neg_log_likelihood));
  EXPECT_NEAR(warm.model.hyperparameters().length_scale / cold.model.hyperparameters().length_scale, 1.0, 0.02);
}

TEST(MvgprFit, HeteroscedasticWarmRefitMatchesColdFit) {
  const Eigen::MatrixXd x = gp_test::uniformInputs(130, 8.0, 25);
  gp_test::Normal rng(26);
  Eigen::VectorXd noise(130);
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = rng.uniform(0.001, 0.01);
  const Eigen::VectorXd y =
      gp_test::drawPrior(x, 1.0, 0.02, 0.0, Eigen::MatrixXd::Identity(1, 1), 27, noise).col(0).array() + 0.3;
  const GpFitOptions o;
  const GpFitResult first = fitHeteroscedasticGp(x.topRows(120), y.head(120), noise.head(120), o);
  const GpFitResult cold = fitHeteroscedasticGp(x.bottomRows(120), y.tail(120), noise.tail(120), o);
  const GpFitResult warm =
      fitHeteroscedasticGp(x.bottomRows(120), y.tail(120), noise.tail(120), o, &first.model.hyperparameters());
  EXPECT_TRUE(warm.warm_started);
  EXPECT_LT(warm.evaluations, cold.evaluations);
  EXPECT_NEAR(warm.neg_log_likelihood, cold.neg_log_likelihood, 0.05);
  EXPECT_NEAR(warm.model.hyperparameters().length_scale / cold.model.hyperparameters().length_scale, 1.0, 0.05);
  EXPECT_NEAR(warm.model.hyperparameters().signal_variance / cold.model.hyperparameters().signal_variance, 1.0, 0.05);
}

TEST(MvgprFit, IsDeterministicAndTranslationInvariant) {
  const Data d = multivariate(60, 30);
  const GpFitOptions o;
  const GpFitResult a = fitMvGpr(d.x, d.y, o);
  const GpFitResult b = fitMvGpr(d.x, d.y, o);
  EXPECT_EQ(a.model.hyperparameters().length_scale, b.model.hyperparameters().length_scale);
  const Eigen::RowVector2d utm(498765.25, 5401234.75);
  const GpFitResult c = fitMvGpr(d.x.rowwise() + utm, d.y, o);
  EXPECT_NEAR(c.model.hyperparameters().length_scale / a.model.hyperparameters().length_scale, 1.0, 1e-6);
  const Eigen::Vector2d q(3.3, 4.4);
  const GpPrediction pa = a.model.predict(q);
  const GpPrediction pc = c.model.predict(q + utm.transpose());
  EXPECT_LT((pa.mean - pc.mean).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((pa.variance - pc.variance).cwiseAbs().maxCoeff(), 1e-6 * pa.variance.maxCoeff());
}

TEST(MvgprFit, DegenerateTrainingSetsGiveFiniteModels) {
  const GpFitOptions o;
  const Eigen::MatrixXd queries = gp_test::uniformInputs(6, 3.0, 40);
  {
    SCOPED_TRACE("single pose");
    const GpFitResult r = fitMvGpr(Eigen::RowVector2d(1.0, 2.0), Eigen::RowVector3d(0.3, 0.01, -0.02), o);
    expectFinite(r, queries);
    EXPECT_NEAR(r.model.predict(Eigen::Vector2d(1.0, 2.0)).mean(0), 0.3, 1e-12);
  }
  {
    SCOPED_TRACE("all inputs identical");
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(20, 2, 5.0);
    expectFinite(fitMvGpr(x, gp_test::drawPrior(gp_test::uniformInputs(20, 3.0, 41), 1, 1, 0.1,
                                                Eigen::MatrixXd::Identity(2, 2), 42),
                          o),
                 queries);
  }
  {
    SCOPED_TRACE("colinear inputs with duplicates");
    Eigen::MatrixXd x(40, 2);
    for (Eigen::Index i = 0; i < 40; ++i) x.row(i) << 0.1 * static_cast<double>(i / 2), 0.05 * static_cast<double>(i / 2);
    const Eigen::MatrixXd y = gp_test::drawPrior(x, 0.5, 1.0, 0.01, correlatedOmega(), 43);
    expectFinite(fitMvGpr(x, y, o), queries);
  }
  {
    SCOPED_TRACE("constant output column");
    Data d = multivariate(40, 44);
    d.y.col(1).setConstant(0.25);
    const GpFitResult r = fitMvGpr(d.x, d.y, o);
    expectFinite(r, queries);
    EXPECT_NEAR(r.model.predict(Eigen::Vector2d(1.0, 1.0)).mean(1), 0.25, 1e-12);
    EXPECT_LT(r.model.hyperparameters().omega(1, 1), 1e-10);
  }
  {
    SCOPED_TRACE("all outputs constant");
    const Eigen::MatrixXd x = gp_test::uniformInputs(30, 3.0, 45);
    expectFinite(fitMvGpr(x, Eigen::MatrixXd::Constant(30, 3, -1.0), o), queries);
  }
  {
    SCOPED_TRACE("UTM-scale inputs");
    Data d = multivariate(50, 46);
    d.x.rowwise() += Eigen::RowVector2d(5e5, 5e6);
    expectFinite(fitMvGpr(d.x, d.y, o), queries.rowwise() + Eigen::RowVector2d(5e5, 5e6));
  }
  {
    SCOPED_TRACE("heteroscedastic: one point, zero noise, constant output");
    expectFinite(fitHeteroscedasticGp(Eigen::RowVector2d(1.0, 2.0), Eigen::VectorXd::Constant(1, 0.1),
                                      Eigen::VectorXd::Zero(1), o),
                 queries);
    const Eigen::MatrixXd x = gp_test::uniformInputs(30, 3.0, 47);
    expectFinite(fitHeteroscedasticGp(x, Eigen::VectorXd::Constant(30, 0.1), Eigen::VectorXd::Zero(30), o), queries);
    expectFinite(fitHeteroscedasticGp(Eigen::MatrixXd::Constant(10, 2, 1.0), Eigen::VectorXd::LinSpaced(10, 0, 1),
                                      Eigen::VectorXd::Zero(10), o),
                 queries);
  }
}

TEST(MvgprFit, InvalidInputsAndOptionsThrow) {
  const Data d = multivariate(10, 50);
  const GpFitOptions o;
  EXPECT_THROW(fitMvGpr(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 3), o), InputError);
  EXPECT_THROW(fitMvGpr(d.x, d.y.topRows(9), o), InputError);
  Eigen::MatrixXd bad = d.y;
  bad(3, 2) = std::nan("");
  EXPECT_THROW(fitMvGpr(d.x, bad, o), InputError);
  EXPECT_THROW(fitHeteroscedasticGp(d.x, d.y.col(0), Eigen::VectorXd::Zero(9), o), InputError);
  EXPECT_THROW(fitHeteroscedasticGp(d.x, d.y.col(0), Eigen::VectorXd::Constant(10, -1.0), o), InputError);
  GpFitOptions bad_o;
  bad_o.min_noise_ratio = 0.0;
  EXPECT_THROW(fitMvGpr(d.x, d.y, bad_o), InputError);
  bad_o = GpFitOptions{};
  bad_o.min_length_scale = 2.0;
  bad_o.max_length_scale = 1.0;
  EXPECT_THROW(bad_o.validate(), InputError);
  bad_o = GpFitOptions{};
  bad_o.optimised_starts = 0;
  EXPECT_THROW(bad_o.validate(), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
