// perrt plan on bad inputs (docs/reliability.md): every case exits with 1, names the
// problem on stderr and writes no output. The parsers' own tests cover the details of each
// message; this suite checks what the user of the program sees, end to end. Cases already
// covered by perrt_plan_test (start outside the bounds, unknown planner or parameter,
// time limit 0, missing configuration) are not repeated.

#include "run_command.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

const std::string kPerrt = PERRT_EXECUTABLE;

test::CommandResult perrt(const std::string& args) { return test::runCommand("'" + kPerrt + "' " + args); }

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The first `n` lines of a text.
std::string firstLines(const std::string& text, int n) {
  std::size_t pos = 0;
  for (int i = 0; i < n && pos != std::string::npos; ++i) pos = text.find('\n', pos + 1);
  return pos == std::string::npos ? text : text.substr(0, pos + 1);
}

const char* kPcdHeader3 =
    "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\nPOINTS 3\nDATA ascii\n";

class BadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    const auto r = perrt("scene --preset flat_grass --seed 2 --size 8 8 --resolution 0.05 --out '" +
                         dir_->path("scene") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string path(const std::string& name) { return dir_->path(name); }
  static std::string tum() { return readAll(path("scene/trajectory.tum")); }

  // Runs `perrt plan` on the scene with the overrides and checks the failure: exit 1, every
  // `expected` piece in stderr, no output directory.
  static void expectFailure(const std::string& sets, const std::vector<std::string>& expected) {
    static int run = 0;
    const std::string out = path("out" + std::to_string(++run));
    const auto r = perrt("plan '" + path("scene/scene.cfg") + "' --quiet --set planner.time_limit=0.3 " + sets +
                         " --set 'output.dir=" + out + "'");
    EXPECT_EQ(r.exit_code, 1) << sets << "\n" << r.out << r.err;
    for (const auto& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << sets << ": want '" << e << "' in\n" << r.err;
    EXPECT_EQ(r.err.find("AddressSanitizer"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("runtime error"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << sets << ": output written on failure";
  }
  static std::unique_ptr<test::TempDir> dir_;
};
std::unique_ptr<test::TempDir> BadInput::dir_;

TEST_F(BadInput, TruncatedAndCorruptPcd) {
  const std::string map = readAll(path("scene/map.pcd"));
  test::writeText(path("truncated.pcd"), map.substr(0, map.size() / 2));
  expectFailure("--set 'problem.map=" + path("truncated.pcd") + "'", {"truncated.pcd", "truncated"});
  test::writeText(path("garbage.pcd"), std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16) + std::string(2000, '\xff'));
  expectFailure("--set 'problem.map=" + path("garbage.pcd") + "'", {"garbage.pcd", "not a valid PCD file"});
}

TEST_F(BadInput, TruncatedAndCorruptPly) {
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n";
  test::writeText(path("truncated.ply"), ply + std::string(100, '\0'));
  expectFailure("--set 'problem.map=" + path("truncated.ply") + "'", {"truncated.ply", "truncated"});
  test::writeText(path("corrupt.ply"), "ply\nformat ascii 1.0\nelement vertex 1\nproperty flaot x\nend_header\n1\n");
  expectFailure("--set 'problem.map=" + path("corrupt.ply") + "'", {"corrupt.ply", "unknown type 'flaot'"});
}

TEST_F(BadInput, CloudsWithoutAUsablePoint) {
  test::writeText(path("nan.pcd"), std::string(kPcdHeader3) + "nan nan nan\nnan 1 2\n1 nan 2\n");
  expectFailure("--set 'problem.map=" + path("nan.pcd") + "'", {"nan.pcd", "no finite point", "3 non-finite"});
  std::string empty = kPcdHeader3;
  empty.replace(empty.find("WIDTH 3"), 7, "WIDTH 0").replace(empty.find("POINTS 3"), 8, "POINTS 0");
  test::writeText(path("empty.pcd"), empty);
  expectFailure("--set 'problem.map=" + path("empty.pcd") + "'", {"empty.pcd", "no finite point"});
  test::writeText(path("huge.pcd"), std::string(kPcdHeader3) + "1e38 0 0\n-1e38 1 2\n1 1 2\n");
  expectFailure("--set 'problem.map=" + path("huge.pcd") + "'", {"huge.pcd", "corrupt coordinates"});
}

// A map of one return per 0.2 m cell and the default 0.15 m plane radius: perrt warns with
// the typical count and a radius that would do, and the start's error says how few points
// its fit found.
TEST_F(BadInput, AMapTooSparseForThePlaneRadius) {
  const auto r = perrt("scene --preset flat_grass --seed 2 --size 8 8 --resolution 0.2 --out '" + path("sparse") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expectFailure("--set 'problem.map=" + path("sparse/map.pcd") + "' --set estimator.map_resolution=0.2",
                {"perrt plan: warning: map '", "sparse/map.pcd': its median density is ",
                 "a Surf-Plane radius of 0.15 m typically holds ", "fewer than min_points = 10",
                 "m or more typically holds 10 ([estimator] plane_radius)", "has no surface in the map (only ",
                 "map points within the plane radius, not counting any canopy: fewer than the fit's min_points)"});
}

// The scene's 5 cm map with the library's default map_resolution, 2 cm: the step test would
// read its grass as rigid.
TEST_F(BadInput, AMapResolutionFinerThanTheMap) {
  expectFailure("--set estimator.map_resolution=0.02",
                {"map_resolution 0.020000 m is finer than the map's point spacing", "[estimator] map_resolution",
                 "[robot] step_height to h_crit or more"});
}

TEST_F(BadInput, MissingMapOfASceneConfigurationWritesNothingElsewhere) {
  fs::create_directories(path("elsewhere"));
  expectFailure("--set 'problem.map=" + path("elsewhere/missing.pcd") + "'", {"missing.pcd", "no such file"});
  EXPECT_TRUE(fs::is_empty(path("elsewhere")));
}

TEST_F(BadInput, BadTrajectories) {
  const std::string head = firstLines(tum(), 20);
  struct Case {
    const char* name;
    std::string text;
    std::vector<std::string> expected;
  };
  std::vector<Case> cases = {
      {"seven.tum", head + "9 1 2 3 0 0 0\n", {"seven.tum' line 21", "expected 8 fields", "found 7"}},
      {"word.tum", head + "9 1 2 zwei 0 0 0 1\n", {"line 21", "(tz) is not a number: 'zwei'"}},
      {"one.tum", firstLines(tum(), 2), {"one.tum", "1 poses, at least 2 needed"}},
      {"norm.tum", head + "9 1 2 3 0 0 0 2\n", {"line 21", "norm 2"}},
      {"nan.tum", head + "9 nan 2 3 0 0 0 1\n", {"line 21", "(tx) is not finite"}},
      {"dup.tum", head + "1.8 1 2 3 0 0 0 1\n", {"line 21", "repeats", "strictly increase"}},
      {"back.tum", head + "0.5 1 2 3 0 0 0 1\n", {"line 21", "is before", "strictly increase"}},
  };
  // Every pose at the first pose's spot: proprioception has a single training location.
  std::istringstream lines(tum());
  std::string one_spot;
  for (std::string line; std::getline(lines, line);) {
    std::istringstream f(line);
    std::string t;
    f >> t;
    one_spot += line.empty() || line[0] == '#' ? line + "\n" : t + " 1.5 1.5 0.15 0 0 0 1\n";
  }
  cases.push_back({"spot.tum", one_spot, {"poses of the trajectory are at (1.5, 1.5)", "never drove"}});
  for (const auto& c : cases) {
    test::writeText(path(c.name), c.text);
    expectFailure("--set 'problem.trajectory=" + path(c.name) + "'", c.expected);
  }
}

TEST_F(BadInput, GoalOutsideTheMapAndNonFiniteStart) {
  expectFailure("--set problem.goal.y=-50", {"the goal", "outside the planning bounds"});
  expectFailure("--set problem.start.x=nan", {"problem.start.x", "not a finite number"});
}

TEST_F(BadInput, NonPositiveRadiiAndSizes) {
  expectFailure("--set estimator.plane_radius=0", {"radius", "> 0"});
  expectFailure("--set estimator.plane_radius=-1", {"radius", "> 0"});
  expectFailure("--set problem.threshold=0", {"problem.threshold", "must be > 0"});
  expectFailure("--set problem.threshold=-0.3", {"problem.threshold", "must be > 0"});
  expectFailure("--set robot.length=0", {"robot.length", "must be > 0"});
  expectFailure("--set robot.width=-1", {"robot.width", "must be > 0"});
  expectFailure("--set robot.padding=-0.1", {"robot.padding", "must be >= 0"});
  expectFailure("--set robot.flank_reach=-0.2", {"robot.flank_reach", "must be >= 0"});
  expectFailure("--set robot.step_height=-0.15", {"robot.step_height", "must be > 0"});
  expectFailure("--set robot.solid_height=-1", {"robot.solid_height", "must be >= 0"});
  expectFailure("--set robot.flank_height=0.3", {"robot.flank_height = '0.3'", "must be below the estimator's h_crit (0.3 m)"});
}

TEST_F(BadInput, AlphasNotSummingToOne) {
  expectFailure("--set estimator.alpha_slope=0.9", {"alpha_slope + alpha_uncertainty + alpha_height", "sum to 1"});
}

TEST_F(BadInput, UnknownSectionAndEstimatorParameter) {
  expectFailure("--set extra.key=1", {"unknown section [extra]"});
  expectFailure("--set estimator.radius=0.5", {"unknown estimator parameter 'radius'", "plane_radius"});
}

TEST_F(BadInput, PluginPathsThatHoldNoPlugin) {
  expectFailure("--set planner.plugin_path=/nope", {"plugin directory '/nope' does not exist"});
  expectFailure("--set 'planner.plugin_path=" + kPerrt + "'", {"is not a directory"});
  fs::create_directories(path("textso"));
  test::writeText(path("textso/libfake.so"), "not a library\n");
  expectFailure("--set 'planner.plugin_path=" + path("textso") + "'", {"libfake.so", "not a loadable shared library"});
  // A real shared library without the plugin symbol: the core library itself.
  const fs::path core = fs::path(kPerrt).parent_path() / ".." / "lib" / "libpe_rrtstar_core.so";
  ASSERT_TRUE(fs::exists(core)) << core;
  fs::create_directories(path("notplugin"));
  fs::copy_file(core, path("notplugin/libnot_a_plugin.so"), fs::copy_options::overwrite_existing);
  expectFailure("--set 'planner.plugin_path=" + path("notplugin") + "'",
                {"libnot_a_plugin.so", "not a pe_rrtstar planner plugin"});
}

// Issue 8: OMPL's own setters take any value; PE-RRT*'s reject these, naming the entry.
TEST_F(BadInput, PlannerParametersOutOfRange) {
  expectFailure("--set planner.goal_bias=2", {"planner.goal_bias = '2'", "PERRTstar: goal_bias must be in [0, 1]"});
  expectFailure("--set planner.rewire_factor=-1", {"planner.rewire_factor = '-1'", "rewire_factor must be"});
  expectFailure("--set planner.range=-3", {"planner.range = '-3'", "range must be 0 (automatic)"});
  expectFailure("--set planner.range=nan", {"planner.range = 'nan'", "not a value planner 'PERRTstar' reads"});
  expectFailure("--set planner.inflation_radius=-1", {"planner.inflation_radius = '-1'", "inflation_radius must be"});
  expectFailure("--set planner.name=PFRRTstar --set planner.goal_bias=-0.1", {"PFRRTstar: goal_bias must be"});
  // OMPL itself would read any of these as true.
  for (const char* value : {"2", "yes", "flase", "True"})
    expectFailure(std::string("--set planner.prefetch_estimates=") + value,
                  {std::string("planner.prefetch_estimates = '") + value + "'", "not a boolean (true, false, 1 or 0)"});
  expectFailure("--set planner.informed_sampling=on", {"planner.informed_sampling = 'on'", "not a boolean"});
}

TEST_F(BadInput, NonPositiveOrNonFiniteTimeLimit) {
  expectFailure("--set planner.time_limit=-1", {"planner.time_limit", "must be > 0"});
  expectFailure("--set planner.time_limit=nan", {"planner.time_limit", "not a finite number"});
}

// An output directory that cannot be made is reported before the map is loaded, not after
// planning: no "planning" line, nothing written.
TEST_F(BadInput, OutputDirectoryThatCannotBeMadeFailsBeforePlanning) {
  const std::string file = path("scene/map.pcd");
  for (const std::string& out : {file, file + "/run"}) {
    const auto r = perrt("plan '" + path("scene/scene.cfg") + "' --set planner.time_limit=0.3 --set 'output.dir=" +
                         out + "'");
    EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
    EXPECT_NE(r.err.find("output.dir '" + out + "'"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("map.pcd' exists and is not a directory"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("perrt plan: PERRTstar"), std::string::npos) << r.out;
    EXPECT_TRUE(fs::is_regular_file(file));
  }
}

}  // namespace
}  // namespace pe_rrtstar
