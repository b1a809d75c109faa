// perrt surf: the Surf-Plane of a map at one point, as one JSON object on stdout.

#include "cli.h"

#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/plane/surf_plane.h"

#include <nlohmann/json.hpp>

#include <iostream>

namespace po = boost::program_options;

namespace perrt {
namespace {

const char* statusName(pe_rrtstar::SurfPlaneStatus s) {
  switch (s) {
    case pe_rrtstar::SurfPlaneStatus::kOk: return "ok";
    case pe_rrtstar::SurfPlaneStatus::kTooFewPoints: return "too_few_points";
    case pe_rrtstar::SurfPlaneStatus::kDegenerate: return "degenerate";
  }
  return "unknown";
}

nlohmann::json toJson(const pe_rrtstar::SurfPlane& p, double x, double y) {
  nlohmann::json j;
  j["surface"] = p.valid();
  j["x"] = x;
  j["y"] = y;
  if (!p.valid()) {
    j["reason"] = statusName(p.status);
    j["points"] = p.points;
    return j;
  }
  j["z"] = p.z();
  j["roll"] = p.roll;
  j["pitch"] = p.pitch;
  j["var_z"] = p.var_z;
  j["var_roll"] = p.var_roll;
  j["var_pitch"] = p.var_pitch;
  j["points"] = p.points;
  j["inliers"] = p.inliers;
  j["normal"] = {p.normal.x(), p.normal.y(), p.normal.z()};
  return j;
}

}  // namespace

int runSurf(const std::vector<std::string>& args) {
  pe_rrtstar::SurfPlaneOptions fit;
  std::string map_path;
  double x = 0.0, y = 0.0;
  po::options_description options("options (metres, radians; coordinates in the map's frame)");
  options.add_options()
      ("map", po::value(&map_path)->required(), "point-cloud map, PCD or PLY")
      ("x", po::value(&x)->required(), "x of the query point")
      ("y", po::value(&y)->required(), "y of the query point")
      ("radius", po::value(&fit.radius)->default_value(fit.radius), "radius of the fitted disc")
      ("inlier-threshold", po::value(&fit.inlier_threshold)->default_value(fit.inlier_threshold),
       "RANSAC inlier distance")
      ("min-points", po::value(&fit.min_points)->default_value(fit.min_points),
       "fewer points in the disc: no surface")
      ("kappa-roll", po::value(&fit.kappa_roll)->default_value(fit.kappa_roll), "kappa_r of the roll variance")
      ("kappa-pitch", po::value(&fit.kappa_pitch)->default_value(fit.kappa_pitch), "kappa_p of the pitch variance")
      ("seed", po::value(&fit.seed)->default_value(fit.seed), "RANSAC seed");
  po::variables_map vm;
  if (!parseOptions("surf", "--map FILE --x X --y Y [--radius R] [options]", options, {}, args, vm, std::cout))
    return kOk;

  const auto map = pe_rrtstar::PointCloudMap::load(map_path);
  const auto& report = map.loadReport();
  std::cerr << "perrt surf: " << map.size() << " points from " << report.path;
  if (report.dropped_non_finite > 0) std::cerr << " (" << report.dropped_non_finite << " non-finite dropped)";
  std::cerr << "\n";
  const pe_rrtstar::SurfPlaneFitter fitter(map, fit);
  std::cout << toJson(fitter.fit(x, y), x, y).dump() << "\n";
  return kOk;
}

}  // namespace perrt
