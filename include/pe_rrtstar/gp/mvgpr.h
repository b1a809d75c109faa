#pragma once
/// \file
/// Multivariate Gaussian process regression (MV-GPR, paper IV-A; Chen et al. 2020) with a
/// squared-exponential kernel: the trained model and its predictions.
///
/// Model: Y (n×d) ~ MN(1ȳᵀ, K′, Ω) with K′ = sf2·exp(−‖xᵢ−xⱼ‖²/(2l²)) + sn2·I + diag(noise),
/// all d outputs sharing one kernel; Ω (d×d) carries the outputs' scales and correlation.
/// The univariate GP is the case d = 1.

#include <Eigen/Core>

#include <cstddef>

namespace pe_rrtstar {

/// Hyperparameters of an MV-GPR with a squared-exponential kernel
/// k(x, x′) = signal_variance·exp(−‖x − x′‖²/(2·length_scale²)).
/// Units: length_scale in the inputs' units (metres); signal_variance and noise_variance are
/// in "kernel units" — the covariance of output j is Ω_jj·k, so for d > 1 models (where
/// signal_variance is fixed to 1) the noise variance of output j is Ω_jj·noise_variance, in
/// the squared units of that output. For a univariate GP with Ω = [1] they are plain output².
struct GpHyperparameters {
  double length_scale = 1.0;     ///< l > 0, metres.
  double signal_variance = 1.0;  ///< sf2 > 0, kernel units.
  double noise_variance = 1e-6;  ///< sn2 ≥ 0 added to K's diagonal (plus any per-point noise), kernel units.
  Eigen::MatrixXd omega;         ///< Ω, d×d symmetric positive definite; empty means identity.
};

/// Prediction at one query point: mean and variance per output. The variance is that of
/// the latent function f(x*) (the support height itself), Ω_jj·σ̂²(x*) with
/// σ̂²(x*) = k(x*,x*) − k*ᵀK′⁻¹k* clamped at 0; it does NOT include the observation noise
/// (add GpModel::noiseVariance(j) for the variance of a new noisy observation).
struct GpPrediction {
  Eigen::VectorXd mean;      ///< d values, in the outputs' units.
  Eigen::VectorXd variance;  ///< d latent variances, output units².
};

/// Predictions at m query points, one row per point.
struct GpPredictions {
  Eigen::MatrixXd mean;      ///< m×d.
  Eigen::MatrixXd variance;  ///< m×d latent variances (see GpPrediction).
};

/// How the variance's quadratic form k*ᵀK′⁻¹k* is evaluated; both give the same value to
/// rounding. bench_gp measures both (docs/benchmarks.md): at N = 200 the triangular solve
/// was as fast as the product with a precomputed K′⁻¹ (≈5 µs a prediction either way, the
/// N exps dominate) and halves the training cost, so it is the default.
enum class GpVarianceSolve {
  kInverse,         ///< k*ᵀ(K′⁻¹k*) with K′⁻¹ precomputed at training: one matrix-vector product.
  kTriangularSolve, ///< ‖L⁻¹k*‖² with K′ = LLᵀ: one triangular solve per query.
};

/// A trained MV-GPR: the training set (inputs re-centred on their mean in double, outputs
/// centred on their column means), the Cholesky factor of K′ and α = K′⁻¹(Y − ȳ), computed
/// once at construction. Immutable; predict() is const, allocates only locals and keeps no
/// state, so one model may be queried from several threads at once.
class GpModel {
 public:
  /// Trains on `inputs` (n×p, any frame: UTM-scale coordinates are re-centred) and
  /// `outputs` (n×d) with the given hyperparameters. `noise` (size n, output² of the
  /// univariate case, ≥ 0) is per-point noise added to K′'s diagonal; empty for none.
  /// \throws InputError on empty or mismatched inputs, non-finite values, invalid
  ///   hyperparameters (non-positive l or sf2, negative noise, Ω not d×d positive definite),
  ///   or a K′ that is not positive definite (exact duplicates with zero noise).
  GpModel(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs,
          const GpHyperparameters& hyperparameters, const Eigen::VectorXd& noise = Eigen::VectorXd(),
          GpVarianceSolve variance_solve = GpVarianceSolve::kTriangularSolve);

  /// Mean and latent variance of every output at `x` (p values, same frame as the inputs).
  /// \throws InputError if x has the wrong size or is not finite.
  GpPrediction predict(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// As predict(x), writing into caller-sized vectors (d each) to avoid returning allocations.
  void predict(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> mean,
               Eigen::Ref<Eigen::VectorXd> variance) const;

  /// The mean alone, as predict(x, mean, variance) writes it: without the variance's
  /// triangular solve (O(n²)), only the kernel column and α (O(n)).
  void predictMean(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::Ref<Eigen::VectorXd> mean) const;

  /// Predictions at every row of `queries` (m×p).
  GpPredictions predictMany(const Eigen::MatrixXd& queries) const;

  /// σ̂²(x) = k(x,x) − k*ᵀK′⁻¹k* ≥ 0, the shared latent variance before scaling by Ω_jj.
  double latentVariance(const Eigen::Ref<const Eigen::VectorXd>& x) const;

  /// Homoscedastic observation-noise variance of output j: Ω_jj·sn2, output units².
  double noiseVariance(std::size_t j) const;

  std::size_t size() const { return static_cast<std::size_t>(x_.rows()); }
  std::size_t inputDim() const { return static_cast<std::size_t>(x_.cols()); }
  std::size_t outputDim() const { return static_cast<std::size_t>(alpha_.cols()); }
  const GpHyperparameters& hyperparameters() const { return hyp_; }  ///< omega is always set (d×d).
  const Eigen::VectorXd& inputMean() const { return x_mean_; }   ///< Subtracted from every input.
  const Eigen::RowVectorXd& outputMean() const { return y_mean_; }  ///< ȳ, added back by predict.
  const Eigen::MatrixXd& alpha() const { return alpha_; }  ///< K′⁻¹(Y − ȳ), n×d.

 private:
  Eigen::VectorXd kernelColumn(const Eigen::Ref<const Eigen::VectorXd>& x) const;
  double quadraticForm(const Eigen::VectorXd& k) const;
  void meanFrom(const Eigen::VectorXd& k, Eigen::Ref<Eigen::VectorXd> mean) const;  // kᵀα + ȳ

  GpHyperparameters hyp_;
  GpVarianceSolve variance_solve_;
  Eigen::VectorXd x_mean_;
  Eigen::MatrixXd x_;           // n×p centred inputs
  Eigen::RowVectorXd y_mean_;
  Eigen::MatrixXd alpha_;       // n×d
  Eigen::MatrixXd chol_;        // lower Cholesky factor of K′ (kTriangularSolve)
  Eigen::MatrixXd k_inverse_;   // K′⁻¹ (kInverse)
};

}  // namespace pe_rrtstar
