// boxMeetsColumn: the body check's box-against-column primitive, against FCL alone.

#include "pe_rrtstar/ompl/body_collision.h"

#include "pe_rrtstar/common/angles.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <Eigen/Geometry>

#include <cmath>

namespace pe_rrtstar::ompl_layer {
namespace {

struct Case {
  Eigen::Vector3d half, centre, top;
  Eigen::Matrix3d rotation;
  double drop, radius;
};

fcl::Transform3d poseOf(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = rotation;
  pose.translation() = translation;
  return pose;
}

// FCL alone: the box and the capsule as FCL objects, posed.
struct FclPair {
  fcl::Boxd box;
  fcl::Capsuled capsule;
  fcl::Transform3d box_pose, capsule_pose;
  explicit FclPair(const Case& c)
      : box(2.0 * c.half),
        capsule(c.radius, c.drop),
        box_pose(poseOf(c.rotation, c.centre)),
        capsule_pose(poseOf(Eigen::Matrix3d::Identity(), c.top - Eigen::Vector3d(0.0, 0.0, 0.5 * c.drop))) {}
  bool collides() const {
    fcl::CollisionResultd result;
    return fcl::collide(&box, box_pose, &capsule, capsule_pose, fcl::CollisionRequestd(), result) > 0;
  }
  double distance() const {  // 0 when they meet
    fcl::DistanceResultd result;
    fcl::distance(&box, box_pose, &capsule, capsule_pose, fcl::DistanceRequestd(), result);
    return result.min_distance;
  }
};

// A robot-sized box leaning up to 30° at any yaw, and columns whose points lie within
// 0.1 m of its surface, above and beside it (the exact tests' rejects, accepts and the
// shell FCL decides all occur). The verdicts are FCL's; where they differ, only by FCL's
// tolerance at contact.
TEST(BoxMeetsColumn, AgreesWithFclAlone) {
  ompl::RNG rng(7);
  int met = 0, apart = 0, differ = 0;
  for (int k = 0; k < 20000; ++k) {
    Case c;
    c.half = Eigen::Vector3d(0.3, 0.3, 0.2);
    c.centre = Eigen::Vector3d(rng.uniformReal(-5, 5), rng.uniformReal(-5, 5), rng.uniformReal(-1, 1));
    c.rotation = (Eigen::AngleAxisd(rng.uniformReal(-kPi, kPi), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rng.uniformReal(0.0, 0.52), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
    // A point on the box's surface, pushed out along a random direction by up to 0.1 m.
    Eigen::Vector3d local(rng.uniformReal(-1, 1), rng.uniformReal(-1, 1), rng.uniformReal(-1, 1));
    const int axis = static_cast<int>(rng.uniformInt(0, 2));
    local[axis] = local[axis] < 0 ? -1.0 : 1.0;
    local = local.cwiseProduct(c.half);
    const Eigen::Vector3d out(rng.gaussian01(), rng.gaussian01(), rng.gaussian01());
    c.top = c.centre + c.rotation * local + out.normalized() * rng.uniformReal(-0.02, 0.1);
    c.drop = rng.uniformReal(0.0, 0.6);
    c.radius = rng.uniformBool() ? 0.01 : rng.uniformReal(0.0, 0.05);
    const bool ours = boxMeetsColumn(c.half, c.rotation, c.centre, c.top, c.drop, c.radius);
    const FclPair fcl_pair(c);
    const bool theirs = fcl_pair.collides();
    met += ours;
    apart += !ours;
    if (ours != theirs) {
      ++differ;
      EXPECT_NEAR(fcl_pair.distance(), 0.0, 1e-6) << "case " << k;  // at contact: within FCL's tolerance
    }
  }
  EXPECT_GT(met, 2000);
  EXPECT_GT(apart, 2000);
  EXPECT_LE(differ, 10);
  RecordProperty("met", met);
  RecordProperty("differ", differ);
}

TEST(BoxMeetsColumn, ExactCases) {
  const Eigen::Vector3d half(0.3, 0.2, 0.2);
  const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
  const Eigen::Vector3d centre(1.0, 2.0, 0.2);
  // A column through the box, one beside it by 1 cm more than its radius, one grazing its
  // top edge by less than the radius (FCL's shell), one above the box ending over it.
  EXPECT_TRUE(boxMeetsColumn(half, level, centre, {1.1, 2.0, 0.35}, 0.35, 0.01));
  EXPECT_FALSE(boxMeetsColumn(half, level, centre, {1.32, 2.0, 0.35}, 0.35, 0.01));
  EXPECT_TRUE(boxMeetsColumn(half, level, centre, {1.305, 2.0, 0.39}, 0.1, 0.01));
  EXPECT_FALSE(boxMeetsColumn(half, level, centre, {1.0, 2.0, 0.9}, 0.4, 0.01));  // bottom 0.1 m above the top
  EXPECT_TRUE(boxMeetsColumn(half, level, centre, {1.0, 2.0, 0.9}, 0.495, 0.01));  // reaches within 5 mm
}

}  // namespace
}  // namespace pe_rrtstar::ompl_layer
