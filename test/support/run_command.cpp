#include "run_command.h"

#include "test_clouds.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

namespace pe_rrtstar::test {
namespace {
std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

CommandResult runCommand(const std::string& command) {
  TempDir dir;
  const std::string out = dir.path("out"), err = dir.path("err");
  const std::string full = command + " </dev/null >'" + out + "' 2>'" + err + "'";
  const int status = std::system(full.c_str());
  CommandResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

}  // namespace pe_rrtstar::test
