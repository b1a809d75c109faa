// The steps' single-layer test (ReturnShape) against the generator's labels, per preset:
// vegetation in the step band is hardly ever read as a surface (each such return is a
// rigid point the body avoids, some 0.4 m² of poses), and most of a low rock's returns are
// (its flanks spread from them). The rarest misreads are a short dense lawn's top and a
// bush's (docs/reliability.md).

#include "return_shape_study.h"

#include "pe_rrtstar/scene/preset.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>

namespace pe_rrtstar {
namespace {

constexpr double kStep = 0.15, kCrit = 0.3;  // the body check's defaults, metres
constexpr double kVegetationRead = 1e-3, kRockRead = 0.5, kOtherRead = 1e-3, kCoarserMapVegetationRead = 0.02;

// The readings of seeds 1..seeds of a preset at 16 m × 16 m, generated once per test program.
const study::LayerReading& reading(const std::string& preset, double resolution) {
  static std::map<std::pair<std::string, double>, study::LayerReading> done;
  const auto key = std::make_pair(preset, resolution);
  if (const auto it = done.find(key); it != done.end()) return it->second;
  SceneOptions options;
  options.size_x = options.size_y = 16.0;
  options.resolution = resolution;
  const int seeds = resolution < 0.03 ? 1 : 3;  // a 2 cm scene holds six times the returns
  study::LayerReading sum;
  for (int s = 1; s <= seeds; ++s)
    sum = sum + study::readLayers(generateScene(presetSpec(preset), static_cast<std::uint64_t>(s), options), kStep, kCrit);
  return done[key] = sum;
}

void expectAtMost(const char* preset, const char* what, std::size_t read, double share, std::size_t returns) {
  EXPECT_LE(static_cast<double>(read), share * static_cast<double>(returns))
      << preset << ": " << read << " of " << returns << " " << what << " returns";
}

class ReturnShapeOnPreset : public ::testing::TestWithParam<double> {};

TEST_P(ReturnShapeOnPreset, ReadsLowRocksAndHardlyEverVegetationAsALayer) {
  std::size_t vegetation = 0;
  for (const char* preset : {"hillside", "garden", "park"}) {
    const auto& r = reading(preset, GetParam());
    ASSERT_GT(r.rock, 100u) << preset;
    EXPECT_GE(static_cast<double>(r.rock_read), kRockRead * static_cast<double>(r.rock))
        << preset << ": " << r.rock_read << " of " << r.rock << " rock returns";
    // A class with few returns in the band says little (garden has no grass in it).
    if (r.grass >= 1000) expectAtMost(preset, "grass", r.grass_read, kVegetationRead, r.grass);
    if (r.bush >= 1000) expectAtMost(preset, "bush", r.bush_read, kVegetationRead, r.bush);
    expectAtMost(preset, "other", r.other_read, kOtherRead, r.other);
    vegetation += r.grass + r.bush;
  }
  EXPECT_GT(vegetation, 100000u);
}

// A map_resolution finer than the map: the 5 cm scenes read on 2 cm and 3 cm grids, where
// vegetation's scattered returns fill the finer columns about one each. Without the
// single-layer test's fill bound (ReturnShape::kLayerFill) 7-61% of the grass and bush
// returns in the band read as a layer; the bound turns steps off there instead.
TEST(ReturnShapeOnACoarserMap, HardlyReadsVegetationAsALayer) {
  for (const double grid : {0.02, 0.03}) {
    for (const char* preset : {"hillside", "garden", "park"}) {
      SceneOptions options;
      options.size_x = options.size_y = 16.0;
      options.resolution = 0.05;
      const auto r = study::readLayers(generateScene(presetSpec(preset), 1, options), kStep, kCrit, grid);
      const std::string what = std::string(preset) + " on a " + std::to_string(grid) + " m grid";
      expectAtMost(what.c_str(), "grass", r.grass_read, kCoarserMapVegetationRead, r.grass);
      expectAtMost(what.c_str(), "bush", r.bush_read, kCoarserMapVegetationRead, r.bush);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Resolutions, ReturnShapeOnPreset, ::testing::Values(0.02, 0.05));

}  // namespace
}  // namespace pe_rrtstar
