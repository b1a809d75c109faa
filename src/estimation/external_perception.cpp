#include "pe_rrtstar/estimation/external_perception.h"

#include "pe_rrtstar/common/error.h"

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

VegetationDepth::VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth,
                                 const Eigen::VectorXd& noise, const GpFitOptions& fit,
                                 const GpHyperparameters* warm_start, AngleVarianceScale angle_scale)
    : inputs_(inputs), depth_(depth), noise_(noise), angle_scale_(angle_scale) {
  if (inputs.rows() != depth.size() || depth.size() != noise.size() || (inputs.rows() > 0 && inputs.cols() != 2))
    throw InputError("vegetation depth: inputs (" + std::to_string(inputs.rows()) + "x" +
                     std::to_string(inputs.cols()) + "), depths (" + std::to_string(depth.size()) +
                     ") and noise (" + std::to_string(noise.size()) + ") do not match");
  if (depth.size() > 0) fit_.emplace(fitHeteroscedasticGp(inputs, depth, noise, fit, warm_start));
}

std::pair<double, double> VegetationDepth::predict(double x, double y) const {
  if (!fit_) return {0.0, std::numeric_limits<double>::infinity()};
  Eigen::Matrix<double, 1, 1> mean, variance;
  fit_->model.predict(Eigen::Vector2d(x, y), mean, variance);
  return {mean(0), variance(0)};
}

PlaneEstimate VegetationDepth::epPlane(const SurfPlane& surf) const {
  const auto [h, var_h] = predict(surf.center.x(), surf.center.y());
  PlaneEstimate ep{surf.z() - h, surf.roll, surf.pitch, var_h + surf.var_z, surf.var_roll, surf.var_pitch};
  ep.var_roll *= angle_scale_.roll;
  ep.var_pitch *= angle_scale_.pitch;
  return ep;
}

}  // namespace pe_rrtstar
