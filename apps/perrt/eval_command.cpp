// perrt eval: metrics of a path (and of estimates along it) against a scene's ground truth.

#include "cli.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/metrics/metrics.h"
#include "pe_rrtstar/metrics/path_csv.h"
#include "pe_rrtstar/scene/ground_truth.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace po = boost::program_options;

namespace perrt {
namespace {

nlohmann::json summaryJson(const pe_rrtstar::ErrorSummary& e) {
  return {{"count", e.count}, {"rmse", e.rmse}, {"max_abs", e.max_abs}, {"mean", e.mean}};
}

/// A JSON number, or null for infinity (JSON has no infinity).
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

}  // namespace

int runEval(const std::vector<std::string>& args) {
  std::string scene_dir, path_file;
  pe_rrtstar::PathMetricsOptions options;
  po::options_description desc("options (metres)");
  desc.add_options()
      ("scene", po::value(&scene_dir)->required(), "scene directory (or its scene.cfg) written by 'perrt scene'")
      ("path", po::value(&path_file)->required(),
       "path CSV with header x,y[,z,roll,pitch,...]; z, roll, pitch are compared with the truth if present")
      ("robot-radius", po::value(&options.robot_radius)->default_value(options.robot_radius),
       "clearance below this is a collision")
      ("vegetation-threshold", po::value(&options.vegetation_threshold)->default_value(options.vegetation_threshold),
       "vegetation taller than this counts as 'in vegetation'")
      ("step", po::value(&options.step)->default_value(options.step), "densification step along segments");
  po::variables_map vm;
  if (!parseOptions("eval", "--scene DIR --path PATH.csv [--robot-radius R]", desc, {}, args, vm, std::cout))
    return kOk;

  const auto truth = pe_rrtstar::GroundTruth::load(scene_dir);
  const auto table = pe_rrtstar::readPathCsv(path_file);
  const auto path = table.xy();
  const auto m = pe_rrtstar::evaluatePath(truth, path, options);
  constexpr double kDeg = 180.0 / pe_rrtstar::kPi;  // multiplied in, as before: degrees() rounds differently
  nlohmann::json j;
  j["path"] = path_file;
  j["waypoints"] = m.waypoints;
  j["length_2d"] = m.length_2d;
  j["length_3d"] = m.length_3d;
  j["min_clearance"] = number(m.min_clearance);
  if (m.nearest_obstacle >= 0) {
    const auto& o = truth.obstacles()[static_cast<std::size_t>(m.nearest_obstacle)];
    j["nearest_obstacle"] = {{"index", m.nearest_obstacle}, {"kind", o.kind}, {"x", o.x}, {"y", o.y}, {"radius", o.radius}};
  } else {
    j["nearest_obstacle"] = nullptr;
  }
  j["collision"] = m.collision;
  j["robot_radius"] = options.robot_radius;
  j["max_slope_deg"] = m.max_slope * kDeg;
  j["mean_slope_deg"] = m.mean_slope * kDeg;
  j["max_vegetation"] = m.max_vegetation;
  j["vegetation_share"] = m.vegetation_share;
  j["vegetation_threshold"] = options.vegetation_threshold;

  const bool has_z = table.column("z") >= 0;
  const bool has_rp = table.column("roll") >= 0 && table.column("pitch") >= 0;
  if (has_z || has_rp) {
    std::vector<pe_rrtstar::SupportEstimate> estimates(path.size());
    const auto z = table.values("z"), roll = table.values("roll"), pitch = table.values("pitch");
    for (std::size_t i = 0; i < path.size(); ++i) {
      estimates[i].x = path[i].x();
      estimates[i].y = path[i].y();
      if (has_z) estimates[i].z = z[i];
      if (has_rp) {
        estimates[i].roll = roll[i];
        estimates[i].pitch = pitch[i];
      }
    }
    const auto e = pe_rrtstar::supportErrors(truth, estimates, has_z, has_rp);
    nlohmann::json s;
    if (has_z) s["z"] = summaryJson(e.z);
    if (has_rp) {
      s["roll"] = summaryJson(e.roll);
      s["pitch"] = summaryJson(e.pitch);
    }
    j["support_errors"] = s;
  }
  std::cout << j.dump(2) << "\n";
  return kOk;
}

}  // namespace perrt
