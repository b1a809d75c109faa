#pragma once
// Internal: reads the x, y, z coordinates of a PCD or PLY file through PCL IO.

#include "pe_rrtstar/map/point_cloud_map.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pe_rrtstar::detail {

/// Reads every point's (x, y, z) as double, finite or not, and fills report.path,
/// report.format and report.points_read. Throws InputError naming the file and problem.
std::vector<Eigen::Vector3d> readCloudFile(const std::string& path, MapLoadReport& report);

}  // namespace pe_rrtstar::detail
