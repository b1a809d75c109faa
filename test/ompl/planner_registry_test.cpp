#include "pe_rrtstar/ompl/planner_registry.h"

#include "analytic_terrain.h"
#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

namespace pe_rrtstar {
namespace {

using ompl_layer::PlannerRegistry;

const std::string kPlugin = PE_RRTSTAR_TEST_PLUGIN;          // the built plugin
const std::string kNotAPlugin = PE_RRTSTAR_TEST_NOT_A_PLUGIN;  // a shared library without the symbol

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(PlannerRegistry, LoadsThePluginAndListsItsPlanners) {
  PlannerRegistry registry;
  registry.loadLibrary(kPlugin);
  ASSERT_EQ(registry.plugins().size(), 1u);
  EXPECT_EQ(registry.plugins()[0].info.name, "pe_rrtstar_planners");
  const auto names = registry.plannerNames();
  for (const char* n : {"PERRTstar", "PFRRTstar", "ProRRTstar", "PrevMapRRTstar", "RRTstar", "InformedRRTstar", "BITstar"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(PlannerRegistry, AllocatesByNameAndNamesTheKnownOnesOtherwise) {
  PlannerRegistry registry;
  registry.loadLibrary(kPlugin);
  auto terrain = std::make_shared<test::AnalyticTerrain>();
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  ompl_layer::installTerrainChecking(si, terrain);
  ompl_layer::PlannerContext ctx;
  ctx.estimator = terrain;
  const auto planner = registry.allocate("PERRTstar", si, ctx);
  ASSERT_NE(planner, nullptr);
  EXPECT_EQ(planner->getName(), "PERRTstar");
  const std::string error = errorOf([&] { registry.allocate("RRTsharp", si, ctx); });
  EXPECT_NE(error.find("unknown planner 'RRTsharp'"), std::string::npos) << error;
  EXPECT_NE(error.find("PERRTstar"), std::string::npos) << error;
}

TEST(PlannerRegistry, PlannersOutliveTheRegistry) {
  ompl::base::PlannerPtr planner;
  auto terrain = std::make_shared<test::AnalyticTerrain>();
  auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  ompl_layer::installTerrainChecking(si, terrain);
  {
    PlannerRegistry registry;
    registry.loadLibrary(kPlugin);
    ompl_layer::PlannerContext ctx;
    ctx.estimator = terrain;
    planner = registry.allocate("RRTstar", si, ctx);
  }
  EXPECT_EQ(planner->getName(), "RRTstar");
}

TEST(PlannerRegistry, BadPluginPathsAreClearErrors) {
  PlannerRegistry registry;
  std::string e = errorOf([&] { registry.loadLibrary("/nonexistent/libplugin.so"); });
  EXPECT_NE(e.find("no such file"), std::string::npos) << e;
  e = errorOf([&] { registry.loadLibrary(kNotAPlugin); });
  EXPECT_NE(e.find("not a pe_rrtstar planner plugin"), std::string::npos) << e;
  e = errorOf([&] { registry.loadSearchPath({"/nonexistent/plugin-dir"}); });
  EXPECT_NE(e.find("/nonexistent/plugin-dir"), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  // A regular file (the plugin itself) where a directory is expected.
  e = errorOf([&] { registry.loadSearchPath({kPlugin}); });
  EXPECT_NE(e.find("'" + kPlugin + "' is not a directory"), std::string::npos) << e;
  e = errorOf([&] { registry.loadLibrary(std::string(PE_RRTSTAR_SHARED_DATA_DIR) + "/isprs/SOURCE.md"); });
  if (std::filesystem::exists(std::string(PE_RRTSTAR_SHARED_DATA_DIR) + "/isprs/SOURCE.md")) {
    EXPECT_NE(e.find("not a loadable shared library"), std::string::npos) << e;
  }
}

TEST(PlannerRegistry, RefusesTheSamePlannerNameTwice) {
  PlannerRegistry registry;
  registry.loadLibrary(kPlugin);
  const std::string e = errorOf([&] { registry.loadLibrary(kPlugin); });
  EXPECT_NE(e.find("already provided"), std::string::npos) << e;
}

TEST(PlannerRegistry, SearchPathLoadsTheDirectoryOfThePlugin) {
  PlannerRegistry registry;
  const std::string dir = std::filesystem::path(kPlugin).parent_path().string();
  EXPECT_GE(registry.loadSearchPath({dir}), 1u);
  EXPECT_FALSE(registry.plannerNames().empty());
}

}  // namespace
}  // namespace pe_rrtstar
