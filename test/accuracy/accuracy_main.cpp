// Support-plane accuracy on generated scenes: the table of docs/accuracy.md.
//   accuracy_study [--seeds N] [--first-seed S] [--presets hillside,garden,park] [--size M] [--resolution M]
//                  [--set NAME=VALUE]...   (--size: square scenes of M metres; default each preset's own)

#include "accuracy_study.h"
#include "study_options.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/scene/preset.h"

#include <cstdio>
#include <stdexcept>
#include <string>

using namespace pe_rrtstar;

namespace {

void row(const char* preset, const char* what, const study::ModeErrors& m) {
  std::printf("| %s | %s | %zu | %.1f | %.2f | %.2f | %zu | %zu |\n", preset, what, m.points, 100.0 * m.rmse_z,
              degrees(m.rmse_roll), degrees(m.rmse_pitch), m.tilted, m.no_surface);
}

std::string vegetationRow(const std::string& preset, const char* kind, const study::VegetationErrors& v) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "| %s | %s | %zu | %.1f | %+.1f | %+.1f | %.1f |", preset.c_str(), kind, v.points,
                100.0 * v.mean_true, 100.0 * v.bias_true, 100.0 * v.bias_visible, 100.0 * v.rmse_visible);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, first_seed = 1;
  std::vector<std::string> presets = {"hillside", "garden", "park"};
  EstimatorParameters base;
  SceneOptions scene;
  const char* usage =
      "usage: accuracy_study [--seeds N] [--first-seed S] [--presets a,b,c] [--size M] [--resolution M] "
      "[--set NAME=VALUE]...\n";
  try {
    for (int i = 1; i < argc; i += 2) {
      const std::string option = argv[i];
      if (option != "--seeds" && option != "--first-seed" && option != "--presets" && option != "--set" &&
          option != "--size" && option != "--resolution")
        throw std::invalid_argument("unknown option '" + option + "'");
      if (i + 1 >= argc) throw std::invalid_argument(option + " has no value");
      const std::string value = argv[i + 1];
      if (option == "--seeds") seeds = study::parseInt("--seeds", value, 1);
      else if (option == "--first-seed") first_seed = study::parseInt("--first-seed", value, 0);
      else if (option == "--presets") presets = study::splitList(value);
      else if (option == "--size") scene.size_x = scene.size_y = study::parsePositive("--size", value);
      else if (option == "--resolution") scene.resolution = study::parsePositive("--resolution", value);
      else {
        const auto [name, text] = study::parseAssignment("--set", value);
        base.set(name, text);
      }
    }
    base.validate();
    for (const auto& preset : presets) presetSpec(preset);  // an unknown name fails here, before any work
  } catch (const std::exception& e) {
    std::fprintf(stderr, "accuracy_study: %s\n%s", e.what(), usage);
    return 2;
  }
  std::printf("| preset | estimate | points | z RMSE (cm) | roll RMSE (°) | pitch RMSE (°) | normal > 10° off | no surface |\n"
              "| --- | --- | --- | --- | --- | --- | --- | --- |\n");
  std::vector<std::string> obstacle_rows, vegetation_rows;
  for (const auto& preset : presets) {
    std::vector<study::ModeErrors> pe_far, pf_far, pro_far, pe_near, pro_near, pe_lattice_far, pe_bush_rim;
    std::vector<study::VegetationErrors> grass_height, bush_height;
    std::size_t trunk_q = 0, trunk_f = 0, grass_q = 0, grass_f = 0, ring = 0, gated = 0;
    double seconds = 0.0;
    for (int s = first_seed; s < first_seed + seeds; ++s) {
      const auto a = study::runScene(preset, static_cast<std::uint64_t>(s), base, scene);
      pe_far.push_back(a.pe_far);
      pf_far.push_back(a.pf_far);
      pro_far.push_back(a.pro_far);
      pe_near.push_back(a.pe_near);
      pro_near.push_back(a.pro_near);
      pe_lattice_far.push_back(a.pe_lattice_far);
      pe_bush_rim.push_back(a.pe_bush_rim);
      grass_height.push_back(a.grass_height);
      bush_height.push_back(a.bush_height);
      trunk_q += a.trunk_queries;
      trunk_f += a.trunk_flagged;
      grass_q += a.grass_queries;
      grass_f += a.grass_flagged;
      seconds += a.estimate_seconds;
      ring += a.pe_tilt_from_ring;
      gated += a.pe_angles_gated;
    }
    const auto pe = study::pool(pe_far);
    row(preset.c_str(), "pe, ≤ 10 m", pe);
    row(preset.c_str(), "pf, ≤ 10 m", study::pool(pf_far));
    row(preset.c_str(), "pro, ≤ 10 m", study::pool(pro_far));
    row(preset.c_str(), "pe, ≤ 2 m", study::pool(pe_near));
    row(preset.c_str(), "pro, ≤ 2 m", study::pool(pro_near));
    row(preset.c_str(), "pe on the lattice, ≤ 10 m", study::pool(pe_lattice_far));
    row(preset.c_str(), "pe at bush rims, ≤ 10 m", study::pool(pe_bush_rim));
    const auto percent = [](std::size_t n, std::size_t of) {
      return of ? 100.0 * static_cast<double>(n) / static_cast<double>(of) : 0.0;
    };
    char buf[320];
    std::snprintf(buf, sizeof buf, "| %s | %zu / %zu (%.1f%%) | %zu / %zu | %.1f µs | %zu (%.1f%%) | %zu (%.1f%%) |",
                  preset.c_str(), trunk_f, trunk_q, percent(trunk_f, trunk_q), grass_f, grass_q,
                  pe.points ? 1e6 * seconds / pe.points : 0.0, ring, percent(ring, pe.points), gated,
                  percent(gated, pe.points));
    obstacle_rows.push_back(buf);
    vegetation_rows.push_back(vegetationRow(preset, "grass", study::pool(grass_height)));
    vegetation_rows.push_back(vegetationRow(preset, "bush", study::pool(bush_height)));
  }
  std::printf("\n| preset | trunk queries flagged | grass ≤ 0.25 m flagged | mean pe estimate (cold) | "
              "pe, ≤ 10 m: tilt from the ring | pe, ≤ 10 m: angles gated |\n"
              "| --- | --- | --- | --- | --- | --- |\n");
  for (const auto& r : obstacle_rows) std::printf("%s\n", r.c_str());
  std::printf("\n| preset | vegetation | points | mean true height (cm) | h − true height, mean (cm) | "
              "h − visible top, mean (cm) | h − visible top, RMSE (cm) |\n"
              "| --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& r : vegetation_rows) std::printf("%s\n", r.c_str());
  return 0;
}
