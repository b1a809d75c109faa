#include "pe_rrtstar/ompl/body_collision.h"

#include "pe_rrtstar/common/geometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>

namespace pe_rrtstar::ompl_layer {

bool boxMeetsColumn(const Eigen::Vector3d& half, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& top, double drop, double radius) {
  // In the box's frame: a segment that misses the box grown by the radius misses the
  // capsule (the capsule's points lie within the radius of the segment); one that meets
  // the box collides. Only the box's rounded edges and corners are left to FCL.
  const Eigen::Vector3d a = rotation.transpose() * (top - centre);
  const Eigen::Vector3d b = a - rotation.transpose().col(2) * drop;
  if (!segmentMeetsBox(a, b, half + Eigen::Vector3d::Constant(radius))) return false;
  if (segmentMeetsBox(a, b, half)) return true;
  const fcl::Boxd box(2.0 * half);
  fcl::Transform3d box_pose = fcl::Transform3d::Identity();
  box_pose.linear() = rotation;
  box_pose.translation() = centre;
  const fcl::Capsuled capsule(radius, drop);  // about its origin, along z
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = top - Eigen::Vector3d(0.0, 0.0, 0.5 * drop);
  fcl::CollisionResultd result;
  return fcl::collide(&box, box_pose, &capsule, pose, fcl::CollisionRequestd(), result) > 0;
}

}  // namespace pe_rrtstar::ompl_layer
