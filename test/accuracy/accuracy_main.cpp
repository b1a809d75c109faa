// Support-plane accuracy on generated scenes: the table of docs/accuracy.md.
//   accuracy_study [--seeds N] [--first-seed S] [--presets hillside,garden,park] [--set NAME=VALUE]...

#include "accuracy_study.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>

using namespace pe_rrtstar;

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

double deg(double rad) { return rad * 180.0 / M_PI; }

void row(const char* preset, const char* what, const study::ModeErrors& m) {
  std::printf("| %s | %s | %zu | %.1f | %.2f | %.2f | %zu |\n", preset, what, m.points, 100.0 * m.rmse_z, deg(m.rmse_roll),
              deg(m.rmse_pitch), m.no_surface);
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 5, first_seed = 1;
  std::vector<std::string> presets = {"hillside", "garden", "park"};
  EstimatorParameters base;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string value = argv[i + 1];
    if (!std::strcmp(argv[i], "--seeds")) seeds = std::stoi(value);
    else if (!std::strcmp(argv[i], "--first-seed")) first_seed = std::stoi(value);
    else if (!std::strcmp(argv[i], "--presets")) presets = split(value);
    else if (!std::strcmp(argv[i], "--set") && value.find('=') != std::string::npos)
      base.set(value.substr(0, value.find('=')), value.substr(value.find('=') + 1));
    else {
      std::fprintf(stderr, "usage: accuracy_study [--seeds N] [--first-seed S] [--presets a,b,c] [--set NAME=VALUE]...\n");
      return 2;
    }
  }
  std::printf("| preset | estimate | points | z RMSE (cm) | roll RMSE (°) | pitch RMSE (°) | no surface |\n"
              "| --- | --- | --- | --- | --- | --- | --- |\n");
  std::vector<std::string> obstacle_rows;
  for (const auto& preset : presets) {
    std::vector<study::ModeErrors> pe_far, pf_far, pro_far, pe_near, pro_near;
    std::size_t trunk_q = 0, trunk_f = 0, grass_q = 0, grass_f = 0;
    double seconds = 0.0;
    for (int s = first_seed; s < first_seed + seeds; ++s) {
      const auto a = study::runScene(preset, static_cast<std::uint64_t>(s), base);
      pe_far.push_back(a.pe_far);
      pf_far.push_back(a.pf_far);
      pro_far.push_back(a.pro_far);
      pe_near.push_back(a.pe_near);
      pro_near.push_back(a.pro_near);
      trunk_q += a.trunk_queries;
      trunk_f += a.trunk_flagged;
      grass_q += a.grass_queries;
      grass_f += a.grass_flagged;
      seconds += a.estimate_seconds;
    }
    const auto pe = study::pool(pe_far);
    row(preset.c_str(), "pe, ≤ 10 m", pe);
    row(preset.c_str(), "pf, ≤ 10 m", study::pool(pf_far));
    row(preset.c_str(), "pro, ≤ 10 m", study::pool(pro_far));
    row(preset.c_str(), "pe, ≤ 2 m", study::pool(pe_near));
    row(preset.c_str(), "pro, ≤ 2 m", study::pool(pro_near));
    char buf[256];
    std::snprintf(buf, sizeof buf, "| %s | %zu / %zu (%.1f%%) | %zu / %zu | %.1f µs |", preset.c_str(), trunk_f, trunk_q,
                  trunk_q ? 100.0 * trunk_f / trunk_q : 0.0, grass_f, grass_q,
                  pe.points ? 1e6 * seconds / pe.points : 0.0);
    obstacle_rows.push_back(buf);
  }
  std::printf("\n| preset | trunk queries flagged | grass ≤ 0.25 m flagged | mean pe estimate (cold) |\n"
              "| --- | --- | --- | --- |\n");
  for (const auto& r : obstacle_rows) std::printf("%s\n", r.c_str());
  return 0;
}
