#pragma once
// Internal: the estimator's cache of estimates, keyed by the exact query (x, y).

#include "pe_rrtstar/common/sharded_cache.h"
#include "pe_rrtstar/estimation/terrain_estimate.h"

namespace pe_rrtstar {

/// A class (not an alias) so that splane_estimator.h can declare it ahead.
class EstimateCache : public ShardedCache<ExactKey<2>, TerrainEstimate> {
 public:
  using ShardedCache::ShardedCache;
  static ExactKey<2> keyOf(double x, double y) { return ExactKey<2>::of({x, y}); }
};

}  // namespace pe_rrtstar
