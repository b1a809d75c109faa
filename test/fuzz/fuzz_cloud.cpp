// libFuzzer target: a point-cloud file through PointCloudMap::load (our header check, then
// PCL's reader). The input's first byte picks the extension (even: .pcd, odd: .ply); the
// rest is written to a temporary file. InputError is an accepted outcome.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/point_cloud_map.h"

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include <unistd.h>

namespace {

std::string tempBase() {
  const char* dir = std::getenv("TMPDIR");
  return std::string(dir && *dir ? dir : "/tmp") + "/fuzz_cloud_" + std::to_string(::getpid());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string base = tempBase();
  const std::string path = base + ((data[0] & 1u) ? ".ply" : ".pcd");
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    if (!out) std::abort();
  }
  try {
    const auto map = pe_rrtstar::PointCloudMap::load(path);
    if (map.empty()) std::abort();  // load() promises at least one finite point
  } catch (const pe_rrtstar::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
