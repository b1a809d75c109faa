#include "pe_rrtstar/plane/orientation.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace pe_rrtstar {

RollPitch rollPitchFromNormal(const Eigen::Vector3d& n_in) {
  const Eigen::Vector3d n = (n_in.z() < 0.0 ? -n_in : n_in).normalized();
  RollPitch rp;
  rp.roll = std::atan2(-n.y(), std::hypot(n.x(), n.z()));
  rp.pitch = std::atan2(n.x(), n.z());
  return rp;
}

Eigen::Vector3d normalFromRollPitch(const RollPitch& rp) {
  const double cr = std::cos(rp.roll), sr = std::sin(rp.roll);
  const double cp = std::cos(rp.pitch), sp = std::sin(rp.pitch);
  return {cr * sp, -sr, cr * cp};
}

Eigen::Vector2d gradientFromNormal(const Eigen::Vector3d& n) { return {-n.x() / n.z(), -n.y() / n.z()}; }

RollPitch rollPitchFromGradient(const Eigen::Vector2d& g) { return rollPitchFromNormal({-g.x(), -g.y(), 1.0}); }

double slopeAngle(const RollPitch& rp) {
  return std::acos(std::clamp(std::cos(rp.roll) * std::cos(rp.pitch), -1.0, 1.0));
}

}  // namespace pe_rrtstar
