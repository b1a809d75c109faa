// libFuzzer target: TUM trajectory text through parseTum. The first byte picks the
// minimum pose count (0-7) so that the "too few poses" path is exercised too.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pe_rrtstar::TumReadOptions options;
  if (size > 0) {
    options.min_poses = data[0] & 7u;
    ++data;
    --size;
  }
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  try {
    const auto poses = pe_rrtstar::parseTum(in, "fuzz.tum", options);
    // What the parser promises: enough poses, finite values, unit quaternions, increasing time.
    if (poses.size() < options.min_poses) std::abort();
    for (std::size_t i = 0; i < poses.size(); ++i) {
      if (!std::isfinite(poses[i].t) || !poses[i].position.allFinite()) std::abort();
      if (std::abs(poses[i].orientation.norm() - 1.0) > 1e-9) std::abort();
      if (i > 0 && !(poses[i].t > poses[i - 1].t)) std::abort();
    }
  } catch (const pe_rrtstar::InputError&) {
  }
  return 0;
}
