#include "pe_rrtstar/ompl/planner_registry.h"

#include "pe_rrtstar/common/error.h"

#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#ifndef PE_RRTSTAR_PLUGIN_RELATIVE_DIR
#define PE_RRTSTAR_PLUGIN_RELATIVE_DIR "lib/pe_rrtstar/plugins"
#endif

namespace pe_rrtstar::ompl_layer {

struct PlannerRegistry::Library {
  boost::dll::shared_library library;
};

namespace {

std::vector<std::string> splitPath(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ':');)
    if (!item.empty()) out.push_back(item);
  return out;
}

std::string programRelativeDirectory() {
  boost::system::error_code ec;
  const auto exe = boost::dll::program_location(ec);
  if (ec) return {};
  return (std::filesystem::path(exe.parent_path().string()) / ".." / PE_RRTSTAR_PLUGIN_RELATIVE_DIR)
      .lexically_normal()
      .string();
}

// The plugin libraries of a directory, sorted so that loading order is reproducible.
std::vector<std::string> pluginFiles(const std::string& dir) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".so") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<std::string> PlannerRegistry::searchPath(const std::vector<std::string>& configured) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("PE_RRTSTAR_PLUGIN_PATH")) dirs = splitPath(env);
  dirs.insert(dirs.end(), configured.begin(), configured.end());
  const std::string fallback = programRelativeDirectory();
  if (!fallback.empty()) dirs.push_back(fallback);
  return dirs;
}

std::size_t PlannerRegistry::loadSearchPath(const std::vector<std::string>& configured) {
  const std::vector<std::string> dirs = searchPath(configured);
  const std::string fallback = programRelativeDirectory();
  std::size_t loaded = 0;
  for (const std::string& dir : dirs) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
      if (dir == fallback) continue;
      // A file where a directory is expected is a different mistake from a missing one.
      const bool exists = std::filesystem::exists(dir, ec);
      throw InputError("plugin directory '" + dir + "' " + (exists ? "is not a directory" : "does not exist") +
                       " (from PE_RRTSTAR_PLUGIN_PATH or the configuration)");
    }
    for (const std::string& file : pluginFiles(dir)) {
      const bool already = std::any_of(plugins_.begin(), plugins_.end(), [&](const LoadedPlugin& p) {
        return std::filesystem::equivalent(p.path, file, ec);
      });
      if (already) continue;
      loadLibrary(file);
      ++loaded;
    }
  }
  return loaded;
}

void PlannerRegistry::loadLibrary(const std::string& path) {
  std::error_code fs_error;
  if (!std::filesystem::exists(path, fs_error)) throw InputError("plugin '" + path + "': no such file");
  auto lib = std::make_shared<Library>();
  boost::system::error_code ec;
  lib->library.load(path, ec, boost::dll::load_mode::rtld_now);
  if (ec) throw InputError("plugin '" + path + "': not a loadable shared library (" + ec.message() + ")");
  if (!lib->library.has(kPlannerPluginSymbol))
    throw InputError("plugin '" + path + "': not a pe_rrtstar planner plugin (no symbol '" +
                     std::string(kPlannerPluginSymbol) + "')");
  PlannerPluginInfo info = lib->library.get_alias<PlannerPluginFunction>(kPlannerPluginSymbol)();
  if (!info.allocate) throw InputError("plugin '" + path + "': provides no allocator");
  for (const auto& entry : info.planners) {
    if (const LoadedPlugin* other = providerOf(entry.name))
      throw InputError("plugin '" + path + "': planner '" + entry.name + "' is already provided by '" + other->path +
                       "'");
  }
  plugins_.push_back({path, std::move(info)});
  libraries_.push_back(std::move(lib));
}

const PlannerRegistry::LoadedPlugin* PlannerRegistry::providerOf(const std::string& name, std::size_t* index) const {
  for (std::size_t i = 0; i < plugins_.size(); ++i) {
    const auto& planners = plugins_[i].info.planners;
    if (std::any_of(planners.begin(), planners.end(), [&](const PlannerPluginEntry& e) { return e.name == name; })) {
      if (index) *index = i;
      return &plugins_[i];
    }
  }
  return nullptr;
}

std::vector<std::string> PlannerRegistry::plannerNames() const {
  std::vector<std::string> names;
  for (const auto& p : plugins_)
    for (const auto& e : p.info.planners) names.push_back(e.name);
  return names;
}

ompl::base::PlannerPtr PlannerRegistry::allocate(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                                 const PlannerContext& context) const {
  std::size_t index = 0;
  const LoadedPlugin* plugin = providerOf(name, &index);
  if (!plugin) {
    std::string known;
    for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
    throw InputError("unknown planner '" + name + "' (known: " + (known.empty() ? "none: no plugin loaded" : known) +
                     ")");
  }
  ompl::base::PlannerPtr planner = plugin->info.allocate(name, si, context);
  // The planner keeps its plugin's library open: the holder releases the planner first.
  struct Holder {
    std::shared_ptr<Library> library;
    ompl::base::PlannerPtr planner;
  };
  auto holder = std::make_shared<Holder>(Holder{libraries_[index], planner});
  return ompl::base::PlannerPtr(holder, planner.get());
}

}  // namespace pe_rrtstar::ompl_layer
