#pragma once
/// \file
/// Small, seedable random number generation that gives the same stream on every platform.

#include <cstdint>

namespace pe_rrtstar {

/// SplitMix64 (Steele, Lea, Flood 2014): a 64-bit generator with a one-word state, cheap to
/// create, so that each query can own a generator seeded from its inputs. Results are then
/// independent of the order and the thread in which queries run.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-32 for n < 2^32).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }

  /// Uniform double in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

 private:
  std::uint64_t state_;
};

/// Mixes several words into one seed (order-sensitive).
inline std::uint64_t mixSeed(std::uint64_t a, std::uint64_t b) {
  return SplitMix64(a ^ (b + 0x9E3779B97F4A7C15ULL + (a << 6) + (a >> 2))).next();
}

}  // namespace pe_rrtstar
