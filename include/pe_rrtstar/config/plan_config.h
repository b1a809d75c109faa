#pragma once
/// \file
/// A planning configuration in the spirit of OMPL.app's .cfg files: problem, planner,
/// estimator, robot, benchmark and output sections.

#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/estimation/estimator_parameters.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// The robot body posed on the S-Plane for collision checks, metres.
struct RobotConfig {
  double length = 0.6;
  double width = 0.4;
  double height = 0.4;
  double padding = 0.1;  ///< Safety margin added to both sides of the box across the heading.
  /// Motions also bound the rise to the terrain beside them, under the body
  /// (ompl_layer::RobotBodyOptions::rise_across).
  bool rise_across = true;
  double flank_reach = 0.2;   ///< ompl_layer::RobotBodyOptions::flank_reach.
  double flank_height = 0.05; ///< ompl_layer::RobotBodyOptions::flank_height.
  double step_height = 0.15;  ///< ompl_layer::RobotBodyOptions::step_height (h_crit or more: off).
  /// ompl_layer::RobotBodyOptions::solid_height; unset: [estimator] overhead_clearance.
  std::optional<double> solid_height;
};

/// [problem]: what to plan. Paths are absolute (resolved against the file's directory).
struct ProblemConfig {
  std::string map;                ///< Point-cloud map (PCD/PLY).
  std::string trajectory;         ///< The robot's previous trajectory (TUM).
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double threshold = 0.3;         ///< Goal radius, m.
  /// How far a start that fails the checks may be moved to one that passes, m, in [0, 1]
  /// (TerrainProblemInputs::start_escape, the same default); 0: none.
  double start_escape = 0.3;
  /// How far back along the trajectory a start that fails the checks (with no passing point
  /// within start_escape) may be moved, m, in [0, 10] (TerrainProblemInputs::start_retrace,
  /// the same default); 0: none.
  double start_retrace = 2.0;
  /// True: vertices read the terrain at their lattice node, as edge points do
  /// (TerrainProblemInputs::terrain_on_lattice); false: each is estimated where it is.
  bool terrain_lattice = false;
  /// Planning bounds; unset: the map's bounding box less the plane radius.
  std::optional<Eigen::Vector2d> bounds_low, bounds_high;
};

/// [planner]: which planner and its parameters by their declared names.
struct PlannerConfig {
  std::string name = "PERRTstar";
  double time_limit = 1.0;        ///< Seconds, > 0.
  std::uint64_t seed = 1;         ///< ompl::RNG::setSeed.
  std::vector<IniEntry> parameters;  ///< Every other key: a planner parameter, with its origin.
};

/// [benchmark]: planners × seeds through ompl::tools::Benchmark.
struct BenchmarkConfig {
  std::vector<std::string> planners = {"PERRTstar", "PFRRTstar", "ProRRTstar", "PrevMapRRTstar"};
  double time_limit = 1.0;        ///< Seconds per run.
  unsigned run_count = 10;
  std::vector<std::uint64_t> seeds;  ///< Empty: 1 … run_count.
  std::string output = "benchmark.log";
};

/// A whole configuration. Sections other than these (and [scene], which the scene
/// generator writes) are errors, as are unknown keys.
struct PlanConfig {
  IniFile file;  ///< The parsed file with its overrides applied.
  std::string directory;  ///< Of the file; relative paths resolve against it.
  ProblemConfig problem;
  PlannerConfig planner;
  EstimatorParameters estimator;
  RobotConfig robot;
  BenchmarkConfig benchmark;
  std::string output_dir;  ///< [output] dir; default the current directory.
  std::vector<std::string> plugin_paths;  ///< [planner] plugin_path, ':'-separated.

  /// Reads `path` and applies the "section.key=value" overrides after it.
  /// \throws InputError naming file, line and key of any unknown section or key, bad
  ///         value or missing required key (problem.map, problem.trajectory, start, goal).
  static PlanConfig read(const std::string& path, const std::vector<std::string>& overrides = {});

  /// As read(), from an already parsed file whose relative paths resolve against `directory`.
  static PlanConfig fromIni(IniFile file, const std::string& directory);
};

}  // namespace pe_rrtstar
