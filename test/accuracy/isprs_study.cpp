// Support height on the real airborne ISPRS samples (about 1 pt/m²): pe and pf against the
// ground-only reference cloud, beside PCL's ProgressiveMorphologicalFilter.
//   isprs_study DATA_DIR
// The "robot" drives a straight line across each sample on the reference ground (its poses
// are simulated there, base 0.5 m up); radii are scaled to the point density.

#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/map/point_cloud_map.h"

#include <pcl/point_types.h>
#include <pcl/segmentation/progressive_morphological_filter.h>

#include <cmath>
#include <cstdio>
#include <memory>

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

void study(const std::string& dir, const std::string& sample) {
  auto full = std::make_shared<const PointCloudMap>(PointCloudMap::load(dir + "/" + sample + "-utm.pcd"));
  const PointCloudMap reference = PointCloudMap::load(dir + "/" + sample + "-utm-ground.pcd");
  const SurfPlaneFitter truth(reference, airborneSurf());
  const Eigen::Vector2d lo = full->lowerBound(), hi = full->upperBound();
  const Eigen::Vector2d a = lo + 0.2 * (hi - lo), b(lo.x() + 0.8 * (hi.x() - lo.x()), lo.y() + 0.3 * (hi.y() - lo.y()));
  const auto drive = simulatedDrive(truth, a, b);
  EstimatorParameters p;
  p.surf = airborneSurf();
  p.base_height = kBase;
  p.training.spacing = 1.0;
  p.pose_variance_z = 0.01;
  p.traversability.h_crit = 1e3;  // every point is estimated; obstacles are not the question here
  p.map_resolution = 1.0;
  const SPlaneEstimator pe(full, drive, p);
  p.mode = EstimatorMode::kPf;
  const SPlaneEstimator pf(full, drive, p);
  const PmfGround pmf(*full);
  const SurfPlaneFitter pmf_fit(pmf.map, airborneSurf());

  double e_pe = 0, e_pf = 0, e_pmf = 0;
  std::size_t n = 0, veg = 0;
  for (double x = lo.x() + 5; x < hi.x() - 5; x += 3.0) {
    for (double y = lo.y() + 5; y < hi.y() - 5; y += 3.0) {
      const SurfPlane t = truth.fit(x, y);
      const TerrainEstimate e = pe.estimate(x, y), f = pf.estimate(x, y);
      const SurfPlane m = pmf_fit.fit(x, y);
      if (!t.valid() || !e.has_surface || !f.has_surface || !m.valid()) continue;
      // Vegetated (or built) points only: where the full cloud's surface is above the ground.
      if (e.surf.z() - t.z() < 0.5) continue;
      const double dpe = e.support.z - t.z(), dpf = f.support.z - t.z(), dpmf = m.z() - t.z();
      e_pe += dpe * dpe;
      e_pf += dpf * dpf;
      e_pmf += dpmf * dpmf;
      ++n;
    }
  }
  veg = n;
  std::printf("| %s | %zu | %zu | %.2f | %.2f | %.2f |\n", sample.c_str(), drive.size(), veg, std::sqrt(e_pe / n),
              std::sqrt(e_pf / n), std::sqrt(e_pmf / n));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: isprs_study DATA_DIR (e.g. ../shared/data/isprs)\n");
    return 2;
  }
  std::printf("| sample | drive poses | points above ground ≥ 0.5 m | pe RMSE (m) | pf RMSE (m) | PMF RMSE (m) |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  for (const char* s : {"samp11", "samp51"}) study(argv[1], s);
  return 0;
}
