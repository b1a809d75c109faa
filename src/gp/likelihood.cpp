#include "pe_rrtstar/gp/likelihood.h"

#include "gp_internal.h"
#include "pe_rrtstar/common/error.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>
#include <sstream>

namespace pe_rrtstar {
namespace {

constexpr double kLog2Pi = 1.8378770664093454836;
constexpr double kInfinity = std::numeric_limits<double>::infinity();

// Cholesky of a small dense matrix; false if it is not numerically positive definite.
bool factorise(const Eigen::MatrixXd& a, Eigen::LLT<Eigen::MatrixXd>& llt, double& log_det) {
  llt.compute(a);
  if (llt.info() != Eigen::Success) return false;
  const auto diag = llt.matrixLLT().diagonal();
  if (!(diag.minCoeff() > 0.0) || !diag.allFinite()) return false;
  log_det = 2.0 * diag.array().log().sum();
  return std::isfinite(log_det);
}

// ½ tr(W ∂K′/∂θ) pieces for K′ = Kse + diagonal, Kse = sf2·exp(−D²/(2l²)).
struct KernelGradient {
  double log_l = 0.0;       // ∂/∂ln l: ½ Σ W ⊙ Kse ⊙ D²/l²
  double se = 0.0;          // ½ Σ W ⊙ Kse (∂Kse/∂ln sf2 = Kse)
  double half_trace = 0.0;  // ½ tr W (times the diagonal's value gives its ∂/∂ln)
};

KernelGradient kernelGradient(const gp_detail::Workspace& ws, const Eigen::MatrixXd& d2, double l) {
  KernelGradient g;
  g.log_l = 0.5 * gp_detail::symmetricDot(ws.kp, ws.kse, d2) / (l * l);
  g.se = 0.5 * gp_detail::symmetricDot(ws.kp, ws.kse);
  g.half_trace = 0.5 * ws.kp.diagonal().sum();
  return g;
}

// ws.kp: L → W = d·K′⁻¹ − αΩ⁻¹αᵀ (lower triangle), in place.
void weightMatrixInPlace(const Eigen::MatrixXd& alpha, const Eigen::MatrixXd& omega_inv, gp_detail::Workspace& ws) {
  gp_detail::choleskyInverseInPlace(ws.kp);
  const Eigen::Index n = ws.kp.rows();
  const double d = static_cast<double>(alpha.cols());
  const Eigen::MatrixXd right = omega_inv * alpha.transpose();  // d×n
  for (Eigen::Index j = 0; j < n; ++j) {
    auto col = ws.kp.col(j).tail(n - j);
    col *= d;
    col.noalias() -= alpha.bottomRows(n - j) * right.col(j);
  }
}

// ws.kse = lower triangle of sf2·exp(−D²/(2l²)); ws.kp = its Cholesky factor after adding
// `diagonal` (and `noise`) to the diagonal.
bool factoriseKernel(const Eigen::MatrixXd& d2, double l, double sf2, double diagonal, const Eigen::VectorXd* noise,
                     gp_detail::Workspace& ws, double& log_det) {
  gp_detail::seKernelLower(d2, l, sf2, ws.kse);
  ws.kp.resize(d2.rows(), d2.cols());
  ws.kp.triangularView<Eigen::Lower>() = ws.kse;
  ws.kp.diagonal().array() += diagonal;
  if (noise != nullptr) ws.kp.diagonal() += *noise;
  return gp_detail::choleskyInPlace(ws.kp, log_det);
}

void requireSize(const char* function, const char* what, Eigen::Index got, Eigen::Index expected) {
  if (got != expected) {
    std::ostringstream os;
    os << function << ": " << what << " has size " << got << ", expected " << expected;
    throw InputError(os.str());
  }
}

void checkData(const char* function, const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs) {
  gp_detail::requireNonEmpty(inputs, "GP likelihood inputs");
  gp_detail::requireNonEmpty(outputs, "GP likelihood outputs");
  requireSize(function, "outputs' row count", outputs.rows(), inputs.rows());
}

}  // namespace

Eigen::MatrixXd phiFromParameters(const Eigen::Ref<const Eigen::VectorXd>& phi_params, Eigen::Index d) {
  requireSize("phiFromParameters", "phi_params", phi_params.size(), phiParameterCount(d));
  Eigen::MatrixXd phi = Eigen::MatrixXd::Zero(d, d);
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) phi(i, j) = phi_params(k++);
    phi(i, i) = std::exp(phi_params(k++));
  }
  return phi;
}

Eigen::VectorXd phiParametersFromOmega(const Eigen::MatrixXd& omega) {
  if (omega.rows() != omega.cols() || omega.rows() == 0) {
    std::ostringstream os;
    os << "omega must be a non-empty square matrix (got " << omega.rows() << "x" << omega.cols() << ")";
    throw InputError(os.str());
  }
  Eigen::LLT<Eigen::MatrixXd> llt;
  double log_det = 0.0;
  const double asymmetry = (omega - omega.transpose()).cwiseAbs().maxCoeff();
  if (!(asymmetry <= 1e-10 * omega.cwiseAbs().maxCoeff()) || !factorise(omega, llt, log_det))
    throw InputError("omega must be symmetric positive definite");
  const Eigen::MatrixXd phi = llt.matrixL();
  const Eigen::Index d = omega.rows();
  Eigen::VectorXd params(phiParameterCount(d));
  Eigen::Index k = 0;
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) params(k++) = phi(i, j);
    params(k++) = std::log(phi(i, i));
  }
  return params;
}

namespace gp_detail {

double mvgprNll(const Eigen::MatrixXd& d2, const Eigen::MatrixXd& y, const Eigen::VectorXd& params,
                Eigen::VectorXd* gradient, Workspace& ws) {
  const Eigen::Index n = y.rows(), d = y.cols();
  const double l = std::exp(params(0)), sf2 = std::exp(params(1)), sn2 = std::exp(params(2));
  double log_det_k = 0.0;
  if (!factoriseKernel(d2, l, sf2, sn2, nullptr, ws, log_det_k)) return kInfinity;
  const Eigen::MatrixXd alpha = choleskySolve(ws.kp, y);

  const Eigen::MatrixXd phi = phiFromParameters(params.tail(phiParameterCount(d)), d);
  const Eigen::MatrixXd phi_inv = phi.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
  const Eigen::MatrixXd omega_inv = phi_inv.transpose() * phi_inv;
  const double log_det_omega = 2.0 * phi.diagonal().array().log().sum();
  const Eigen::MatrixXd s = y.transpose() * alpha;  // YᵀK′⁻¹Y
  const double nd = static_cast<double>(n * d);
  const double value = 0.5 * nd * kLog2Pi + 0.5 * static_cast<double>(d) * log_det_k +
                       0.5 * static_cast<double>(n) * log_det_omega + 0.5 * omega_inv.cwiseProduct(s).sum();
  if (gradient == nullptr) return value;

  weightMatrixInPlace(alpha, omega_inv, ws);
  const KernelGradient kg = kernelGradient(ws, d2, l);
  gradient->resize(params.size());
  (*gradient)(0) = kg.log_l;
  (*gradient)(1) = kg.se;
  (*gradient)(2) = sn2 * kg.half_trace;
  // ∂L/∂Ω = ½(nΩ⁻¹ − Ω⁻¹SΩ⁻¹); dL = tr(G dΩ), dΩ = dΦΦᵀ + ΦdΦᵀ ⇒ ∂L/∂Φ = 2GΦ.
  const Eigen::MatrixXd g_omega = 0.5 * (static_cast<double>(n) * omega_inv - omega_inv * s * omega_inv);
  const Eigen::MatrixXd g_phi = 2.0 * g_omega * phi;
  Eigen::Index k = 3;
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = 0; j < i; ++j) (*gradient)(k++) = g_phi(i, j);
    (*gradient)(k++) = g_phi(i, i) * phi(i, i);  // Φ_ii = exp(ψ_ii)
  }
  return value;
}

double mvgprProfiledNll(const Eigen::MatrixXd& d2, const Eigen::MatrixXd& y, const Eigen::MatrixXd& regulariser,
                        const Eigen::VectorXd& params, Eigen::VectorXd* gradient, Eigen::MatrixXd* omega_hat,
                        Workspace& ws) {
  const Eigen::Index n = y.rows(), d = y.cols();
  const double l = std::exp(params(0)), sn2 = std::exp(params(1));
  double log_det_k = 0.0;
  if (!factoriseKernel(d2, l, 1.0, sn2, nullptr, ws, log_det_k)) return kInfinity;
  const Eigen::MatrixXd alpha = choleskySolve(ws.kp, y);
  const Eigen::MatrixXd omega = (y.transpose() * alpha + regulariser) / static_cast<double>(n);
  Eigen::LLT<Eigen::MatrixXd> llt_omega;
  double log_det_omega = 0.0;
  if (!factorise(omega, llt_omega, log_det_omega)) return kInfinity;
  if (omega_hat != nullptr) *omega_hat = omega;
  const double nd = static_cast<double>(n * d);
  const double value = 0.5 * nd * (kLog2Pi + 1.0) + 0.5 * static_cast<double>(d) * log_det_k +
                       0.5 * static_cast<double>(n) * log_det_omega;
  if (gradient == nullptr) return value;

  const Eigen::MatrixXd omega_inv = llt_omega.solve(Eigen::MatrixXd::Identity(d, d));
  weightMatrixInPlace(alpha, omega_inv, ws);
  const KernelGradient kg = kernelGradient(ws, d2, l);
  gradient->resize(2);
  (*gradient)(0) = kg.log_l;
  (*gradient)(1) = sn2 * kg.half_trace;
  return value;
}

double heteroscedasticNll(const Eigen::MatrixXd& d2, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                          const Eigen::VectorXd& params, Eigen::VectorXd* gradient, Workspace& ws) {
  const Eigen::Index n = y.size();
  const double l = std::exp(params(0)), sf2 = std::exp(params(1)), rho = std::exp(params(2));
  const double floor = rho * sf2;
  double log_det_k = 0.0;
  if (!factoriseKernel(d2, l, sf2, floor, &noise, ws, log_det_k)) return kInfinity;
  const Eigen::VectorXd alpha = choleskySolve(ws.kp, y);
  const double value = 0.5 * static_cast<double>(n) * kLog2Pi + 0.5 * log_det_k + 0.5 * y.dot(alpha);
  if (gradient == nullptr) return value;

  weightMatrixInPlace(alpha, Eigen::MatrixXd::Identity(1, 1), ws);
  const KernelGradient kg = kernelGradient(ws, d2, l);
  gradient->resize(3);
  (*gradient)(0) = kg.log_l;
  (*gradient)(1) = kg.se + floor * kg.half_trace;  // ∂K′/∂ln sf2 = Kse + ρ·sf2·I
  (*gradient)(2) = floor * kg.half_trace;          // ∂K′/∂ln ρ = ρ·sf2·I
  return value;
}

}  // namespace gp_detail

double mvgprNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& centred_outputs,
                             const Eigen::VectorXd& params, Eigen::VectorXd* gradient) {
  checkData("mvgprNegLogLikelihood", inputs, centred_outputs);
  requireSize("mvgprNegLogLikelihood", "params", params.size(), 3 + phiParameterCount(centred_outputs.cols()));
  gp_detail::Workspace ws;
  return gp_detail::mvgprNll(gp_detail::squaredDistances(inputs), centred_outputs, params, gradient, ws);
}

double mvgprProfiledNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& centred_outputs,
                                     const Eigen::MatrixXd& regulariser, const Eigen::VectorXd& params,
                                     Eigen::VectorXd* gradient, Eigen::MatrixXd* omega_hat) {
  checkData("mvgprProfiledNegLogLikelihood", inputs, centred_outputs);
  requireSize("mvgprProfiledNegLogLikelihood", "params", params.size(), 2);
  const Eigen::Index d = centred_outputs.cols();
  requireSize("mvgprProfiledNegLogLikelihood", "regulariser rows", regulariser.rows(), d);
  requireSize("mvgprProfiledNegLogLikelihood", "regulariser cols", regulariser.cols(), d);
  gp_detail::Workspace ws;
  return gp_detail::mvgprProfiledNll(gp_detail::squaredDistances(inputs), centred_outputs, regulariser, params,
                                     gradient, omega_hat, ws);
}

double heteroscedasticNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& centred_output,
                                       const Eigen::VectorXd& noise, const Eigen::VectorXd& params,
                                       Eigen::VectorXd* gradient) {
  checkData("heteroscedasticNegLogLikelihood", inputs, centred_output);
  requireSize("heteroscedasticNegLogLikelihood", "noise", noise.size(), inputs.rows());
  requireSize("heteroscedasticNegLogLikelihood", "params", params.size(), 3);
  gp_detail::Workspace ws;
  return gp_detail::heteroscedasticNll(gp_detail::squaredDistances(inputs), centred_output, noise, params, gradient,
                                       ws);
}

}  // namespace pe_rrtstar
