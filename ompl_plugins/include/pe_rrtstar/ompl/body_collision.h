#pragma once
/// \file
/// The robot body's box against one rigid column, the primitive of the body check.

#include <Eigen/Core>

namespace pe_rrtstar::ompl_layer {

/// Whether a box meets a vertical capsule (all lengths in metres, one frame). The box has
/// half extents `half` (>= 0) about `centre`, its axes the columns of `rotation` (a
/// rotation matrix). The capsule has radius `radius` (>= 0) about the segment from `top`
/// down to `top` − drop·ẑ (drop >= 0): a rigid map point and the structure under it down
/// to the S-Plane. Decided exactly in the box's frame from the segment where it clears the
/// box grown by the radius or meets the box itself, by FCL (GJK, its tolerance) in the
/// shell between.
bool boxMeetsColumn(const Eigen::Vector3d& half, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& centre,
                    const Eigen::Vector3d& top, double drop, double radius);

}  // namespace pe_rrtstar::ompl_layer
