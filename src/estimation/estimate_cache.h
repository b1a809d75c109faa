#pragma once
// Internal: a bounded, sharded, thread-safe cache of estimates keyed by exact (x, y).

#include "pe_rrtstar/estimation/terrain_estimate.h"

#include <array>
#include <cstdint>
#include <mutex>
#include <optional>
#include <unordered_map>

namespace pe_rrtstar {

/// Each shard has its own lock, so concurrent queries rarely wait. A full shard is emptied
/// (planning revisits recent locations; a cold restart costs one recomputation each).
class EstimateCache {
 public:
  explicit EstimateCache(std::size_t capacity) : shard_capacity_(capacity / kShards + 1) {}

  std::optional<TerrainEstimate> find(double x, double y) const;
  void insert(const TerrainEstimate& e);
  void clear();

 private:
  static constexpr std::size_t kShards = 16;
  struct Key {
    std::uint64_t x, y;
    bool operator==(const Key& o) const { return x == o.x && y == o.y; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const;
  };
  struct Shard {
    mutable std::mutex mutex;
    std::unordered_map<Key, TerrainEstimate, KeyHash> entries;
  };
  static Key keyOf(double x, double y);
  const Shard& shardOf(const Key& k) const { return shards_[KeyHash{}(k) % kShards]; }
  Shard& shardOf(const Key& k) { return shards_[KeyHash{}(k) % kShards]; }

  std::size_t shard_capacity_;
  std::array<Shard, kShards> shards_;
};

}  // namespace pe_rrtstar
