// Scene-based planning tests (label "slow"): PE-RRT* and its baselines on generated
// hillside, garden and park scenes, judged against the scenes' ground truth.
//
// To stay well under a minute on two cores the scenes are 20 m × 20 m at 4 cm (the presets
// are 30, 20 and 40 m at 2 cm); the estimator is told the map resolution (pf's sparsity
// term uses it), nothing else is changed from the defaults `perrt plan` uses on a scene.

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/metrics/metrics.h"
#include "pe_rrtstar/ompl/path_cost.h"
#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/terrain_problem.h"
#include "pe_rrtstar/scene/ground_truth.h"
#include "pe_rrtstar/scene/obstacle.h"
#include "pe_rrtstar/scene/scene.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

namespace ob = ompl::base;
namespace pl = pe_rrtstar::ompl_layer;
using pe_rrtstar::PathMetrics;

constexpr double kResolution = 0.04;
constexpr double kSize = 20.0;
// Runs are bounded by iterations, not seconds, so that a loaded machine cannot change a
// result: 500 iterations take well under 1 s on these 20 m scenes at 4 cm (bench_planner
// measures the time on the 30 m hillside: about 370 iterations a second without the path
// bias, twice as many with it). The 60 s bound only stops a runaway. 300 iterations left
// garden seed 2 without an exact path in the RNG sequence the suite then used, once the
// sixth session's estimator changed it (`perrt plan` on that scene at 0.5 s: 8 of 8 seeds
// exact).
constexpr unsigned kIterations = 500;
constexpr std::uint64_t kPlannerSeedBase = 7;
constexpr double kRunawaySeconds = 60.0;

// One generated scene with its map and ground truth, shared by the tests.
struct TestScene {
  std::uint64_t seed = 0;  ///< The generator's seed.
  pe_rrtstar::Scene scene;
  std::shared_ptr<const pe_rrtstar::PointCloudMap> map;
  std::unique_ptr<pe_rrtstar::GroundTruth> truth;
};

const TestScene& sceneOf(const std::string& preset, std::uint64_t seed) {
  static std::map<std::pair<std::string, std::uint64_t>, std::unique_ptr<TestScene>> scenes;
  auto& slot = scenes[{preset, seed}];
  if (slot) return *slot;
  pe_rrtstar::SceneOptions options;
  options.resolution = kResolution;
  options.size_x = options.size_y = kSize;
  slot = std::make_unique<TestScene>();
  slot->seed = seed;
  slot->scene = pe_rrtstar::generateScene(pe_rrtstar::presetSpec(preset), seed, options);
  slot->map = std::make_shared<const pe_rrtstar::PointCloudMap>(pe_rrtstar::PointCloudMap::fromPoints(slot->scene.points));
  const pe_rrtstar::SceneTerrain& t = slot->scene.terrain;
  slot->truth = std::make_unique<pe_rrtstar::GroundTruth>(pe_rrtstar::GroundTruth::sample(
      slot->scene.lower, slot->scene.upper, 0.05, [&t](double x, double y) { return t.groundHeight(x, y); },
      [&t](double x, double y) { return t.groundNormal(x, y); },
      [&t](double x, double y) { return t.vegetation(x, y).height; }, t.obstacles()));
  return *slot;
}

pe_rrtstar::EstimatorParameters parametersOf(const TestScene& s, pe_rrtstar::EstimatorMode mode) {
  pe_rrtstar::EstimatorParameters p = pe_rrtstar::sceneEstimatorParameters(s.scene);  // as scene.cfg sets them
  p.mode = mode;
  return p;
}

pe_rrtstar::EstimatorMode modeOf(const std::string& planner) {
  if (planner == "PFRRTstar") return pe_rrtstar::EstimatorMode::kPf;
  if (planner == "ProRRTstar") return pe_rrtstar::EstimatorMode::kPro;
  return pe_rrtstar::EstimatorMode::kPe;
}

struct RunResult {
  bool exact = false;
  std::vector<Eigen::Vector2d> path;
  PathMetrics metrics;
  double pe_cost = std::numeric_limits<double>::infinity();  ///< d/(1−τ) under the pe estimator
};

// Seeds the random numbers of every RNG created from here on. OMPL logs an error when the
// sequence has already started; that matters only to RNGs created before, and a run
// creates its planner and samplers after this, so the message is silenced.
void reseed(std::uint_fast32_t seed) {
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(seed);
  ompl::msg::setLogLevel(level);
}

// The estimator of `mode` and the problem `perrt plan` builds with it on the scene, the
// endpoints' terrain unchecked (a baseline's view may reject the goal: it then fails).
struct SceneProblem {
  std::shared_ptr<pe_rrtstar::SPlaneEstimator> estimator;
  pl::TerrainProblem problem;
};
SceneProblem sceneProblem(const TestScene& s, pe_rrtstar::EstimatorMode mode) {
  const auto params = parametersOf(s, mode);
  const auto map = mode != pe_rrtstar::EstimatorMode::kPro ? s.map : nullptr;
  auto estimator = std::make_shared<pe_rrtstar::SPlaneEstimator>(map, s.scene.trajectory, params);
  pl::TerrainProblemInputs inputs = pl::sceneProblemInputs(s.scene, estimator, map, params);
  inputs.check_endpoint_terrain = false;
  return {estimator, pl::makeTerrainProblem(inputs)};
}

// Plans as `perrt plan` does on the scene's scene.cfg (default robot and planner settings).
// The planner's random sequence is seeded from the scene's seed, so a run is the same
// whichever tests ran before it (alone under --gtest_filter, or in the whole suite).
RunResult plan(const TestScene& s, const std::string& planner_name) {
  reseed(static_cast<std::uint_fast32_t>(kPlannerSeedBase + s.seed));
  const pe_rrtstar::EstimatorMode mode = modeOf(planner_name);
  const auto [estimator, problem] = sceneProblem(s, mode);
  const ob::ProblemDefinitionPtr& pdef = problem.pdef;
  auto planner = pl::allocatePlanner(planner_name, problem.si, problem.planner_context);
  planner->setProblemDefinition(pdef);
  planner->setup();

  RunResult r;
  // Counts evaluations of the condition: the planner asks once an iteration.
  auto evaluations = std::make_shared<unsigned>(0);
  const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
      ob::PlannerTerminationCondition([evaluations] { return ++*evaluations > kIterations; }),
      ob::timedPlannerTerminationCondition(kRunawaySeconds));
  r.exact = planner->solve(ptc) == ob::PlannerStatus::EXACT_SOLUTION;
  if (const auto path = pdef->getSolutionPath()) {
    r.path = pl::waypoints(static_cast<const ompl::geometric::PathGeometric&>(*path));
    r.metrics = pe_rrtstar::evaluatePath(*s.truth, r.path);
    if (mode == pe_rrtstar::EstimatorMode::kPe) {
      r.pe_cost = pl::recomputePathCost(*estimator, r.path);
    } else {
      const pe_rrtstar::SPlaneEstimator pe(s.map, s.scene.trajectory, parametersOf(s, pe_rrtstar::EstimatorMode::kPe));
      r.pe_cost = pl::recomputePathCost(pe, r.path);
    }
  }
  return r;
}

// Whether `path` passes PE-RRT*'s state and edge checks (terrain and body) on the scene,
// with no obstacle known yet (so no inflation disc): can PE-RRT* take a baseline's path?
bool validUnderPe(const TestScene& s, const std::vector<Eigen::Vector2d>& path) {
  const pl::TerrainProblem problem = sceneProblem(s, pe_rrtstar::EstimatorMode::kPe).problem;
  ompl::geometric::PathGeometric geometric(problem.si);
  ob::ScopedState<> state(problem.si->getStateSpace());
  for (const Eigen::Vector2d& p : path) {
    state[0] = p.x();
    state[1] = p.y();
    geometric.append(state.get());
  }
  return !path.empty() && geometric.check();
}

void print(const std::string& what, const RunResult& r) {
  std::cout << "  " << what << ": exact " << r.exact << ", length_3d " << r.metrics.length_3d << " m, pe cost "
            << r.pe_cost << ", min clearance " << r.metrics.min_clearance << " m, collision "
            << r.metrics.collision << ", max slope " << pe_rrtstar::degrees(r.metrics.max_slope)
            << " deg, max vegetation " << r.metrics.max_vegetation << " m\n";
}

class ScenePlanning : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
};

// Every PE-RRT* run solves exactly within its iterations (about 1 s unloaded), its path never
// puts the robot's centre into a trunk or rock and never crosses vegetation above h_crit.
// Every waypoint is a state the checker accepted, so its estimated slope is below s_crit
// (the slope limit); the true slope crossed stays within kSlopeMargin of s_crit: a guard
// against losing the limit (without it the park's 44–47° mounds were crossed), with room
// for a plane fitted over a 0.15 m disc against the pointwise truth (worst measured excess
// 1.3° in about 100 runs, docs/benchmarks.md). Trunks stay at least kTrunkClearance from
// the path: the body box is padded to a 0.3 m half-width (the robot radius) across its
// heading, less what its tilt on a slope up to s_crit takes from that horizontally
// (0.3·(1 − cos 30°) = 0.04 m) and a centimetre of the trunk returns' range noise. A rock's
// rim lower than h_crit is passable to the body like vegetation, so for rocks the robot
// radius does not hold in every run (measured): that is counted and printed.
constexpr double kSlopeMargin = pe_rrtstar::radians(5.0);
constexpr double kTrunkClearance = 0.25;

// Smallest 2D clearance of the path to the surface of any tree (m; +inf without trees).
double treeClearance(const pe_rrtstar::GroundTruth& truth, const std::vector<Eigen::Vector2d>& path) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& o : truth.obstacles())
    if (o.kind == "tree") best = std::min(best, pe_rrtstar::pathClearance(o, path));
  return best;
}

void expectSafePeRuns(const std::string& preset, const std::vector<std::uint64_t>& seeds) {
  const pe_rrtstar::TraversabilityModel limits;
  int slope_violations = 0;
  std::map<std::string, int> radius_violations;  // by the kind of the nearest obstacle
  for (const std::uint64_t seed : seeds) {
    SCOPED_TRACE(preset + " seed " + std::to_string(seed));
    const TestScene& s = sceneOf(preset, seed);
    const RunResult r = plan(s, "PERRTstar");
    print(preset + " " + std::to_string(seed) + " PE-RRT*", r);
    EXPECT_TRUE(r.exact);
    ASSERT_FALSE(r.path.empty());
    EXPECT_GT(r.metrics.min_clearance, 0.0) << "the path enters obstacle " << r.metrics.nearest_obstacle;
    const double trunks = treeClearance(*s.truth, r.path);
    std::cout << "    clearance to the nearest trunk " << trunks << " m\n";
    EXPECT_GE(trunks, kTrunkClearance);
    EXPECT_LE(r.metrics.max_vegetation, limits.h_crit);
    EXPECT_LE(r.metrics.max_slope, limits.s_crit + kSlopeMargin);
    const pe_rrtstar::SPlaneEstimator pe(s.map, s.scene.trajectory, parametersOf(s, pe_rrtstar::EstimatorMode::kPe));
    for (const Eigen::Vector2d& w : r.path) EXPECT_LT(pe.estimate(w.x(), w.y()).slope, limits.s_crit);
    if (r.metrics.collision) ++radius_violations[s.truth->obstacles()[r.metrics.nearest_obstacle].kind];
    slope_violations += r.metrics.max_slope > limits.s_crit;
  }
  int radius_total = 0;
  std::string by_kind;
  for (const auto& [kind, n] : radius_violations) {
    radius_total += n;
    by_kind += " " + kind + " " + std::to_string(n);
  }
  std::cout << "  " << preset << ": " << radius_total << "/" << seeds.size()
            << " PE-RRT* paths closer than the robot radius to an obstacle (nearest:" << by_kind << "), "
            << slope_violations << "/" << seeds.size() << " steeper than s_crit somewhere\n";
  ::testing::Test::RecordProperty(preset + "_radius_violations", std::to_string(radius_total));
  ::testing::Test::RecordProperty(preset + "_slope_violations", std::to_string(slope_violations));
}

TEST_F(ScenePlanning, PeRrtStarSolvesSafelyOnHillside) { expectSafePeRuns("hillside", {1, 2}); }
TEST_F(ScenePlanning, PeRrtStarSolvesSafelyInGarden) { expectSafePeRuns("garden", {1, 2}); }
TEST_F(ScenePlanning, PeRrtStarSolvesSafelyInPark) { expectSafePeRuns("park", {1, 2}); }

// The paper's hillside claims, over seeds. Pro-RRT* (no map: it sees no tree) collides with
// a tree in some runs: asserted. PE-RRT* shorter and cheaper than PF-RRT* (which detours
// around grass it takes for ground): since the eighteenth session these three scenes are
// estimated with their scene.cfg's inlier band (4 cm) and it holds on each, by about 1% in
// length; on Table 1's scenes it does not (docs/table1.md, "Why PF-RRT* does not detour
// here"). A 1% margin is no ordering to assert, so the numbers are printed, with whether
// PF-RRT*'s path would pass PE-RRT*'s own checks (where it does not, PE-RRT*'s longer path
// is no search failure).
TEST_F(ScenePlanning, HillsideBaselinesAgainstPeRrtStar) {
  const std::vector<std::uint64_t> seeds = {1, 2, 3};
  double pe_length = 0, pf_length = 0, pe_cost = 0, pf_cost = 0;
  int pf_finite = 0, pro_collisions = 0;
  for (const std::uint64_t seed : seeds) {
    const TestScene& s = sceneOf("hillside", seed);
    const RunResult pe = plan(s, "PERRTstar");
    const RunResult pf = plan(s, "PFRRTstar");
    const RunResult pro = plan(s, "ProRRTstar");
    print("hillside " + std::to_string(seed) + " PE-RRT* ", pe);
    print("hillside " + std::to_string(seed) + " PF-RRT* ", pf);
    print("hillside " + std::to_string(seed) + " Pro-RRT*", pro);
    std::cout << "    PF-RRT*'s path passes PE-RRT*'s checks: " << (validUnderPe(s, pf.path) ? "yes" : "no") << "\n";
    ASSERT_TRUE(pe.exact && pf.exact) << "seed " << seed;
    pe_length += pe.metrics.length_3d;
    pf_length += pf.metrics.length_3d;
    if (std::isfinite(pf.pe_cost)) {
      ++pf_finite;
      pe_cost += pe.pe_cost;
      pf_cost += pf.pe_cost;
    }
    pro_collisions += !pro.path.empty() && pro.metrics.collision;
  }
  const double n = static_cast<double>(seeds.size());
  std::cout << "  hillside mean length_3d: PE " << pe_length / n << " m, PF " << pf_length / n
            << " m; mean pe cost over the " << pf_finite << " runs where PF's path is finite under pe: PE "
            << (pf_finite ? pe_cost / pf_finite : NAN) << ", PF " << (pf_finite ? pf_cost / pf_finite : NAN)
            << "; Pro-RRT* collisions " << pro_collisions << "/" << seeds.size() << "\n";
  EXPECT_GE(pro_collisions, 1) << "no Pro-RRT* path came within the robot radius of an obstacle";
  RecordProperty("pe_mean_length_3d", std::to_string(pe_length / n));
  RecordProperty("pf_mean_length_3d", std::to_string(pf_length / n));
  RecordProperty("pro_collisions", std::to_string(pro_collisions));
}

}  // namespace
