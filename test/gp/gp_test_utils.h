#pragma once
// Seeded sampling helpers of the gp tests (platform-independent: SplitMix64 + Box–Muller).

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/random.h"

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <cstdint>

namespace pe_rrtstar::gp_test {

/// Standard normal deviates by Box–Muller from SplitMix64.
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = 1.0 - rng_.uniform();  // (0, 1]
    const double u2 = rng_.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
  }
  double uniform(double lo, double hi) { return lo + (hi - lo) * rng_.uniform(); }

 private:
  SplitMix64 rng_;
};

/// n points uniform in [0, side]².
inline Eigen::MatrixXd uniformInputs(Eigen::Index n, double side, std::uint64_t seed) {
  Normal g(seed);
  Eigen::MatrixXd x(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) x.row(i) << g.uniform(0, side), g.uniform(0, side);
  return x;
}

/// K′ = sf2·exp(−‖xi−xj‖²/(2l²)) + diag(sn2 + noise_i), by the textbook formula.
inline Eigen::MatrixXd denseKernel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double l, double sf2) {
  Eigen::MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j)
      k(i, j) = sf2 * std::exp(-(a.row(i) - b.row(j)).squaredNorm() / (2.0 * l * l));
  return k;
}

/// Y ~ MN(0, K′, Ω) with K′ = K_SE + diag(sn2 + noise): Y = L_K Z L_Ωᵀ.
inline Eigen::MatrixXd drawPrior(const Eigen::MatrixXd& x, double l, double sf2, double sn2,
                                 const Eigen::MatrixXd& omega, std::uint64_t seed,
                                 const Eigen::VectorXd& noise = Eigen::VectorXd()) {
  Eigen::MatrixXd k = denseKernel(x, x, l, sf2);
  k.diagonal().array() += sn2;
  if (noise.size() != 0) k.diagonal() += noise;
  const Eigen::MatrixXd lk = Eigen::LLT<Eigen::MatrixXd>(k).matrixL();
  const Eigen::MatrixXd lo = Eigen::LLT<Eigen::MatrixXd>(omega).matrixL();
  Normal g(seed);
  Eigen::MatrixXd z(x.rows(), omega.rows());
  for (Eigen::Index j = 0; j < z.cols(); ++j)
    for (Eigen::Index i = 0; i < z.rows(); ++i) z(i, j) = g();
  return lk * z * lo.transpose();
}

}  // namespace pe_rrtstar::gp_test
