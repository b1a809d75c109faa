#pragma once
/// \file
/// Writing point clouds as PCD or PLY files (reading is PointCloudMap::load).

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pe_rrtstar {

/// File layout of a written cloud.
enum class CloudFileEncoding { kPcdAscii, kPcdBinary, kPcdBinaryCompressed, kPlyAscii, kPlyBinary };

/// Scalar type of the x, y, z fields: float32, or float64 for coordinates (UTM) whose
/// magnitude would lose centimetres in float32.
enum class CloudScalar { kFloat32, kFloat64 };

/// Writes points (metres) with fields x, y, z. The file appears atomically: it is written
/// beside `path` and renamed, so a reader never sees half a file.
/// \throws InputError if the file cannot be written.
void writeCloudFile(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                    CloudFileEncoding encoding, CloudScalar scalar = CloudScalar::kFloat32);

}  // namespace pe_rrtstar
