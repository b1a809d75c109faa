#include "pe_rrtstar/map/cloud_file.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <cstring>
#include <filesystem>
#include <system_error>

namespace pe_rrtstar {
namespace {

pcl::PCLPointCloud2 toPcl(const std::vector<Eigen::Vector3d>& points, CloudScalar scalar) {
  const bool f64 = scalar == CloudScalar::kFloat64;
  const std::uint32_t size = f64 ? 8 : 4;
  pcl::PCLPointCloud2 cloud;
  const char* names[3] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    pcl::PCLPointField f;
    f.name = names[i];
    f.offset = i * size;
    f.datatype = f64 ? pcl::PCLPointField::FLOAT64 : pcl::PCLPointField::FLOAT32;
    f.count = 1;
    cloud.fields.push_back(f);
  }
  cloud.height = 1;
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.point_step = 3 * size;
  cloud.row_step = cloud.point_step * cloud.width;
  cloud.is_dense = true;
  cloud.data.resize(static_cast<std::size_t>(cloud.row_step));
  std::uint8_t* out = cloud.data.data();
  for (const auto& p : points) {
    for (int k = 0; k < 3; ++k) {
      if (f64) {
        const double v = p[k];
        std::memcpy(out, &v, 8);
      } else {
        const float v = static_cast<float>(p[k]);
        std::memcpy(out, &v, 4);
      }
      out += size;
    }
  }
  return cloud;
}

int writeWithPcl(const std::string& path, const pcl::PCLPointCloud2& cloud, CloudFileEncoding encoding,
                 CloudScalar scalar) {
  const Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  const Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
  switch (encoding) {
    case CloudFileEncoding::kPcdAscii:
      return pcl::PCDWriter().writeASCII(path, cloud, origin, orientation, scalar == CloudScalar::kFloat64 ? 15 : 8);
    case CloudFileEncoding::kPcdBinary: return pcl::PCDWriter().writeBinary(path, cloud, origin, orientation);
    case CloudFileEncoding::kPcdBinaryCompressed:
      return pcl::PCDWriter().writeBinaryCompressed(path, cloud, origin, orientation);
    case CloudFileEncoding::kPlyAscii: return pcl::PLYWriter().writeASCII(path, cloud, origin, orientation, 15);
    case CloudFileEncoding::kPlyBinary: return pcl::PLYWriter().writeBinary(path, cloud, origin, orientation);
  }
  return -1;
}

}  // namespace

void writeCloudFile(const std::string& path, const std::vector<Eigen::Vector3d>& points,
                    CloudFileEncoding encoding, CloudScalar scalar) {
  const std::string tmp = path + ".partial";
  int rc = -1;
  std::error_code ec;
  try {
    rc = writeWithPcl(tmp, toPcl(points, scalar), encoding, scalar);
  } catch (const std::exception& e) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write point cloud '" + path + "': " + e.what());
  }
  if (rc < 0) {
    std::filesystem::remove(tmp, ec);
    throw InputError("cannot write point cloud '" + path + "' (directory missing or not writable?)");
  }
  commitPartialFile(tmp, path);
}

}  // namespace pe_rrtstar
