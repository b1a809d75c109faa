// perrt benchmark CONFIG...: planners × scenes through ompl::tools::Benchmark, logs for
// ompl_benchmark_statistics (Planner Arena), and a summary in the form of the paper's
// Table 1 (path length, safety degree, computation time, success rate, collisions).

#include "cli.h"
#include "planning.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/metrics/metrics.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/scene/ground_truth.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace po = boost::program_options;
namespace fs = std::filesystem;

namespace perrt {
namespace {

// One planner's results over its runs on one scene.
struct PlannerSummary {
  std::string scene, planner;
  unsigned runs = 0, exact = 0, collisions = 0, scored = 0;
  double length_sum = 0.0, clearance_sum = 0.0, time_sum = 0.0;
  unsigned timed = 0, cleared = 0;  // cleared: runs with a finite clearance (an obstacle exists)
  std::string failure;  // why the planner could not run at all (e.g. its view of the goal)
};

double number(const std::map<std::string, std::string>& m, const std::string& key) {
  const auto it = m.find(key);
  double v = NAN;
  return it != m.end() && pe_rrtstar::parseDouble(it->second, v) ? v : NAN;
}

// Time of the first progress sample with a finite best cost: the computation time to a path.
double firstSolutionTime(const ompl::tools::Benchmark::RunProgressData& progress) {
  for (const auto& sample : progress) {
    if (std::isfinite(number(sample, "best cost REAL"))) return number(sample, "time REAL");
  }
  return NAN;
}

std::optional<pe_rrtstar::GroundTruth> groundTruthOf(const pe_rrtstar::PlanConfig& c) {
  if (c.file.section("scene").empty()) return std::nullopt;
  return pe_rrtstar::GroundTruth::load(c.file.source());
}

// "hillside 3" for a generated scene, else the configuration's file name.
std::string sceneName(const pe_rrtstar::PlanConfig& c) {
  const auto* preset = c.file.find("scene", "preset");
  const auto* seed = c.file.find("scene", "seed");
  if (preset) return preset->value + (seed ? " " + seed->value : "");
  return fs::path(c.file.source()).stem().string();
}

std::string logPath(const pe_rrtstar::PlanConfig& c, const std::string& planner) {
  const fs::path out(c.benchmark.output);
  return (out.parent_path() / (out.stem().string() + "." + planner + out.extension().string())).string();
}

// A planner of the benchmark with its problem, or why it cannot run.
struct PreparedPlanner {
  std::string name;
  std::optional<PlanningProblem> problem;
  std::string failure;
};

// Every planner's problem, built before any run: a [planner] key that no planner declares
// (a typo) then stops the benchmark before it has spent its time. Each planner gets the
// keys it declares; a planner that cannot run (a baseline may see the start or the goal
// as untraversable, pro mode far from the drive) is a result, not a reason to stop.
std::vector<PreparedPlanner> preparePlanners(const pe_rrtstar::PlanConfig& config, const PlanningInputs& inputs,
                                             const pe_rrtstar::ompl_layer::PlannerRegistry& registry) {
  std::vector<PreparedPlanner> prepared;
  for (const auto& name : config.benchmark.planners) {
    PreparedPlanner planner{name, std::nullopt, {}};
    try {
      planner.problem = makeProblem(config, inputs, registry, name, UndeclaredParameters::kSkip);
    } catch (const pe_rrtstar::InputError& e) {
      planner.failure = e.what();
      std::cerr << "perrt benchmark: " << name << " cannot run: " << e.what() << "\n";
    }
    prepared.push_back(std::move(planner));
  }
  return prepared;
}

// \throws InputError for a [planner] entry that none of the planners that can run declares.
void requireDeclared(const std::vector<pe_rrtstar::IniEntry>& entries, const std::vector<PreparedPlanner>& planners) {
  const auto declares = [](const PreparedPlanner& p, const pe_rrtstar::IniEntry& e) {
    const auto& undeclared = p.problem->undeclared_parameters;
    return std::none_of(undeclared.begin(), undeclared.end(),
                        [&](const pe_rrtstar::IniEntry& u) { return u.key == e.key; });
  };
  std::string runnable;
  for (const auto& p : planners)
    if (p.problem) runnable += (runnable.empty() ? "" : ", ") + p.name;
  if (runnable.empty()) return;  // nothing runs: the failures say why
  for (const auto& e : entries) {
    bool declared = false;
    for (const auto& p : planners) {
      if (!p.problem) continue;
      if (declares(p, e)) declared = true;
      else std::cerr << "perrt benchmark: " << p.name << " has no parameter '" << e.key << "' (" << e.origin
                     << "); it runs without it\n";
    }
    if (!declared) pe_rrtstar::throwEntryError(e, "no planner of the benchmark declares it (" + runnable + ")");
  }
}

PlannerSummary benchmarkPlanner(const pe_rrtstar::PlanConfig& config, PlanningProblem& p, const std::string& name,
                                const std::optional<pe_rrtstar::GroundTruth>& truth, const std::string& log) {
  ompl::geometric::SimpleSetup ss(p.si);
  const auto& space = p.si->getStateSpace();
  ss.setStartAndGoalStates(ompl::base::ScopedState<>(space, p.pdef->getStartState(0)),
                           ompl::base::ScopedState<>(space, p.pdef->getGoal()->as<ompl::base::GoalState>()->getState()),
                           config.problem.threshold);
  ss.setOptimizationObjective(p.pdef->getOptimizationObjective());
  ss.setPlanner(p.planner);

  PlannerSummary s;
  s.scene = sceneName(config);
  s.planner = name;
  ompl::tools::Benchmark bench(ss, s.scene);
  bench.addPlanner(p.planner);
  pe_rrtstar::PathMetricsOptions metric_options;
  // The strip the padded box sweeps: what the body check keeps clear (the soak's radius).
  metric_options.robot_radius = 0.5 * config.robot.width + config.robot.padding;
  bench.setPostRunEvent([&](const ompl::base::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
    const auto pdef = ss.getProblemDefinition();
    run["estimation time REAL"] = std::to_string(p.estimator_seconds);
    if (!pdef->hasSolution()) return;
    const auto path = pe_rrtstar::ompl_layer::waypoints(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
    run["path cost REAL"] = pe_rrtstar::formatShortest(pe_rrtstar::ompl_layer::recomputePathCost(*p.estimator, path));
    if (!truth) return;
    const pe_rrtstar::PathMetrics m = pe_rrtstar::evaluatePath(*truth, path, metric_options);
    run["path length 3d REAL"] = pe_rrtstar::formatShortest(m.length_3d);
    run["safety degree REAL"] = pe_rrtstar::formatShortest(m.min_clearance);
    run["collision BOOLEAN"] = m.collision ? "1" : "0";
    run["max slope REAL"] = pe_rrtstar::formatShortest(m.max_slope);
    run["max vegetation REAL"] = pe_rrtstar::formatShortest(m.max_vegetation);
  });
  ompl::tools::Benchmark::Request request(config.benchmark.time_limit, 8192.0, config.benchmark.run_count, 0.01,
                                          /*displayProgress=*/false, /*saveConsoleOutput=*/false,
                                          /*simplify=*/false);
  bench.benchmark(request);
  if (!bench.saveResultsToFile(log.c_str())) throw pe_rrtstar::InputError("cannot write benchmark log '" + log + "'");

  const auto& experiment = bench.getRecordedExperimentData().planners.at(0);
  for (std::size_t r = 0; r < experiment.runs.size(); ++r) {
    const auto& run = experiment.runs[r];
    ++s.runs;
    const bool exact = number(run, "approximate solution BOOLEAN") == 0.0 && number(run, "solved BOOLEAN") == 1.0;
    if (!exact) continue;
    ++s.exact;
    const double t = r < experiment.runsProgressData.size() ? firstSolutionTime(experiment.runsProgressData[r]) : NAN;
    if (std::isfinite(t)) {
      s.time_sum += t;
      ++s.timed;
    }
    if (!std::isnan(number(run, "collision BOOLEAN"))) {
      ++s.scored;
      s.length_sum += number(run, "path length 3d REAL");
      s.collisions += number(run, "collision BOOLEAN") == 1.0;
      const double clearance = number(run, "safety degree REAL");
      if (std::isfinite(clearance)) {
        s.clearance_sum += clearance;
        ++s.cleared;
      }
    }
  }
  return s;
}

std::string table(const std::vector<PlannerSummary>& rows) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3)
     << "| scene | planner | path length (m) | safety degree (m) | computation time (s) | success rate | collisions |\n"
     << "| --- | --- | --- | --- | --- | --- | --- |\n";
  std::string notes;
  for (const auto& r : rows) {
    if (!r.failure.empty()) notes += "\n- " + r.planner + " on " + r.scene + " did not run: " + r.failure;
    os << "| " << r.scene << " | " << r.planner << " | ";
    if (r.scored) os << r.length_sum / r.scored << " | ";
    else os << "– | ";
    if (r.cleared) os << r.clearance_sum / r.cleared << " | ";
    else os << (r.scored ? "no obstacle | " : "– | ");
    if (r.timed) os << r.time_sum / r.timed;
    else os << "–";
    os << " | " << r.exact << "/" << r.runs << " | " << r.collisions << "/" << r.scored << " |\n";
  }
  if (!notes.empty()) os << notes << "\n";
  return os.str();
}

}  // namespace

int runBenchmark(const std::vector<std::string>& args) {
  std::vector<std::string> configs, sets;
  std::string markdown;
  po::options_description options("options");
  options.add_options()
      ("config", po::value(&configs)->composing(), "configuration(s) (.cfg), one scene each")
      ("set", po::value(&sets)->composing(), "section.key=value override applied to every configuration")
      ("markdown", po::value(&markdown), "also write the summary table here (default: beside the first log)");
  po::positional_options_description positional;
  positional.add("config", -1);
  po::variables_map vm;
  if (!parseOptions("benchmark", "CONFIG... [--set section.key=value]...", options, positional, args, vm, std::cout))
    return kOk;
  if (configs.empty()) throw UsageError("at least one configuration is needed");
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  std::vector<PlannerSummary> rows;
  std::vector<std::string> logs;
  bool seeded = false;
  for (const auto& path : configs) {
    const auto config = pe_rrtstar::PlanConfig::read(path, sets);
    if (!seeded) {
      // OMPL seeds every RNG from one process-wide seed: set once, before any sampler exists.
      ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(
          config.benchmark.seeds.empty() ? config.planner.seed : config.benchmark.seeds.front()));
      seeded = true;
    }
    if (const fs::path logs = fs::path(config.benchmark.output).parent_path(); !logs.empty()) {
      requireCreatableDirectory("the directory of benchmark.output", logs.string());
      fs::create_directories(logs);
    }
    const auto registry = loadRegistry(config);
    const auto inputs = loadInputs(config);
    const auto& names = config.benchmark.planners;
    if (std::any_of(names.begin(), names.end(),
                    [](const std::string& n) { return modeOfPlanner(n) != pe_rrtstar::EstimatorMode::kPro; }))
      warnIfMapTooSparse("benchmark", config.problem.map, *inputs.map, config.estimator.surf);
    const auto truth = groundTruthOf(config);
    std::vector<PreparedPlanner> planners = preparePlanners(config, inputs, registry);
    requireDeclared(config.planner.parameters, planners);
    for (auto& planner : planners) {
      if (!planner.problem) {
        PlannerSummary failed;
        failed.scene = sceneName(config);
        failed.planner = planner.name;
        failed.runs = config.benchmark.run_count;
        failed.failure = planner.failure;
        rows.push_back(failed);
        continue;
      }
      const std::string log = logPath(config, planner.name);
      std::cout << "perrt benchmark: " << planner.name << " × " << config.benchmark.run_count << " runs of "
                << config.benchmark.time_limit << " s on " << path << "\n";
      rows.push_back(benchmarkPlanner(config, *planner.problem, planner.name, truth, log));
      logs.push_back(log);
      planner.problem.reset();  // its estimator's cache and tree go before the next planner runs
    }
    if (markdown.empty()) markdown = (fs::path(config.benchmark.output).parent_path() / "table1.md").string();
  }
  const std::string summary = table(rows);
  std::cout << "\n" << summary << "\nlogs (ompl_benchmark_statistics LOG... -d results.db):\n";
  for (const auto& l : logs) std::cout << "  " << l << "\n";
  pe_rrtstar::writeTextFileAtomically(markdown, summary);
  return kOk;
}

}  // namespace perrt
