#include "return_shape_study.h"

#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/map/return_shape.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

namespace pe_rrtstar::study {
namespace {

using Key = std::array<std::uint32_t, 3>;  // a local point's float bits

Key keyOf(const Eigen::Vector3f& p) {
  Key k;
  std::memcpy(k.data(), p.data(), sizeof k);
  return k;
}

}  // namespace

LayerReading readLayers(const Scene& scene, double low, double high, double map_resolution) {
  const auto map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(scene.points));
  // The map keeps each return as float in its local frame and reorders them: find each
  // local point's label by those bits (a duplicate return takes the first label).
  std::vector<std::pair<Key, ReturnKind>> labels;
  labels.reserve(scene.points.size());
  for (std::size_t i = 0; i < scene.points.size(); ++i) labels.emplace_back(keyOf(map->toLocal(scene.points[i])), scene.kinds[i]);
  std::stable_sort(labels.begin(), labels.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  const ReturnShape shape(map, map_resolution > 0.0 ? map_resolution : scene.options.resolution);
  LayerReading r;
  r.occupancy_min = r.occupancy_max = shape.columnOccupancy();
  const auto& points = map->local().points();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector3d p = map->toInput(points[i]);
    const double h = p.z() - scene.terrain.groundHeight(p.x(), p.y());
    if (!(h > low && h <= high)) continue;
    const Key key = keyOf(points[i]);
    const auto it = std::lower_bound(labels.begin(), labels.end(), key,
                                     [](const auto& a, const Key& k) { return a.first < k; });
    if (it == labels.end() || it->first != key) throw std::logic_error("return shape study: a map point has no label");
    const ReturnKind kind = it->second;
    const bool read = shape.singleLayer(i);
    if (kind == ReturnKind::kVegetation && scene.terrain.vegetation(p.x(), p.y()).kind == VegetationKind::kBush) {
      ++r.bush;
      r.bush_read += read;
    } else if (kind == ReturnKind::kVegetation) {
      ++r.grass;
      r.grass_read += read;
    } else if (kind == ReturnKind::kRock) {
      ++r.rock;
      r.rock_read += read;
    } else {
      ++r.other;
      r.other_read += read;
    }
  }
  return r;
}

LayerReading operator+(const LayerReading& a, const LayerReading& b) {
  return {a.grass + b.grass,
          a.grass_read + b.grass_read,
          a.bush + b.bush,
          a.bush_read + b.bush_read,
          a.rock + b.rock,
          a.rock_read + b.rock_read,
          a.other + b.other,
          a.other_read + b.other_read,
          std::min(a.occupancy_min, b.occupancy_min),
          std::max(a.occupancy_max, b.occupancy_max)};
}

}  // namespace pe_rrtstar::study
