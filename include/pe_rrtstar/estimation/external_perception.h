#pragma once
/// \file
/// External perception (paper IV-C.2): vegetation depth learnt along the trajectory, and
/// the EP-Plane it gives under a Surf-Plane.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/gp/fit.h"

#include <Eigen/Core>

#include <cstddef>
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

/// The depth of the vegetation (Surf-Plane height minus ground-contact height) at the
/// trajectory's contacts, H_i = z_Surf,i − z_Pro,i with noise σ²_H,i = σ²_Pro,z,i + σ²_Surf,z,i,
/// regressed by a heteroscedastic univariate GP. Without any contact under a Surf-Plane
/// there is nothing to learn: the depth is then unknown (infinite variance).
class VegetationDepth {
 public:
  /// Training contacts (n×2, input frame), their depths (n, m) and noise (n, m²); n may be 0.
  /// `warm_start` seeds the fit (e.g. the previous one's hyperparameters).
  /// \throws InputError on mismatched sizes or non-finite values.
  /// `angle_scale` multiplies the Surf-Plane's roll and pitch variances in the EP-Plane.
  VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth, const Eigen::VectorXd& noise,
                  const GpFitOptions& fit, const GpHyperparameters* warm_start = nullptr,
                  AngleVarianceScale angle_scale = {});

  /// Ĥ(x, y) and its latent variance σ²_H,* (infinite without training data), m and m².
  std::pair<double, double> predict(double x, double y) const;

  /// The EP-Plane under `surf`: z = z_Surf − Ĥ, σ²_z = σ²_H,* + σ²_Surf,z; roll and pitch
  /// are the Surf-Plane's (the vegetation is taken as uniform), their variances the
  /// Surf-Plane's times angleScale().
  PlaneEstimate epPlane(const SurfPlane& surf) const;

  bool trained() const { return fit_.has_value(); }
  const GpFitResult& fit() const { return *fit_; }  ///< Only when trained().
  const Eigen::MatrixXd& inputs() const { return inputs_; }
  const Eigen::VectorXd& depth() const { return depth_; }
  const Eigen::VectorXd& noise() const { return noise_; }
  const AngleVarianceScale& angleScale() const { return angle_scale_; }

 private:
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd depth_;
  Eigen::VectorXd noise_;
  std::optional<GpFitResult> fit_;
  AngleVarianceScale angle_scale_;
};

}  // namespace pe_rrtstar
