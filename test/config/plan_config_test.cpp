#include "pe_rrtstar/config/plan_config.h"

#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

namespace pe_rrtstar {
namespace {

const char* kConfig =
    "[problem]\nmap = scene/map.pcd\ntrajectory = /abs/trajectory.tum\nstart.x = 1\nstart.y = -2.5\n"
    "goal.x = 10\ngoal.y = 3\nthreshold = 0.5\n"
    "[planner]\nname = PFRRTstar\ntime_limit = 2\nseed = 7\nrange = 0.8\ninflation_radius = 0.3\n"
    "[estimator]\nbase_height = 0.2\nh_crit = 0.25\n"
    "[robot]\nlength = 0.8\n"
    "[benchmark]\nplanners = PERRTstar RRTstar\nrun_count = 3\nseeds = 4 5 6\noutput = out/bench.log\n"
    "[output]\ndir = results\n"
    "[scene]\npreset = hillside\n";

std::string errorOf(const std::string& path, const std::vector<std::string>& overrides = {}) {
  try {
    PlanConfig::read(path, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlanConfig, ReadsEverySectionAndResolvesPaths) {
  test::TempDir dir;
  const std::string path = dir.path("plan.cfg");
  test::writeText(path, kConfig);
  const PlanConfig c = PlanConfig::read(path);
  EXPECT_EQ(c.problem.map, dir.path("scene/map.pcd"));
  EXPECT_EQ(c.problem.trajectory, "/abs/trajectory.tum");
  EXPECT_EQ(c.problem.start, Eigen::Vector2d(1.0, -2.5));
  EXPECT_DOUBLE_EQ(c.problem.threshold, 0.5);
  EXPECT_FALSE(c.problem.terrain_lattice);  // the default
  EXPECT_FALSE(c.problem.bounds_low.has_value());
  EXPECT_EQ(c.planner.name, "PFRRTstar");
  EXPECT_DOUBLE_EQ(c.planner.time_limit, 2.0);
  EXPECT_EQ(c.planner.seed, 7u);
  ASSERT_EQ(c.planner.parameters.size(), 2u);
  EXPECT_EQ(c.planner.parameters[0].key, "range");
  EXPECT_EQ(c.planner.parameters[0].origin, path + ":13");
  EXPECT_DOUBLE_EQ(c.estimator.base_height, 0.2);
  EXPECT_DOUBLE_EQ(c.estimator.traversability.h_crit, 0.25);
  EXPECT_DOUBLE_EQ(c.robot.length, 0.8);
  EXPECT_EQ(c.benchmark.planners, (std::vector<std::string>{"PERRTstar", "RRTstar"}));
  EXPECT_EQ(c.benchmark.seeds, (std::vector<std::uint64_t>{4, 5, 6}));
  EXPECT_EQ(c.benchmark.output, dir.path("out/bench.log"));
  EXPECT_EQ(c.output_dir, dir.path("results"));
}

TEST(PlanConfig, OverridesFromTheCommandLine) {
  test::TempDir dir;
  const std::string path = dir.path("plan.cfg");
  test::writeText(path, kConfig);
  const PlanConfig c =
      PlanConfig::read(path, {"estimator.base_height=0.3", "problem.goal.x=-4", "robot.padding=0"});
  EXPECT_DOUBLE_EQ(c.estimator.base_height, 0.3);
  EXPECT_DOUBLE_EQ(c.robot.padding, 0.0);
  EXPECT_DOUBLE_EQ(c.problem.goal.x(), -4.0);
  EXPECT_NE(errorOf(path, {"estimator.base_hieght=0.3"}).find("--set"), std::string::npos);
  EXPECT_FALSE(PlanConfig::read(path, {"problem.terrain_lattice=false"}).problem.terrain_lattice);
  EXPECT_TRUE(PlanConfig::read(path, {"problem.terrain_lattice=1"}).problem.terrain_lattice);
  const std::string bad = errorOf(path, {"problem.terrain_lattice=yes"});
  EXPECT_NE(bad.find("terrain_lattice"), std::string::npos) << bad;
  EXPECT_NE(bad.find("not a boolean (true, false, 1 or 0)"), std::string::npos) << bad;
  EXPECT_TRUE(PlanConfig::read(path, {}).robot.rise_across);
  EXPECT_FALSE(PlanConfig::read(path, {"robot.rise_across=false"}).robot.rise_across);
  EXPECT_NE(errorOf(path, {"robot.rise_across=2"}).find("rise_across"), std::string::npos);
  EXPECT_DOUBLE_EQ(PlanConfig::read(path, {}).robot.flank_reach, 0.2);
  EXPECT_DOUBLE_EQ(PlanConfig::read(path, {"robot.flank_reach=0"}).robot.flank_reach, 0.0);
  EXPECT_DOUBLE_EQ(PlanConfig::read(path, {"robot.flank_height=0.08"}).robot.flank_height, 0.08);
  EXPECT_DOUBLE_EQ(PlanConfig::read(path, {}).robot.step_height, 0.15);
  EXPECT_DOUBLE_EQ(PlanConfig::read(path, {"robot.step_height=0.3"}).robot.step_height, 0.3);
  EXPECT_FALSE(PlanConfig::read(path, {}).robot.solid_height);
  EXPECT_EQ(PlanConfig::read(path, {"robot.solid_height=0"}).robot.solid_height, 0.0);
  for (const char* kv : {"robot.solid_height=-1", "robot.solid_height=nan"}) {
    const std::string e = errorOf(path, {kv});
    EXPECT_NE(e.find("solid_height"), std::string::npos) << kv << ": " << e;
  }
  for (const char* kv : {"robot.step_height=0", "robot.step_height=nan"}) {
    const std::string e = errorOf(path, {kv});
    EXPECT_NE(e.find("step_height"), std::string::npos) << kv << ": " << e;
  }
  for (const char* kv : {"robot.flank_reach=-0.1", "robot.flank_reach=nan", "robot.flank_height=-1"}) {
    const std::string e = errorOf(path, {kv});
    EXPECT_NE(e.find(std::string(kv).substr(6, 11)), std::string::npos) << kv << ": " << e;
  }
  // The start's two moves: default, both ends of the range, and out of it.
  struct Move {
    const char* key;
    double ProblemConfig::*field;
    double fallback, top;
    const char* over;
  };
  for (const Move& m : {Move{"start_escape", &ProblemConfig::start_escape, 0.3, 1.0, "1.5"},
                        Move{"start_retrace", &ProblemConfig::start_retrace, 2.0, 10.0, "12"}}) {
    const std::string set = std::string("problem.") + m.key + "=";
    EXPECT_DOUBLE_EQ(PlanConfig::read(path, {}).problem.*m.field, m.fallback) << m.key;
    EXPECT_DOUBLE_EQ(PlanConfig::read(path, {set + "0"}).problem.*m.field, 0.0) << m.key;
    EXPECT_DOUBLE_EQ(PlanConfig::read(path, {set + std::to_string(m.top)}).problem.*m.field, m.top) << m.key;
    for (const char* v : {"-0.1", m.over, "nan"}) {
      const std::string e = errorOf(path, {set + v});
      EXPECT_NE(e.find(m.key), std::string::npos) << set << v << ": " << e;
    }
  }
}

TEST(PlanConfig, UnknownSectionsKeysAndBadValuesNameFileLineAndKey) {
  test::TempDir dir;
  const std::string path = dir.path("bad.cfg");
  auto with = [&](const std::string& extra) {
    test::writeText(path, std::string(kConfig) + extra);
    return errorOf(path);
  };
  std::string e = with("[planer]\nname = X\n");
  EXPECT_NE(e.find(path + ":30"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown section [planer]"), std::string::npos) << e;
  e = with("[robot]\nwheels = 4\n");
  EXPECT_NE(e.find(path + ":29"), std::string::npos) << "a repeated section is a syntax error: " << e;
  const std::string minimal = "[problem]\nmap = m.pcd\ntrajectory = t.tum\nstart.x = 1\nstart.y = 1\ngoal.x = 2\ngoal.y = 2\n";
  test::writeText(path, minimal + "[robot]\nwheels = 4\n");
  e = errorOf(path);
  EXPECT_NE(e.find(path + ":9: robot.wheels = '4': unknown key"), std::string::npos) << e;
  test::writeText(path, "[problem]\nmap = m.pcd\ntrajectory = t.tum\nstart.x = one\n");
  e = errorOf(path);
  EXPECT_NE(e.find(path + ":4: problem.start.x = 'one'"), std::string::npos) << e;
  test::writeText(path, "[problem]\nmap = m.pcd\ntrajectory = t.tum\nstart.x = 1\nstart.y = 1\ngoal.x = 2\n");
  EXPECT_NE(errorOf(path).find("missing required key problem.goal.y"), std::string::npos);
  test::writeText(path, minimal + "[estimator]\nalpha_slope = 0.9\n");
  EXPECT_NE(errorOf(path).find("sum to 1"), std::string::npos);
  test::writeText(path, minimal + "[estimator]\nplane_radius = -1\n");
  EXPECT_NE(errorOf(path).find("'radius'"), std::string::npos) << errorOf(path);
  test::writeText(path, minimal + "[planner]\ntime_limit = 0\n");
  EXPECT_NE(errorOf(path).find(":9: planner.time_limit = '0': must be > 0"), std::string::npos) << errorOf(path);
  // flank_height against the estimator's h_crit, at the entry that makes them cross.
  test::writeText(path, minimal + "[robot]\nflank_height = 0.3\n");
  e = errorOf(path);
  EXPECT_NE(e.find(path + ":9: robot.flank_height = '0.3': must be below the estimator's h_crit (0.3 m)"),
            std::string::npos) << e;
  test::writeText(path, minimal + "[estimator]\nh_crit = 0.2\n[robot]\nflank_height = 0.25\n");
  e = errorOf(path);
  EXPECT_NE(e.find(path + ":11: robot.flank_height = '0.25': must be below the estimator's h_crit (0.2 m)"),
            std::string::npos) << e;
  test::writeText(path, minimal + "[estimator]\nh_crit = 0.05\n");
  e = errorOf(path);
  EXPECT_NE(e.find(path + ":9: estimator.h_crit = '0.05': must be above [robot] flank_height (0.05 m"),
            std::string::npos) << e;
  test::writeText(path, minimal + "[estimator]\nh_crit = 0.2\n[robot]\nflank_height = 0.19\n");
  EXPECT_DOUBLE_EQ(PlanConfig::read(path).robot.flank_height, 0.19);
  test::writeText(path, minimal + "bounds.low.x = 0\n");
  EXPECT_NE(errorOf(path).find("all four"), std::string::npos);
}

}  // namespace
}  // namespace pe_rrtstar
