// perrt: the command-line front end of PE-RRT*. Each subcommand lives in its own file.

#include "cli.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/version.h"

#include <iomanip>
#include <iostream>

namespace {

const std::vector<perrt::Command>& commands() {
  static const std::vector<perrt::Command> table = {
      {"surf", "fit the Surf-Plane of a point-cloud map at a point (JSON)", perrt::runSurf},
      {"scene", "write a synthetic vegetated-terrain scene with ground truth", perrt::runScene},
      {"estimate", "S-Plane estimates at query points from a map and a trajectory (CSV, JSON)", perrt::runEstimate},
      {"plan", "plan a path (PE-RRT* or a baseline) from a configuration; no argument: the hillside demo", perrt::runPlan},
      {"benchmark", "planners x scenes through ompl::tools::Benchmark; Planner Arena logs, Table 1 summary", perrt::runBenchmark},
      {"planners", "list the planner plugins found and the planners each provides", perrt::runPlanners},
      {"eval", "metrics of a path against a scene's ground truth (JSON)", perrt::runEval},
      {"reachable", "whether a scene's ground truth holds a path from its start to its goal (JSON)", perrt::runReachable},
  };
  return table;
}

void printHelp(std::ostream& out) {
  out << "usage: perrt [--help] [--version] COMMAND [ARGS...]\n\n"
         "PE-RRT*: support-plane estimation under vegetation and path planning for wheeled robots.\n\n"
         "commands:\n";
  for (const auto& c : commands()) out << "  " << std::left << std::setw(10) << c.name << c.summary << "\n";
  out << "\nRun 'perrt COMMAND --help' for the options of a command.\n";
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printHelp(std::cerr);
    return perrt::kUsageError;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printHelp(std::cout);
    return perrt::kOk;
  }
  if (args[0] == "--version") {
    std::cout << "perrt " << PE_RRTSTAR_VERSION << "\n";
    return perrt::kOk;
  }
  for (const auto& c : commands()) {
    if (c.name != args[0]) continue;
    try {
      return c.run({args.begin() + 1, args.end()});
    } catch (const perrt::UsageError& e) {
      std::cerr << "perrt " << c.name << ": " << e.what() << "\n(see 'perrt " << c.name << " --help')\n";
      return perrt::kUsageError;
    } catch (const pe_rrtstar::InputError& e) {
      std::cerr << "perrt " << c.name << ": error: " << e.what() << "\n";
      return perrt::kInputError;
    } catch (const std::exception& e) {
      std::cerr << "perrt " << c.name << ": error: " << e.what() << "\n";
      return perrt::kInputError;
    }
  }
  std::cerr << "perrt: unknown command '" << args[0] << "'; known commands:";
  for (const auto& c : commands()) std::cerr << " " << c.name;
  std::cerr << "\n";
  return perrt::kUsageError;
}
