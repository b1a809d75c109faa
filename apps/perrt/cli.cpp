#include "cli.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/plane/surf_plane.h"

#include <unistd.h>

#include <filesystem>
#include <iostream>
#include <system_error>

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

void requireCreatableDirectory(const std::string& what, const std::string& dir) {
  namespace fs = std::filesystem;
  const auto fail = [&](const fs::path& at, const std::string& problem) {
    const std::string where = at == fs::path(dir) ? "" : ": '" + at.string() + "'";
    throw pe_rrtstar::InputError(what + " '" + dir + "'" + where + " " + problem);
  };
  if (dir.empty()) fail(dir, "is empty");
  std::error_code ec;
  const fs::path target = fs::absolute(dir, ec);
  if (ec) fail(dir, "cannot be resolved: " + ec.message());
  // The directory itself, or the nearest of its parents that exists.
  fs::path at = target;
  while (!fs::exists(at, ec) && at.has_relative_path()) at = at.parent_path();
  if (!fs::is_directory(at, ec)) fail(at, "exists and is not a directory");
  if (at != target && ::access(at.c_str(), W_OK | X_OK) != 0)
    fail(at, "is not a directory this user may create entries in");
}

}  // namespace perrt
