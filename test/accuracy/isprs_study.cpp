// Support height on the real airborne ISPRS samples (about 1 pt/m²): pe and pf against the
// ground-only reference cloud, beside PCL's ProgressiveMorphologicalFilter.
//   isprs_study DATA_DIR [--set NAME=VALUE]...   (estimator parameters over the airborne defaults)
// The "robot" drives a straight line across each sample on the reference ground (its poses
// are simulated there, base 0.5 m up); radii are scaled to the point density. A second
// table repeats pe with the Surf-Plane's floor on (floor_window W, overhead_clearance O):
// how many of the same points still have a surface, and the errors there.

#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "study_options.h"

#include <pcl/point_types.h>
#include <pcl/segmentation/progressive_morphological_filter.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

using namespace pe_rrtstar;

namespace {

constexpr double kBase = 0.5;

SurfPlaneOptions airborneSurf() {
  SurfPlaneOptions o;
  o.radius = 4.0;
  o.inlier_threshold = 0.3;
  o.min_points = 6;
  o.overhead_clearance = 1e9;  // an aircraft sees canopies from above: nothing is overhead
  return o;
}

// The same with the floor on: returns more than `overhead` above the fifth lowest return
// within about `window` of a location are left out of its fit, metres.
SurfPlaneOptions airborneSurfWithFloor(double window, double overhead) {
  SurfPlaneOptions o = airborneSurf();
  o.floor_window = window;
  o.overhead_clearance = overhead;
  return o;
}

// Root mean square of a sum of squares over n; "-" without any.
std::string rms(double sum_squares, std::size_t n) {
  if (n == 0) return "-";
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", std::sqrt(sum_squares / static_cast<double>(n)));
  return text;
}

// Poses along the segment a–b on the reference ground, 0.5 m apart.
std::vector<Pose> simulatedDrive(const SurfPlaneFitter& ground, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  std::vector<Pose> poses;
  const double length = (b - a).norm();
  for (double s = 0.0; s <= length; s += 0.5) {
    const Eigen::Vector2d p = a + (b - a) * (s / length);
    const SurfPlane g = ground.fit(p.x(), p.y());
    if (!g.valid()) continue;
    const Eigen::Vector3d n = g.normal;
    Eigen::Vector3d forward(b.x() - a.x(), b.y() - a.y(), 0.0);
    forward = (forward - forward.dot(n) * n).normalized();
    Eigen::Matrix3d r;
    r << forward, n.cross(forward), n;
    Pose pose;
    pose.t = s;
    pose.position = g.center + kBase * n;
    pose.orientation = Eigen::Quaterniond(r);
    poses.push_back(pose);
  }
  return poses;
}

// Ground height of PMF's ground points near (x, y): a plane fit on them.
struct PmfGround {
  PointCloudMap map;
  explicit PmfGround(const PointCloudMap& full) {
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : full.local().points()) cloud->push_back({p.x(), p.y(), p.z()});
    pcl::ProgressiveMorphologicalFilter<pcl::PointXYZ> pmf;
    pmf.setInputCloud(cloud);
    pmf.setMaxWindowSize(20);
    pmf.setSlope(1.0f);
    pmf.setInitialDistance(0.5f);
    pmf.setMaxDistance(3.0f);
    pmf.setCellSize(1.0f);
    pcl::Indices ground;
    pmf.extract(ground);
    std::vector<Eigen::Vector3d> pts;
    for (int i : ground) pts.push_back(full.toInput(cloud->points[static_cast<std::size_t>(i)].getVector3fMap()));
    map = PointCloudMap::fromPoints(pts);
  }
};

// Estimator parameters by name (--set NAME=VALUE), set over the airborne defaults.
using Overrides = std::vector<std::pair<std::string, std::string>>;

struct Sample {
  std::string name;
  std::shared_ptr<const PointCloudMap> full;
  std::vector<Pose> drive;
  std::unique_ptr<const PointCloudMap> reference;  // the ground-only cloud
  std::unique_ptr<SurfPlaneFitter> truth;          // of *reference
  std::unique_ptr<const PmfGround> pmf;            // PMF's ground points of `full`
  std::unique_ptr<SurfPlaneFitter> pmf_fit;        // of pmf->map
  std::unique_ptr<const SPlaneEstimator> pe;       // the defaults for airborne data, no floor
  std::vector<Eigen::Vector2d> queries;  // where the full cloud stands >= 0.5 m above the ground
  std::vector<double> truth_z;
  Overrides overrides;  // --set NAME=VALUE, on every estimator
};

// The airborne defaults with `overrides` (estimator parameters by name) set over them.
EstimatorParameters airborneEstimator(const SurfPlaneOptions& surf, const Overrides& overrides) {
  EstimatorParameters p;
  p.surf = surf;
  p.base_height = kBase;
  p.training.spacing = 1.0;
  p.pose_variance_z = 0.01;
  p.traversability.h_crit = 1e3;  // every point is estimated; obstacles are not the question here
  p.map_resolution = 1.0;
  for (const auto& [name, value] : overrides) p.set(name, value);
  p.validate();
  return p;
}

Sample load(const std::string& dir, const std::string& name, const Overrides& overrides) {
  Sample s;
  s.name = name;
  s.overrides = overrides;
  s.full = std::make_shared<const PointCloudMap>(PointCloudMap::load(dir + "/" + name + "-utm.pcd"));
  s.reference = std::make_unique<const PointCloudMap>(PointCloudMap::load(dir + "/" + name + "-utm-ground.pcd"));
  s.truth = std::make_unique<SurfPlaneFitter>(*s.reference, airborneSurf());
  const Eigen::Vector2d lo = s.full->lowerBound(), hi = s.full->upperBound();
  const Eigen::Vector2d a = lo + 0.2 * (hi - lo), b(lo.x() + 0.8 * (hi.x() - lo.x()), lo.y() + 0.3 * (hi.y() - lo.y()));
  s.drive = simulatedDrive(*s.truth, a, b);
  s.pmf = std::make_unique<const PmfGround>(*s.full);
  s.pmf_fit = std::make_unique<SurfPlaneFitter>(s.pmf->map, airborneSurf());
  s.pe = std::make_unique<const SPlaneEstimator>(s.full, s.drive, airborneEstimator(airborneSurf(), s.overrides));
  const SurfPlaneFitter surface(*s.full, airborneSurf());
  for (double x = lo.x() + 5; x < hi.x() - 5; x += 3.0)
    for (double y = lo.y() + 5; y < hi.y() - 5; y += 3.0) {
      const SurfPlane t = s.truth->fit(x, y), top = surface.fit(x, y);
      // Vegetated (or built) points only: where the full cloud's surface is above the ground.
      if (!t.valid() || !top.valid() || top.z() - t.z() < 0.5) continue;
      s.queries.emplace_back(x, y);
      s.truth_z.push_back(t.z());
    }
  return s;
}

// The support height one method gives at a point; nothing where it has no surface.
using Height = std::function<std::optional<double>(const Eigen::Vector2d&)>;

Height heightOf(const SPlaneEstimator& estimator) {
  return [&estimator](const Eigen::Vector2d& q) -> std::optional<double> {
    const TerrainEstimate e = estimator.estimate(q.x(), q.y());
    if (!e.has_surface) return std::nullopt;
    return e.support.z;
  };
}

Height heightOf(const SurfPlaneFitter& fitter) {
  return [&fitter](const Eigen::Vector2d& q) -> std::optional<double> {
    const SurfPlane m = fitter.fit(q.x(), q.y());
    if (!m.valid()) return std::nullopt;
    return m.z();
  };
}

// Each method's RMS error against the truth (formatted, m) over the sample's points where
// every method has a surface, and how many those are.
std::pair<std::size_t, std::vector<std::string>> errors(const Sample& s, const std::vector<Height>& methods) {
  std::vector<double> sums(methods.size(), 0.0);
  std::vector<double> z(methods.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.queries.size(); ++i) {
    bool all = true;
    for (std::size_t k = 0; k < methods.size() && all; ++k) {
      const std::optional<double> h = methods[k](s.queries[i]);
      all = h.has_value();
      if (all) z[k] = *h;
    }
    if (!all) continue;
    for (std::size_t k = 0; k < methods.size(); ++k) sums[k] += (z[k] - s.truth_z[i]) * (z[k] - s.truth_z[i]);
    ++n;
  }
  std::vector<std::string> out;
  for (const double sum : sums) out.push_back(rms(sum, n));
  return {n, out};
}

void compare(const Sample& s) {
  EstimatorParameters p = airborneEstimator(airborneSurf(), s.overrides);
  p.mode = EstimatorMode::kPf;
  const SPlaneEstimator pf(s.full, s.drive, p);
  const auto [n, e] = errors(s, {heightOf(*s.pe), heightOf(pf), heightOf(*s.pmf_fit)});
  std::printf("| %s | %zu | %zu | %s | %s | %s |\n", s.name.c_str(), s.drive.size(), n, e[0].c_str(), e[1].c_str(),
              e[2].c_str());
}

// pe with the floor on, against pe without it and PMF on the points where it has a surface.
void floorSweep(const Sample& s) {
  for (const double window : {5.0, 10.0, 20.0}) {
    for (const double overhead : {1.0, 2.0, 4.0}) {
      const SPlaneEstimator floored(s.full, s.drive, airborneEstimator(airborneSurfWithFloor(window, overhead), s.overrides));
      const auto [n, e] = errors(s, {heightOf(floored), heightOf(*s.pe), heightOf(*s.pmf_fit)});
      std::printf("| %s | %.0f | %.0f | %zu of %zu | %s | %s | %s |\n", s.name.c_str(), window, overhead, n,
                  s.queries.size(), e[0].c_str(), e[1].c_str(), e[2].c_str());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Overrides overrides;
  try {
    if (argc < 2 || argc % 2 != 0) throw std::invalid_argument("a data directory and --set NAME=VALUE pairs");
    for (int i = 2; i + 1 < argc; i += 2) {
      if (std::string(argv[i]) != "--set") throw std::invalid_argument(std::string("unknown option '") + argv[i] + "'");
      overrides.push_back(study::parseAssignment("--set", argv[i + 1]));
    }
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "isprs_study: %s\nusage: isprs_study DATA_DIR [--set NAME=VALUE]... (e.g. ../shared/data/isprs)\n",
                 e.what());
    return 2;
  }
  try {
    airborneEstimator(airborneSurf(), overrides);  // a bad override fails before any cloud is read
    std::vector<Sample> samples;
    for (const char* name : {"samp11", "samp51"}) samples.push_back(load(argv[1], name, overrides));
    std::printf("| sample | drive poses | points above ground ≥ 0.5 m | pe RMSE (m) | pf RMSE (m) | PMF RMSE (m) |\n"
                "| --- | --- | --- | --- | --- | --- |\n");
    for (const Sample& s : samples) compare(s);
    std::printf("\n| sample | floor_window W (m) | overhead_clearance O (m) | points with a surface | pe with the floor | "
                "pe | PMF |\n| --- | --- | --- | --- | --- | --- | --- |\n");
    for (const Sample& s : samples) floorSweep(s);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "isprs_study: %s\n", e.what());
    return 1;
  }
  return 0;
}
