// perrt reachable: whether a scene's ground truth holds any path from its start to its goal
// region, by the limits of its own configuration (JSON).

#include "cli.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/metrics/reachability.h"
#include "pe_rrtstar/scene/ground_truth.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace po = boost::program_options;

namespace perrt {

int runReachable(const std::vector<std::string>& args) {
  std::string scene;
  std::optional<double> clearance, max_slope_deg, max_vegetation;
  pe_rrtstar::ReachabilityOptions options;
  po::options_description desc("options (metres, degrees)");
  desc.add_options()
      ("scene", po::value(&scene)->required(), "scene directory (or its scene.cfg) written by 'perrt scene'")
      ("clearance", po::value<double>()->notifier([&](double v) { clearance = v; }),
       "least distance to an obstacle's surface (default: half [robot] width)")
      ("max-slope-deg", po::value<double>()->notifier([&](double v) { max_slope_deg = v; }),
       "steepest true slope (default: [estimator] s_crit)")
      ("max-vegetation", po::value<double>()->notifier([&](double v) { max_vegetation = v; }),
       "tallest vegetation (default: [estimator] h_crit)")
      ("cell", po::value(&options.cell)->default_value(options.cell), "spacing of the cells searched");
  po::variables_map vm;
  if (!parseOptions("reachable", "--scene DIR [--clearance R] [--max-slope-deg S] [--max-vegetation H]", desc, {}, args,
                    vm, std::cout))
    return kOk;

  const std::string cfg = std::filesystem::is_directory(scene) ? (std::filesystem::path(scene) / "scene.cfg").string()
                                                                : scene;
  const pe_rrtstar::PlanConfig config = pe_rrtstar::PlanConfig::read(cfg);
  const auto truth = pe_rrtstar::GroundTruth::load(cfg);
  options.clearance = clearance.value_or(0.5 * config.robot.width);
  options.max_slope =
      max_slope_deg ? pe_rrtstar::radians(*max_slope_deg) : config.estimator.traversability.s_crit;
  options.max_vegetation = max_vegetation.value_or(config.estimator.traversability.h_crit);
  const auto& p = config.problem;
  const pe_rrtstar::Reachability r = pe_rrtstar::trueReachability(truth, p.start, p.goal, p.threshold, options);
  nlohmann::json j;
  j["scene"] = cfg;
  j["reachable"] = r.reachable;
  j["start_passes"] = r.start_passes;
  j["goal_region_passes"] = r.goal_region_passes;
  j["cells"] = r.cells;
  j["passing"] = r.passing;
  j["reached"] = r.reached;
  // The gentlest walk's steepest slope; null when vegetation or obstacles close every walk.
  j["bottleneck_slope_deg"] = std::isfinite(r.bottleneck_slope) ? nlohmann::json(pe_rrtstar::degrees(r.bottleneck_slope))
                                                                : nlohmann::json(nullptr);
  j["limits"] = {{"clearance", options.clearance},
                 {"max_slope_deg", pe_rrtstar::degrees(options.max_slope)},
                 {"max_vegetation", options.max_vegetation},
                 {"cell", options.cell},
                 {"goal_radius", p.threshold}};
  std::cout << j.dump(2) << "\n";
  return kOk;
}

}  // namespace perrt
