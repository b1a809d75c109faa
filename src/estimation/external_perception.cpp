#include "pe_rrtstar/estimation/external_perception.h"

#include "pe_rrtstar/common/error.h"

#include <limits>

namespace pe_rrtstar {

VegetationDepth::VegetationDepth(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& depth,
                                 const Eigen::VectorXd& noise, const GpFitOptions& fit,
                                 const GpHyperparameters* warm_start)
    : inputs_(inputs), depth_(depth), noise_(noise) {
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
  return {surf.z() - h, surf.roll, surf.pitch, var_h + surf.var_z, surf.var_roll, surf.var_pitch};
}

}  // namespace pe_rrtstar
