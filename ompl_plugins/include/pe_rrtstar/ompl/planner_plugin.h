#pragma once
/// \file
/// The interface between a planner plugin (a shared library) and the registry that loads it.
///
/// A plugin exports one function under the name kPlannerPluginSymbol with
///   BOOST_DLL_ALIAS(my_namespace::describePlugin, pe_rrtstar_planner_plugin)
/// where describePlugin has the signature PlannerPluginInfo(). Plugin and host must be
/// built against the same pe_rrtstar and OMPL (the types cross the library boundary).

#include "pe_rrtstar/ompl/planner_factory.h"

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <string>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// The exported symbol's name.
inline constexpr const char* kPlannerPluginSymbol = "pe_rrtstar_planner_plugin";

/// One planner a plugin provides.
struct PlannerPluginEntry {
  std::string name;         ///< As allocated by name, e.g. "PERRTstar".
  std::string description;  ///< One line.
};

/// What a plugin provides: its name and version, its planners, and how to allocate them.
struct PlannerPluginInfo {
  std::string name;
  std::string version;
  std::vector<PlannerPluginEntry> planners;
  /// Allocates one of `planners` by name on `si`.
  std::function<ompl::base::PlannerPtr(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                       const PlannerContext& context)>
      allocate;
};

/// The signature of the exported function.
using PlannerPluginFunction = PlannerPluginInfo();

}  // namespace pe_rrtstar::ompl_layer
