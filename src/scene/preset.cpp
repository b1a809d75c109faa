#include "pe_rrtstar/scene/preset.h"

#include "pe_rrtstar/common/error.h"

namespace pe_rrtstar {
namespace {

// The paper's main scenario: a hillside with grass, bushes and trees (Sec. V, Fig. 6).
PresetSpec hillside() {
  PresetSpec p;
  p.name = "hillside";
  p.description = "30 m x 30 m hillside: 8-14 deg slope, grass 0.05-0.25 m, bush patches 0.3-0.6 m, trees, rocks";
  p.size_x = p.size_y = 30.0;
  GroundSpec& g = p.ground;
  g.base_slope_deg = {8, 14};
  g.bumps = 25;
  g.bump_amplitude = {0.15, 0.7};
  g.bump_sigma = {1.2, 3.5};
  g.ridges = 2;
  g.ridge_amplitude = {0.3, 0.8};
  g.ridge_width = {1.5, 3.0};
  g.steep_mounds = 3;
  g.steep_amplitude = {0.8, 1.4};
  g.steep_slope_deg = {38, 45};
  VegetationSpec& v = p.vegetation;
  v.grass_cover = 0.85;
  v.grass_height = {0.05, 0.25};
  v.grass_patch_scale = 4.0;
  v.grass_height_scale = 1.5;
  v.bushes = 10;
  v.bush_radius = {0.5, 1.5};
  v.bush_height = {0.3, 0.6};
  ObstacleSpec& o = p.obstacles;
  o.rocks = 5;
  o.rock_radius = {0.3, 0.7};
  o.rock_height = {0.3, 0.8};
  o.trees = 8;
  o.tree_height = {5, 9};
  o.canopy_radius = {1.5, 3.0};
  return p;
}

// A garden: nearly flat lawn, shrubs, garden stones, a few trees and one steep bank.
PresetSpec garden() {
  PresetSpec p;
  p.name = "garden";
  p.description = "20 m x 20 m garden: 0-4 deg, lawn 0.03-0.10 m, shrubs 0.3-0.6 m, stones, a few trees";
  p.size_x = p.size_y = 20.0;
  GroundSpec& g = p.ground;
  g.base_slope_deg = {0, 4};
  g.bumps = 8;
  g.bump_amplitude = {0.05, 0.2};
  g.bump_sigma = {1.5, 3.0};
  g.steep_mounds = 1;
  g.steep_amplitude = {0.6, 0.9};
  g.steep_slope_deg = {38, 42};
  VegetationSpec& v = p.vegetation;
  v.grass_cover = 0.7;
  v.grass_height = {0.03, 0.10};
  v.grass_penetration = 0.02;
  v.grass_patch_scale = 3.0;
  v.grass_height_scale = 1.0;
  v.bushes = 12;
  v.bush_radius = {0.4, 1.0};
  v.bush_height = {0.3, 0.6};
  ObstacleSpec& o = p.obstacles;
  o.rocks = 4;
  o.rock_radius = {0.25, 0.5};
  o.rock_height = {0.2, 0.5};
  o.trees = 4;
  o.tree_height = {4, 7};
  return p;
}

// A park: gently rolling lawn with scattered trees and a few bushes.
PresetSpec park() {
  PresetSpec p;
  p.name = "park";
  p.description = "40 m x 40 m park: 2-8 deg rolling lawn 0.04-0.15 m, scattered trees, bushes, rocks";
  p.size_x = p.size_y = 40.0;
  GroundSpec& g = p.ground;
  g.base_slope_deg = {2, 8};
  g.bumps = 20;
  g.bump_amplitude = {0.1, 0.5};
  g.bump_sigma = {2.0, 5.0};
  g.ridges = 1;
  g.ridge_amplitude = {0.2, 0.5};
  g.ridge_width = {2.0, 4.0};
  g.steep_mounds = 2;
  g.steep_amplitude = {0.8, 1.2};
  g.steep_slope_deg = {38, 45};
  VegetationSpec& v = p.vegetation;
  v.grass_cover = 0.9;
  v.grass_height = {0.04, 0.15};
  v.grass_patch_scale = 5.0;
  v.grass_height_scale = 2.0;
  v.bushes = 8;
  v.bush_radius = {0.5, 1.5};
  v.bush_height = {0.3, 0.6};
  ObstacleSpec& o = p.obstacles;
  o.rocks = 3;
  o.rock_radius = {0.3, 0.6};
  o.rock_height = {0.3, 0.6};
  o.trees = 14;
  o.tree_height = {6, 12};
  o.canopy_radius = {2.0, 3.5};
  return p;
}

// Sanity check: a level plane under uniform dense grass, nothing else.
PresetSpec flatGrass() {
  PresetSpec p;
  p.name = "flat_grass";
  p.description = "20 m x 20 m level plane under dense grass 0.10-0.20 m; no obstacles, no hazards";
  p.size_x = p.size_y = 20.0;
  VegetationSpec& v = p.vegetation;
  v.grass_cover = 1.0;
  v.grass_height = {0.10, 0.20};
  v.grass_height_scale = 1.5;
  p.obstacles.rocks = 0;
  p.obstacles.trees = 0;
  return p;
}

}  // namespace

std::vector<std::string> presetNames() { return {"hillside", "garden", "park", "flat_grass"}; }

PresetSpec presetSpec(const std::string& name) {
  if (name == "hillside") return hillside();
  if (name == "garden") return garden();
  if (name == "park") return park();
  if (name == "flat_grass") return flatGrass();
  std::string known;
  for (const auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown scene preset '" + name + "' (known: " + known + ")");
}

}  // namespace pe_rrtstar
