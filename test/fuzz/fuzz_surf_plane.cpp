// libFuzzer target: a cloud built from the input, its floor grid and index (through
// SurfPlaneFitter), and Surf-Plane fits at points of the cloud. The first byte picks how the
// rest is read (bit 0: raw float32 x y z, else int16 centimetres, a dense cloud of up to
// ±327 m) and the plane radius (bits 1-2). InputError is an accepted outcome; a fit that
// says it is valid must be a finite plane with an upward unit normal and non-negative
// variances, else the target aborts.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/plane/surf_plane.h"

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

constexpr std::size_t kMaxPoints = 4096;
constexpr std::size_t kQueries = 8;

template <class T>
T read(const std::uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

std::vector<Eigen::Vector3d> pointsOf(const std::uint8_t* data, std::size_t size, bool raw) {
  const std::size_t stride = raw ? 3 * sizeof(float) : 3 * sizeof(std::int16_t);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t at = 0; at + stride <= size && points.size() < kMaxPoints; at += stride) {
    if (raw)
      points.emplace_back(read<float>(data + at), read<float>(data + at + 4), read<float>(data + at + 8));
    else
      points.emplace_back(0.01 * read<std::int16_t>(data + at), 0.01 * read<std::int16_t>(data + at + 2),
                          0.01 * read<std::int16_t>(data + at + 4));
  }
  return points;
}

void check(bool ok) {
  if (!ok) std::abort();
}

void checkFit(const pe_rrtstar::SurfPlane& s, const pe_rrtstar::SurfPlaneOptions& options) {
  if (!s.valid()) return;
  check(s.center.allFinite() && s.normal.allFinite() && s.density_gradient.allFinite());
  check(std::abs(s.normal.norm() - 1.0) < 1e-9 && s.normal.z() > 0.0);
  check(std::isfinite(s.roll) && std::isfinite(s.pitch));
  check(s.var_z >= 0.0 && s.var_roll >= 0.0 && s.var_pitch >= 0.0);
  check(std::isfinite(s.var_z) && std::isfinite(s.var_roll) && std::isfinite(s.var_pitch));
  check(s.points >= options.min_points);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool raw = (data[0] & 1u) != 0;
  constexpr double kRadii[] = {0.15, 0.05, 0.5, 2.0};
  pe_rrtstar::SurfPlaneOptions options;
  options.radius = kRadii[(data[0] >> 1) & 3u];
  const std::vector<Eigen::Vector3d> points = pointsOf(data + 1, size - 1, raw);
  try {
    const pe_rrtstar::PointCloudMap map = pe_rrtstar::PointCloudMap::fromPoints(points);
    if (map.empty()) return 0;
    (void)pe_rrtstar::sparseMapProblem(map, options);
    const pe_rrtstar::SurfPlaneFitter fitter(map, options);
    std::size_t asked = 0;
    for (const Eigen::Vector3d& p : points) {
      if (!p.allFinite()) continue;
      checkFit(fitter.fit(p.x(), p.y()), options);
      if (++asked == kQueries) break;
    }
  } catch (const pe_rrtstar::InputError&) {
  }
  return 0;
}
