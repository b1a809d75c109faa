#include "pe_rrtstar/plane/orientation.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {

Eigen::Matrix3d zyx(double yaw, double pitch, double roll) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(Orientation, NormalOfAKnownTiltedPoseGivesItsRollAndPitch) {
  for (double roll : {-0.4, -0.1, 0.0, 0.2, 0.5}) {
    for (double pitch : {-0.5, -0.2, 0.0, 0.3}) {
      const Eigen::Matrix3d r = zyx(0.0, pitch, roll);
      const RollPitch rp = rollPitchFromNormal(r.col(2));
      EXPECT_NEAR(rp.roll, roll, 1e-12);
      EXPECT_NEAR(rp.pitch, pitch, 1e-12);
      EXPECT_TRUE(normalFromRollPitch(rp).isApprox(r.col(2), 1e-12));
    }
  }
}

TEST(Orientation, PapersPrintedFormulasGiveTheNegatedAngles) {
  // Documents the sign convention (see orientation.h): for R = Rz Ry Rx, the paper's
  // p = atan2(R31, sqrt(R32² + R33²)) and r = atan2(−R32, R33) are −pitch and −roll.
  const double roll = 0.25, pitch = -0.15;
  const Eigen::Matrix3d r = zyx(0.0, pitch, roll);
  const double p_paper = std::atan2(r(2, 0), std::hypot(r(2, 1), r(2, 2)));
  const double r_paper = std::atan2(-r(2, 1) / std::cos(p_paper), r(2, 2) / std::cos(p_paper));
  EXPECT_NEAR(p_paper, -pitch, 1e-12);
  EXPECT_NEAR(r_paper, -roll, 1e-12);
}

TEST(Orientation, GroundRisingAlongXHasNegativePitchAlongYPositiveRoll) {
  const RollPitch up_x = rollPitchFromNormal(Eigen::Vector3d(-0.5, 0.0, 1.0));
  EXPECT_NEAR(up_x.pitch, -std::atan(0.5), 1e-12);
  EXPECT_NEAR(up_x.roll, 0.0, 1e-12);
  const RollPitch up_y = rollPitchFromNormal(Eigen::Vector3d(0.0, -0.5, 1.0));
  EXPECT_NEAR(up_y.roll, std::atan(0.5), 1e-12);
  EXPECT_NEAR(up_y.pitch, 0.0, 1e-12);
}

TEST(Orientation, DownwardNormalIsFlipped) {
  const RollPitch a = rollPitchFromNormal(Eigen::Vector3d(0.1, 0.2, 1.0));
  const RollPitch b = rollPitchFromNormal(Eigen::Vector3d(-0.1, -0.2, -1.0));
  EXPECT_DOUBLE_EQ(a.roll, b.roll);
  EXPECT_DOUBLE_EQ(a.pitch, b.pitch);
}

TEST(Orientation, SlopeIsTheAngleToTheVertical) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 1.0).normalized();
  EXPECT_NEAR(slopeAngle(rollPitchFromNormal(n)), std::acos(n.z()), 1e-12);
  EXPECT_EQ(slopeAngle({0.0, 0.0}), 0.0);
}

TEST(Orientation, GradientAndNormalDescribeTheSamePlane) {
  for (const Eigen::Vector2d& g : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, -0.2), Eigen::Vector2d(-1.2, 0.7)}) {
    const RollPitch rp = rollPitchFromGradient(g);
    const Eigen::Vector3d n = normalFromRollPitch(rp);
    EXPECT_TRUE(gradientFromNormal(n).isApprox(g, 1e-12) || g.isZero()) << g.transpose();
    EXPECT_NEAR(gradientFromNormal(n).x(), g.x(), 1e-12);
    EXPECT_NEAR(gradientFromNormal(2.5 * n).y(), g.y(), 1e-12) << "any length of normal";
    EXPECT_NEAR(n.dot(Eigen::Vector3d(1.0, 0.0, g.x())), 0.0, 1e-12) << "the plane rises g.x along x";
    EXPECT_NEAR(n.dot(Eigen::Vector3d(0.0, 1.0, g.y())), 0.0, 1e-12);
  }
}

}  // namespace
}  // namespace pe_rrtstar
