#pragma once
// Shared plumbing of perrt's subcommands: the command table, option parsing, exit codes.

#include <boost/program_options.hpp>

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace pe_rrtstar {
class PointCloudMap;
struct SurfPlaneOptions;
}  // namespace pe_rrtstar

namespace perrt {

/// Exit codes of every subcommand.
enum ExitCode : int {
  kOk = 0,
  kInputError = 1,  ///< A file, value or runtime condition the program cannot work with.
  kUsageError = 2,  ///< Unknown option, missing argument, bad number on the command line.
};

/// One subcommand: its name, a one-line summary, and its entry point, which gets the
/// arguments after the subcommand's name.
struct Command {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>& args)> run;
};

/// Thrown for a command-line mistake; main prints it with the subcommand's usage hint.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Parses `args` against `options` (with --help added) and `positional`. Returns false
/// when --help was given (the help text has been printed on `out`).
/// \throws UsageError on unknown options, missing values or values that do not parse.
bool parseOptions(const std::string& command, const std::string& synopsis,
                  boost::program_options::options_description options,
                  const boost::program_options::positional_options_description& positional,
                  const std::vector<std::string>& args, boost::program_options::variables_map& vm,
                  std::ostream& out);

/// Prints "perrt COMMAND: warning: map 'PATH': ..." on stderr when `map` is too sparse
/// for Surf-Planes of `surf` (pe_rrtstar::sparseMapProblem), naming [estimator]
/// plane_radius: most places would read as having no surface.
void warnIfMapTooSparse(const std::string& command, const std::string& map_path, const pe_rrtstar::PointCloudMap& map,
                        const pe_rrtstar::SurfPlaneOptions& surf);

/// Checks, without creating anything, that directory `dir` (named `what` in the message,
/// e.g. "output.dir") exists or can be created: it is a directory if it exists, and the
/// nearest of its parents that exists is a writable directory. Run before the work, so that
/// a bad output path is reported at once instead of after planning.
/// \throws pe_rrtstar::InputError naming `what`, `dir` and the part of it at fault.
void requireCreatableDirectory(const std::string& what, const std::string& dir);

// The subcommands, one file each.
int runSurf(const std::vector<std::string>& args);
int runScene(const std::vector<std::string>& args);
int runEval(const std::vector<std::string>& args);
int runReachable(const std::vector<std::string>& args);
int runEstimate(const std::vector<std::string>& args);
int runPlan(const std::vector<std::string>& args);
int runBenchmark(const std::vector<std::string>& args);
int runPlanners(const std::vector<std::string>& args);

}  // namespace perrt
