// bench_nearest_neighbors: PE-RRT*'s planar grid against OMPL's GNAT (RRTstar's default),
// on the queries RRT* makes: k nearest of a new sample and the nearest one, over n motions
// uniform in a 30 m square. OMPL's RRT* asks for k = k_rrt·log n neighbours, k_rrt =
// rewire_factor·2^(d+1)·e·(1 + 1/d): about 350 at 20 000 motions in 2D (rewire factor 1.1);
// k = 40 is a small-k reference.

#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/ompl/planar_nearest_neighbors.h"

#include <benchmark/benchmark.h>

#include <iostream>  // before OMPL's GNAT header, which uses std::cout without it

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <memory>
#include <vector>

namespace {

struct Item {
  Eigen::Vector2d p;
};

std::vector<Item> uniformItems(std::size_t n, std::uint64_t seed) {
  pe_rrtstar::SplitMix64 rng(seed);
  std::vector<Item> items(n);
  for (Item& i : items) i.p = {rng.uniform() * 30.0, rng.uniform() * 30.0};
  return items;
}

std::unique_ptr<ompl::NearestNeighbors<const Item*>> make(bool grid) {
  if (grid)
    return std::make_unique<pe_rrtstar::ompl_layer::PlanarNearestNeighbors<const Item*>>(
        [](const Item* const& i) { return i->p; });
  auto gnat = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<const Item*>>();
  gnat->setDistanceFunction([](const Item* a, const Item* b) { return (a->p - b->p).norm(); });
  return gnat;
}

// state.range(0): elements; state.range(1): 1 for the grid, 0 for GNAT; state.range(2): k.
void BM_NearestK(benchmark::State& state) {
  const auto items = uniformItems(static_cast<std::size_t>(state.range(0)), 3);
  const auto queries = uniformItems(4096, 5);
  auto nn = make(state.range(1) == 1);
  for (const Item& i : items) nn->add(&i);
  std::vector<const Item*> out;
  std::size_t q = 0;
  for (auto _ : state) {
    nn->nearestK(&queries[q++ % queries.size()], static_cast<std::size_t>(state.range(2)), out);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_NearestK)->ArgNames({"n", "grid", "k"})->ArgsProduct({{1000, 10000, 30000}, {0, 1}, {40, 350}});

void BM_Nearest(benchmark::State& state) {
  const auto items = uniformItems(static_cast<std::size_t>(state.range(0)), 3);
  const auto queries = uniformItems(4096, 5);
  auto nn = make(state.range(1) == 1);
  for (const Item& i : items) nn->add(&i);
  std::size_t q = 0;
  for (auto _ : state) benchmark::DoNotOptimize(nn->nearest(&queries[q++ % queries.size()]));
}
BENCHMARK(BM_Nearest)->ArgNames({"n", "grid"})->ArgsProduct({{1000, 10000, 30000}, {0, 1}});

// Building a tree of n elements one by one (the grid's rebuilds included).
void BM_AddAll(benchmark::State& state) {
  const auto items = uniformItems(static_cast<std::size_t>(state.range(0)), 3);
  for (auto _ : state) {
    auto nn = make(state.range(1) == 1);
    for (const Item& i : items) nn->add(&i);
    benchmark::DoNotOptimize(nn->size());
  }
}
BENCHMARK(BM_AddAll)->ArgNames({"n", "grid"})->ArgsProduct({{10000}, {0, 1}})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
