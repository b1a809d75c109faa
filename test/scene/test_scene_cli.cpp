// The 'perrt scene' and 'perrt eval' subcommands, run as programs.

#include "run_command.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

const std::string kPerrt = PERRT_EXECUTABLE;

test::CommandResult perrt(const std::string& args) { return test::runCommand("'" + kPerrt + "' " + args); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

class sceneCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pe_rrtstar_test_scene_cli_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string scene(const std::string& name, int seed) const {
    const std::string out = (dir_ / name).string();
    const auto r = perrt("scene --preset garden --seed " + std::to_string(seed) + " --out '" + out +
                         "' --size 12 10 --resolution 0.05");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return out;
  }
  std::string writeCsv(const std::string& text) const {
    const std::string p = (dir_ / "path.csv").string();
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

TEST_F(sceneCli, SameSeedSameFilesDifferentSeedDifferentFiles) {
  const fs::path a = scene("a", 5), b = scene("b", 5), c = scene("c", 6);
  std::size_t files = 0;
  for (const auto& e : fs::recursive_directory_iterator(a)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), a);
    EXPECT_EQ(slurp(a / rel), slurp(b / rel)) << rel;
    ++files;
  }
  EXPECT_EQ(files, 10u);
  EXPECT_NE(slurp(a / "map.pcd"), slurp(c / "map.pcd"));
}

TEST_F(sceneCli, PrintsASummaryAndWritesTheConfiguredSize) {
  const std::string out = (dir_ / "s").string();
  const auto r = perrt("scene --preset garden --seed 2 --out '" + out + "' --size 12 10 --resolution 0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["preset"], "garden");
  EXPECT_GT(j["points"].get<double>(), 12 * 10 / (0.05 * 0.05) * 0.9);
  EXPECT_NE(slurp(fs::path(out) / "scene.cfg").find("bounds.high.x = 6\nbounds.high.y = 5\n"), std::string::npos);
}

TEST_F(sceneCli, EvalPrintsPathMetricsAndSupportErrors) {
  const fs::path s = scene("s", 3);
  // A path through the middle of the first obstacle collides.
  const auto obstacles = nlohmann::json::parse(slurp(s / "obstacles.json"))["obstacles"];
  ASSERT_FALSE(obstacles.empty());
  const double ox = obstacles[0]["x"], oy = obstacles[0]["y"];
  const std::string csv = writeCsv("x,y,z,roll,pitch\n" + std::to_string(ox - 1) + "," + std::to_string(oy) +
                                   ",0,0,0\n" + std::to_string(ox + 1) + "," + std::to_string(oy) + ",0,0,0\n");
  const auto r = perrt("eval --scene '" + s.string() + "' --path '" + csv + "' --robot-radius 0.3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["collision"].get<bool>());
  EXPECT_LT(j["min_clearance"].get<double>(), 0.0);
  EXPECT_NEAR(j["length_2d"].get<double>(), 2.0, 1e-6);
  EXPECT_GE(j["length_3d"].get<double>(), 2.0);
  for (const char* k : {"max_slope_deg", "mean_slope_deg", "max_vegetation", "vegetation_share"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_EQ(j["support_errors"]["z"]["count"], 2);
  EXPECT_TRUE(j["support_errors"].contains("pitch"));
}

TEST_F(sceneCli, ErrorsAreClearAndExitNonZero) {
  auto r = perrt("scene --preset forest --seed 1 --out '" + (dir_ / "f").string() + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("unknown scene preset 'forest'"), std::string::npos) << r.err;
  r = perrt("scene --preset garden --seed 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("out"), std::string::npos) << r.err;
  r = perrt("scene --preset garden --seed 1 --out x --size 10");
  EXPECT_EQ(r.exit_code, 2);
  const fs::path s = scene("s", 1);
  const std::string csv = writeCsv("x,y\n0,0\n1,oops\n");
  r = perrt("eval --scene '" + s.string() + "' --path '" + csv + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("path.csv' line 3"), std::string::npos) << r.err;
  r = perrt("eval --scene '" + (dir_ / "nope").string() + "' --path '" + csv + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("scene.cfg"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace pe_rrtstar
