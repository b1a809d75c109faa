#include "accuracy_study.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/scene/scene.h"

#include <chrono>
#include <cmath>
#include <limits>

namespace pe_rrtstar::study {
namespace {

struct Accumulator {
  std::size_t n = 0, none = 0, tilted = 0;
  double z2 = 0.0, r2 = 0.0, p2 = 0.0;

  void add(const TerrainEstimate& e, const SceneTerrain& truth) {
    if (!e.has_surface) {
      ++none;
      return;
    }
    const RollPitch t = rollPitchFromNormal(truth.groundNormal(e.x, e.y));
    const double dz = e.support.z - truth.groundHeight(e.x, e.y);
    z2 += dz * dz;
    r2 += (e.support.roll - t.roll) * (e.support.roll - t.roll);
    p2 += (e.support.pitch - t.pitch) * (e.support.pitch - t.pitch);
    const double cos_error = normalFromRollPitch({e.support.roll, e.support.pitch}).dot(truth.groundNormal(e.x, e.y));
    tilted += cos_error < std::cos(radians(10.0));
    ++n;
  }

  ModeErrors result() const {
    const double k = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
    return {n, none, std::sqrt(z2 * k), std::sqrt(r2 * k), std::sqrt(p2 * k), tilted};
  }
};

// Sums of VegetationErrors' terms.
struct VegetationAccumulator {
  std::size_t n = 0;
  double height = 0.0, e_true = 0.0, e_visible = 0.0, e2_visible = 0.0;

  void add(const TerrainEstimate& e, const VegetationSample& v) {
    if (!e.has_surface) return;
    const double visible = e.vegetation_height - (v.height - v.penetration);
    height += v.height;
    e_true += e.vegetation_height - v.height;
    e_visible += visible;
    e2_visible += visible * visible;
    ++n;
  }

  VegetationErrors result() const {
    const double k = n > 0 ? 1.0 / static_cast<double>(n) : 0.0;
    return {n, height * k, e_true * k, e_visible * k, std::sqrt(e2_visible * k)};
  }
};

double distanceToDrive(const Scene& scene, const Eigen::Vector2d& p) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& q : scene.true_drive) best = std::min(best, (q - p).norm());
  return best;
}

// A bush's rim passes within r of p.
bool nearBushRim(const SceneTerrain& t, const Eigen::Vector2d& p, double r) {
  for (const auto& b : t.bushes())
    if (std::abs((p - Eigen::Vector2d(b.x, b.y)).norm() - b.radius) < r) return true;
  return false;
}

// Nothing rigid or bushy reaches into the disc of radius r around p.
bool clearDisc(const SceneTerrain& t, const Eigen::Vector2d& p, double r) {
  for (const auto& o : t.obstacles())
    if (clearance(o, p) < r + 0.05) return false;
  for (const auto& b : t.bushes())
    if ((p - Eigen::Vector2d(b.x, b.y)).norm() < b.radius + r + 0.05) return false;
  return true;
}

EstimatorParameters forMode(EstimatorParameters p, EstimatorMode mode, const Scene& scene) {
  const EstimatorParameters from_scene = sceneEstimatorParameters(scene);  // as scene.cfg sets them
  p.mode = mode;
  p.base_height = from_scene.base_height;
  p.map_resolution = from_scene.map_resolution;
  p.surf.inlier_threshold = from_scene.surf.inlier_threshold;
  return p;
}

}  // namespace

SceneAccuracy runScene(const std::string& preset, std::uint64_t seed, const EstimatorParameters& base,
                       const SceneOptions& scene_options) {
  const Scene scene = generateScene(presetSpec(preset), seed, scene_options);
  const SceneTerrain& truth = scene.terrain;
  auto map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(scene.points));
  const SPlaneEstimator pe(map, scene.trajectory, forMode(base, EstimatorMode::kPe, scene));
  const SPlaneEstimator pf(map, scene.trajectory, forMode(base, EstimatorMode::kPf, scene));
  const SPlaneEstimator pro(nullptr, scene.trajectory, forMode(base, EstimatorMode::kPro, scene));
  const double r = pe.parameters().surf.radius;
  // Its own pe estimator, so that its nodes' estimates do not warm pe's timed cache.
  const LatticeTerrainEstimator pe_lattice(
      std::make_shared<const SPlaneEstimator>(map, scene.trajectory, forMode(base, EstimatorMode::kPe, scene)),
      LatticeTerrainEstimator::sideForResolution(r));

  SceneAccuracy out;
  out.preset = preset;
  out.seed = seed;
  Accumulator pe_far, pf_far, pro_far, pe_near, pro_near, pe_lattice_far, pe_bush_rim;
  VegetationAccumulator grass_height, bush_height;
  double seconds = 0.0;
  SplitMix64 rng(mixSeed(seed, 0xACC));
  const Eigen::Vector2d lo = scene.lower.array() + 0.5, hi = scene.upper.array() - 0.5;
  for (int i = 0; i < 4000; ++i) {
    const Eigen::Vector2d p(lo.x() + (hi.x() - lo.x()) * rng.uniform(), lo.y() + (hi.y() - lo.y()) * rng.uniform());
    const VegetationSample vegetation = truth.vegetation(p.x(), p.y());
    const double veg = vegetation.height;
    const double d = distanceToDrive(scene, p);
    if (veg <= 0.02 || d > 10.0 || truth.trunkAt(p.x(), p.y()) >= 0 || truth.rockAt(p.x(), p.y()) >= 0) continue;
    bool near_obstacle = false;
    for (const auto& o : truth.obstacles()) near_obstacle |= clearance(o, p) < r;
    if (near_obstacle) continue;
    const auto t0 = std::chrono::steady_clock::now();
    const TerrainEstimate e = pe.estimate(p.x(), p.y());
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    pe_far.add(e, truth);
    if (e.has_surface) {
      out.pe_tilt_from_ring += e.tilt_from_ring;
      out.pe_angles_gated += e.angles_gated;
    }
    if (vegetation.kind == VegetationKind::kGrass) grass_height.add(e, vegetation);
    if (vegetation.kind == VegetationKind::kBush) bush_height.add(e, vegetation);
    if (nearBushRim(truth, p, pe.parameters().surf.tiltRadius())) pe_bush_rim.add(e, truth);
    pf_far.add(pf.estimate(p.x(), p.y()), truth);
    pro_far.add(pro.estimate(p.x(), p.y()), truth);
    pe_lattice_far.add(pe_lattice.estimate(p.x(), p.y()), truth);
    if (d <= 2.0) {
      pe_near.add(e, truth);
      pro_near.add(pro.estimate(p.x(), p.y()), truth);
    }
    if (veg <= 0.25 && clearDisc(truth, p, r)) {
      ++out.grass_queries;
      out.grass_flagged += e.obstacle;
    }
  }
  for (const auto& o : truth.obstacles()) {
    if (o.kind != "tree") continue;
    for (int k = 0; k < 40; ++k) {
      const double a = 2.0 * kPi * rng.uniform(), rho = (o.radius + r) * std::sqrt(rng.uniform());
      const TerrainEstimate e = pe.estimate(o.x + rho * std::cos(a), o.y + rho * std::sin(a));
      ++out.trunk_queries;
      out.trunk_flagged += e.obstacle || !e.has_surface;
    }
  }
  out.pe_far = pe_far.result();
  out.pf_far = pf_far.result();
  out.pro_far = pro_far.result();
  out.pe_near = pe_near.result();
  out.pe_lattice_far = pe_lattice_far.result();
  out.grass_height = grass_height.result();
  out.pe_bush_rim = pe_bush_rim.result();
  out.bush_height = bush_height.result();
  out.pro_near = pro_near.result();
  out.estimate_seconds = seconds;
  return out;
}

std::vector<double> mapEdgeAngleErrors(const std::string& preset, std::uint64_t seed,
                                       const std::vector<EstimatorParameters>& variants, double band, int queries) {
  const Scene scene = generateScene(presetSpec(preset), seed);
  auto map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(scene.points));
  std::vector<double> out;
  for (const EstimatorParameters& v : variants) {
    const SPlaneEstimator pe(map, scene.trajectory, forMode(v, EstimatorMode::kPe, scene));
    SplitMix64 rng(mixSeed(seed, 0xED6E));
    Accumulator edge;
    for (int i = 0; i < queries; ++i) {
      const double x = scene.lower.x() + band * rng.uniform();
      const double y = scene.lower.y() + 1.0 + (scene.upper.y() - scene.lower.y() - 2.0) * rng.uniform();
      edge.add(pe.estimate(x, y), scene.terrain);
    }
    const ModeErrors m = edge.result();
    out.push_back(m.points > 0 ? std::hypot(m.rmse_roll, m.rmse_pitch) / std::sqrt(2.0)
                               : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

ModeErrors pool(const std::vector<ModeErrors>& parts) {
  ModeErrors out;
  double z2 = 0, r2 = 0, p2 = 0;
  for (const auto& m : parts) {
    const double n = static_cast<double>(m.points);
    z2 += m.rmse_z * m.rmse_z * n;
    r2 += m.rmse_roll * m.rmse_roll * n;
    p2 += m.rmse_pitch * m.rmse_pitch * n;
    out.points += m.points;
    out.no_surface += m.no_surface;
    out.tilted += m.tilted;
  }
  const double k = out.points > 0 ? 1.0 / static_cast<double>(out.points) : 0.0;
  out.rmse_z = std::sqrt(z2 * k);
  out.rmse_roll = std::sqrt(r2 * k);
  out.rmse_pitch = std::sqrt(p2 * k);
  return out;
}

VegetationErrors pool(const std::vector<VegetationErrors>& parts) {
  VegetationErrors out;
  double e2 = 0.0;
  for (const auto& v : parts) {
    const double n = static_cast<double>(v.points);
    out.mean_true += v.mean_true * n;
    out.bias_true += v.bias_true * n;
    out.bias_visible += v.bias_visible * n;
    e2 += v.rmse_visible * v.rmse_visible * n;
    out.points += v.points;
  }
  const double k = out.points > 0 ? 1.0 / static_cast<double>(out.points) : 0.0;
  out.mean_true *= k;
  out.bias_true *= k;
  out.bias_visible *= k;
  out.rmse_visible = std::sqrt(e2 * k);
  return out;
}

}  // namespace pe_rrtstar::study
