#pragma once
/// \file
/// Maximum-likelihood hyperparameters for the MV-GPR (paper IV-C, "Parameter Estimation")
/// and for the heteroscedastic univariate vegetation-depth GP, on the analytic gradients of
/// likelihood.h: cold fits screen seeded start points and run bounded L-BFGS-B (LBFGSpp)
/// from the best; warm refits start from the previous optimum (Newton steps, see
/// GpFitOptions::warm_max_iterations). All parameters are searched as logarithms within
/// bounds, so l, sn2 and sf2 stay positive.

#include "pe_rrtstar/gp/mvgpr.h"

#include <Eigen/Core>

#include <cstdint>

namespace pe_rrtstar {

/// How Ω is estimated. sf2 and Ω are not separately identifiable (only sf2·Ω enters the
/// likelihood), so for every MV-GPR fit sf2 is fixed to 1 and Ω carries the output scales:
/// Ω_jj is output j's signal variance and sn2 the noise-to-signal ratio shared by all outputs
/// (the MV-GPR puts the noise inside the kernel). kProfiled is the default: it optimises 2
/// parameters instead of 2 + d(d+1)/2 (at N = 200, d = 3: 28 likelihood evaluations a cold
/// fit instead of 39, see docs/benchmarks.md), and cannot stall in Ω.
enum class GpOmegaEstimate {
  /// Ω is profiled out in closed form, Ω̂ = (YᵀK′⁻¹Y + R)/n, and only (l, sn2) are searched:
  /// 2 parameters whatever d, no local optima in Ω, and Ω̂ is exactly the joint optimum.
  kProfiled,
  /// Ω = ΦΦᵀ is searched jointly with (l, sn2) as in the paper (2 + d(d+1)/2 parameters).
  /// Reaches the same optimum as kProfiled, more slowly; kept for comparison.
  kJoint,
};

/// Options of the hyperparameter fit. Bounds of 0 are derived from the training inputs.
struct GpFitOptions {
  /// Lower bound on l, metres; 0: half the median nearest-neighbour distance of the inputs
  /// (a kernel narrower than the sample spacing only interpolates noise).
  double min_length_scale = 0.0;
  /// Upper bound on l, metres; 0: 10× the largest distance between inputs.
  double max_length_scale = 0.0;
  /// Jitter floor: lower bound on the noise ratio sn2/sf2. Keeps K′ invertible (cond ≤ n/ratio)
  /// with duplicate or noise-free inputs.
  double min_noise_ratio = 1e-6;
  double max_noise_ratio = 1e2;  ///< Upper bound on the noise ratio sn2/sf2.
  /// Heteroscedastic GP: bounds on sf2 relative to the output's sample variance (or to
  /// output_variance_floor when that is larger).
  double min_signal_ratio = 1e-4;
  double max_signal_ratio = 1e4;  ///< See min_signal_ratio.
  /// Variance floor per output (output units²) for constant outputs: Ω̂ is regularised with
  /// R = n·1e-8·diag(max(var_j, floor)), and sf2 bounds use it.
  double output_variance_floor = 1e-12;
  GpOmegaEstimate omega = GpOmegaEstimate::kProfiled;
  /// Cold fits: seeded random start points besides the default one, stratified over a grid of
  /// ⌈restarts/3⌉ cells in ln l (from the lower bound to the inputs' extent) × 3 cells in the
  /// noise ratio (1e-4 … 1), one point per cell. All starts are screened by likelihood value
  /// (one Cholesky each) and the optimiser runs from the best `optimised_starts` of them.
  /// The likelihood has local optima (e.g. short l with no noise); the grid finds the right basin.
  int restarts = 12;
  int optimised_starts = 1;   ///< See restarts; at least 1.
  int max_iterations = 50;    ///< L-BFGS-B iterations per optimised start of a cold fit.
  /// Iterations of a warm refit. With ≤ 3 parameters (profiled MV-GPR, heteroscedastic GP)
  /// a warm refit takes Newton steps on a finite-difference Hessian of the analytic gradient
  /// (k extra evaluations, BFGS-updated after each step): about 1 + k + 2 evaluations from a
  /// nearby optimum. Otherwise (joint Ω) it runs L-BFGS-B with a first step of 0.1 in the
  /// log-parameters. The cap bounds a refit's cost; each refit starts where the last ended.
  int warm_max_iterations = 6;
  /// Stop when the projected gradient's ∞-norm of L/(n·d) (nats per observation, with respect
  /// to the log-parameters) is below this. The optimiser works on L/(n·d) so that its first
  /// quasi-Newton steps are well scaled whatever n.
  double gradient_tolerance = 1e-5;
  double relative_tolerance = 1e-9;   ///< Stop when an iteration changes L relatively less than this.
  std::uint64_t seed = 0;     ///< Seed of the random restarts.
  GpVarianceSolve variance_solve = GpVarianceSolve::kTriangularSolve;  ///< Passed to the model.

  /// \throws InputError naming the first invalid field and its value.
  void validate() const;
};

/// A fitted model and how the fit went.
struct GpFitResult {
  GpModel model;                  ///< Trained with the fitted hyperparameters (model.hyperparameters()).
  double neg_log_likelihood = 0;  ///< L at the optimum (the profiled L for kProfiled), nats.
  int evaluations = 0;            ///< Likelihood evaluations, screening included.
  bool warm_started = false;      ///< True if the fit started from a previous optimum.
};

/// Fits an MV-GPR (sf2 = 1; l, sn2 and Ω by maximum likelihood) to `inputs` (n×p) and
/// `outputs` (n×d). With `warm_start` (e.g. the previous fit's hyperparameters) the optimiser
/// starts there with no restarts, which takes few iterations when the data changed little.
/// Never returns NaN: degenerate data (one point, duplicates, constant outputs) ends at the
/// bounds with a floor-regularised Ω.
/// \throws InputError on empty or mismatched inputs, non-finite values or invalid options.
GpFitResult fitMvGpr(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs, const GpFitOptions& options,
                     const GpHyperparameters* warm_start = nullptr);

/// Fits the heteroscedastic univariate GP: `noise` (n values ≥ 0, output²) is the given
/// per-point noise σ²_H,i; l, sf2 and a small noise floor ρ ≥ min_noise_ratio (sn2 = ρ·sf2)
/// are fitted; Ω = [1]. Warm start as for fitMvGpr.
/// \throws InputError as fitMvGpr, or if noise has the wrong size or a negative value.
GpFitResult fitHeteroscedasticGp(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& output,
                                 const Eigen::VectorXd& noise, const GpFitOptions& options,
                                 const GpHyperparameters* warm_start = nullptr);

}  // namespace pe_rrtstar
