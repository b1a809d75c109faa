#pragma once
/// \file
/// Roll and pitch of a ground plane, and the convention that links them to a normal.
///
/// Convention (REP-103, Z-Y-X Euler angles, x forward, y left, z up): a body with yaw 0
/// resting on the plane has rotation R = Ry(pitch) Rx(roll), so its z axis, the plane's
/// upward unit normal, is n = (cos r sin p, −sin r, cos r cos p). Positive roll lifts the
/// +y side; positive pitch lowers the +x side (ground rising along +x has negative pitch).
/// The paper's printed formulas p = atan2(R31, √(R32²+R33²)), r = atan2(−R32, R33) give the
/// negatives of these angles for R = Rz Ry Rx; this library uses REP-103 throughout and
/// reads a pose's roll/pitch through its ground normal (R's third column), which makes
/// them independent of the yaw (heading) of the pose, as the paper intends.

#include <Eigen/Core>

namespace pe_rrtstar {

/// Roll and pitch in radians (REP-103, at yaw 0).
struct RollPitch {
  double roll = 0.0;
  double pitch = 0.0;
};

/// Roll/pitch of the plane with normal n (any length > 0; flipped upward if n.z < 0).
RollPitch rollPitchFromNormal(const Eigen::Vector3d& n);

/// Upward unit normal of the plane with the given roll/pitch.
Eigen::Vector3d normalFromRollPitch(const RollPitch& rp);

/// Ground gradient (∂z/∂x, ∂z/∂y) of the plane with upward normal n (n.z > 0), m/m.
Eigen::Vector2d gradientFromNormal(const Eigen::Vector3d& n);

/// Roll/pitch of the plane z = g.x·x + g.y·y (+ const).
RollPitch rollPitchFromGradient(const Eigen::Vector2d& g);

/// Slope angle in radians of a plane with the given roll/pitch: arccos(cos r cos p),
/// the angle between its normal and the vertical; the argument is clamped to [−1, 1].
double slopeAngle(const RollPitch& rp);

}  // namespace pe_rrtstar
