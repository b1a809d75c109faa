#pragma once
/// \file
/// External perception (paper IV-C.2): vegetation depth learnt along the trajectory, and
/// the EP-Plane it gives under a Surf-Plane.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/gp/fit.h"

#include <Eigen/Core>

#include <optional>

namespace pe_rrtstar {

/// The depth of the vegetation (Surf-Plane height minus ground-contact height) at the
/// trajectory's contacts, H_i = z_Surf,i − z_Pro,i with noise σ²_H,i = σ²_Pro,z,i + σ²_Surf,z,i,
/// regressed by a heteroscedastic univariate GP. Without any contact under a Surf-Plane
/// there is nothing to learn: the depth is then unknown (infinite variance).
class VegetationDepth {
 public:
  /// Training contacts (n×2, input frame), their depths (n, m) and noise (n, m²); n may be 0.
  /// `warm_start` seeds the fit (e.g. the previous one's hyperparameters).
  /// \throws InputError on mismatched sizes or non-finite values.
  VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth, const Eigen::VectorXd& noise,
                  const GpFitOptions& fit, const GpHyperparameters* warm_start = nullptr);

  /// Ĥ(x, y) and its latent variance σ²_H,* (infinite without training data), m and m².
  std::pair<double, double> predict(double x, double y) const;

  /// The EP-Plane under `surf`: z = z_Surf − Ĥ, σ²_z = σ²_H,* + σ²_Surf,z; roll, pitch and
  /// their variances are the Surf-Plane's (the vegetation is taken as uniform).
  PlaneEstimate epPlane(const SurfPlane& surf) const;

  bool trained() const { return fit_.has_value(); }
  const GpFitResult& fit() const { return *fit_; }  ///< Only when trained().
  const Eigen::MatrixXd& inputs() const { return inputs_; }
  const Eigen::VectorXd& depth() const { return depth_; }
  const Eigen::VectorXd& noise() const { return noise_; }

 private:
  Eigen::MatrixXd inputs_;
  Eigen::VectorXd depth_;
  Eigen::VectorXd noise_;
  std::optional<GpFitResult> fit_;
};

}  // namespace pe_rrtstar
