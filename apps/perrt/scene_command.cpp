// perrt scene: writes a synthetic vegetated-terrain scene with ground truth into a directory.

#include "cli.h"

#include "pe_rrtstar/scene/scene.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <iostream>

namespace po = boost::program_options;

namespace perrt {

int runScene(const std::vector<std::string>& args) {
  std::string preset, out;
  std::uint64_t seed = 0;
  pe_rrtstar::SceneOptions options;
  pe_rrtstar::SceneWriteOptions write;
  std::vector<double> size, origin;
  std::string known;
  for (const auto& n : pe_rrtstar::presetNames()) known += (known.empty() ? "" : ", ") + n;
  po::options_description desc("options (metres)");
  desc.add_options()
      ("preset", po::value(&preset)->required(), ("scene preset: " + known).c_str())
      ("seed", po::value(&seed)->required(), "random seed (same seed and version => same bytes)")
      ("out", po::value(&out)->required(), "output directory (created if needed)")
      ("resolution", po::value(&options.resolution)->default_value(options.resolution),
       "map cell: one top-surface return per cell")
      ("size", po::value(&size)->multitoken(), "scene width and depth W H (default: the preset's)")
      ("truth-resolution", po::value(&write.truth_resolution)->default_value(write.truth_resolution),
       "node spacing of the ground-truth grids")
      ("origin", po::value(&origin)->multitoken(),
       "X Y Z added to every written coordinate, e.g. UTM (the map is then written as float64)");
  po::variables_map vm;
  if (!parseOptions("scene", "--preset NAME --seed S --out DIR [--resolution M] [--size W H] [--origin X Y Z]", desc, {}, args, vm,
                    std::cout))
    return kOk;
  if (vm.count("size")) {
    if (size.size() != 2) throw UsageError("--size takes two values, W and H");
    options.size_x = size[0];
    options.size_y = size[1];
    if (!(options.size_x > 0.0) || !(options.size_y > 0.0)) throw UsageError("--size values must be > 0");
  }
  if (vm.count("origin")) {
    if (origin.size() != 3) throw UsageError("--origin takes three values, X Y Z");
    write.origin = {origin[0], origin[1], origin[2]};
  }
  if (!(options.resolution > 0.0)) throw UsageError("--resolution must be > 0");
  if (!(write.truth_resolution > 0.0)) throw UsageError("--truth-resolution must be > 0");

  const auto t0 = std::chrono::steady_clock::now();
  const pe_rrtstar::Scene scene = pe_rrtstar::generateScene(pe_rrtstar::presetSpec(preset), seed, options);
  const auto t1 = std::chrono::steady_clock::now();
  pe_rrtstar::writeScene(scene, out, write);
  const auto t2 = std::chrono::steady_clock::now();
  const double gen = std::chrono::duration<double>(t1 - t0).count();
  const double wr = std::chrono::duration<double>(t2 - t1).count();

  const auto& s = scene.stats;
  nlohmann::json j = {{"out", out},
                      {"preset", scene.spec.name},
                      {"seed", seed},
                      {"points", s.points},
                      {"poses", scene.trajectory.size()},
                      {"drive_length", s.drive_length},
                      {"start", {scene.start.x(), scene.start.y()}},
                      {"goal", {scene.goal.x(), scene.goal.y()}},
                      {"goal_blocker", s.goal_blocker},
                      {"obstacles", scene.terrain.obstacles().size()},
                      {"hazards", scene.terrain.hazards().size()},
                      {"dense_grass_ground_fraction",
                       s.dense_grass_returns ? double(s.dense_grass_ground_returns) / double(s.dense_grass_returns) : 0.0}};
  std::cout << j.dump() << "\n";
  std::cerr << "perrt scene: generated in " << gen << " s, written in " << wr << " s\n";
  return kOk;
}

}  // namespace perrt
