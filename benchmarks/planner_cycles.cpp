// planner_cycles: memory of one PE-RRT* planner over many solve()/clear() cycles (issue 8).
//
//   planner_cycles [--cycles N] [--iterations N] [--cache-capacity N] [--rigid-cache-capacity N]
//                  [--preset NAME] [--size M] [--resolution M] [--scene-seed N] [--seed N]
//
// Builds one problem (makeTerrainProblem) on a generated scene (hillside, 16 m at 5 cm by
// default, as scripts/planner-soak.sh) and runs N cycles (100) of solve() for a fixed
// number of iterations (500; deterministic, unlike a time limit), clear() and
// clearSolutionPaths(). Prints per cycle the resident set size (/proc/self/statm), the heap
// in use (mallinfo2; 0 under valgrind, which replaces malloc) and the tree size.
// --cache-capacity sets the estimator's cache_capacity (its default unless given; 0: no
// cache). The cache keeps every queried (x, y) up to that bound, so it grows with every
// new sample until full. --rigid-cache-capacity sets the body check's cache of rigid points
// per lattice node (RobotBodyOptions::rigid_cache_capacity) likewise. With both off, what
// remains is the planner's own memory.
// See docs/reliability.md "Memory over solve()/clear() cycles".

#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_problem.h"
#include "pe_rrtstar/scene/scene.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <malloc.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

namespace pl = pe_rrtstar::ompl_layer;

struct Options {
  unsigned cycles = 100;
  unsigned iterations = 500;
  std::size_t cache_capacity = pe_rrtstar::EstimatorParameters{}.cache_capacity;
  std::size_t rigid_cache_capacity = pl::RobotBodyOptions{}.rigid_cache_capacity;
  std::string preset = "hillside";
  double size = 16.0;
  double resolution = 0.05;
  std::uint64_t scene_seed = 1;
  std::uint64_t planner_seed = 1;
};

[[noreturn]] void usage(const std::string& problem) {
  std::cerr << "planner_cycles: " << problem
            << "\nusage: planner_cycles [--cycles N] [--iterations N] [--cache-capacity N] "
               "[--rigid-cache-capacity N] [--preset NAME] [--size M] [--resolution M] [--scene-seed N] [--seed N]\n";
  std::exit(2);
}

Options parseOptions(int argc, char** argv) {
  if (argc % 2 == 0) usage("every option takes a value");
  std::map<std::string, std::string> args;
  for (int i = 1; i + 1 < argc; i += 2) args[argv[i]] = argv[i + 1];
  Options o;
  for (const auto& [key, value] : args) {
    try {
      if (key == "--cycles") o.cycles = static_cast<unsigned>(std::stoul(value));
      else if (key == "--iterations") o.iterations = static_cast<unsigned>(std::stoul(value));
      else if (key == "--cache-capacity") o.cache_capacity = std::stoull(value);
      else if (key == "--rigid-cache-capacity") o.rigid_cache_capacity = std::stoull(value);
      else if (key == "--preset") o.preset = value;
      else if (key == "--size") o.size = std::stod(value);
      else if (key == "--resolution") o.resolution = std::stod(value);
      else if (key == "--scene-seed") o.scene_seed = std::stoull(value);
      else if (key == "--seed") o.planner_seed = std::stoull(value);
      else usage("unknown option " + key);
    } catch (const std::logic_error&) {  // stoul/stod: not a number
      usage(key + " '" + value + "' is not a number");
    }
  }
  if (o.cycles == 0 || o.iterations == 0) usage("--cycles and --iterations must be > 0");
  return o;
}

// Resident set size in KiB: statm's second field counts pages.
long residentKiB() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// Heap bytes in use (glibc: small blocks + mmapped ones), in KiB. Unlike the RSS it drops
// when memory is freed, so a flat line means nothing is kept across cycles.
long heapInUseKiB() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<long>((m.uordblks + m.hblkhd) / 1024);
}

pl::TerrainProblem buildProblem(const pe_rrtstar::Scene& scene, const Options& o) {
  auto map = std::make_shared<const pe_rrtstar::PointCloudMap>(pe_rrtstar::PointCloudMap::fromPoints(scene.points));
  pe_rrtstar::EstimatorParameters params = pe_rrtstar::sceneEstimatorParameters(scene);  // as scene.cfg sets them
  params.cache_capacity = o.cache_capacity;
  pl::TerrainProblemInputs in = pl::sceneProblemInputs(
      scene, std::make_shared<const pe_rrtstar::SPlaneEstimator>(map, scene.trajectory, params), map, params);
  in.origin = "planner_cycles";
  in.body.rigid_cache_capacity = o.rigid_cache_capacity;
  return pl::makeTerrainProblem(in);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parseOptions(argc, argv);
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  ompl::RNG::setSeed(o.planner_seed);
  pe_rrtstar::SceneOptions so;
  so.resolution = o.resolution;
  so.size_x = so.size_y = o.size;
  const pe_rrtstar::Scene scene = pe_rrtstar::generateScene(pe_rrtstar::presetSpec(o.preset), o.scene_seed, so);
  const pl::TerrainProblem problem = buildProblem(scene, o);
  const ompl::base::PlannerPtr planner = pl::allocatePlanner("PERRTstar", problem.si, problem.planner_context);
  planner->setProblemDefinition(problem.pdef);
  planner->setup();
  std::cout << "scene " << o.preset << " " << o.size << " m at " << o.resolution << " m (" << scene.points.size()
            << " points), " << o.iterations << " iterations a cycle, estimate cache capacity " << o.cache_capacity
            << ", rigid-point cache capacity " << o.rigid_cache_capacity
            << "\ncycle rss_kib heap_kib tree_size solved\n";
  std::cout << 0 << " " << residentKiB() << " " << heapInUseKiB() << " 0 -" << std::endl;
  for (unsigned c = 1; c <= o.cycles; ++c) {
    const ompl::base::PlannerStatus status = planner->solve(ompl::base::IterationTerminationCondition(o.iterations));
    ompl::base::PlannerData data(problem.si);
    planner->getPlannerData(data);
    const unsigned tree = data.numVertices();
    data.clear();
    planner->clear();
    problem.pdef->clearSolutionPaths();
    std::cout << c << " " << residentKiB() << " " << heapInUseKiB() << " " << tree << " "
              << (status == ompl::base::PlannerStatus::EXACT_SOLUTION) << std::endl;
  }
  return 0;
}
