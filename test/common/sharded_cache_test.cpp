#include "pe_rrtstar/common/sharded_cache.h"

#include <gtest/gtest.h>

#include <cmath>

#include <string>
#include <thread>
#include <vector>

namespace pe_rrtstar {
namespace {

using Key2 = ExactKey<2>;

TEST(ExactKey, ComparesBitForBitWithOneZero) {
  EXPECT_EQ(Key2::of({0.0, 1.0}), Key2::of({-0.0, 1.0}));
  EXPECT_EQ(Key2::Hash{}(Key2::of({0.0, 1.0})), Key2::Hash{}(Key2::of({-0.0, 1.0})));
  EXPECT_FALSE(Key2::of({0.1, 1.0}) == Key2::of({std::nextafter(0.1, 1.0), 1.0}));  // no tolerance
  EXPECT_FALSE(Key2::of({1.0, 2.0}) == Key2::of({2.0, 1.0}));  // order matters
}

TEST(ShardedCache, FindsWhatWasInsertedAndKeepsTheFirstValue) {
  ShardedCache<Key2, std::string> cache(100);
  std::string out = "untouched";
  EXPECT_FALSE(cache.find(Key2::of({1.0, 2.0}), out));
  EXPECT_EQ(out, "untouched");
  cache.insert(Key2::of({1.0, 2.0}), "a");
  cache.insert(Key2::of({1.0, 2.0}), "b");
  ASSERT_TRUE(cache.find(Key2::of({1.0, 2.0}), out));
  EXPECT_EQ(out, "a");
  cache.clear();
  EXPECT_FALSE(cache.find(Key2::of({1.0, 2.0}), out));
}

// Capacity 16 gives each of the 16 shards 2 entries: a third key in a shard empties it.
TEST(ShardedCache, StaysWithinItsCapacity) {
  ShardedCache<Key2, int> cache(16);
  for (int i = 0; i < 1000; ++i) cache.insert(Key2::of({double(i), 0.0}), i);
  int kept = 0, value = 0;
  for (int i = 0; i < 1000; ++i) {
    if (!cache.find(Key2::of({double(i), 0.0}), value)) continue;
    EXPECT_EQ(value, i);
    ++kept;
  }
  EXPECT_GE(kept, 16);  // at least one entry per shard survives the last insertions
  EXPECT_LE(kept, 32);
}

TEST(ShardedCache, TwoThreadsFillAndReadIt) {
  ShardedCache<Key2, int> cache(1u << 12);
  auto work = [&cache](int offset, int& found) {
    int value = 0;
    for (int i = 0; i < 2000; ++i) {
      const Key2 key = Key2::of({double((i + offset) % 2000), 1.0});
      if (cache.find(key, value)) {
        found += value == (i + offset) % 2000;
      } else {
        cache.insert(key, (i + offset) % 2000);
      }
    }
  };
  int found_a = 0, found_b = 0;
  std::thread a([&] { work(0, found_a); });
  std::thread b([&] { work(1000, found_b); });
  a.join();
  b.join();
  int value = 0, all = 0;
  for (int i = 0; i < 2000; ++i) all += cache.find(Key2::of({double(i), 1.0}), value) && value == i;
  EXPECT_EQ(all, 2000);
}

}  // namespace
}  // namespace pe_rrtstar
