#include "cli.h"

#include "pe_rrtstar/plane/surf_plane.h"

#include <iostream>

namespace po = boost::program_options;

namespace perrt {

bool parseOptions(const std::string& command, const std::string& synopsis, po::options_description options,
                  const po::positional_options_description& positional, const std::vector<std::string>& args,
                  po::variables_map& vm, std::ostream& out) {
  options.add_options()("help", "print this help and exit (also -h)");
  // Short options are off so that negative numbers ("--x -3.5") parse as values.
  const int style = po::command_line_style::unix_style ^ po::command_line_style::allow_short;
  std::vector<std::string> normalized = args;
  for (auto& a : normalized) a = a == "-h" ? "--help" : a;
  try {
    po::store(po::command_line_parser(normalized).options(options).positional(positional).style(style).run(), vm);
    if (vm.count("help")) {
      out << "usage: perrt " << command << " " << synopsis << "\n\n" << options << "\n";
      return false;
    }
    po::notify(vm);
  } catch (const po::error& e) {
    throw UsageError(e.what());
  }
  return true;
}

void warnIfMapTooSparse(const std::string& command, const std::string& map_path, const pe_rrtstar::PointCloudMap& map,
                        const pe_rrtstar::SurfPlaneOptions& surf) {
  const std::string problem = pe_rrtstar::sparseMapProblem(map, surf);
  if (!problem.empty())
    std::cerr << "perrt " << command << ": warning: map '" << map_path << "': " << problem
              << " ([estimator] plane_radius)\n";
}

}  // namespace perrt
