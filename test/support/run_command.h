#pragma once
// Runs a program for the command-line tests and captures what it printed.

#include <string>

namespace pe_rrtstar::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `command` through /bin/sh, with stdin from /dev/null.
CommandResult runCommand(const std::string& command);

}  // namespace pe_rrtstar::test
