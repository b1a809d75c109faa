#include "run_command.h"
#include "test_clouds.h"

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
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  for (const char* key : {"path_length", "path_cost", "planning_time_s", "time_to_first_solution_s", "iterations",
                          "tree_size", "obstacles_found", "pruned_nodes"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_GE(report["path_cost"].get<double>(), report["path_length"].get<double>() * 0.999);
  ASSERT_GE(report["path"].size(), 2u);
  EXPECT_TRUE(report["path"][0].contains("tau"));
  EXPECT_NE(r.out.find("| PERRTstar | yes | yes |"), std::string::npos) << r.out;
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
