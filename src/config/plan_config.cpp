#include "pe_rrtstar/config/plan_config.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/config/estimator_config.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

namespace pe_rrtstar {
namespace {

double number(const IniEntry& e) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(e.value.c_str(), &end);
  if (e.value.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) throwEntryError(e, "not a finite number");
  return v;
}

double positive(const IniEntry& e) {
  const double v = number(e);
  if (!(v > 0.0)) throwEntryError(e, "must be > 0");
  return v;
}

double nonNegative(const IniEntry& e) {
  const double v = number(e);
  if (!(v >= 0.0)) throwEntryError(e, "must be >= 0");
  return v;
}

std::uint64_t count(const IniEntry& e) {
  const double v = number(e);
  if (v < 0.0 || v != std::floor(v) || v > 1e15) throwEntryError(e, "not a non-negative integer");
  return static_cast<std::uint64_t>(v);
}

std::vector<std::string> words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

std::string resolve(const std::string& dir, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(dir) / path).lexically_normal().string();
}

const IniEntry& required(const IniFile& f, const std::string& section, const std::string& key) {
  const IniEntry* e = f.find(section, key);
  if (!e) throw InputError(f.source() + ": missing required key " + section + "." + key);
  return *e;
}

void readProblem(PlanConfig& c) {
  const IniFile& f = c.file;
  ProblemConfig& p = c.problem;
  Eigen::Vector2d low(NAN, NAN), high(NAN, NAN);
  for (const IniEntry* e : f.section("problem")) {
    const std::string& k = e->key;
    if (k == "map") p.map = resolve(c.directory, e->value);
    else if (k == "trajectory") p.trajectory = resolve(c.directory, e->value);
    else if (k == "start.x") p.start.x() = number(*e);
    else if (k == "start.y") p.start.y() = number(*e);
    else if (k == "goal.x") p.goal.x() = number(*e);
    else if (k == "goal.y") p.goal.y() = number(*e);
    else if (k == "threshold") p.threshold = positive(*e);
    else if (k == "start_escape") {
      p.start_escape = nonNegative(*e);
      if (p.start_escape > 1.0) throwEntryError(*e, "must be <= 1 m (a move under the robot)");
    }
    else if (k == "start_retrace") {
      p.start_retrace = nonNegative(*e);
      if (p.start_retrace > 10.0) throwEntryError(*e, "must be <= 10 m (of the trajectory walked back)");
    }
    else if (k == "terrain_lattice") p.terrain_lattice = entryBoolean(*e);
    else if (k == "bounds.low.x") low.x() = number(*e);
    else if (k == "bounds.low.y") low.y() = number(*e);
    else if (k == "bounds.high.x") high.x() = number(*e);
    else if (k == "bounds.high.y") high.y() = number(*e);
    else throwEntryError(*e, "unknown key in [problem] (map, trajectory, start.x, start.y, goal.x, goal.y, threshold, "
                             "start_escape, start_retrace, terrain_lattice, bounds.low.x, bounds.low.y, bounds.high.x, bounds.high.y)");
  }
  for (const char* k : {"map", "trajectory", "start.x", "start.y", "goal.x", "goal.y"}) required(f, "problem", k);
  const int given = (low.array() == low.array()).count() + (high.array() == high.array()).count();
  if (given != 0 && given != 4)
    throw InputError(f.source() + ": [problem] bounds need all four of bounds.low.x/y and bounds.high.x/y");
  if (given == 4) {
    if (!(low.array() < high.array()).all())
      throw InputError(f.source() + ": [problem] bounds.low must be below bounds.high in x and y");
    p.bounds_low = low;
    p.bounds_high = high;
  }
}

void readPlanner(PlanConfig& c) {
  for (const IniEntry* e : c.file.section("planner")) {
    if (e->key == "name") c.planner.name = e->value;
    else if (e->key == "time_limit") c.planner.time_limit = positive(*e);
    else if (e->key == "seed") c.planner.seed = count(*e);
    else if (e->key == "plugin_path") {
      std::stringstream in(e->value);
      for (std::string dir; std::getline(in, dir, ':');)
        if (!dir.empty()) c.plugin_paths.push_back(resolve(c.directory, dir));
    } else c.planner.parameters.push_back(*e);  // checked against the planner's declared names
  }
}

void readRobot(PlanConfig& c) {
  for (const IniEntry* e : c.file.section("robot")) {
    if (e->key == "length") c.robot.length = positive(*e);
    else if (e->key == "width") c.robot.width = positive(*e);
    else if (e->key == "height") c.robot.height = positive(*e);
    else if (e->key == "padding") c.robot.padding = nonNegative(*e);
    else if (e->key == "rise_across") c.robot.rise_across = entryBoolean(*e);
    else if (e->key == "flank_reach") c.robot.flank_reach = nonNegative(*e);
    else if (e->key == "flank_height") c.robot.flank_height = nonNegative(*e);
    else if (e->key == "step_height") c.robot.step_height = positive(*e);
    else if (e->key == "solid_height") c.robot.solid_height = nonNegative(*e);
    else
      throwEntryError(*e, "unknown key in [robot] (length, width, height, padding, rise_across, flank_reach, flank_height, "
                          "step_height, solid_height)");
  }
}

void readBenchmark(PlanConfig& c) {
  for (const IniEntry* e : c.file.section("benchmark")) {
    if (e->key == "planners") {
      c.benchmark.planners = words(e->value);
      if (c.benchmark.planners.empty()) throwEntryError(*e, "names no planner");
    } else if (e->key == "time_limit") c.benchmark.time_limit = positive(*e);
    else if (e->key == "run_count") {
      const auto n = count(*e);
      if (n < 1 || n > 100000) throwEntryError(*e, "must lie in [1, 100000]");
      c.benchmark.run_count = static_cast<unsigned>(n);
    } else if (e->key == "seeds") {
      for (const std::string& w : words(e->value)) {
        IniEntry one = *e;
        one.value = w;
        c.benchmark.seeds.push_back(count(one));
      }
    } else if (e->key == "output") c.benchmark.output = resolve(c.directory, e->value);
    else throwEntryError(*e, "unknown key in [benchmark] (planners, time_limit, run_count, seeds, output)");
  }
}

void readOutput(PlanConfig& c) {
  for (const IniEntry* e : c.file.section("output")) {
    if (e->key == "dir") c.output_dir = resolve(c.directory, e->value);
    else throwEntryError(*e, "unknown key in [output] (dir)");
  }
}

// [robot] flank_height is measured against the estimator's h_crit: checked here, where the
// entry's file and line are known, rather than by the checker that receives both numbers.
void checkRobotAgainstEstimator(const PlanConfig& c) {
  const double h_crit = c.estimator.traversability.h_crit;
  if (c.robot.flank_height < h_crit) return;
  const std::string problem = "must be below the estimator's h_crit (" + formatShortest(h_crit) + " m)";
  if (const IniEntry* e = c.file.find("robot", "flank_height")) throwEntryError(*e, problem);
  // The default flank_height, against an h_crit the file lowered to it or below.
  const IniEntry* h = c.file.find("estimator", "h_crit");
  if (h == nullptr) throw InputError(c.file.source() + ": [robot] flank_height " + problem);
  throwEntryError(*h, "must be above [robot] flank_height (" + formatShortest(c.robot.flank_height) + " m, the default)");
}

void checkSections(const IniFile& f) {
  static const std::set<std::string> known = {"problem", "planner", "estimator", "robot", "benchmark", "output", "scene"};
  for (const IniEntry& e : f.entries())
    if (!known.count(e.section))
      throwEntryError(e, "unknown section [" + e.section +
                             "] (problem, planner, estimator, robot, benchmark, output, scene)");
}

}  // namespace

PlanConfig PlanConfig::read(const std::string& path, const std::vector<std::string>& overrides) {
  IniFile file = IniFile::read(path);
  for (const auto& o : overrides) file.override(o);
  const auto dir = std::filesystem::absolute(path).parent_path().string();
  return fromIni(std::move(file), dir);
}

PlanConfig PlanConfig::fromIni(IniFile file, const std::string& directory) {
  PlanConfig c;
  c.file = std::move(file);
  c.directory = directory;
  c.output_dir = ".";
  checkSections(c.file);
  readProblem(c);
  readPlanner(c);
  readRobot(c);
  readBenchmark(c);
  readOutput(c);
  applyEstimatorConfig(c.file, c.estimator);
  checkRobotAgainstEstimator(c);
  return c;
}

}  // namespace pe_rrtstar
