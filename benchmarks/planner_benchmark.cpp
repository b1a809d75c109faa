// bench_planner: PE-RRT* on a generated scene (hillside by default), timed over seeds.
//
//   bench_planner [--preset NAME] [--scene-seed N] [--runs N] [--time S] [--compare-time S]
//                 [--resolution M] [--size M] [--compare 0|1] [--seed N] [--iterations N]
//                 [--params NAME=VALUE[,NAME=VALUE...]]   (PE-RRT*'s planner parameters, by name)
//                 [--set NAME=VALUE[,NAME=VALUE...]]   (estimator parameters by name, over the scene's)
//                 [--trace 0|1]   (part 1 prints every change of the best cost: ms, cost)
//                 [--padding M]   (the robot body's safety margin, [robot] padding)
//                 [--warm-up S]   (part 1: an untimed solve of S s on the same estimator,
//                                  then clear(), before each run: no estimate is cold)
//                 [--terrain-lattice 0|1]   (TerrainProblemInputs::terrain_on_lattice, 0)
//                 [--rise-across 0|1]   (RobotBodyOptions::rise_across, [robot] rise_across, 1)
//                 [--flank-reach M]   (RobotBodyOptions::flank_reach, [robot] flank_reach)
//                 [--step-height M]   (RobotBodyOptions::step_height, [robot] step_height; h_crit: off)
//                 [--solid-height M]   (RobotBodyOptions::solid_height; default the estimator's
//                                       overhead_clearance, as `perrt plan`; 0: off)
//
// Part 1, PE-RRT* alone, one run per planner seed 1..runs, each `--time` seconds (5 s):
//   first  = wall time from solve() to the first exact solution (the estimator and
//            problem are built before the clock starts, as in `perrt plan`; the estimate
//            cache starts empty in every run);
//   conv   = wall time until the best cost first came within 2% of that run's cost at the
//            end of the run;
//   lost   = how often the best cost rose: PurnBranch removed the best path;
//   dense  = the returned path's d/(1−τ) with its edges cut into pieces of at most
//            kDenseStep: the edge cost reads τ at the child only, so a long edge does not
//            pay for the terrain it crosses; this is the cost of the same route if it did.
// Part 2, PE-RRT* vs RRT*+PrevMap side by side, each for `--compare-time` seconds (5 s)
// per seed:
//   first  = time to the first exact solution (PrevMap's includes its grid build, as the
//            paper counts it);
//   total  = time until the planner's best cost first came within 2% of its own cost at
//            the end of the run (the time it takes to settle on the path it returns);
//   cost   = the returned path's d/(1−τ) recomputed with the pe estimator (so the two are
//            comparable: PrevMap's internal cost reads its 0.1 m grid).
// The best cost is read between iterations (through the termination condition, at most
// every 0.2 ms), so times are exact to that and add no thread. Medians are printed.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/geometry.h"
#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_problem.h"
#include "pe_rrtstar/scene/scene.h"

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace ob = ompl::base;
namespace pl = pe_rrtstar::ompl_layer;
using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDenseStep = 0.05;  ///< metres: finer than the edge checks' lattice

struct Options {
  std::string preset = "hillside";
  std::uint64_t scene_seed = 1;
  unsigned runs = 10;
  double time = 5.0;
  double compare_time = 5.0;
  double resolution = 0.02;
  double size = 0.0;
  bool compare = true;
  std::uint64_t planner_seed = 1;
  unsigned iterations = 0;  ///< > 0: part 1 stops after this many iterations and prints CPU time
  std::vector<pe_rrtstar::IniEntry> pe_params;  ///< set on every PE-RRT* by name
  std::vector<std::pair<std::string, std::string>> estimator_set;  ///< estimator parameters by name (--set)
  bool trace = false;  ///< part 1 also prints every best-cost change (time, cost)
  double padding = pe_rrtstar::RobotConfig{}.padding;  ///< the body's safety margin (m)
  double warm_up = 0.0;  ///< > 0: part 1 solves this long untimed first, on the same estimator (s)
  bool terrain_lattice = false;  ///< true: vertices read the terrain at their lattice node
  bool rise_across = pe_rrtstar::RobotConfig{}.rise_across;  ///< motions bound the rise beside them too
  double flank_reach = pe_rrtstar::RobotConfig{}.flank_reach;  ///< rigid structure's flank below h_crit (m)
  double step_height = pe_rrtstar::RobotConfig{}.step_height;  ///< single-layer returns rigid above it (m)
  std::optional<double> solid_height;  ///< solid caps above the body rigid up to it (m); unset: robotBody()'s
};

// "a=1,b=2" -> (a, 1) and (b, 2); exits with a message naming `option` on an entry without '='.
std::vector<std::pair<std::string, std::string>> parseAssignments(const std::string& text, const char* option) {
  std::vector<std::pair<std::string, std::string>> out;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "bench_planner: " << option << " entry '" << item << "' is not NAME=VALUE\n";
      std::exit(2);
    }
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
  }
  return out;
}

std::vector<pe_rrtstar::IniEntry> parseParams(const std::string& text) {
  std::vector<pe_rrtstar::IniEntry> out;
  for (const auto& [name, value] : parseAssignments(text, "--params")) out.push_back({"planner", name, value, "--params"});
  return out;
}

Options parseOptions(int argc, char** argv) {
  Options o;
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  if (argc % 2 == 0) {
    std::cerr << "usage: bench_planner [--preset NAME] [--scene-seed N] [--runs N] [--time S] [--compare-time S] "
                 "[--resolution M] [--size M] [--compare 0|1] [--seed N] [--iterations N] "
                 "[--params NAME=VALUE[,...]] [--set NAME=VALUE[,...]] [--trace 0|1] [--padding M] [--warm-up S] [--terrain-lattice 0|1] "
                 "[--rise-across 0|1] [--flank-reach M] [--step-height M] [--solid-height M]\n";
    std::exit(2);
  }
  for (const auto& [key, value] : args) {
    if (key == "--preset") o.preset = value;
    else if (key == "--scene-seed") o.scene_seed = std::stoull(value);
    else if (key == "--seed") o.planner_seed = std::stoull(value);
    else if (key == "--iterations") o.iterations = static_cast<unsigned>(std::stoul(value));
    else if (key == "--runs") o.runs = static_cast<unsigned>(std::stoul(value));
    else if (key == "--time") o.time = std::stod(value);
    else if (key == "--compare-time") o.compare_time = std::stod(value);
    else if (key == "--resolution") o.resolution = std::stod(value);
    else if (key == "--size") o.size = std::stod(value);
    else if (key == "--compare") o.compare = value != "0";
    else if (key == "--params") o.pe_params = parseParams(value);
    else if (key == "--set") o.estimator_set = parseAssignments(value, "--set");
    else if (key == "--trace") o.trace = value != "0";
    else if (key == "--padding") o.padding = std::stod(value);
    else if (key == "--warm-up") o.warm_up = std::stod(value);
    else if (key == "--terrain-lattice") o.terrain_lattice = value != "0";
    else if (key == "--rise-across") o.rise_across = value != "0";
    else if (key == "--flank-reach") o.flank_reach = std::stod(value);
    else if (key == "--step-height") o.step_height = std::stod(value);
    else if (key == "--solid-height") o.solid_height = std::stod(value);
    else {
      std::cerr << "bench_planner: unknown option " << key << "\n";
      std::exit(2);
    }
  }
  if (!(o.warm_up >= 0.0 && std::isfinite(o.warm_up))) {
    std::cerr << "bench_planner: --warm-up must be finite and >= 0 s (got " << o.warm_up << ")\n";
    std::exit(2);
  }
  return o;
}

// The scene's map, trajectory and problem, built once; every run gets a fresh estimator.
struct SceneInputs {
  pe_rrtstar::Scene scene;
  std::shared_ptr<const pe_rrtstar::PointCloudMap> map;
  pe_rrtstar::EstimatorParameters params;
};

SceneInputs loadScene(const Options& o) {
  pe_rrtstar::SceneOptions so;
  so.resolution = o.resolution;
  so.size_x = so.size_y = o.size;
  SceneInputs in{pe_rrtstar::generateScene(pe_rrtstar::presetSpec(o.preset), o.scene_seed, so), nullptr, {}};
  in.map = std::make_shared<const pe_rrtstar::PointCloudMap>(pe_rrtstar::PointCloudMap::fromPoints(in.scene.points));
  in.params = pe_rrtstar::sceneEstimatorParameters(in.scene);  // what the scene's scene.cfg sets
  for (const auto& [name, value] : o.estimator_set) in.params.set(name, value);
  in.params.validate();
  return in;
}

// As `perrt plan` builds it from the scene's scene.cfg (default robot, planner defaults).
struct Problem {
  std::shared_ptr<pe_rrtstar::SPlaneEstimator> estimator;
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  ob::PlannerPtr planner;
};

Problem makeProblem(const SceneInputs& in, const std::string& planner_name, const Options& o) {
  Problem p;
  p.estimator = std::make_shared<pe_rrtstar::SPlaneEstimator>(in.map, in.scene.trajectory, in.params);
  pl::TerrainProblemInputs inputs = pl::sceneProblemInputs(in.scene, p.estimator, in.map, in.params);
  inputs.body.padding = o.padding;
  inputs.body.rise_across = o.rise_across;
  inputs.body.flank_reach = o.flank_reach;
  inputs.body.step_height = o.step_height;
  if (o.solid_height) inputs.body.solid_height = *o.solid_height;
  inputs.check_endpoint_terrain = false;  // PrevMap's view may reject an endpoint: a failed run
  inputs.terrain_on_lattice = o.terrain_lattice;
  const pl::TerrainProblem problem = pl::makeTerrainProblem(inputs);
  p.si = problem.si;
  p.pdef = problem.pdef;
  p.planner = pl::allocatePlanner(planner_name, p.si, problem.planner_context);
  if (planner_name == "PERRTstar") pl::setPlannerParameters(*p.planner, o.pe_params);
  p.planner->setProblemDefinition(p.pdef);
  p.planner->setup();
  return p;
}

double bestCostOf(const ob::Planner& planner) {
  const auto& props = planner.getPlannerProgressProperties();
  const auto it = props.find("best cost REAL");
  return it == props.end() ? kNaN : std::stod(it->second());
}

// The best-cost trace of one solve(): (seconds since the start, cost) at every change from
// the first solution on, rises included. The best cost of RRT* only falls; PE-RRT*'s rises
// when PurnBranch removes the best path (a new obstacle within r_infl of it), to infinity
// while no goal motion is left.
struct Trace {
  std::vector<std::pair<double, double>> points;
  double cost = kNaN;  ///< of the returned path, recomputed with the pe estimator
  double dense_cost = kNaN;  ///< the same with the path's edges cut at kDenseStep
  bool exact = false;

  void record(double t, double c) {
    if (std::isnan(c) || (points.empty() ? !std::isfinite(c) : c == points.back().second)) return;
    points.emplace_back(t, c);
  }
  // How often the best cost rose.
  unsigned losses() const {
    unsigned n = 0;
    for (std::size_t i = 1; i < points.size(); ++i) n += points[i].second > points[i - 1].second ? 1 : 0;
    return n;
  }
  double firstSolution() const { return points.empty() ? kNaN : points.front().first; }
  // The best cost when the run ended (infinite if its best path had just been removed).
  double finalCost() const { return points.empty() ? kNaN : points.back().second; }
  // First time the cost came within `ratio` of `target`; none for a target that is not
  // finite (a run that ended with its best path just removed).
  double timeToWithin(double target, double ratio) const {
    if (!std::isfinite(target)) return kNaN;
    for (const auto& [t, c] : points)
      if (c <= target * ratio) return t;
    return kNaN;
  }
};

unsigned iterationsOf(const ob::Planner& planner) {
  const auto& props = planner.getPlannerProgressProperties();
  const auto it = props.find("iterations INTEGER");
  return it == props.end() ? 0u : static_cast<unsigned>(std::stoul(it->second()));
}

Trace runTimed(const Problem& p, double seconds, const pe_rrtstar::TerrainEstimator& pe_estimator,
               unsigned max_iterations = 0) {
  Trace trace;
  const auto t0 = Clock::now();
  double last_check = -1.0;
  const ob::PlannerTerminationCondition ptc([&] {
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    if (t - last_check >= 2e-4) {
      last_check = t;
      trace.record(t, bestCostOf(*p.planner));
    }
    return t >= seconds || (max_iterations > 0 && iterationsOf(*p.planner) >= max_iterations);
  });
  const ob::PlannerStatus status = p.planner->solve(ptc);
  trace.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (const auto path = p.pdef->getSolutionPath()) {
    const auto& geometric = static_cast<const ompl::geometric::PathGeometric&>(*path);
    trace.cost = pl::recomputePathCost(pe_estimator, geometric);
    trace.dense_cost = pl::recomputePathCost(pe_estimator, pe_rrtstar::densified(pl::waypoints(geometric), kDenseStep));
  }
  return trace;
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return kNaN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string ms(double seconds) {
  if (std::isnan(seconds)) return "    -";
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << seconds * 1e3;
  return os.str();
}

void runAlone(const SceneInputs& in, const Options& o) {
  std::cout << "PE-RRT* alone, " << o.time
            << " s per run (ms):\n  seed  first   conv   cost(5s)  iterations  cpu  dense  lost\n";
  std::vector<double> first, conv, dense;
  unsigned runs_with_losses = 0;
  for (unsigned seed = 1; seed <= o.runs; ++seed) {
    const Problem p = makeProblem(in, "PERRTstar", o);
    if (o.warm_up > 0.0) {  // fills the estimator's caches; the tree and obstacles are forgotten
      p.planner->solve(o.warm_up);
      p.planner->clear();
      p.pdef->clearSolutionPaths();
    }
    const std::clock_t cpu0 = std::clock();
    const Trace t = runTimed(p, o.time, *p.estimator, o.iterations);
    const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
    first.push_back(t.firstSolution());
    conv.push_back(t.timeToWithin(t.finalCost(), 1.02));
    std::cout << "  " << std::setw(4) << seed << " " << std::setw(6) << ms(first.back()) << " " << std::setw(6)
              << ms(conv.back()) << "  " << std::setw(8) << std::setprecision(4) << t.finalCost() << "  "
              << iterationsOf(*p.planner) << "  cpu " << ms(cpu) << "  dense " << std::setprecision(4)
              << t.dense_cost << "  lost " << t.losses() << "\n";
    dense.push_back(t.dense_cost);
    runs_with_losses += t.losses() > 0 ? 1 : 0;
    if (o.trace) {
      std::cout << "        trace:";
      for (const auto& [time, cost] : t.points) std::cout << " " << ms(time) << ":" << std::setprecision(4) << cost;
      std::cout << "\n";
    }
  }
  std::cout << "  median first solution " << ms(median(first)) << " ms, within 2% of the " << o.time << "-s cost "
            << ms(median(conv)) << " ms, dense cost " << std::setprecision(4) << median(dense) << "; best path lost in "
            << runs_with_losses << " of " << o.runs << " runs\n";
}

void runCompare(const SceneInputs& in, const Options& o) {
  std::cout << "PE-RRT* vs RRT*+PrevMap, " << o.compare_time
            << " s per run (ms; cost recomputed with the pe estimator):\n"
               "  seed  PE first  PE total  PE cost  PM first  PM total  PM cost\n";
  std::vector<double> pe_first, pe_total, pm_first, pm_total, pe_cost, pm_cost;
  for (unsigned seed = 1; seed <= o.runs; ++seed) {
    const Problem pe = makeProblem(in, "PERRTstar", o);
    const Trace a = runTimed(pe, o.compare_time, *pe.estimator);
    const Problem pm = makeProblem(in, "PrevMapRRTstar", o);
    const Trace b = runTimed(pm, o.compare_time, *pe.estimator);
    pe_first.push_back(a.firstSolution());
    pe_total.push_back(a.timeToWithin(a.finalCost(), 1.02));
    pe_cost.push_back(a.exact ? a.cost : kNaN);
    pm_first.push_back(b.firstSolution());
    pm_total.push_back(b.timeToWithin(b.finalCost(), 1.02));
    pm_cost.push_back(b.exact ? b.cost : kNaN);
    std::cout << "  " << std::setw(4) << seed << "  " << std::setw(8) << ms(pe_first.back()) << "  " << std::setw(8)
              << ms(pe_total.back()) << "  " << std::setw(7) << std::setprecision(4) << pe_cost.back() << "  "
              << std::setw(8) << ms(pm_first.back()) << "  " << std::setw(8) << ms(pm_total.back()) << "  "
              << std::setw(7) << pm_cost.back() << "\n";
  }
  std::cout << "  median        " << std::setw(8) << ms(median(pe_first)) << "  " << std::setw(8)
            << ms(median(pe_total)) << "  " << std::setw(7) << median(pe_cost) << "  " << std::setw(8)
            << ms(median(pm_first)) << "  " << std::setw(8) << ms(median(pm_total)) << "  " << std::setw(7)
            << median(pm_cost) << "\n";
  std::cout << "  PE-RRT* / PrevMap: first solution " << std::setprecision(2)
            << median(pe_first) / median(pm_first) * 100.0 << "%, total " << median(pe_total) / median(pm_total) * 100.0
            << "% (paper: 63%)\n";
}

}  // namespace

int main(int argc, char** argv) try {
  const Options o = parseOptions(argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(o.planner_seed);  // once: OMPL ignores later calls; runs follow one sequence
  const auto t0 = Clock::now();
  const SceneInputs in = loadScene(o);
  std::cout << "scene " << o.preset << " seed " << o.scene_seed << " at " << o.resolution << " m: "
            << in.scene.points.size() << " points, " << (in.scene.upper - in.scene.lower).transpose()
            << " m, start " << in.scene.start.transpose() << ", goal " << in.scene.goal.transpose() << " ("
            << std::chrono::duration<double>(Clock::now() - t0).count() << " s to generate)\n";
  if (o.runs > 0 && o.time > 0) runAlone(in, o);
  if (o.compare && o.runs > 0) runCompare(in, o);
  return 0;
} catch (const pe_rrtstar::InputError& e) {  // e.g. a --params entry the planner rejects
  std::cerr << "bench_planner: " << e.what() << "\n";
  return 2;
}
