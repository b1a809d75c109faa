#pragma once
// How the map's single-layer test (ReturnShape, the steps of the body check) reads the
// returns of generated scenes, against the generator's labels (docs/reliability.md).

#include "pe_rrtstar/scene/scene.h"

#include <cstddef>
#include <limits>

namespace pe_rrtstar::study {

/// Returns in a height band above the true ground, and how many of them ReturnShape reads
/// as a single surface layer, by what the generator says they hit.
struct LayerReading {
  /// Vegetation returns where the scene's tallest vegetation is grass, and bushes.
  std::size_t grass = 0, grass_read = 0;
  std::size_t bush = 0, bush_read = 0;
  std::size_t rock = 0, rock_read = 0;
  std::size_t other = 0, other_read = 0;  ///< trunks, canopy, ground (a return below its own column's ground)
  /// The least and greatest ReturnShape::columnOccupancy() of the maps read.
  double occupancy_min = std::numeric_limits<double>::infinity();
  double occupancy_max = -std::numeric_limits<double>::infinity();
};

/// Reads every return of `scene` whose height above the true ground lies in (low, high]
/// metres with ReturnShape on the scene's map, its grid of side `map_resolution` metres
/// (<= 0: the scene's own resolution, as scene.cfg sets it).
LayerReading readLayers(const Scene& scene, double low, double high, double map_resolution = 0.0);

/// The sum of two readings.
LayerReading operator+(const LayerReading& a, const LayerReading& b);

}  // namespace pe_rrtstar::study
