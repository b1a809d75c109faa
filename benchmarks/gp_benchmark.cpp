// MV-GPR (paper IV-A, IV-C): hyperparameter fit (cold and warm) and one prediction at
// N = 200, on a robot's trajectory: 200 poses 0.1 m apart on a curved drive, outputs
// (z, roll, pitch) of a smooth terrain with odometry noise.

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/gp/fit.h"
#include "pe_rrtstar/gp/mvgpr.h"

#include <benchmark/benchmark.h>

#include <cmath>

namespace {

using namespace pe_rrtstar;

constexpr int kN = 200;
constexpr double kSpacing = 0.1;

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    const double u1 = 1.0 - rng_.uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * rng_.uniform());
  }

 private:
  SplitMix64 rng_;
};

double terrain(double x, double y) { return 0.4 * std::sin(0.3 * x) * std::cos(0.25 * y) + 0.03 * x; }

// Poses first..first+count of a drive along an arc, at a UTM-like offset; rows (x, y) and
// (z, roll, pitch) from the terrain's height and gradient, plus noise.
struct Trajectory {
  Eigen::MatrixXd x, y;
  Eigen::VectorXd noise;
};

Trajectory trajectory(int first, int count) {
  Trajectory t;
  t.x.resize(count, 2);
  t.y.resize(count, 3);
  t.noise.resize(count);
  Gaussian g(0x5eed);
  for (int skip = 0; skip < 3 * first; ++skip) g();  // the same noise on the same pose
  for (int k = 0; k < count; ++k) {
    const double s = kSpacing * (first + k), kappa = 0.05;  // an arc of 20 m radius
    const double px = std::sin(kappa * s) / kappa, py = (1.0 - std::cos(kappa * s)) / kappa;
    const double h = 1e-3;
    const double gx = (terrain(px + h, py) - terrain(px - h, py)) / (2 * h);
    const double gy = (terrain(px, py + h) - terrain(px, py - h)) / (2 * h);
    t.x.row(k) << 512000.0 + px, 5403000.0 + py;
    t.y.row(k) << terrain(px, py) + 0.01 * g(), std::atan(gy) + 0.005 * g(), -std::atan(gx) + 0.005 * g();
    t.noise(k) = 1e-4 * (1.0 + (k % 7));
  }
  return t;
}

// Times fitMvGpr on `t` (warm-started from `warm` if given) and reports how many
// likelihood evaluations the optimiser took.
void timeMvGprFits(benchmark::State& state, const Trajectory& t, const GpFitOptions& o,
                   const GpHyperparameters* warm = nullptr) {
  int evaluations = 0;
  for (auto _ : state) {
    GpFitResult r = fitMvGpr(t.x, t.y, o, warm);
    evaluations = r.evaluations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["evaluations"] = evaluations;
}

void BM_MvGprColdFit(benchmark::State& state) {
  const Trajectory t = trajectory(0, kN);
  const GpFitOptions o;
  timeMvGprFits(state, t, o);
}
BENCHMARK(BM_MvGprColdFit)->Unit(benchmark::kMillisecond);

// The paper's parametrisation: Ω = ΦΦᵀ searched jointly with (l, sn2), 8 parameters.
void BM_MvGprColdFitJointOmega(benchmark::State& state) {
  const Trajectory t = trajectory(0, kN);
  GpFitOptions o;
  o.omega = GpOmegaEstimate::kJoint;
  timeMvGprFits(state, t, o);
}
BENCHMARK(BM_MvGprColdFitJointOmega)->Unit(benchmark::kMillisecond);

// The window moved on by 5 poses (0.5 m); warm start from the previous window's optimum.
void BM_MvGprWarmRefit(benchmark::State& state) {
  const Trajectory before = trajectory(0, kN), after = trajectory(5, kN);
  const GpFitOptions o;
  const GpHyperparameters previous = fitMvGpr(before.x, before.y, o).model.hyperparameters();
  timeMvGprFits(state, after, o, &previous);
}
BENCHMARK(BM_MvGprWarmRefit)->Unit(benchmark::kMillisecond);

void BM_HeteroscedasticColdFit(benchmark::State& state) {
  const Trajectory t = trajectory(0, kN);
  const GpFitOptions o;
  for (auto _ : state) benchmark::DoNotOptimize(fitHeteroscedasticGp(t.x, t.y.col(0), t.noise, o));
}
BENCHMARK(BM_HeteroscedasticColdFit)->Unit(benchmark::kMillisecond);

void BM_HeteroscedasticWarmRefit(benchmark::State& state) {
  const Trajectory before = trajectory(0, kN), after = trajectory(5, kN);
  const GpFitOptions o;
  const GpHyperparameters previous =
      fitHeteroscedasticGp(before.x, before.y.col(0), before.noise, o).model.hyperparameters();
  for (auto _ : state)
    benchmark::DoNotOptimize(fitHeteroscedasticGp(after.x, after.y.col(0), after.noise, o, &previous));
}
BENCHMARK(BM_HeteroscedasticWarmRefit)->Unit(benchmark::kMillisecond);

// Training with given hyperparameters: Cholesky, α and the precomputed inverse.
void BM_GpModelTrain(benchmark::State& state) {
  const Trajectory t = trajectory(0, kN);
  const GpHyperparameters h = fitMvGpr(t.x, t.y, GpFitOptions{}).model.hyperparameters();
  const auto solve = static_cast<GpVarianceSolve>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(GpModel(t.x, t.y, h, Eigen::VectorXd(), solve));
}
BENCHMARK(BM_GpModelTrain)->Arg(0)->Arg(1)->ArgNames({"triangular"})->Unit(benchmark::kMicrosecond);

// One prediction (mean + variance of z, roll, pitch) near the end of the trajectory.
// Arg 0: precomputed K′⁻¹; arg 1: triangular solve.
void BM_GpPredict(benchmark::State& state) {
  const Trajectory t = trajectory(0, kN);
  GpFitOptions o;
  o.variance_solve = static_cast<GpVarianceSolve>(state.range(0));
  const GpFitResult fit = fitMvGpr(t.x, t.y, o);
  Eigen::VectorXd mean(3), variance(3);
  Eigen::Vector2d q = t.x.row(kN - 1).transpose() + Eigen::Vector2d(0.5, 0.3);
  for (auto _ : state) {
    fit.model.predict(q, mean, variance);
    benchmark::DoNotOptimize(mean.data());
    benchmark::DoNotOptimize(variance.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_GpPredict)->Arg(0)->Arg(1)->ArgNames({"triangular"})->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
