#pragma once
/// \file
/// A bounded, sharded, thread-safe cache, and a key made of exact doubles.

#include "pe_rrtstar/common/random.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace pe_rrtstar {

/// N doubles as one key, compared bit for bit: a cached result belongs to exactly these
/// inputs, with no tolerance. +0.0 and −0.0 are one value.
template <std::size_t N>
struct ExactKey {
  std::array<std::uint64_t, N> bits{};

  static ExactKey of(const std::array<double, N>& values) {
    ExactKey k;
    for (std::size_t i = 0; i < N; ++i) {
      const double v = values[i] + 0.0;  // −0.0 + 0.0 is +0.0
      std::memcpy(&k.bits[i], &v, sizeof v);
    }
    return k;
  }
  bool operator==(const ExactKey& o) const { return bits == o.bits; }

  struct Hash {
    std::size_t operator()(const ExactKey& k) const {
      std::uint64_t h = SplitMix64(k.bits[0]).next();
      for (std::size_t i = 1; i < N; ++i) h = mixSeed(h, k.bits[i]);
      return static_cast<std::size_t>(h);
    }
  };
};

/// A map from Key to Value that many threads query and fill at once. The keys are spread
/// over 16 shards by their hash, each with its own lock, so concurrent queries rarely wait.
/// A shard holding capacity/16 + 1 entries is emptied before its next insertion: planning
/// revisits recent keys, and a cold restart costs one recomputation per key.
template <class Key, class Value, class Hash = typename Key::Hash>
class ShardedCache {
 public:
  explicit ShardedCache(std::size_t capacity) : shard_capacity_(capacity / kShards + 1) {}

  /// Copies the value cached for `key` into `out` and returns true; false (out untouched)
  /// if there is none.
  bool find(const Key& key, Value& out) const {
    const Shard& s = shardOf(key);
    std::lock_guard<std::mutex> lock(s.mutex);
    const auto it = s.entries.find(key);
    if (it == s.entries.end()) return false;
    out = it->second;
    return true;
  }

  /// Caches `value` for `key` unless a value is cached for it already.
  void insert(const Key& key, Value value) {
    Shard& s = shardOf(key);
    std::lock_guard<std::mutex> lock(s.mutex);
    if (s.entries.size() >= shard_capacity_) s.entries.clear();
    s.entries.emplace(key, std::move(value));
  }

  void clear() {
    for (Shard& s : shards_) {
      std::lock_guard<std::mutex> lock(s.mutex);
      s.entries.clear();
    }
  }

 private:
  static constexpr std::size_t kShards = 16;
  struct Shard {
    mutable std::mutex mutex;
    std::unordered_map<Key, Value, Hash> entries;
  };
  const Shard& shardOf(const Key& k) const { return shards_[Hash{}(k) % kShards]; }
  Shard& shardOf(const Key& k) { return shards_[Hash{}(k) % kShards]; }

  std::size_t shard_capacity_;
  std::array<Shard, kShards> shards_;
};

}  // namespace pe_rrtstar
