#pragma once
// Helpers shared by the gp sources; not installed.
//
// Memory note: on this kind of (virtual) machine a fresh 200×200 double matrix costs about
// 0.5 ms in page faults (malloc serves it by mmap), more than a Cholesky factorisation. So
// the kernel, its factor and its inverse share one n×n buffer (in-place LLT and inversion),
// symmetric matrices are filled and read by their lower triangle only, and a fit reuses one
// Workspace across all its likelihood evaluations.

#include <Eigen/Core>

#include <string>

namespace pe_rrtstar {
namespace gp_detail {

/// Throws InputError("<what> <rule> (got <value>)").
[[noreturn]] void fail(const std::string& what, const std::string& rule, double value);

/// Throws InputError naming `what`, the first non-finite entry's (row, col) and its value.
void requireFinite(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what);

/// Throws InputError unless m has at least one row and one column.
void requireNonEmpty(const Eigen::Ref<const Eigen::MatrixXd>& m, const char* what);

/// Pairwise squared distances of the rows of x (n×p), from coordinate differences, into the
/// lower triangle (with the zero diagonal) of out (resized to n×n; upper triangle untouched).
void squaredDistancesLower(const Eigen::MatrixXd& x, Eigen::MatrixXd& out);

/// Full symmetric n×n squared-distance matrix of the rows of x.
Eigen::MatrixXd squaredDistances(const Eigen::MatrixXd& x);

/// Lower triangle of out = sf2·exp(−D²/(2l²)) from the lower triangle of d2 (out may be d2).
void seKernelLower(const Eigen::MatrixXd& d2, double length_scale, double sf2, Eigen::MatrixXd& out);

/// Factorises the symmetric matrix held in a's lower triangle in place (a's lower triangle
/// becomes L, K = LLᵀ). False if it is not numerically positive definite; else log|K|.
bool choleskyInPlace(Eigen::MatrixXd& a, double& log_det);

/// Y → K⁻¹Y for K = LLᵀ, L in a's lower triangle.
Eigen::MatrixXd choleskySolve(const Eigen::MatrixXd& l, const Eigen::MatrixXd& y);

/// In place: a's lower triangle holds L; on return it holds the lower triangle of (LLᵀ)⁻¹
/// (L⁻¹ by backward columns, then L⁻ᵀL⁻¹ by forward columns; n³/3 flops, no other buffer).
void choleskyInverseInPlace(Eigen::MatrixXd& a);

/// Σ_ij a_ij b_ij over full symmetric matrices given by their lower triangles.
double symmetricDot(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// Σ_ij a_ij b_ij c_ij over full symmetric matrices given by their lower triangles.
double symmetricDot(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const Eigen::MatrixXd& c);

/// n×n buffers of one likelihood evaluation, reused across the evaluations of a fit.
struct Workspace {
  Eigen::MatrixXd kse;  // lower triangle of the SE part of K′
  Eigen::MatrixXd kp;   // K′ → L → K′⁻¹ → W, in place (lower triangles)
};

// The likelihoods of likelihood.h on precomputed squared distances d2 (n×n, lower triangle
// used), so that a fit computes them once. Same parameter layouts and return conventions;
// no size checks.
double mvgprNll(const Eigen::MatrixXd& d2, const Eigen::MatrixXd& y, const Eigen::VectorXd& params,
                Eigen::VectorXd* gradient, Workspace& ws);
double mvgprProfiledNll(const Eigen::MatrixXd& d2, const Eigen::MatrixXd& y, const Eigen::MatrixXd& regulariser,
                        const Eigen::VectorXd& params, Eigen::VectorXd* gradient, Eigen::MatrixXd* omega_hat,
                        Workspace& ws);
double heteroscedasticNll(const Eigen::MatrixXd& d2, const Eigen::VectorXd& y, const Eigen::VectorXd& noise,
                          const Eigen::VectorXd& params, Eigen::VectorXd* gradient, Workspace& ws);

}  // namespace gp_detail
}  // namespace pe_rrtstar
