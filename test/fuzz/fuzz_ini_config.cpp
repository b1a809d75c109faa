// libFuzzer target: a configuration file through IniFile::parse and PlanConfig::fromIni.
// Any InputError is an accepted outcome; a crash, a sanitizer report or another exception
// escaping is a finding.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/config/plan_config.h"

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    pe_rrtstar::IniFile file = pe_rrtstar::IniFile::parse(in, "fuzz.cfg");
    (void)pe_rrtstar::PlanConfig::fromIni(std::move(file), "/fuzz");
  } catch (const pe_rrtstar::InputError&) {
  }
  return 0;
}
