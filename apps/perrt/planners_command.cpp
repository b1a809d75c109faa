// perrt planners: the planner plugins found on the search path and what each provides.

#include "cli.h"

#include "pe_rrtstar/ompl/planner_registry.h"

#include <iomanip>
#include <iostream>
#include <sstream>

namespace po = boost::program_options;

namespace perrt {

int runPlanners(const std::vector<std::string>& args) {
  std::string plugin_path;
  po::options_description options("options");
  options.add_options()("plugin-path", po::value(&plugin_path), "extra plugin directories, ':'-separated");
  po::variables_map vm;
  if (!parseOptions("planners", "[--plugin-path DIRS]", options, {}, args, vm, std::cout)) return kOk;
  std::vector<std::string> dirs;
  std::stringstream in(plugin_path);
  for (std::string d; std::getline(in, d, ':');)
    if (!d.empty()) dirs.push_back(d);
  pe_rrtstar::ompl_layer::PlannerRegistry registry;
  std::cout << "search path:\n";
  for (const auto& d : pe_rrtstar::ompl_layer::PlannerRegistry::searchPath(dirs)) std::cout << "  " << d << "\n";
  registry.loadSearchPath(dirs);
  for (const auto& p : registry.plugins()) {
    std::cout << "\nplugin " << p.info.name << " " << p.info.version << " (" << p.path << ")\n";
    for (const auto& e : p.info.planners) std::cout << "  " << std::left << std::setw(16) << e.name << e.description << "\n";
  }
  if (registry.plugins().empty()) {
    std::cerr << "perrt planners: no plugin found\n";
    return kInputError;
  }
  return kOk;
}

}  // namespace perrt
