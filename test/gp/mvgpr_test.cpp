#include "pe_rrtstar/gp/mvgpr.h"

#include "gp_test_utils.h"
#include "pe_rrtstar/common/error.h"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace pe_rrtstar {
namespace {

GpHyperparameters someHyperparameters() {
  GpHyperparameters h;
  h.length_scale = 0.8;
  h.signal_variance = 1.7;
  h.noise_variance = 0.02;
  h.omega.resize(3, 3);
  h.omega << 0.5, 0.1, -0.05, 0.1, 0.2, 0.02, -0.05, 0.02, 0.1;
  return h;
}

struct Fixture {
  Eigen::MatrixXd x = gp_test::uniformInputs(30, 4.0, 5);
  Eigen::MatrixXd y = gp_test::drawPrior(x, 0.8, 1.0, 0.02, Eigen::MatrixXd::Identity(3, 3), 6).array() + 3.0;
};

// Mean and variance by the textbook formulas with an explicit inverse (LU).
void expectMatchesDense(const GpModel& model, const Eigen::MatrixXd& x, const Eigen::MatrixXd& y,
                        const GpHyperparameters& h, const Eigen::VectorXd& noise, const Eigen::MatrixXd& queries) {
  Eigen::MatrixXd k = gp_test::denseKernel(x, x, h.length_scale, h.signal_variance);
  k.diagonal().array() += h.noise_variance;
  if (noise.size() != 0) k.diagonal() += noise;
  const Eigen::MatrixXd k_inv = k.fullPivLu().inverse();
  const Eigen::RowVectorXd y_mean = y.colwise().mean();
  const Eigen::MatrixXd yc = y.rowwise() - y_mean;
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    const Eigen::VectorXd ks = gp_test::denseKernel(x, queries.row(q), h.length_scale, h.signal_variance).col(0);
    const Eigen::VectorXd mean = (ks.transpose() * k_inv * yc + y_mean).transpose();
    const double s2 = h.signal_variance - ks.dot(k_inv * ks);
    const GpPrediction p = model.predict(queries.row(q).transpose());
    for (Eigen::Index j = 0; j < y.cols(); ++j) {
      EXPECT_NEAR(p.mean(j), mean(j), 1e-9 * (1.0 + std::abs(mean(j)))) << "query " << q << " output " << j;
      EXPECT_NEAR(p.variance(j), h.omega(j, j) * s2, 1e-9 * h.omega(j, j) * h.signal_variance) << "query " << q;
    }
  }
}

TEST(MvgprModel, PredictionsEqualDenseFormulas) {
  const Fixture f;
  const GpHyperparameters h = someHyperparameters();
  const Eigen::MatrixXd queries = gp_test::uniformInputs(12, 5.0, 7).array() - 0.5;
  for (const GpVarianceSolve solve : {GpVarianceSolve::kInverse, GpVarianceSolve::kTriangularSolve}) {
    const GpModel model(f.x, f.y, h, Eigen::VectorXd(), solve);
    expectMatchesDense(model, f.x, f.y, h, Eigen::VectorXd(), queries);
  }
}

TEST(MvgprModel, HeteroscedasticPredictionsEqualDenseFormulas) {
  const Fixture f;
  GpHyperparameters h;
  h.length_scale = 1.1;
  h.signal_variance = 0.03;
  h.noise_variance = 1e-5;
  gp_test::Normal rng(8);
  Eigen::VectorXd noise(f.x.rows());
  for (Eigen::Index i = 0; i < noise.size(); ++i) noise(i) = rng.uniform(0.0, 0.01);
  h.omega = Eigen::MatrixXd::Identity(1, 1);
  const GpModel model(f.x, f.y.col(0), h, noise);
  expectMatchesDense(model, f.x, f.y.col(0), h, noise, gp_test::uniformInputs(8, 4.0, 9));
}

TEST(MvgprModel, BatchPredictionEqualsSinglePredictions) {
  const Fixture f;
  const GpModel model(f.x, f.y, someHyperparameters());
  const Eigen::MatrixXd queries = gp_test::uniformInputs(5, 4.0, 10);
  const GpPredictions batch = model.predictMany(queries);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    const GpPrediction p = model.predict(queries.row(q).transpose());
    EXPECT_EQ((batch.mean.row(q).transpose() - p.mean).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((batch.variance.row(q).transpose() - p.variance).cwiseAbs().maxCoeff(), 0.0);
  }
}

TEST(MvgprModel, MeanAlonePredictsTheSameMeanAndRejectsAWrongSize) {
  const Fixture f;
  const GpModel model(f.x, f.y, someHyperparameters());
  const Eigen::MatrixXd queries = gp_test::uniformInputs(5, 4.0, 11);
  Eigen::VectorXd mean(3);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    model.predictMean(queries.row(q).transpose(), mean);
    EXPECT_EQ((mean - model.predict(queries.row(q).transpose()).mean).cwiseAbs().maxCoeff(), 0.0) << "query " << q;
  }
  Eigen::VectorXd wrong(2);
  EXPECT_THROW(model.predictMean(queries.row(0).transpose(), wrong), InputError);
}

TEST(MvgprModel, VarianceGrowsAwayFromTheDataToThePriorWithoutNoise) {
  const Fixture f;
  const GpHyperparameters h = someHyperparameters();
  const GpModel model(f.x, f.y, h);
  const Eigen::Vector2d centre(2.0, 2.0);
  double previous = -1.0;
  for (double r = 3.0; r <= 12.0; r += 0.25) {  // from the edge of the data outwards
    const double v = model.latentVariance(centre + r * Eigen::Vector2d(0.6, 0.8));
    EXPECT_GE(v, previous - 1e-12) << "r = " << r;
    previous = v;
  }
  // Far away: the prior variance Ω_jj·sf2 exactly (the noise is not included).
  const GpPrediction far = model.predict(Eigen::Vector2d(100.0, -100.0));
  for (Eigen::Index j = 0; j < 3; ++j) EXPECT_NEAR(far.variance(j), h.omega(j, j) * h.signal_variance, 1e-12);
  // At a training input the latent variance is below the noise, and positive.
  const double at_data = model.latentVariance(f.x.row(0).transpose());
  EXPECT_GT(at_data, 0.0);
  EXPECT_LT(at_data, h.noise_variance);
  EXPECT_NEAR(model.noiseVariance(1), h.omega(1, 1) * h.noise_variance, 1e-15);
}

TEST(MvgprModel, UtmOffsetGivesTheSamePredictions) {
  const Fixture f;
  const GpHyperparameters h = someHyperparameters();
  const Eigen::RowVector2d offset(512345.678, 5412345.321);
  const GpModel near(f.x, f.y, h);
  const GpModel utm(f.x.rowwise() + offset, f.y, h);
  const Eigen::MatrixXd queries = gp_test::uniformInputs(10, 5.0, 11);
  for (Eigen::Index q = 0; q < queries.rows(); ++q) {
    const GpPrediction a = near.predict(queries.row(q).transpose());
    const GpPrediction b = utm.predict((queries.row(q) + offset).transpose());
    EXPECT_LT((a.mean - b.mean).cwiseAbs().maxCoeff(), 1e-8) << "query " << q;
    EXPECT_LT((a.variance - b.variance).cwiseAbs().maxCoeff(), 1e-8) << "query " << q;
  }
  EXPECT_NEAR(utm.inputMean()(0), f.x.col(0).mean() + offset(0), 1e-6);
}

TEST(MvgprModel, OutputMeanIsExposedAndAddedBack) {
  const Fixture f;
  const GpModel model(f.x, f.y, someHyperparameters());
  EXPECT_LT((model.outputMean() - f.y.colwise().mean()).cwiseAbs().maxCoeff(), 1e-12);
  // Far from the data the mean reverts to the output mean.
  const GpPrediction far = model.predict(Eigen::Vector2d(1e3, 1e3));
  EXPECT_LT((far.mean - model.outputMean().transpose()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(MvgprModel, ConstantOutputAndSinglePointAreFinite) {
  const Fixture f;
  const GpModel constant(f.x, Eigen::MatrixXd::Constant(f.x.rows(), 2, 4.2), GpHyperparameters{});
  const GpPrediction c = constant.predict(Eigen::Vector2d(1.0, 1.0));
  EXPECT_NEAR(c.mean(0), 4.2, 1e-12);
  EXPECT_TRUE(c.variance.allFinite());
  const GpModel single(Eigen::RowVector2d(3.0, 4.0), Eigen::RowVector3d(1.0, 2.0, 3.0), GpHyperparameters{});
  const GpPrediction s = single.predict(Eigen::Vector2d(3.0, 4.0));
  EXPECT_LT((s.mean - Eigen::Vector3d(1.0, 2.0, 3.0)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(s.variance.allFinite());
  EXPECT_GE(s.variance.minCoeff(), 0.0);
}

TEST(MvgprModel, DuplicateInputsNeedNoise) {
  Eigen::MatrixXd x(3, 2);
  x << 1, 1, 1, 1, 2, 2;
  const Eigen::MatrixXd y = Eigen::Vector3d(0.0, 0.1, 0.5);
  GpHyperparameters h;
  h.noise_variance = 0.0;
  EXPECT_THROW(GpModel(x, y, h), InputError);
  h.noise_variance = 1e-6;
  const GpModel model(x, y, h);
  EXPECT_NEAR(model.predict(Eigen::Vector2d(1, 1)).mean(0), 0.05, 1e-3);  // averages the duplicates
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no InputError";
}

TEST(MvgprModel, InvalidInputsThrowNamedInputErrors) {
  const Fixture f;
  const GpHyperparameters h;
  EXPECT_THROW(GpModel(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(0, 1), h), InputError);
  EXPECT_NE(messageOf([&] { GpModel(f.x, f.y.topRows(5), h); }).find("rows"), std::string::npos);
  Eigen::MatrixXd bad = f.x;
  bad(2, 1) = std::nan("");
  EXPECT_NE(messageOf([&] { GpModel(bad, f.y, h); }).find("input(2,1)"), std::string::npos);
  Eigen::MatrixXd bad_y = f.y;
  bad_y(4, 0) = INFINITY;
  EXPECT_NE(messageOf([&] { GpModel(f.x, bad_y, h); }).find("output(4,0)"), std::string::npos);
  GpHyperparameters neg = h;
  neg.length_scale = -1.0;
  EXPECT_NE(messageOf([&] { GpModel(f.x, f.y, neg); }).find("length_scale"), std::string::npos);
  GpHyperparameters wrong_omega = h;
  wrong_omega.omega = Eigen::MatrixXd::Identity(2, 2);
  EXPECT_THROW(GpModel(f.x, f.y, wrong_omega), InputError);
  EXPECT_THROW(GpModel(f.x, f.y, h, Eigen::VectorXd::Constant(3, 0.1)), InputError);
  EXPECT_THROW(GpModel(f.x, f.y.col(0), h, Eigen::VectorXd::Constant(f.x.rows(), -0.1)), InputError);
  const GpModel model(f.x, f.y, h);
  EXPECT_THROW(model.predict(Eigen::Vector3d(1, 2, 3)), InputError);
  EXPECT_THROW(model.predict(Eigen::Vector2d(1, std::nan(""))), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
