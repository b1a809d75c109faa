#include "run_command.h"
#include "test_clouds.h"

#include "pe_rrtstar/estimation/estimator_parameters.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

namespace pe_rrtstar {
namespace {

const std::string kPerrt = PERRT_EXECUTABLE;

test::CommandResult perrt(const std::string& args) { return test::runCommand("'" + kPerrt + "' " + args); }

// A small flat_grass scene shared by the tests of this file.
class PerrtPlan : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    const auto r = perrt("scene --preset flat_grass --seed 2 --size 12 12 --resolution 0.04 --out '" +
                         dir_->path("scene") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string cfg() { return "'" + dir_->path("scene/scene.cfg") + "'"; }
  static std::string out(const std::string& name) { return dir_->path(name); }
  static std::unique_ptr<test::TempDir> dir_;
};
std::unique_ptr<test::TempDir> PerrtPlan::dir_;

TEST_F(PerrtPlan, WritesPathReportPictureAndPly) {
  const std::string o = out("plan");
  const auto r = perrt("plan " + cfg() + " --quiet --set planner.time_limit=1 --set 'output.dir=" + o + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  for (const char* f : {"path.csv", "report.json", "map.png", "path.ply"})
    EXPECT_TRUE(std::filesystem::exists(o + "/" + f)) << f;
  std::ifstream in(o + "/report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_TRUE(report["solved"].get<bool>());
  EXPECT_TRUE(report["exact"].get<bool>());
  EXPECT_TRUE(report["path_valid"].get<bool>());  // the space's check(), with the obstacles found
  EXPECT_TRUE(report["goal_region"].is_null());    // examined only without an exact path
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  for (const char* key : {"path_length", "path_cost", "planning_time_s", "time_to_first_solution_s", "iterations",
                          "tree_size", "obstacles_found", "pruned_nodes"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_GE(report["path_cost"].get<double>(), report["path_length"].get<double>() * 0.999);
  EXPECT_EQ(report["plane_radius"].get<double>(), EstimatorParameters{}.surf.radius);  // the scene sets none
  ASSERT_GE(report["path"].size(), 2u);
  EXPECT_TRUE(report["path"][0].contains("tau"));
  EXPECT_NE(r.out.find("| PERRTstar | yes | yes |"), std::string::npos) << r.out;
}

// A run that ends without an exact path says what the goal region tells of why: here it is
// open (flat grass) and out of reach (steps of 2 mm cannot cover the 11 m in 0.1 s).
TEST_F(PerrtPlan, ARunWithoutAnExactPathReportsTheGoalRegion) {
  const std::string o = out("short");
  const auto r = perrt("plan " + cfg() + " --quiet --set planner.range=0.002 --set planner.time_limit=0.1" +
                       " --set 'output.dir=" + o + "'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("perrt plan: no exact path to the goal within 0.1 s; the goal passes the checks; 136 of the "
                       "136 points tried within the goal threshold (0.3 m) pass, but the planner reached none of them"),
            std::string::npos)
      << r.err;
  std::ifstream in(o + "/report.json");
  const auto report = nlohmann::json::parse(in);
  EXPECT_FALSE(report["exact"].get<bool>());
  ASSERT_TRUE(report["goal_region"].is_object()) << report.dump(1);
  EXPECT_EQ(report["goal_region"]["points"].get<int>(), 136);
  EXPECT_EQ(report["goal_region"]["passing"].get<int>(), 136);
  EXPECT_EQ(report["goal_region"]["goal_problem"].get<std::string>(), "");
}

TEST_F(PerrtPlan, BadProblemsAreClearErrors) {
  auto r = perrt("plan " + cfg() + " --quiet --set problem.start.x=500");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("start"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside the planning bounds"), std::string::npos) << r.err;
  r = perrt("plan " + cfg() + " --quiet --set planner.name=RRTsharp");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown planner 'RRTsharp'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("PERRTstar"), std::string::npos) << r.err;
  r = perrt("plan " + cfg() + " --quiet --set planner.rnage=0.5");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown parameter of planner 'PERRTstar'"), std::string::npos) << r.err;
  r = perrt("plan " + cfg() + " --quiet --set planner.time_limit=0");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("time_limit"), std::string::npos) << r.err;
  r = perrt("plan /nonexistent/plan.cfg");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("/nonexistent/plan.cfg"), std::string::npos) << r.err;
}

TEST_F(PerrtPlan, RunsEveryBaselineByName) {
  for (const char* name : {"PFRRTstar", "ProRRTstar", "PrevMapRRTstar", "RRTstar"}) {
    const std::string o = out(std::string("plan_") + name);
    const auto r = perrt("plan " + cfg() + " --quiet --set planner.name=" + name +
                         " --set planner.time_limit=1.5 --set 'output.dir=" + o + "'");
    EXPECT_TRUE(std::filesystem::exists(o + "/report.json")) << name << ": " << r.err;
    EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 1) << name << " exit " << r.exit_code << ": " << r.err;
  }
}

// The robot stands beside a tree, its padded body over the trunk at some headings: the
// start fails the state check. With problem.start_escape (default 0.3 m) perrt plans from
// the nearest point that passes and the path begins with the move there; with 0 the start
// is an error that names the check. As a goal with a 5 cm threshold the point is an error
// too. A garden scene: its trees, 0.2 m from each trunk, until
// one gives that start (the scene is seeded; generator changes may pick another tree).
TEST(PerrtPlanStartEscape, AStartBesideATreeIsLeftByTheNearestPointThatPasses) {
  test::TempDir dir;
  const auto g = perrt("scene --preset garden --seed 1 --size 12 12 --resolution 0.05 --out '" + dir.path("g") + "'");
  ASSERT_EQ(g.exit_code, 0) << g.err;
  std::ifstream obstacles_file(dir.path("g/obstacles.json"));
  const auto obstacles = nlohmann::json::parse(obstacles_file)["obstacles"];
  const std::string cfg = "'" + dir.path("g/scene.cfg") + "'";
  std::string start;
  double x = 0.0, y = 0.0;
  for (const auto& o : obstacles) {
    if (o["kind"] != "tree") continue;
    x = o["x"].get<double>() + o["radius"].get<double>() + 0.2;
    y = o["y"].get<double>();
    start = " --set problem.start.x=" + std::to_string(x) + " --set problem.start.y=" + std::to_string(y);
    const auto r = perrt("plan " + cfg + start + " --quiet --set problem.start_escape=0 --set 'output.dir=" +
                         dir.path("no") + "'");
    if (r.err.find("fails the state check") == std::string::npos) continue;
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_NE(r.err.find("the start ("), std::string::npos) << r.err;
    break;
  }
  ASSERT_FALSE(start.empty()) << "no tree in the scene";
  // The same point as a goal: a path may end anywhere within the threshold, at one heading,
  // so it is an error only when no point within it passes at any heading (5 cm there, 0.2 m
  // from the trunk; 0.3 m reaches past).
  const std::string goal = " --set problem.goal.x=" + std::to_string(x) + " --set problem.goal.y=" + std::to_string(y);
  const auto closed = perrt("plan " + cfg + goal + " --quiet --set problem.threshold=0.05 --set 'output.dir=" +
                            dir.path("closed") + "'");
  EXPECT_EQ(closed.exit_code, 1);
  EXPECT_NE(closed.err.find("the goal ("), std::string::npos) << closed.err;
  EXPECT_NE(closed.err.find(") fails the state check (the robot body meets a rigid map point at every heading), and "
                            "no point tried within the goal threshold (0.05 m) of it passes the checks"),
            std::string::npos)
      << closed.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("closed")));
  const std::string o = dir.path("escape");
  const auto r = perrt("plan " + cfg + start + " --quiet --set planner.time_limit=1 --set 'output.dir=" + o + "'");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("perrt plan: the start fails the state check"), std::string::npos) << r.out;
  std::ifstream report_file(o + "/report.json");
  const auto report = nlohmann::json::parse(report_file);
  const auto& escape = report["start_escape"];
  ASSERT_TRUE(escape.is_object()) << report.dump(1);
  EXPECT_DOUBLE_EQ(escape["from"]["x"].get<double>(), std::stod(std::to_string(x)));
  EXPECT_GT(escape["distance"].get<double>(), 0.0);
  EXPECT_LE(escape["distance"].get<double>(), 0.3 + 1e-9);
  EXPECT_TRUE(report["path_valid"].get<bool>());  // the planner's path, from the escape point
  const auto& path = report["path"];
  ASSERT_GE(path.size(), 3u);  // the start, the escape point, ...
  EXPECT_DOUBLE_EQ(path[0]["x"].get<double>(), escape["from"]["x"].get<double>());
  EXPECT_DOUBLE_EQ(path[0]["y"].get<double>(), escape["from"]["y"].get<double>());
  EXPECT_DOUBLE_EQ(path[1]["x"].get<double>(), escape["to"]["x"].get<double>());
  EXPECT_DOUBLE_EQ(path[1]["y"].get<double>(), escape["to"]["y"].get<double>());
}

// `perrt benchmark` gives one configuration to several planners: each gets the [planner]
// keys it declares (path_bias is PE-RRT*'s, RRTstar has none), and a key that none of
// them declares is a typo that stops the benchmark before any run.
TEST_F(PerrtPlan, BenchmarkGivesEachPlannerTheParametersItDeclares) {
  const std::string o = out("bench_keys");
  const std::string common = "benchmark " + cfg() +
                             " --set 'benchmark.planners=PERRTstar RRTstar' --set benchmark.run_count=1"
                             " --set benchmark.time_limit=0.2 --set 'benchmark.output=" + o + "/bench.log'";
  auto r = perrt(common + " --set planner.path_bias=0");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("RRTstar has no parameter 'path_bias' (--set); it runs without it"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("cannot run"), std::string::npos) << r.err;
  EXPECT_TRUE(std::filesystem::exists(o + "/bench.PERRTstar.log"));
  EXPECT_TRUE(std::filesystem::exists(o + "/bench.RRTstar.log"));

  r = perrt(common + " --set planner.path_bais=0 --set 'benchmark.output=" + o + "/typo/bench.log'");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("planner.path_bais = '0': no planner of the benchmark declares it (PERRTstar, RRTstar)"),
            std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(o + "/typo/bench.PERRTstar.log"));  // stopped before any run
}

}  // namespace
}  // namespace pe_rrtstar
