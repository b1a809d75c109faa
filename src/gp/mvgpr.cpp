#include "pe_rrtstar/gp/mvgpr.h"

#include "gp_internal.h"
#include "pe_rrtstar/common/error.h"


#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace pe_rrtstar {
namespace {

void requireRows(const char* what, Eigen::Index got, Eigen::Index expected) {
  if (got != expected) {
    std::ostringstream os;
    os << what << " has " << got << " rows, expected " << expected << " (one per training input)";
    throw InputError(os.str());
  }
}

void checkPositive(const char* what, double value) {
  if (!(value > 0.0) || !std::isfinite(value)) gp_detail::fail(what, "must be finite and > 0", value);
}

// Ω: identity if empty, else checked to be d×d symmetric positive definite.
Eigen::MatrixXd checkedOmega(const Eigen::MatrixXd& omega, Eigen::Index d) {
  if (omega.size() == 0) return Eigen::MatrixXd::Identity(d, d);
  if (omega.rows() != d || omega.cols() != d) {
    std::ostringstream os;
    os << "GP hyperparameter omega must be " << d << "x" << d << " (got " << omega.rows() << "x" << omega.cols()
       << ")";
    throw InputError(os.str());
  }
  gp_detail::requireFinite(omega, "GP hyperparameter omega");
  const double asymmetry = (omega - omega.transpose()).cwiseAbs().maxCoeff();
  if (!(asymmetry <= 1e-10 * omega.cwiseAbs().maxCoeff()))
    gp_detail::fail("GP hyperparameter omega", "must be symmetric: max |omega - omega^T|", asymmetry);
  Eigen::LLT<Eigen::MatrixXd> llt(omega);
  if (llt.info() != Eigen::Success || !(llt.matrixLLT().diagonal().minCoeff() > 0.0))
    gp_detail::fail("GP hyperparameter omega", "must be positive definite: min diagonal", omega.diagonal().minCoeff());
  return omega;
}

void checkNoise(const Eigen::VectorXd& noise, Eigen::Index n) {
  if (noise.size() == 0) return;
  requireRows("GP per-point noise", noise.size(), n);
  gp_detail::requireFinite(noise, "GP per-point noise");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (noise(i) < 0.0) gp_detail::fail("GP per-point noise(" + std::to_string(i) + ")", "must be >= 0", noise(i));
  }
}

}  // namespace

GpModel::GpModel(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
                 const GpHyperparameters& hyperparameters, const Eigen::VectorXd& noise,
                 GpVarianceSolve variance_solve)
    : hyp_(hyperparameters), variance_solve_(variance_solve) {
  gp_detail::requireNonEmpty(inputs, "GP training inputs");
  gp_detail::requireNonEmpty(outputs, "GP training outputs");
  requireRows("GP training outputs", outputs.rows(), inputs.rows());
  gp_detail::requireFinite(inputs, "GP training input");
  gp_detail::requireFinite(outputs, "GP training output");
  checkNoise(noise, inputs.rows());
  checkPositive("GP hyperparameter length_scale", hyp_.length_scale);
  checkPositive("GP hyperparameter signal_variance", hyp_.signal_variance);
  if (!(hyp_.noise_variance >= 0.0) || !std::isfinite(hyp_.noise_variance))
    gp_detail::fail("GP hyperparameter noise_variance", "must be finite and >= 0", hyp_.noise_variance);
  hyp_.omega = checkedOmega(hyp_.omega, outputs.cols());

  // Re-centre in double: only differences to this mean enter any later arithmetic.
  x_mean_ = inputs.colwise().mean().transpose();
  x_ = inputs.rowwise() - x_mean_.transpose();
  y_mean_ = outputs.colwise().mean();
  const Eigen::MatrixXd y = outputs.rowwise() - y_mean_;

  // One n×n buffer: squared distances → K′ → L → K′⁻¹ (lower triangles, in place).
  Eigen::MatrixXd k;
  gp_detail::squaredDistancesLower(x_, k);
  gp_detail::seKernelLower(k, hyp_.length_scale, hyp_.signal_variance, k);
  k.diagonal().array() += hyp_.noise_variance;
  if (noise.size() != 0) k.diagonal() += noise;
  double log_det = 0.0;
  if (!gp_detail::choleskyInPlace(k, log_det))
    gp_detail::fail("GP kernel matrix K' (duplicate inputs need noise_variance > 0)",
                    "must be positive definite: noise_variance", hyp_.noise_variance);
  alpha_ = gp_detail::choleskySolve(k, y);
  if (variance_solve_ == GpVarianceSolve::kInverse) {
    gp_detail::choleskyInverseInPlace(k);
    k.triangularView<Eigen::StrictlyUpper>() = k.transpose();
    k_inverse_ = std::move(k);
  } else {
    chol_ = std::move(k);
  }
}

Eigen::VectorXd GpModel::kernelColumn(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  if (x.size() != x_.cols()) {
    std::ostringstream os;
    os << "GP query point has " << x.size() << " coordinates, expected " << x_.cols();
    throw InputError(os.str());
  }
  gp_detail::requireFinite(x, "GP query point");
  Eigen::ArrayXd r2 = (x_.col(0).array() - (x(0) - x_mean_(0))).square();
  for (Eigen::Index k = 1; k < x_.cols(); ++k) r2 += (x_.col(k).array() - (x(k) - x_mean_(k))).square();
  const double c = -0.5 / (hyp_.length_scale * hyp_.length_scale);
  return hyp_.signal_variance * (r2 * c).exp().matrix();
}

void GpModel::meanFrom(const Eigen::VectorXd& k, Eigen::Ref<Eigen::VectorXd> mean) const {
  mean.noalias() = alpha_.transpose() * k;
  mean += y_mean_.transpose();
}

double GpModel::quadraticForm(const Eigen::VectorXd& k) const {
  if (variance_solve_ == GpVarianceSolve::kInverse) return k.dot(k_inverse_ * k);
  return chol_.triangularView<Eigen::Lower>().solve(k).squaredNorm();
}

double GpModel::latentVariance(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  return std::max(0.0, hyp_.signal_variance - quadraticForm(kernelColumn(x)));
}

void GpModel::predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> mean,
                      Eigen::Ref<Eigen::VectorXd> variance) const {
  const Eigen::Index d = alpha_.cols();
  if (mean.size() != d || variance.size() != d) {
    std::ostringstream os;
    os << "GP predict: mean and variance must have " << d << " entries (got " << mean.size() << " and "
       << variance.size() << ")";
    throw InputError(os.str());
  }
  const Eigen::VectorXd k = kernelColumn(x);
  meanFrom(k, mean);
  const double s2 = std::max(0.0, hyp_.signal_variance - quadraticForm(k));
  variance = s2 * hyp_.omega.diagonal();
}

void GpModel::predictMean(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> mean) const {
  if (mean.size() != alpha_.cols()) {
    std::ostringstream os;
    os << "GP predictMean: mean must have " << alpha_.cols() << " entries (got " << mean.size() << ")";
    throw InputError(os.str());
  }
  meanFrom(kernelColumn(x), mean);
}

GpPrediction GpModel::predict(const Eigen::Ref<const Eigen::VectorXd>& x) const {
  GpPrediction p;
  p.mean.resize(alpha_.cols());
  p.variance.resize(alpha_.cols());
  predict(x, p.mean, p.variance);
  return p;
}

GpPredictions GpModel::predictMany(const Eigen::MatrixXd& queries) const {
  GpPredictions p;
  p.mean.resize(queries.rows(), alpha_.cols());
  p.variance.resize(queries.rows(), alpha_.cols());
  Eigen::VectorXd mean(alpha_.cols()), variance(alpha_.cols());
  for (Eigen::Index i = 0; i < queries.rows(); ++i) {
    predict(queries.row(i).transpose(), mean, variance);
    p.mean.row(i) = mean.transpose();
    p.variance.row(i) = variance.transpose();
  }
  return p;
}

double GpModel::noiseVariance(std::size_t j) const {
  if (j >= outputDim()) gp_detail::fail("GP noiseVariance output index", "must be < output count", static_cast<double>(j));
  return hyp_.omega(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(j)) * hyp_.noise_variance;
}

}  // namespace pe_rrtstar
