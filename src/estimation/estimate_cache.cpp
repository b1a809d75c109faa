#include "estimate_cache.h"

#include "pe_rrtstar/common/random.h"

#include <cstring>

namespace pe_rrtstar {

EstimateCache::Key EstimateCache::keyOf(double x, double y) {
  Key k;
  // +0.0 and −0.0 are one location.
  x += 0.0;
  y += 0.0;
  std::memcpy(&k.x, &x, sizeof x);
  std::memcpy(&k.y, &y, sizeof y);
  return k;
}

std::size_t EstimateCache::KeyHash::operator()(const Key& k) const {
  return static_cast<std::size_t>(mixSeed(k.x, k.y));
}

std::optional<TerrainEstimate> EstimateCache::find(double x, double y) const {
  const Key k = keyOf(x, y);
  const Shard& s = shardOf(k);
  std::lock_guard<std::mutex> lock(s.mutex);
  const auto it = s.entries.find(k);
  if (it == s.entries.end()) return std::nullopt;
  return it->second;
}

void EstimateCache::insert(const TerrainEstimate& e) {
  const Key k = keyOf(e.x, e.y);
  Shard& s = shardOf(k);
  std::lock_guard<std::mutex> lock(s.mutex);
  if (s.entries.size() >= shard_capacity_) s.entries.clear();
  s.entries.emplace(k, e);
}

void EstimateCache::clear() {
  for (Shard& s : shards_) {
    std::lock_guard<std::mutex> lock(s.mutex);
    s.entries.clear();
  }
}

}  // namespace pe_rrtstar
