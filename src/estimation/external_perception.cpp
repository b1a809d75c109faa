#include "pe_rrtstar/estimation/external_perception.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/plane/orientation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pe_rrtstar {
namespace {

// Sums over the contacts for one angle: the squared Surf − Pro differences and both
// variances; factor() is max(1, (Σ(surf − pro)² − Σvar_pro) / Σvar_surf).
struct Understatement {
  double err2 = 0.0, var_surf = 0.0, var_pro = 0.0;
  void add(double surf, double surf_variance, double pro, double pro_variance) {
    err2 += (surf - pro) * (surf - pro);
    var_surf += surf_variance;
    var_pro += pro_variance;
  }
  double factor() const {
    if (!(var_surf > 0.0)) return 1.0;
    const double ratio = (err2 - var_pro) / var_surf;
    return std::isfinite(ratio) ? std::max(1.0, ratio) : 1.0;
  }
};

}  // namespace

AngleVarianceScale measureAngleVarianceScale(const std::vector<SurfPlane>& surf, const std::vector<PlaneEstimate>& pro,
                                             std::size_t min_contacts) {
  if (surf.size() != pro.size())
    throw InputError("angle variance scale: " + std::to_string(surf.size()) + " Surf-Planes but " +
                     std::to_string(pro.size()) + " Pro-Planes");
  Understatement roll, pitch;
  std::size_t contacts = 0;
  for (std::size_t i = 0; i < surf.size(); ++i) {
    const SurfPlane& s = surf[i];
    const PlaneEstimate& p = pro[i];
    if (!s.valid() || !std::isfinite(p.roll + p.pitch + p.var_roll + p.var_pitch)) continue;
    roll.add(s.roll, s.var_roll, p.roll, p.var_roll);
    pitch.add(s.pitch, s.var_pitch, p.pitch, p.var_pitch);
    ++contacts;
  }
  if (contacts < std::max<std::size_t>(min_contacts, 1)) return {};
  return {roll.factor(), pitch.factor(), contacts};
}

double DepthTrend::variance(double feature) const {
  if (contacts == 0) return 0.0;
  const Eigen::Vector2d a(1.0, feature);
  return residual_variance * a.dot(unscaled_covariance * a);
}

DepthTrend fitDepthTrend(const Eigen::VectorXd& feature, const Eigen::VectorXd& depth, std::size_t min_contacts,
                         double min_t) {
  if (feature.size() != depth.size())
    throw InputError("depth trend: " + std::to_string(feature.size()) + " feature values but " +
                     std::to_string(depth.size()) + " depths");
  const auto n = static_cast<std::size_t>(depth.size());
  if (n < std::max<std::size_t>(min_contacts, 3)) return {};
  // Centred for conditioning (K is in the hundreds): H = c0 + c1 (φ − φ̄).
  const double mean_feature = feature.mean();
  const Eigen::VectorXd centred = feature.array() - mean_feature;
  const double spread = centred.squaredNorm();
  if (!(spread > 1e-12 * std::max(1.0, mean_feature * mean_feature) * static_cast<double>(n))) return {};
  DepthTrend t;
  const double c0 = depth.mean();
  const double c1 = centred.dot(depth) / spread;
  t.slope = c1;
  t.intercept = c0 - c1 * mean_feature;
  const Eigen::VectorXd residual = depth.array() - c0 - c1 * centred.array();
  t.residual_variance = residual.squaredNorm() / static_cast<double>(n - 2);
  if (!(std::abs(c1) >= min_t * std::sqrt(t.residual_variance / spread))) return {};  // |t| below min_t
  // (AᵀA)⁻¹ for A = [1 φ]: from the centred form, var(c0) = 1/n, var(c1) = 1/spread.
  const double nn = static_cast<double>(n);
  t.unscaled_covariance << 1.0 / nn + mean_feature * mean_feature / spread, -mean_feature / spread,
      -mean_feature / spread, 1.0 / spread;
  t.contacts = n;
  return t;
}

TiltTrend fitTiltTrend(const std::vector<Eigen::Vector2d>& density_gradient, const std::vector<Eigen::Vector2d>& tilt,
                       std::size_t min_contacts, double min_t) {
  if (density_gradient.size() != tilt.size())
    throw InputError("tilt trend: " + std::to_string(density_gradient.size()) + " density gradients but " +
                     std::to_string(tilt.size()) + " tilts");
  double gg = 0.0, gt = 0.0, tt = 0.0, longest = 0.0;
  for (std::size_t i = 0; i < tilt.size(); ++i) {
    if (!density_gradient[i].allFinite() || !tilt[i].allFinite())
      throw InputError("tilt trend: contact " + std::to_string(i) + " has a value that is not finite");
    longest = std::max(longest, density_gradient[i].norm());
    gg += density_gradient[i].squaredNorm();
    gt += density_gradient[i].dot(tilt[i]);
    tt += tilt[i].squaredNorm();
  }
  const std::size_t n = tilt.size();
  if (n < std::max<std::size_t>(min_contacts, 2) || !(gg > 0.0)) return {};
  TiltTrend t;
  t.slope = gt / gg;
  // 2n equations (both components), one unknown; Σ(t − βg)² = Σt² − β Σg·t.
  const double residual_variance = std::max(0.0, tt - t.slope * gt) / static_cast<double>(2 * n - 1);
  t.slope_variance = residual_variance / gg;
  if (!(std::abs(t.slope) >= min_t * std::sqrt(t.slope_variance))) return {};
  t.max_gradient = longest;
  t.contacts = n;
  return t;
}

VegetationDepth::VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth,
                                 const Eigen::VectorXd& noise, const GpFitOptions& fit,
                                 const GpHyperparameters* warm_start, AngleVarianceScale angle_scale,
                                 const Eigen::VectorXd& features, TiltTrend tilt)
    : inputs_(inputs), depth_(depth), noise_(noise), features_(features), tilt_(tilt), angle_scale_(angle_scale) {
  if (inputs.rows() != depth.size() || depth.size() != noise.size() || (inputs.rows() > 0 && inputs.cols() != 2) ||
      (features.size() != 0 && features.size() != depth.size()))
    throw InputError("vegetation depth: inputs (" + std::to_string(inputs.rows()) + "x" +
                     std::to_string(inputs.cols()) + "), depths (" + std::to_string(depth.size()) + "), noise (" +
                     std::to_string(noise.size()) + ") and features (" + std::to_string(features.size()) +
                     ") do not match");
  if (!features.allFinite()) throw InputError("vegetation depth: a feature value is not finite");
  if (features.size() > 0) trend_ = fitDepthTrend(features, depth);
  if (depth.size() > 0) fit_.emplace(fitHeteroscedasticGp(inputs, gpTargets(), noise, fit, warm_start));
}

Eigen::VectorXd VegetationDepth::gpTargets() const {
  Eigen::VectorXd targets = depth_;
  for (Eigen::Index i = 0; i < features_.size(); ++i) targets(i) -= trend_.mean(features_(i));
  return targets;
}

std::pair<double, double> VegetationDepth::predict(double x, double y, double feature) const {
  if (!fit_) return {0.0, std::numeric_limits<double>::infinity()};
  Eigen::Matrix<double, 1, 1> mean, variance;
  fit_->model.predict(Eigen::Vector2d(x, y), mean, variance);
  return {mean(0) + trend_.mean(feature), variance(0) + trend_.variance(feature)};
}

double VegetationDepth::supportHeight(const SurfPlane& surf) const {
  const double feature = static_cast<double>(surf.points);
  if (!fit_) return surf.z();  // as predict(): no contacts, no depth known (its variance is infinite)
  Eigen::Matrix<double, 1, 1> mean;
  fit_->model.predictMean(Eigen::Vector2d(surf.center.x(), surf.center.y()), mean);
  return surf.z() - (mean(0) + trend_.mean(feature));
}

PlaneEstimate VegetationDepth::epPlane(const SurfPlane& surf) const {
  const auto [h, var_h] = predict(surf.center.x(), surf.center.y(), static_cast<double>(surf.points));
  PlaneEstimate ep{surf.z() - h, surf.roll, surf.pitch, var_h + surf.var_z, surf.var_roll, surf.var_pitch};
  ep.var_roll *= angle_scale_.roll;
  ep.var_pitch *= angle_scale_.pitch;
  if (tilt_.contacts == 0) return ep;
  const RollPitch rp = rollPitchFromGradient(gradientFromNormal(surf.normal) - tilt_.tilt(surf.density_gradient, h));
  const double var_tilt = tilt_.slope_variance * surf.density_gradient.squaredNorm();
  ep.roll = rp.roll;
  ep.pitch = rp.pitch;
  ep.var_roll += var_tilt;
  ep.var_pitch += var_tilt;
  return ep;
}

}  // namespace pe_rrtstar
