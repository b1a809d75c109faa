#pragma once
/// \file
/// Negative log marginal likelihoods of the MV-GPR and of the heteroscedastic univariate GP,
/// with analytic gradients, in the positive (log) parametrisations the fitter optimises.
///
/// Inputs are n×p (any frame: only differences enter), outputs must already be centred
/// (the fitter subtracts column means). With α = K′⁻¹Y and W = d·K′⁻¹ − αΩ⁻¹αᵀ, every
/// kernel gradient is ∂L/∂θ = ½ tr(W ∂K′/∂θ).

#include <Eigen/Core>

namespace pe_rrtstar {

/// Number of free entries of the lower-triangular factor Φ of a d×d Ω: d(d+1)/2.
inline Eigen::Index phiParameterCount(Eigen::Index d) { return d * (d + 1) / 2; }

/// Φ (d×d lower triangular) from its parameters, row by row: ψ11, φ21, ψ22, φ31, φ32, ψ33, …
/// with Φ_ii = exp(ψ_ii), Φ_ij = φ_ij (i > j). Ω = ΦΦᵀ is then positive definite.
Eigen::MatrixXd phiFromParameters(const Eigen::Ref<const Eigen::VectorXd>& phi_params, Eigen::Index d);

/// The inverse map: parameters of the Cholesky factor of a positive definite Ω.
/// \throws InputError if omega is not square positive definite.
Eigen::VectorXd phiParametersFromOmega(const Eigen::MatrixXd& omega);

/// Full MV-GPR negative log marginal likelihood
///   L = (nd/2) ln 2π + (d/2) ln|K′| + (n/2) ln|Ω| + ½ tr(K′⁻¹YΩ⁻¹Yᵀ),
/// K′ = sf2·exp(−D²/(2l²)) + sn2·I, Ω = ΦΦᵀ, at params = [ln l, ln sf2, ln sn2, Φ params…]
/// (size 3 + d(d+1)/2). If `gradient` is non-null it receives ∂L/∂params (same layout):
/// ∂L/∂Ω = ½(nΩ⁻¹ − Ω⁻¹YᵀK′⁻¹YΩ⁻¹), ∂L/∂Φ = 2(∂L/∂Ω)Φ, times Φ_ii on the ψ_ii entries.
/// Returns +inf if K′ is not numerically positive definite.
double mvgprNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& centred_outputs,
                             const Eigen::VectorXd& params, Eigen::VectorXd* gradient);

/// Profiled MV-GPR negative log likelihood with sf2 = 1: Ω is replaced by its conditional
/// optimum Ω̂ = (YᵀK′⁻¹Y + R)/n, where R (d×d, symmetric positive semi-definite, usually a tiny
/// diagonal; zero matrix allowed when YᵀK′⁻¹Y is definite) regularises constant or collinear
/// outputs (it is an inverse-Wishart-like prior term ½tr(Ω⁻¹R)). Then
///   L = (nd/2)(ln 2π + 1) + (d/2) ln|K′| + (n/2) ln|Ω̂|,
/// at params = [ln l, ln sn2]. Its gradient is the full one at Ω = Ω̂ (envelope theorem).
/// `omega_hat`, if non-null, receives Ω̂. Returns +inf if K′ or Ω̂ is not positive definite.
double mvgprProfiledNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& centred_outputs,
                                     const Eigen::MatrixXd& regulariser, const Eigen::VectorXd& params,
                                     Eigen::VectorXd* gradient, Eigen::MatrixXd* omega_hat = nullptr);

/// Heteroscedastic univariate GP negative log marginal likelihood
///   L = (n/2) ln 2π + ½ ln|K′| + ½ yᵀK′⁻¹y,  K′ = sf2·(exp(−D²/(2l²)) + ρ·I) + diag(noise),
/// at params = [ln l, ln sf2, ln ρ]: `noise` (n values ≥ 0, output²) is given per point and
/// fixed; ρ is a learnable noise floor relative to sf2 (so sn2 = ρ·sf2). Gradient optional.
/// Returns +inf if K′ is not numerically positive definite.
double heteroscedasticNegLogLikelihood(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& centred_output,
                                       const Eigen::VectorXd& noise, const Eigen::VectorXd& params,
                                       Eigen::VectorXd* gradient);

}  // namespace pe_rrtstar
