#include "cloud_file_reader.h"

#include "cloud_header_check.h"
#include "pe_rrtstar/common/error.h"

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>

namespace pe_rrtstar::detail {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError("map '" + path + "': " + what);
}

enum class Format { kPcd, kPly };

// The extension decides; without a known one, the first bytes do.
Format detectFormat(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pcd") return Format::kPcd;
  if (ext == ".ply") return Format::kPly;
  std::ifstream in(path, std::ios::binary);
  char head[3] = {0, 0, 0};
  in.read(head, sizeof head);
  if (in.gcount() == 3 && std::memcmp(head, "ply", 3) == 0) return Format::kPly;
  return Format::kPcd;
}

void checkReadable(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(path, "no such file");
  if (std::filesystem::is_directory(status)) fail(path, "is a directory, not a point-cloud file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading (permissions?)");
  if (in.peek() == std::ifstream::traits_type::eof()) fail(path, "is empty (0 bytes)");
}

double readScalar(const std::uint8_t* p, std::uint8_t datatype) {
  auto as = [p](auto v) {
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  };
  switch (datatype) {
    case pcl::PCLPointField::INT8: return as(std::int8_t{});
    case pcl::PCLPointField::UINT8: return as(std::uint8_t{});
    case pcl::PCLPointField::INT16: return as(std::int16_t{});
    case pcl::PCLPointField::UINT16: return as(std::uint16_t{});
    case pcl::PCLPointField::INT32: return as(std::int32_t{});
    case pcl::PCLPointField::UINT32: return as(std::uint32_t{});
    case pcl::PCLPointField::FLOAT32: return as(float{});
    case pcl::PCLPointField::FLOAT64: return as(double{});
    default: return 0.0;  // rejected earlier by fieldOffset()
  }
}

std::size_t datatypeSize(std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: case pcl::PCLPointField::UINT8: return 1;
    case pcl::PCLPointField::INT16: case pcl::PCLPointField::UINT16: return 2;
    case pcl::PCLPointField::INT32: case pcl::PCLPointField::UINT32:
    case pcl::PCLPointField::FLOAT32: return 4;
    case pcl::PCLPointField::FLOAT64: return 8;
    default: return 0;
  }
}

const pcl::PCLPointField& findField(const pcl::PCLPointCloud2& cloud, const std::string& name,
                                    const std::string& path) {
  for (const auto& f : cloud.fields) {
    if (f.name != name) continue;
    const std::size_t size = datatypeSize(f.datatype);
    if (size == 0) fail(path, "field '" + name + "' has unsupported type code " + std::to_string(f.datatype));
    if (f.offset + size > cloud.point_step)
      fail(path, "field '" + name + "' lies outside the point record (offset " + std::to_string(f.offset) +
                     ", point size " + std::to_string(cloud.point_step) + ")");
    return f;
  }
  fail(path, "has no field '" + name + "' (a map needs x, y and z)");
}

pcl::PCLPointCloud2 readWithPcl(const std::string& path, Format format) {
  if (format == Format::kPcd) checkPcdFile(path);
  else checkPlyFile(path);
  pcl::PCLPointCloud2 cloud;
  int rc = -1;
  try {
    if (format == Format::kPcd) {
      pcl::PCDReader reader;
      rc = reader.read(path, cloud);
    } else {
      pcl::PLYReader reader;
      rc = reader.read(path, cloud);
    }
  } catch (const std::exception& e) {
    fail(path, std::string("corrupt or unreadable: ") + e.what());
  }
  if (rc < 0) fail(path, std::string("not a valid ") + (format == Format::kPcd ? "PCD" : "PLY") +
                             " file (PCL's reader rejected its header or data: truncated or corrupt)");
  return cloud;
}

}  // namespace

std::vector<Eigen::Vector3d> readCloudFile(const std::string& path, MapLoadReport& report) {
  checkReadable(path);
  const Format format = detectFormat(path);
  const pcl::PCLPointCloud2 cloud = readWithPcl(path, format);
  report.path = path;
  report.format = format == Format::kPcd ? "pcd" : "ply";

  const auto& fx = findField(cloud, "x", path);
  const auto& fy = findField(cloud, "y", path);
  const auto& fz = findField(cloud, "z", path);
  const std::size_t n = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (n > 0 && cloud.point_step == 0) fail(path, "has a point size of 0 bytes");
  const std::size_t row_step = std::max<std::size_t>(cloud.row_step, std::size_t{cloud.width} * cloud.point_step);
  if (n > 0 && cloud.data.size() < (cloud.height - 1) * row_step + std::size_t{cloud.width} * cloud.point_step)
    fail(path, "is truncated: " + std::to_string(n) + " points of " + std::to_string(cloud.point_step) +
                   " bytes announced, " + std::to_string(cloud.data.size()) + " bytes of data");

  std::vector<Eigen::Vector3d> points;
  points.reserve(n);
  for (std::size_t row = 0; row < cloud.height; ++row) {
    for (std::size_t col = 0; col < cloud.width; ++col) {
      const std::uint8_t* rec = cloud.data.data() + row * row_step + col * cloud.point_step;
      points.emplace_back(readScalar(rec + fx.offset, fx.datatype), readScalar(rec + fy.offset, fy.datatype),
                          readScalar(rec + fz.offset, fz.datatype));
    }
  }
  report.points_read = n;
  return points;
}

}  // namespace pe_rrtstar::detail
