// One S-Plane estimate on the 2 cm hillside scene: cold (a cache miss computes the
// Surf-Plane, both GPs, the fusion, the rigid-point share and τ) and cached; and, side by
// side, cold with the density gradient measured over the fit's own disc
// (gradient_radius_factor 1, as before the sixth session) to price the wider disc.

#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/scene/scene.h"

#include <benchmark/benchmark.h>

#include <memory>

namespace {

using namespace pe_rrtstar;

struct Fixture {
  Scene scene = generateScene(presetSpec("hillside"), 1);
  std::shared_ptr<const PointCloudMap> map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(scene.points));
  std::unique_ptr<SPlaneEstimator> estimator, own_disc;
  std::vector<Eigen::Vector2d> queries;

  Fixture() {
    EstimatorParameters p;
    p.base_height = scene.spec.drive.base_height;
    estimator = std::make_unique<SPlaneEstimator>(map, scene.trajectory, p);
    p.surf.gradient_radius_factor = 1.0;
    own_disc = std::make_unique<SPlaneEstimator>(map, scene.trajectory, p);
    SplitMix64 rng(11);
    for (int i = 0; i < 100000; ++i)
      queries.emplace_back(scene.lower.x() + 0.5 + (scene.upper.x() - scene.lower.x() - 1.0) * rng.uniform(),
                           scene.lower.y() + 0.5 + (scene.upper.y() - scene.lower.y() - 1.0) * rng.uniform());
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void coldEstimates(benchmark::State& state, const SPlaneEstimator& estimator) {
  auto& f = fixture();
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = f.queries[i++ % f.queries.size()];
    benchmark::DoNotOptimize(estimator.compute(q.x(), q.y()));
  }
  state.counters["map_points"] = static_cast<double>(f.map->size());
}

void BM_EstimateCold(benchmark::State& state) { coldEstimates(state, *fixture().estimator); }
BENCHMARK(BM_EstimateCold);

void BM_EstimateColdOwnGradientDisc(benchmark::State& state) { coldEstimates(state, *fixture().own_disc); }
BENCHMARK(BM_EstimateColdOwnGradientDisc);

void BM_EstimateCached(benchmark::State& state) {
  auto& f = fixture();
  constexpr std::size_t kHot = 1024;
  for (std::size_t i = 0; i < kHot; ++i) f.estimator->estimate(f.queries[i].x(), f.queries[i].y());
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& q = f.queries[i++ % kHot];
    benchmark::DoNotOptimize(f.estimator->estimate(q.x(), q.y()));
  }
}
BENCHMARK(BM_EstimateCached);

}  // namespace

BENCHMARK_MAIN();
