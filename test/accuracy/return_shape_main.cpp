// How ReturnShape's single-layer test reads generated scenes' returns in the step band,
// by the generator's labels: the table of docs/reliability.md ("Steps").
//   return_shape_study [--seeds N] [--first-seed S] [--presets a,b,c] [--size M] [--resolution R]
//                      [--band LOW,HIGH] [--map-resolution M]
// --size 0 (the default) keeps each preset's size; the band defaults to the body check's
// step_height and h_crit, 0.15 and 0.3 m above the true ground; --map-resolution reads the
// map on another grid than the scene's own resolution (what a mismatched
// [estimator] map_resolution does).

#include "return_shape_study.h"
#include "study_options.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/scene/preset.h"

#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

using namespace pe_rrtstar;

namespace {

std::string share(std::size_t part, std::size_t whole) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%zu / %zu (%.4f%%)", part, whole, whole ? 100.0 * part / whole : 0.0);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 1, first_seed = 1;
  std::vector<std::string> presets = {"hillside", "garden", "park"};
  SceneOptions options;
  double low = 0.15, high = 0.3, map_resolution = 0.0;
  const char* usage =
      "usage: return_shape_study [--seeds N] [--first-seed S] [--presets a,b,c] [--size M] [--resolution R] "
      "[--band LOW,HIGH] [--map-resolution M]\n";
  try {
    for (int i = 1; i < argc; i += 2) {
      const std::string option = argv[i];
      if (i + 1 >= argc) throw std::invalid_argument(option + " has no value");
      const std::string value = argv[i + 1];
      if (option == "--seeds") seeds = study::parseInt("--seeds", value, 1);
      else if (option == "--first-seed") first_seed = study::parseInt("--first-seed", value, 0);
      else if (option == "--presets") presets = study::splitList(value);
      else if (option == "--size") options.size_x = options.size_y = value == "0" ? 0.0 : study::parsePositive("--size", value);
      else if (option == "--resolution") options.resolution = study::parsePositive("--resolution", value);
      else if (option == "--map-resolution") map_resolution = study::parsePositive("--map-resolution", value);
      else if (option == "--band") {
        const auto band = study::splitList(value);
        if (band.size() != 2) throw std::invalid_argument("--band '" + value + "' is not LOW,HIGH");
        low = study::parsePositive("--band", band[0]);
        high = study::parsePositive("--band", band[1]);
        if (!(low < high)) throw std::invalid_argument("--band '" + value + "': LOW must be below HIGH");
      } else throw std::invalid_argument("unknown option '" + option + "'");
    }
    for (const auto& preset : presets) presetSpec(preset);  // an unknown name fails here, before any work
  } catch (const std::exception& e) {
    std::fprintf(stderr, "return_shape_study: %s\n%s", e.what(), usage);
    return 2;
  }
  std::printf("Returns %.2f-%.2f m above the true ground read as a single layer, seeds %d-%d\n\n", low, high,
              first_seed, first_seed + seeds - 1);
  std::printf("| preset | grass | bush | rock | other | column occupancy |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  try {
    for (const auto& preset : presets) {
      study::LayerReading sum;
      for (int s = first_seed; s < first_seed + seeds; ++s)
        sum = sum + study::readLayers(generateScene(presetSpec(preset), static_cast<std::uint64_t>(s), options), low, high,
                                     map_resolution);
      std::printf("| %s | %s | %s | %s | %s | %.2f-%.2f |\n", preset.c_str(), share(sum.grass_read, sum.grass).c_str(),
                  share(sum.bush_read, sum.bush).c_str(), share(sum.rock_read, sum.rock).c_str(),
                  share(sum.other_read, sum.other).c_str(), sum.occupancy_min, sum.occupancy_max);
    }
  } catch (const InputError& e) {  // a scene the generator refuses
    std::fprintf(stderr, "return_shape_study: %s\n", e.what());
    return 1;
  }
  return 0;
}
