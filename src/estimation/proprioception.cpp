#include "pe_rrtstar/estimation/proprioception.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/plane/orientation.h"

#include <algorithm>

namespace pe_rrtstar {

GroundContact groundContact(const Pose& pose, double base_height) {
  const Eigen::Vector3d up = pose.orientation.normalized() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d contact = pose.position - base_height * up;
  const RollPitch rp = rollPitchFromNormal(up);
  return {contact.head<2>(), contact.z(), rp.roll, rp.pitch};
}

Proprioception::Proprioception(const std::vector<Pose>& poses, double base_height,
                               const TrainingWindowOptions& window, const GpFitOptions& fit)
    : base_height_(base_height), gp_(2, 3, window, fit) {
  if (poses.empty()) throw InputError("proprioception: the trajectory has no pose");
  offer(poses);
  // Poses that never moved (all at one spot, or closer together than the window's spacing)
  // leave the GP a single training location: it would fit its length scales to nothing and
  // extrapolate that one contact over the whole map with confidence.
  if (poses.size() >= 2 && window.capacity >= 2) {
    const Eigen::MatrixXd xy = gp_.window().inputs();
    double spread = 0.0;
    for (Eigen::Index i = 1; i < xy.rows(); ++i) spread = std::max(spread, (xy.row(i) - xy.row(0)).norm());
    if (!(spread > 0.0)) {
      const Eigen::Vector3d& p = poses.front().position;
      throw InputError("proprioception: all " + std::to_string(poses.size()) + " poses of the trajectory are at (" +
                       formatShortest(p.x()) + ", " + formatShortest(p.y()) + "), within the training spacing of " +
                       formatShortest(window.spacing) + " m: the robot never drove, so its poses say nothing about the ground");
    }
  }
  gp_.refit();
}

bool Proprioception::update(const std::vector<Pose>& poses) {
  offer(poses);
  return gp_.refit();
}

void Proprioception::offer(const std::vector<Pose>& poses) {
  for (const Pose& pose : poses) {
    const GroundContact c = groundContact(pose, base_height_);
    gp_.add(c.xy, Eigen::Vector3d(c.z, c.roll, c.pitch));
  }
}

PlaneEstimate Proprioception::predict(double x, double y) const {
  Eigen::Vector3d mean, variance;
  gp_.model()->predict(Eigen::Vector2d(x, y), mean, variance);
  return {mean(0), mean(1), mean(2), variance(0), variance(1), variance(2)};
}

}  // namespace pe_rrtstar
