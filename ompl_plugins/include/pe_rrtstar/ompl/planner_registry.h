#pragma once
/// \file
/// Loads planner plugins from a search path and allocates their planners by name.

#include "pe_rrtstar/ompl/planner_plugin.h"

#include <memory>
#include <string>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// A set of loaded planner plugins. Loading a plugin keeps its library open for as long as
/// the registry or any planner allocated from it lives (each planner holds a reference),
/// so no code is unloaded under a live planner. Planner names must be unique across
/// plugins. Not thread-safe for loading; allocate() may be called concurrently.
class PlannerRegistry {
 public:
  /// The directories searched by loadSearchPath(), in order: those in the environment
  /// variable PE_RRTSTAR_PLUGIN_PATH (':'-separated), then `configured` ones, then
  /// <directory of the running program>/../<libdir>/pe_rrtstar/plugins, which is where the
  /// build tree and an installed prefix keep the project's own plugin.
  static std::vector<std::string> searchPath(const std::vector<std::string>& configured = {});

  /// Loads every plugin (*.so) found in the directories of searchPath(configured); a
  /// directory in the environment or configuration that does not exist is an error, the
  /// program-relative default is skipped when absent. Returns the number loaded.
  /// \throws InputError as loadLibrary().
  std::size_t loadSearchPath(const std::vector<std::string>& configured = {});

  /// Loads one plugin library. \throws InputError if the file does not exist, is not a
  /// shared library, exports no kPlannerPluginSymbol, or provides a planner name that is
  /// already registered; the message names the file.
  void loadLibrary(const std::string& path);

  /// A planner by name. \throws InputError for an unknown name, listing the known ones.
  ompl::base::PlannerPtr allocate(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                  const PlannerContext& context) const;

  /// The loaded plugins, in load order.
  struct LoadedPlugin {
    std::string path;
    PlannerPluginInfo info;
  };
  const std::vector<LoadedPlugin>& plugins() const { return plugins_; }

  /// Every planner name, in load order.
  std::vector<std::string> plannerNames() const;

 private:
  struct Library;
  const LoadedPlugin* providerOf(const std::string& name, std::size_t* index = nullptr) const;

  // Declared first so it is destroyed last: plugins_ holds code (std::function) of them.
  std::vector<std::shared_ptr<Library>> libraries_;  // parallel to plugins_
  std::vector<LoadedPlugin> plugins_;
};

}  // namespace pe_rrtstar::ompl_layer
