#include "gp_internal.h"

#include "pe_rrtstar/common/error.h"

#include <Eigen/Cholesky>

#include <cmath>
#include <sstream>

namespace pe_rrtstar {
namespace gp_detail {

void fail(const std::string& what, const std::string& rule, double value) {
  std::ostringstream os;
  os << what << ' ' << rule << " (got " << value << ")";
  throw InputError(os.str());
}

void requireFinite(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
  for (Eigen::Index j = 0; j < m.cols(); ++j) {
    for (Eigen::Index i = 0; i < m.rows(); ++i) {
      if (!std::isfinite(m(i, j))) {
        std::ostringstream os;
        os << what << '(' << i << ',' << j << ')';
        fail(os.str(), "must be finite", m(i, j));
      }
    }
  }
}

void requireNonEmpty(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what) {
  if (m.rows() == 0 || m.cols() == 0) {
    std::ostringstream os;
    os << what << " must not be empty (got " << m.rows() << "x" << m.cols() << ")";
    throw InputError(os.str());
  }
}

void squaredDistancesLower(const Eigen::MatrixXd& x, Eigen::MatrixXd& out) {
  const Eigen::Index n = x.rows();
  out.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    auto col = out.col(j).tail(n - j);
    col = (x.col(0).tail(n - j).array() - x(j, 0)).square().matrix();
    for (Eigen::Index k = 1; k < x.cols(); ++k) col.array() += (x.col(k).tail(n - j).array() - x(j, k)).square();
  }
}

Eigen::MatrixXd squaredDistances(const Eigen::MatrixXd& x) {
  Eigen::MatrixXd d2;
  squaredDistancesLower(x, d2);
  d2.triangularView<Eigen::StrictlyUpper>() = d2.transpose();
  return d2;
}

void seKernelLower(const Eigen::MatrixXd& d2, double length_scale, double sf2, Eigen::MatrixXd& out) {
  const Eigen::Index n = d2.rows();
  const double c = -0.5 / (length_scale * length_scale);
  if (&out != &d2) out.resize(n, n);
  for (Eigen::Index j = 0; j < n; ++j) out.col(j).tail(n - j).array() = sf2 * (d2.col(j).tail(n - j).array() * c).exp();
}

bool choleskyInPlace(Eigen::MatrixXd& a, double& log_det) {
  Eigen::LLT<Eigen::Ref<Eigen::MatrixXd>> llt(a);
  if (llt.info() != Eigen::Success) return false;
  const auto diag = a.diagonal();
  if (!(diag.minCoeff() > 0.0) || !diag.allFinite()) return false;
  log_det = 2.0 * diag.array().log().sum();
  return std::isfinite(log_det);
}

Eigen::MatrixXd choleskySolve(const Eigen::MatrixXd& l, const Eigen::MatrixXd& y) {
  Eigen::MatrixXd x = y;
  l.triangularView<Eigen::Lower>().solveInPlace(x);
  l.triangularView<Eigen::Lower>().transpose().solveInPlace(x);
  return x;
}

void choleskyInverseInPlace(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  // L = [l 0; c T] ⇒ L⁻¹ = [1/l 0; −T⁻¹c/l T⁻¹], with T⁻¹ already in place.
  for (Eigen::Index j = n - 1; j >= 0; --j) {
    const double inv = 1.0 / a(j, j);
    a(j, j) = inv;
    const Eigen::Index m = n - j - 1;
    if (m > 0) {
      a.col(j).tail(m) = a.bottomRightCorner(m, m).triangularView<Eigen::Lower>() * a.col(j).tail(m);
      a.col(j).tail(m) *= -inv;
    }
  }
  // (K⁻¹)_ij = Σ_{k ≥ i} (L⁻¹)_ki (L⁻¹)_kj for i ≥ j: column j from the untouched columns ≥ j.
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::Index m = n - j;
    a.col(j).tail(m) = a.bottomRightCorner(m, m).triangularView<Eigen::Lower>().transpose() * a.col(j).tail(m);
  }
}

double symmetricDot(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const Eigen::Index n = a.rows();
  double off = 0.0, diag = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    diag += a(j, j) * b(j, j);
    if (j + 1 < n) off += a.col(j).tail(n - j - 1).dot(b.col(j).tail(n - j - 1));
  }
  return diag + 2.0 * off;
}

double symmetricDot(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c) {
  const Eigen::Index n = a.rows();
  double off = 0.0, diag = 0.0;
  for (Eigen::Index j = 0; j < n; ++j) {
    diag += a(j, j) * b(j, j) * c(j, j);
    const Eigen::Index m = n - j - 1;
    if (m > 0) off += (a.col(j).tail(m).array() * b.col(j).tail(m).array() * c.col(j).tail(m).array()).sum();
  }
  return diag + 2.0 * off;
}

}  // namespace gp_detail
}  // namespace pe_rrtstar
