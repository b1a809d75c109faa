#include "pe_rrtstar/map/point_cloud_map.h"

#include "cloud_file_reader.h"
#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <utility>

namespace pe_rrtstar {
namespace {

bool isFinite(const Eigen::Vector3d& p) { return p.allFinite(); }

// Local coordinates are float: a cloud wider than this (10 000 km) is corrupt, not a map, and
// its points would overflow the float frame and the index's cell arithmetic.
constexpr double kMaxExtent = 1e7;

// The rounded centre of the finite points' bounding box: whole metres, so that the
// subtraction is exact and origins are readable.
Eigen::Vector3d chooseOrigin(const std::vector<Eigen::Vector3d>& points) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = Eigen::Vector3d::Constant(-INFINITY);
  for (const auto& p : points) {
    if (!isFinite(p)) continue;
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (!(lo.array() <= hi.array()).all()) return Eigen::Vector3d::Zero();
  return (0.5 * (lo + hi)).array().round();
}

}  // namespace

PointCloudMap::PointCloudMap(std::vector<Eigen::Vector3f> local_points, const Eigen::Vector3d& origin,
                             MapLoadReport report, const PointCloudMapOptions& options)
    : index_(std::move(local_points), options.index_cell_size), origin_(origin), report_(std::move(report)) {}

PointCloudMap PointCloudMap::fromPoints(const std::vector<Eigen::Vector3d>& points,
                                        const PointCloudMapOptions& options) {
  MapLoadReport report;
  report.format = "memory";
  report.points_read = points.size();
  const Eigen::Vector3d origin = chooseOrigin(points);
  std::vector<Eigen::Vector3f> local;
  local.reserve(points.size());
  for (const auto& p : points) {
    if (!isFinite(p)) continue;
    if (!((p - origin).cwiseAbs().array() <= kMaxExtent).all())
      throw InputError("the cloud spans more than " + std::to_string(2 * kMaxExtent / 1000) +
                       " km (a point lies at (" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + ", " +
                       std::to_string(p.z()) + ")): corrupt coordinates, not a map");
    local.push_back((p - origin).cast<float>());
  }
  report.dropped_non_finite = points.size() - local.size();
  return PointCloudMap(std::move(local), origin, std::move(report), options);
}

PointCloudMap PointCloudMap::load(const std::string& path, const PointCloudMapOptions& options) {
  MapLoadReport file_report;
  const std::vector<Eigen::Vector3d> points = detail::readCloudFile(path, file_report);
  PointCloudMap map;
  try {
    map = fromPoints(points, options);
  } catch (const InputError& e) {
    throw InputError("map '" + path + "': " + e.what());
  }
  map.report_.path = file_report.path;
  map.report_.format = file_report.format;
  if (map.empty())
    throw InputError("map '" + path + "': no finite point (" + std::to_string(map.report_.points_read) +
                     " read, " + std::to_string(map.report_.dropped_non_finite) + " non-finite)");
  return map;
}

double PointCloudMap::typicalPointsWithin(double r) const { return kPi * r * r * index_.medianOccupiedDensity(); }

void PointCloudMap::cylinderQuery(double x, double y, double r, std::vector<Eigen::Vector3f>& out) const {
  index_.radiusQuery(static_cast<float>(x - origin_.x()), static_cast<float>(y - origin_.y()),
                     static_cast<float>(r), out);
}

}  // namespace pe_rrtstar
