#pragma once
/// \file
/// External perception (paper IV-C.2): vegetation depth learnt along the trajectory, and
/// the EP-Plane it gives under a Surf-Plane.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/gp/fit.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <vector>

namespace pe_rrtstar {

/// Factors by which the Surf-Plane's roll and pitch variances (κ times its residuals)
/// understate its real angle error, measured along the trajectory, where the Pro-Plane
/// knows the ground's angles: for roll, s_r = max(1, (mean (r_Surf − r_Pro)² −
/// mean σ²_Pro,r) / mean σ²_Surf,r) over the contacts, likewise for pitch. The residual
/// variance sees only uncorrelated scatter; vegetation tops are tilted coherently over a
/// disc, which the comparison with the ground measures. Never below 1: the trajectory can
/// show the residuals to be optimistic, not the κ of the user to be too large.
struct AngleVarianceScale {
  double roll = 1.0;
  double pitch = 1.0;
  std::size_t contacts = 0;  ///< Contacts the factors were measured on (0: not measured).
};

/// AngleVarianceScale of Surf-Planes `surf` against the Pro-Planes `pro` at the same
/// contacts; {1, 1, 0} with fewer than `min_contacts`. \throws InputError if sizes differ.
AngleVarianceScale measureAngleVarianceScale(const std::vector<SurfPlane>& surf, const std::vector<PlaneEstimate>& pro,
                                             std::size_t min_contacts = 10);

/// The vegetation depth as a straight line in a local map feature φ, fitted by least
/// squares along the trajectory: H ≈ intercept + slope·φ. The feature is the Surf-Plane's
/// point count K: vegetation returns the LiDAR at several depths, so a disc under taller
/// vegetation holds more points than one on bare ground. What the line does not explain is
/// left to the GP; where φ says nothing about H the slope comes out near 0.
struct DepthTrend {
  double intercept = 0.0;          ///< m.
  double slope = 0.0;              ///< m per unit of φ.
  double residual_variance = 0.0;  ///< σ²_r of the fit's residuals, m².
  Eigen::Matrix2d unscaled_covariance = Eigen::Matrix2d::Zero();  ///< (AᵀA)⁻¹, A = [1 φ_i].
  std::size_t contacts = 0;        ///< 0: no trend (mean and variance 0).

  double mean(double feature) const { return intercept + slope * feature; }
  /// Variance of mean(feature) from the fitted coefficients' uncertainty,
  /// σ²_r·[1 φ](AᵀA)⁻¹[1 φ]ᵀ, m²: grows as φ leaves what the trajectory saw.
  double variance(double feature) const;
};

/// DepthTrend of `depth` (m) in `feature`; none (contacts 0) with fewer than `min_contacts`
/// contacts, a feature without spread, or a slope within `min_t` standard errors of 0 (the
/// feature does not tell the depth there: a line fitted to noise would be extrapolated far
/// from the drive). \throws InputError if the sizes differ.
DepthTrend fitDepthTrend(const Eigen::VectorXd& feature, const Eigen::VectorXd& depth,
                         std::size_t min_contacts = 10, double min_t = 3.0);

/// The tilt a change of vegetation height across the disc puts in the Surf-Plane, as a
/// linear function of the disc's density gradient ∇K (SurfPlane::density_gradient), fitted
/// along the trajectory against the ground's gradient there (the poses' roll and pitch):
/// ∇z_Surf − ∇z_ground ≈ slope·∇K, least squares through the origin over both components
/// of every contact. Taller vegetation holds more returns (see DepthTrend), so where it
/// grows taller across the disc, its top rises and the points crowd on that side. Because
/// ∇K is itself noisy, the least-squares slope is shrunk toward 0 by that noise (regression
/// dilution), which is the slope that best predicts the tilt from a noisy ∇K.
///
/// The tilt is bounded by the vegetation's depth. Over a disc of radius r, a least-squares
/// plane tilts against the ground by (4/r²) times the first moment of the layer's depth
/// about the centre (per unit area), which for a depth that is nowhere negative and has
/// mean Ĥ is at most 4Ĥ/r (all of the depth at the rim). A ∇K that is no layer's (a map
/// edge, a rigid column that got in) then cannot ask for any tilt. Ĥ/r, the bound of a
/// layer whose top is itself a plane, is too tight where the depth steps, at a patch's
/// edge: a step through the centre tilts the plane by 16Ĥ/(3πr) ≈ 1.7Ĥ/r (docs/accuracy.md).
struct TiltTrend {
  double slope = 0.0;           ///< m/m per point/m (ideally DepthTrend::slope, m per point).
  double slope_variance = 0.0;  ///< Variance of the slope from the residuals, (m/m per point/m)².
  double max_gradient = 0.0;    ///< Longest ∇K among the contacts, points/m (for the record).
  double radius = std::numeric_limits<double>::infinity();  ///< r of the bound 4Ĥ/r, m (∞: none).
  std::size_t contacts = 0;     ///< 0: no trend (no correction).

  /// The Surf-Plane's tilt against the ground at density gradient `g` where the
  /// vegetation is `depth` metres deep (a negative depth counts as 0), m/m.
  Eigen::Vector2d tilt(const Eigen::Vector2d& g, double depth) const {
    const Eigen::Vector2d t = slope * g;
    if (!std::isfinite(radius)) return t;
    const double bound = 4.0 * std::max(0.0, depth) / radius, length = t.norm();
    return length > bound ? Eigen::Vector2d(t * (bound / length)) : t;
  }
};

/// TiltTrend of the tilt errors `tilt` (∇z_Surf − ∇z_ground at the contacts, m/m) in the
/// density gradients `density_gradient` (points/m); none (contacts 0) with fewer than
/// `min_contacts` contacts, no spread in ∇K, or a slope within `min_t` standard errors of 0.
/// \throws InputError if the sizes differ or a value is not finite.
TiltTrend fitTiltTrend(const std::vector<Eigen::Vector2d>& density_gradient, const std::vector<Eigen::Vector2d>& tilt,
                       std::size_t min_contacts = 10, double min_t = 3.0);

/// The depth of the vegetation (Surf-Plane height minus ground-contact height) at the
/// trajectory's contacts, H_i = z_Surf,i − z_Pro,i with noise σ²_H,i = σ²_Pro,z,i + σ²_Surf,z,i,
/// regressed by a heteroscedastic univariate GP, optionally on top of a DepthTrend in the
/// Surf-Plane's point count (the GP then models H_i − trend(K_i)). Without any contact
/// under a Surf-Plane there is nothing to learn: the depth is then unknown (infinite
/// variance).
class VegetationDepth {
 public:
  /// Training contacts (n×2, input frame), their depths (n, m) and noise (n, m²); n may be 0.
  /// `warm_start` seeds the fit (e.g. the previous one's hyperparameters).
  /// `angle_scale` multiplies the Surf-Plane's roll and pitch variances in the EP-Plane.
  /// `features` (n, the Surf-Plane point counts K_i, or empty for no trend) are fitted a
  /// DepthTrend. \throws InputError on mismatched sizes or non-finite values.
  /// `tilt` corrects the Surf-Plane's roll and pitch in the EP-Plane.
  VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth, const Eigen::VectorXd& noise,
                  const GpFitOptions& fit, const GpHyperparameters* warm_start = nullptr,
                  AngleVarianceScale angle_scale = {}, const Eigen::VectorXd& features = {}, TiltTrend tilt = {});

  /// Ĥ(x, y) at feature value φ and its latent variance σ²_H,* (the GP's plus the trend's;
  /// infinite without training data), m and m².
  std::pair<double, double> predict(double x, double y, double feature) const;

  /// The EP-Plane under `surf`: z = z_Surf − Ĥ (at φ = surf.points), σ²_z = σ²_H,* +
  /// σ²_Surf,z; roll and pitch are those of the gradient ∇z_Surf − tiltTrend().tilt(∇K)
  /// (the Surf-Plane's own without a tilt trend: the vegetation is then taken as uniform),
  /// their variances the Surf-Plane's times angleScale(), plus the tilt slope's variance
  /// times |∇K|².
  PlaneEstimate epPlane(const SurfPlane& surf) const;

  /// epPlane(surf).z alone, z_Surf − Ĥ, without the variances (cheaper: the GP's mean only), m.
  double supportHeight(const SurfPlane& surf) const;

  bool trained() const { return fit_.has_value(); }
  const GpFitResult& fit() const { return *fit_; }  ///< Only when trained().
  const Eigen::MatrixXd& inputs() const { return inputs_; }
  const Eigen::VectorXd& depth() const { return depth_; }
  const Eigen::VectorXd& noise() const { return noise_; }
  const AngleVarianceScale& angleScale() const { return angle_scale_; }
  const DepthTrend& trend() const { return trend_; }
  const TiltTrend& tiltTrend() const { return tilt_; }
  /// The point counts K_i given for the trend (empty when none were; kept when the line
  /// failed its significance test and trend().contacts is 0).
  const Eigen::VectorXd& features() const { return features_; }
  /// What the GP was fitted on: depth_i − trend().mean(K_i) (the depths without a trend), m.
  Eigen::VectorXd gpTargets() const;

 private:
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd depth_;
  Eigen::VectorXd noise_;
  Eigen::VectorXd features_;
  DepthTrend trend_;
  TiltTrend tilt_;
  std::optional<GpFitResult> fit_;
  AngleVarianceScale angle_scale_;
};

}  // namespace pe_rrtstar
