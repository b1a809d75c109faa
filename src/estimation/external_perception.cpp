#include "pe_rrtstar/estimation/external_perception.h"

#include "pe_rrtstar/common/error.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pe_rrtstar {
namespace {

// max(1, (mean (a − b)² − mean var_b) / mean var_a) over the pairs.
double understatement(const std::vector<double>& a, const std::vector<double>& var_a, const std::vector<double>& b,
                      const std::vector<double>& var_b) {
  double err2 = 0.0, sum_var_a = 0.0, sum_var_b = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    err2 += (a[i] - b[i]) * (a[i] - b[i]);
    sum_var_a += var_a[i];
    sum_var_b += var_b[i];
  }
  if (!(sum_var_a > 0.0)) return 1.0;
  const double ratio = (err2 - sum_var_b) / sum_var_a;
  return std::isfinite(ratio) ? std::max(1.0, ratio) : 1.0;
}

}  // namespace

AngleVarianceScale measureAngleVarianceScale(const std::vector<SurfPlane>& surf, const std::vector<PlaneEstimate>& pro,
                                             std::size_t min_contacts) {
  if (surf.size() != pro.size())
    throw InputError("angle variance scale: " + std::to_string(surf.size()) + " Surf-Planes but " +
                     std::to_string(pro.size()) + " Pro-Planes");
  std::vector<double> r_s, vr_s, r_p, vr_p, p_s, vp_s, p_p, vp_p;
  for (std::size_t i = 0; i < surf.size(); ++i) {
    const SurfPlane& s = surf[i];
    const PlaneEstimate& p = pro[i];
    if (!s.valid() || !std::isfinite(p.roll + p.pitch + p.var_roll + p.var_pitch)) continue;
    r_s.push_back(s.roll);
    vr_s.push_back(s.var_roll);
    r_p.push_back(p.roll);
    vr_p.push_back(p.var_roll);
    p_s.push_back(s.pitch);
    vp_s.push_back(s.var_pitch);
    p_p.push_back(p.pitch);
    vp_p.push_back(p.var_pitch);
  }
  if (r_s.size() < std::max<std::size_t>(min_contacts, 1)) return {};
  return {understatement(r_s, vr_s, r_p, vr_p), understatement(p_s, vp_s, p_p, vp_p), r_s.size()};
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
