// perrt plan [CONFIG]: plans one path and writes path.csv, report.json, map.png, path.ply.
// With no configuration it generates the hillside scene in a temporary directory first.

#include "cli.h"
#include "planning.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/terrain_problem.h"
#include "pe_rrtstar/report/path_ply.h"
#include "pe_rrtstar/report/plan_picture.h"
#include "pe_rrtstar/scene/scene.h"

#include <nlohmann/json.hpp>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <thread>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace perrt {
namespace {

using Clock = std::chrono::steady_clock;

// Generates the hillside scene (seed 1) in a fresh temporary directory; returns its cfg.
std::string makeDemoScene() {
  std::string pattern = (fs::temp_directory_path() / "perrt-demo-XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw pe_rrtstar::InputError("cannot create a temporary directory for the demo");
  std::cout << "perrt plan: no configuration given; generating the hillside scene (seed 1) in " << pattern << "\n";
  const auto scene = pe_rrtstar::generateScene(pe_rrtstar::presetSpec("hillside"), 1);
  pe_rrtstar::writeScene(scene, pattern);
  return pattern + "/scene.cfg";
}

std::string progressValue(const ompl::base::Planner& planner, const std::string& property) {
  const auto& props = planner.getPlannerProgressProperties();
  const auto it = props.find(property);
  return it == props.end() ? "" : it->second();
}

double progressNumber(const ompl::base::Planner& planner, const std::string& property) {
  const std::string v = progressValue(planner, property);
  double x = NAN;
  return pe_rrtstar::parseDouble(v, x) ? x : NAN;
}

struct RunStats {
  double planning_time_s = 0.0;
  double time_to_first_solution_s = NAN;
};

// Solves with a progress line every 0.25 s; the first finite best cost is timed at 5 ms.
RunStats solveWithProgress(ompl::base::Planner& planner, double time_limit, bool verbose) {
  std::atomic<bool> done{false};
  RunStats stats;
  const auto t0 = Clock::now();
  std::thread monitor([&] {
    auto next_print = t0 + std::chrono::milliseconds(250);
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      const double cost = progressNumber(planner, "best cost REAL");
      if (std::isnan(stats.time_to_first_solution_s) && std::isfinite(cost))
        stats.time_to_first_solution_s = std::chrono::duration<double>(Clock::now() - t0).count();
      if (verbose && Clock::now() >= next_print) {
        next_print += std::chrono::milliseconds(250);
        std::cout << "  " << std::fixed << std::setprecision(2)
                  << std::chrono::duration<double>(Clock::now() - t0).count() << " s  iterations "
                  << progressValue(planner, "iterations INTEGER") << "  best cost " << std::setprecision(3) << cost
                  << "  obstacles " << progressValue(planner, "obstacles INTEGER") << "\n";
      }
    }
  });
  planner.solve(time_limit);
  stats.planning_time_s = std::chrono::duration<double>(Clock::now() - t0).count();
  done = true;
  monitor.join();
  return stats;
}

/// The robot's path: the planner's solution, after the move from the configured start when
/// the problem plans from a point near it (empty without a solution).
std::vector<Eigen::Vector2d> solutionWaypoints(const PlanningProblem& p) {
  const auto path = p.pdef->getSolutionPath();
  if (!path) return {};
  std::vector<Eigen::Vector2d> w = pe_rrtstar::ompl_layer::waypoints(*path->as<ompl::geometric::PathGeometric>());
  if (const auto& escape = p.start_escape) {
    w.insert(w.begin(), escape->via.begin(), escape->via.end());
    w.insert(w.begin(), escape->from);
  }
  return w;
}

/// The solution passes the space's own PathGeometric::check(), with every obstacle the
/// planner found, as the planner judged it (ompl_layer::solutionPassesChecks: a start that an
/// obstacle found later puts inside its inflation disc does not fail the path); false when
/// there is no solution.
bool solutionPassesCheck(const PlanningProblem& p) {
  const auto path = std::dynamic_pointer_cast<ompl::geometric::PathGeometric>(p.pdef->getSolutionPath());
  return path && pe_rrtstar::ompl_layer::solutionPassesChecks(*path, *p.obstacles);
}

// The goal region's part of the message for a run without an exact path.
std::string goalRegionText(const pe_rrtstar::ompl_layer::GoalRegionCheck& g, double threshold) {
  const std::string goal = g.goal_problem.empty() ? "the goal passes the checks" : "the goal " + g.goal_problem;
  const std::string tried =
      " points tried within the goal threshold (" + pe_rrtstar::formatShortest(threshold) + " m) pass";
  if (g.passing == 0)
    return goal + ", and none of the " + std::to_string(g.points) + tried +
           " the checks: with the obstacles found, no path can end in the goal region";
  return goal + "; " + std::to_string(g.passing) + " of the " + std::to_string(g.points) + tried +
         ", but the planner reached none of them: the way there is closed, or longer than the time limit allowed";
}

double length3d(const std::vector<pe_rrtstar::TerrainEstimate>& e) {
  double total = 0.0;
  for (std::size_t i = 1; i < e.size(); ++i)
    total += Eigen::Vector3d(e[i].x - e[i - 1].x, e[i].y - e[i - 1].y, e[i].support.z - e[i - 1].support.z).norm();
  return total;
}

pe_rrtstar::RasterField rasterOf(const pe_rrtstar::TerrainEstimator& est, const Eigen::Vector2d& lo,
                                 const Eigen::Vector2d& hi, double cell, bool vegetation) {
  pe_rrtstar::RasterField r;
  r.origin = lo;
  r.cell = cell;
  r.cols = static_cast<std::size_t>(std::ceil((hi.x() - lo.x()) / cell));
  r.rows = static_cast<std::size_t>(std::ceil((hi.y() - lo.y()) / cell));
  r.values.resize(r.cols * r.rows);
  for (std::size_t j = 0; j < r.rows; ++j)
    for (std::size_t i = 0; i < r.cols; ++i) {
      const auto e = est.estimate(lo.x() + (i + 0.5) * cell, lo.y() + (j + 0.5) * cell);
      r.values[j * r.cols + i] =
          !e.has_surface ? NAN : vegetation ? std::max(0.0, e.vegetation_height) : e.support.z;
    }
  return r;
}

pe_rrtstar::PlanPicture picture(const pe_rrtstar::PlanConfig& c, const PlanningProblem& p,
                                const std::vector<pe_rrtstar::TerrainEstimate>& path) {
  const auto& b = p.si->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
  pe_rrtstar::PlanPicture pic;
  pic.lower = {b.low[0], b.low[1]};
  pic.upper = {b.high[0], b.high[1]};
  const double cell = std::max(c.estimator.surf.radius, (pic.upper - pic.lower).maxCoeff() / 120.0);
  pic.ground_height = rasterOf(*p.estimator, pic.lower, pic.upper, cell, false);
  pic.vegetation_height = rasterOf(*p.estimator, pic.lower, pic.upper, cell, true);
  pic.inflation_radius = p.obstacles->inflationRadius();
  for (const auto& o : p.obstacles->points()) pic.obstacles.push_back({o, 0.05});
  ompl::base::PlannerData data(p.si);
  p.planner->getPlannerData(data);
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> out;
    data.getEdges(i, out);
    const Eigen::Vector2d a = pe_rrtstar::ompl_layer::positionOf(data.getVertex(i).getState());
    for (unsigned j : out)
      pic.tree_edges.push_back({a, pe_rrtstar::ompl_layer::positionOf(data.getVertex(j).getState())});
  }
  for (const auto& e : path) pic.path.push_back({{e.x, e.y}, std::clamp(e.traversability, 0.0, 0.999)});
  pic.start = c.problem.start;
  pic.goal = c.problem.goal;
  pic.goal_radius = c.problem.threshold;
  pic.title = c.planner.name + " on " + fs::path(c.problem.map).filename().string();
  return pic;
}

}  // namespace

int runPlan(const std::vector<std::string>& args) {
  std::string config_path;
  std::vector<std::string> sets;
  bool quiet = false;
  po::options_description options("options");
  options.add_options()
      ("config", po::value(&config_path), "configuration (.cfg); default: generate the hillside scene and plan on it")
      ("set", po::value(&sets)->composing(), "section.key=value override, repeatable (e.g. planner.time_limit=2)")
      ("quiet", po::bool_switch(&quiet), "no progress lines");
  po::positional_options_description positional;
  positional.add("config", 1);
  po::variables_map vm;
  if (!parseOptions("plan", "[CONFIG] [--set section.key=value]...", options, positional, args, vm, std::cout))
    return kOk;

  if (config_path.empty()) config_path = makeDemoScene();
  const auto config = pe_rrtstar::PlanConfig::read(config_path, sets);
  requireCreatableDirectory("output.dir", config.output_dir);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(config.planner.seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto registry = loadRegistry(config);
  const auto inputs = loadInputs(config);
  if (modeOfPlanner(config.planner.name) != pe_rrtstar::EstimatorMode::kPro)
    warnIfMapTooSparse("plan", config.problem.map, *inputs.map, config.estimator.surf);
  const PlanningProblem problem = makeProblem(config, inputs, registry, config.planner.name);
  std::cout << "perrt plan: " << config.planner.name << " for " << config.planner.time_limit << " s from ("
            << config.problem.start.transpose() << ") to (" << config.problem.goal.transpose() << ")\n";
  if (const auto& escape = problem.start_escape) {
    std::cout << "perrt plan: the start " << escape->reason << "; planning from (" << escape->to.transpose() << "), ";
    if (escape->via.empty())
      std::cout << escape->length() << " m away (problem.start_escape = " << config.problem.start_escape << " m)\n";
    else
      std::cout << escape->length() << " m back along the trajectory (problem.start_retrace = "
                << config.problem.start_retrace << " m)\n";
  }
  const RunStats stats = solveWithProgress(*problem.planner, config.planner.time_limit, !quiet);

  const bool exact = problem.pdef->hasExactSolution();
  const bool solved = problem.pdef->hasSolution();
  std::vector<pe_rrtstar::TerrainEstimate> path;
  const std::vector<Eigen::Vector2d> waypoints = solutionWaypoints(problem);
  for (const auto& w : waypoints) path.push_back(problem.estimator->estimate(w.x(), w.y()));
  const double cost = solved ? pe_rrtstar::ompl_layer::recomputePathCost(*problem.estimator, waypoints)
                             : INFINITY;
  ompl::base::PlannerData data(problem.si);
  problem.planner->getPlannerData(data);

  nlohmann::json report;
  report["planner"] = config.planner.name;
  report["solved"] = solved;
  report["exact"] = exact;
  const bool path_valid = solutionPassesCheck(problem);
  report["path_valid"] = path_valid;
  report["start_escape"] = nullptr;
  if (const auto& escape = problem.start_escape) {
    nlohmann::json via = nlohmann::json::array();
    for (const Eigen::Vector2d& v : escape->via) via.push_back({{"x", v.x()}, {"y", v.y()}});
    report["start_escape"] = {{"from", {{"x", escape->from.x()}, {"y", escape->from.y()}}},
                              {"to", {{"x", escape->to.x()}, {"y", escape->to.y()}}},
                              {"via", via},
                              {"distance", (escape->to - escape->from).norm()},
                              {"length", escape->length()},
                              {"reason", escape->reason}};
  }
  // Why there is no exact path, as far as the goal region tells: closed to every path, or
  // open but not reached.
  std::optional<pe_rrtstar::ompl_layer::GoalRegionCheck> goal_region;
  report["goal_region"] = nullptr;
  if (!exact) {
    goal_region = pe_rrtstar::ompl_layer::checkGoalRegion(*problem.pdef);
    report["goal_region"] = {{"points", goal_region->points},
                             {"passing", goal_region->passing},
                             {"goal_problem", goal_region->goal_problem}};
  }
  report["path_length"] = length3d(path);
  report["path_cost"] = std::isfinite(cost) ? nlohmann::json(cost) : nlohmann::json(nullptr);
  report["planning_time_s"] = stats.planning_time_s;
  report["time_to_first_solution_s"] = std::isfinite(stats.time_to_first_solution_s)
                                           ? nlohmann::json(stats.time_to_first_solution_s) : nlohmann::json(nullptr);
  report["estimator_fit_s"] = problem.estimator_seconds;
  report["plane_radius"] = problem.estimator->parameters().surf.radius;  // also the motion checks' resolution
  report["iterations"] = progressNumber(*problem.planner, "iterations INTEGER");
  report["tree_size"] = data.numVertices();
  report["obstacles_found"] = problem.obstacles->size();
  report["pruned_nodes"] = progressNumber(*problem.planner, "pruned nodes INTEGER");
  report["path"] = nlohmann::json::array();
  for (const auto& e : path)
    report["path"].push_back({{"x", e.x}, {"y", e.y}, {"z", e.support.z}, {"roll", e.support.roll},
                              {"pitch", e.support.pitch}, {"tau", e.traversability}});
  if (std::isnan(report["pruned_nodes"].get<double>())) report["pruned_nodes"] = nullptr;

  fs::create_directories(config.output_dir);
  const fs::path out(config.output_dir);
  std::string csv = "x,y,z,roll,pitch,tau\n";
  for (const auto& e : path) {
    csv += pe_rrtstar::formatShortest(e.x) + "," + pe_rrtstar::formatShortest(e.y) + "," +
           pe_rrtstar::formatShortest(e.support.z) + "," + pe_rrtstar::formatShortest(e.support.roll) + "," +
           pe_rrtstar::formatShortest(e.support.pitch) + "," + pe_rrtstar::formatShortest(e.traversability) + "\n";
  }
  pe_rrtstar::writeTextFileAtomically((out / "path.csv").string(), csv);
  pe_rrtstar::writeTextFileAtomically((out / "report.json").string(), report.dump(1) + "\n");
  pe_rrtstar::renderPlanPng(picture(config, problem, path), (out / "map.png").string());
  if (!path.empty()) {
    std::vector<pe_rrtstar::PlyPlaneDisc> discs;
    for (const auto& e : path)
      discs.push_back({{e.x, e.y, e.support.z}, {e.support.roll, e.support.pitch}, config.estimator.surf.radius,
                       std::clamp(e.traversability, 0.0, 0.999)});
    pe_rrtstar::writePathPly(discs, (out / "path.ply").string());
  }

  std::cout << "\n| planner | solved | exact | length (m) | cost | time (s) | first (s) | tree | obstacles |\n"
            << "| --- | --- | --- | --- | --- | --- | --- | --- | --- |\n"
            << "| " << config.planner.name << " | " << (solved ? "yes" : "no") << " | " << (exact ? "yes" : "no")
            << " | " << std::setprecision(3) << length3d(path) << " | " << cost << " | " << stats.planning_time_s
            << " | " << stats.time_to_first_solution_s << " | " << data.numVertices() << " | "
            << problem.obstacles->size() << " |\n\nwrote path.csv, report.json, map.png"
            << (path.empty() ? "" : ", path.ply") << " to " << fs::absolute(out).lexically_normal().string() << "\n";
  if (exact && !path_valid)
    std::cerr << "perrt plan: warning: the exact path fails the space's check() against the " << problem.obstacles->size()
              << " obstacles found\n";
  if (!exact) {
    std::cerr << "perrt plan: no exact path to the goal within " << config.planner.time_limit << " s; "
              << goalRegionText(*goal_region, config.problem.threshold) << "\n";
    return kInputError;
  }
  return kOk;
}

}  // namespace perrt
