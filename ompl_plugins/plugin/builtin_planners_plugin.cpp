// The project's own planner plugin: PE-RRT*, its baselines and OMPL's planners on the same
// checker and objective, registered by name for PlannerRegistry.

#include "pe_rrtstar/ompl/planner_factory.h"
#include "pe_rrtstar/ompl/planner_plugin.h"
#include "pe_rrtstar/version.h"

#include <boost/dll/alias.hpp>

namespace pe_rrtstar::ompl_layer {
namespace {

const char* describe(const std::string& name) {
  if (name == "PERRTstar") return "PE-RRT*: support-plane estimation, inflation pruning (Jian et al. 2023)";
  if (name == "PFRRTstar") return "PF-RRT*: the plane fitted on the cloud is the ground (Jian et al. 2022)";
  if (name == "ProRRTstar") return "RRT* on proprioception only (no map)";
  if (name == "PrevMapRRTstar") return "RRT* on a traversability grid built first with the same estimator";
  return "OMPL's planner on the same checker and objective";
}

PlannerPluginInfo describePlugin() {
  PlannerPluginInfo info;
  info.name = "pe_rrtstar_planners";
  info.version = PE_RRTSTAR_VERSION;
  for (const std::string& name : knownPlannerNames()) info.planners.push_back({name, describe(name)});
  info.allocate = [](const std::string& name, const ompl::base::SpaceInformationPtr& si, const PlannerContext& ctx) {
    return allocatePlanner(name, si, ctx);
  };
  return info;
}

}  // namespace
}  // namespace pe_rrtstar::ompl_layer

BOOST_DLL_ALIAS(pe_rrtstar::ompl_layer::describePlugin, pe_rrtstar_planner_plugin)
