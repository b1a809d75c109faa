#pragma once
/// \file
/// The robot's previous trajectory: timestamped 6-DoF poses, read from and written to TUM
/// files (`timestamp tx ty tz qx qy qz qw`, one pose a line).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// One pose of the robot's base: time t in seconds, position in metres (map frame, may be
/// UTM-scale), orientation as a unit quaternion rotating body vectors into the map frame
/// (REP-103: body x forward, y left, z up).
struct Pose {
  double t = 0.0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// How strictly a TUM file is read.
struct TumReadOptions {
  /// Fewer poses than this is an error (the caller's minimum, e.g. the GP's training size).
  std::size_t min_poses = 1;
  /// A quaternion whose norm differs from 1 by at most this is renormalised; a larger
  /// deviation (including a zero quaternion) is an error. Writers that print 6 to 9
  /// significant digits stay far inside 1e-3, while a wrong column order or a
  /// non-quaternion rotation field lands outside it.
  double unit_tolerance = 1e-3;
};

/// Parses TUM text from `in`. Blank lines and lines whose first non-blank character is '#'
/// are skipped. Every other line must hold exactly 8 finite numbers; timestamps must
/// strictly increase.
/// \param source  the name used in error messages (usually the file's path).
/// \throws InputError naming source, line number and the problem (field count, which
///         field does not parse or is not finite, a non-unit quaternion with its norm, a
///         duplicate or decreasing timestamp with both values, too few poses).
std::vector<Pose> parseTum(std::istream& in, const std::string& source, const TumReadOptions& options = {});

/// Reads a TUM file; see parseTum().
/// \throws InputError also if the file cannot be opened.
std::vector<Pose> readTumFile(const std::string& path, const TumReadOptions& options = {});

/// Writes poses as a TUM file with the shortest decimal representation that reads back to
/// the same double (so UTM coordinates keep full precision), after a '#' header line.
/// The file appears atomically: it is written to path + ".partial" and renamed.
/// \throws InputError if the file cannot be written or a value is not finite.
void writeTumFile(const std::string& path, const std::vector<Pose>& poses);

}  // namespace pe_rrtstar
