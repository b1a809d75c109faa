// One S-Plane estimate on the 2 cm hillside scene: cold (a cache miss computes the
// Surf-Plane, both GPs, the fusion, the rigid-point share and τ) and cached; and, side by
// side, cold with the Surf-Plane's tilt disc at tilt_radius_factor = Arg / 100 (100: the
// fit's own disc) to price the wider disc, and cold in pf mode (the PF-RRT* baseline's
// estimate: the Surf-Plane alone).

#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/scene/scene.h"

#include <benchmark/benchmark.h>

#include <map>
#include <memory>

namespace {

using namespace pe_rrtstar;

constexpr int kTiltFactors[] = {100, 150, 175, 200};

struct Fixture {
  Scene scene = generateScene(presetSpec("hillside"), 1);
  std::shared_ptr<const PointCloudMap> map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(scene.points));
  std::unique_ptr<SPlaneEstimator> estimator;
  std::unique_ptr<SPlaneEstimator> pf;
  std::map<int, std::unique_ptr<SPlaneEstimator>> by_tilt_factor;  // key: factor × 100; not the default's
  std::vector<Eigen::Vector2d> queries;

  Fixture() {
    const EstimatorParameters p = sceneEstimatorParameters(scene);  // as scene.cfg sets them
    estimator = std::make_unique<SPlaneEstimator>(map, scene.trajectory, p);
    EstimatorParameters surface_only = p;
    surface_only.mode = EstimatorMode::kPf;
    pf = std::make_unique<SPlaneEstimator>(map, scene.trajectory, surface_only);
    for (const int percent : kTiltFactors) {
      EstimatorParameters factor = p;
      factor.surf.tilt_radius_factor = percent / 100.0;
      if (factor.surf.tilt_radius_factor != p.surf.tilt_radius_factor)
        by_tilt_factor[percent] = std::make_unique<SPlaneEstimator>(map, scene.trajectory, factor);
    }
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

void BM_EstimateColdTiltFactor(benchmark::State& state) {
  const Fixture& f = fixture();
  const auto it = f.by_tilt_factor.find(static_cast<int>(state.range(0)));
  coldEstimates(state, it != f.by_tilt_factor.end() ? *it->second : *f.estimator);
}
BENCHMARK(BM_EstimateColdTiltFactor)->Arg(100)->Arg(150)->Arg(175)->Arg(200);

void BM_EstimateColdPf(benchmark::State& state) { coldEstimates(state, *fixture().pf); }
BENCHMARK(BM_EstimateColdPf);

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
