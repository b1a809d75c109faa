// Radius query, Surf-Plane fit and map loading on a 30 m × 30 m vegetated cloud at 2 cm.
// PCL's RANSAC plane fit on the same points is measured beside ours as the reference.

#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/map/cloud_file.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/plane/surf_plane.h"

#include <benchmark/benchmark.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/ransac.h>
#include <pcl/sample_consensus/sac_model_plane.h>

#include <cmath>
#include <filesystem>
#include <memory>

namespace {

using pe_rrtstar::PointCloudMap;
using pe_rrtstar::SplitMix64;

constexpr double kSize = 30.0;
constexpr double kSpacing = 0.02;

double groundHeight(double x, double y) {
  return 0.8 * std::sin(0.21 * x) * std::cos(0.17 * y) + 0.05 * x + 0.3 * std::exp(-((x - 12) * (x - 12) + (y - 18) * (y - 18)) / 20.0);
}

// Vegetation height in metres: smooth patches of grass (0.05–0.25 m) covering about 60%.
double vegetationHeight(double x, double y) {
  const double m = std::sin(0.6 * x + 1.3) * std::sin(0.45 * y) + 0.3 * std::sin(1.7 * x * 0.3 + y * 0.2);
  return m > -0.2 ? 0.05 + 0.2 * std::min(1.0, (m + 0.2) / 1.2) : 0.0;
}

// About 3 M points: the ground, and in vegetation a canopy-top return, returns inside the
// canopy and a rare ground return, with 1 cm range noise.
std::vector<Eigen::Vector3d> makeVegetatedCloud() {
  SplitMix64 rng(42);
  auto noise = [&rng] { return 0.01 * (rng.uniform() + rng.uniform() + rng.uniform() - 1.5) * 2.0; };
  std::vector<Eigen::Vector3d> pts;
  pts.reserve(3500000);
  const int n = static_cast<int>(kSize / kSpacing);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = (i + rng.uniform()) * kSpacing, y = (j + rng.uniform()) * kSpacing;
      const double g = groundHeight(x, y), h = vegetationHeight(x, y);
      if (h <= 0.0) {
        pts.emplace_back(x, y, g + noise());
        continue;
      }
      pts.emplace_back(x, y, g + h + noise());
      if (rng.uniform() < 0.5) pts.emplace_back(x, y, g + h * (1.0 - 0.5 * rng.uniform()) + noise());
      if (rng.uniform() < 0.1) pts.emplace_back(x, y, g + noise());
    }
  }
  return pts;
}

const std::vector<Eigen::Vector3d>& cloud() {
  static const std::vector<Eigen::Vector3d> pts = makeVegetatedCloud();
  return pts;
}

const PointCloudMap& map() {
  static const PointCloudMap m = PointCloudMap::fromPoints(cloud());
  return m;
}

// Query locations inside the cloud, away from its border.
std::vector<Eigen::Vector2d> queries(std::size_t n) {
  SplitMix64 rng(7);
  std::vector<Eigen::Vector2d> q(n);
  for (auto& p : q) p = {1.0 + 28.0 * rng.uniform(), 1.0 + 28.0 * rng.uniform()};
  return q;
}

void BM_CylinderQuery(benchmark::State& state) {
  const auto q = queries(4096);
  std::vector<Eigen::Vector3f> out;
  std::size_t i = 0, total = 0;
  for (auto _ : state) {
    out.clear();
    map().cylinderQuery(q[i].x(), q[i].y(), 0.15, out);
    total += out.size();
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) % q.size();
  }
  state.counters["points_per_query"] = static_cast<double>(total) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_CylinderQuery);

void fits(benchmark::State& state, const pe_rrtstar::SurfPlaneOptions& options) {
  const auto q = queries(4096);
  const pe_rrtstar::SurfPlaneFitter fitter(map(), options);
  pe_rrtstar::SurfPlaneWorkspace workspace;
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fitter.fit(q[i].x(), q[i].y(), workspace));
    i = (i + 1) % q.size();
  }
}

void BM_SurfPlaneFit(benchmark::State& state) { fits(state, pe_rrtstar::SurfPlaneOptions{}); }
BENCHMARK(BM_SurfPlaneFit);

// The same fits without the density gradient, as the pf estimator and tilt_trend = 0 fit:
// the difference is what ∇K costs.
void BM_SurfPlaneFitWithoutDensityGradient(benchmark::State& state) {
  pe_rrtstar::SurfPlaneOptions options;
  options.measure_density_gradient = false;
  fits(state, options);
}
BENCHMARK(BM_SurfPlaneFitWithoutDensityGradient);

// The same fits without a workspace: what a caller pays for each fit allocating its buffers.
void BM_SurfPlaneFitOwnBuffers(benchmark::State& state) {
  const auto q = queries(4096);
  const pe_rrtstar::SurfPlaneFitter fitter(map(), pe_rrtstar::SurfPlaneOptions{});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fitter.fit(q[i].x(), q[i].y()));
    i = (i + 1) % q.size();
  }
}
BENCHMARK(BM_SurfPlaneFitOwnBuffers);

// PCL's RANSAC (plane model, same 2 cm threshold, 100 iterations, no refinement) on the
// points of the same cylinders: the reference the lean fit is compared with.
void BM_PclRansacPlaneReference(benchmark::State& state) {
  const auto q = queries(4096);
  std::vector<Eigen::Vector3f> pts;
  std::size_t i = 0;
  for (auto _ : state) {
    pts.clear();
    map().cylinderQuery(q[i].x(), q[i].y(), 0.15, pts);
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (const auto& p : pts) cloud->push_back({p.x(), p.y(), p.z()});
    auto model = std::make_shared<pcl::SampleConsensusModelPlane<pcl::PointXYZ>>(cloud);
    pcl::RandomSampleConsensus<pcl::PointXYZ> ransac(model, 0.02);
    ransac.setMaxIterations(100);
    benchmark::DoNotOptimize(ransac.computeModel());
    i = (i + 1) % q.size();
  }
}
BENCHMARK(BM_PclRansacPlaneReference);

void BM_IndexBuildFromMemory(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(PointCloudMap::fromPoints(cloud()).size());
  state.counters["points"] = static_cast<double>(cloud().size());
}
BENCHMARK(BM_IndexBuildFromMemory)->Unit(benchmark::kMillisecond)->Iterations(3);

// Loading a binary PCD of 4 M points and building the index.
void BM_LoadAndIndex4M(benchmark::State& state) {
  const std::string path = (std::filesystem::temp_directory_path() / "pe_rrtstar_bench_4m.pcd").string();
  std::vector<Eigen::Vector3d> pts = cloud();
  SplitMix64 rng(3);
  while (pts.size() < 4000000) pts.emplace_back(kSize * rng.uniform(), kSize * rng.uniform(), rng.uniform());
  pts.resize(4000000);
  pe_rrtstar::writeCloudFile(path, pts, pe_rrtstar::CloudFileEncoding::kPcdBinary);
  for (auto _ : state) benchmark::DoNotOptimize(PointCloudMap::load(path).size());
  std::filesystem::remove(path);
  state.counters["points"] = 4e6;
}
BENCHMARK(BM_LoadAndIndex4M)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
