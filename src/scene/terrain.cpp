#include "pe_rrtstar/scene/terrain.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/scene/sampling.h"

#include <algorithm>
#include <cmath>

namespace pe_rrtstar {
namespace {

constexpr double kBumpCutoff = 4.0;  // bumps are truncated at 4σ
constexpr std::uint64_t kStreamGround = 1, kStreamVegetation = 2, kStreamObstacles = 3;

double draw(SplitMix64& rng, const Range& r) { return uniformIn(rng, r.lo, r.hi); }
double signedDraw(SplitMix64& rng, const Range& r) {
  const double a = draw(rng, r);
  return rng.uniform() < 0.5 ? -a : a;
}
double smoothstep01(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

Eigen::Vector2d drawPoint(SplitMix64& rng, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double margin) {
  return {uniformIn(rng, lo.x() + margin, hi.x() - margin), uniformIn(rng, lo.y() + margin, hi.y() - margin)};
}

}  // namespace

DiscIndex::DiscIndex(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double bin) : lower_(lower), bin_(bin) {
  cols_ = std::max(1L, static_cast<long>(std::ceil((upper.x() - lower.x()) / bin)) + 1);
  rows_ = std::max(1L, static_cast<long>(std::ceil((upper.y() - lower.y()) / bin)) + 1);
  bins_.resize(static_cast<std::size_t>(cols_ * rows_));
}

void DiscIndex::add(std::uint32_t id, double x, double y, double radius) {
  if (bins_.empty()) return;
  const long i0 = std::max(0L, static_cast<long>(std::floor((x - radius - lower_.x()) / bin_)));
  const long i1 = std::min(cols_ - 1, static_cast<long>(std::floor((x + radius - lower_.x()) / bin_)));
  const long j0 = std::max(0L, static_cast<long>(std::floor((y - radius - lower_.y()) / bin_)));
  const long j1 = std::min(rows_ - 1, static_cast<long>(std::floor((y + radius - lower_.y()) / bin_)));
  for (long j = j0; j <= j1; ++j)
    for (long i = i0; i <= i1; ++i) bins_[static_cast<std::size_t>(j * cols_ + i)].push_back(id);
}

const std::vector<std::uint32_t>& DiscIndex::candidates(double x, double y) const {
  if (bins_.empty()) return none_;
  const long i = static_cast<long>(std::floor((x - lower_.x()) / bin_));
  const long j = static_cast<long>(std::floor((y - lower_.y()) / bin_));
  if (i < 0 || j < 0 || i >= cols_ || j >= rows_) return none_;
  return bins_[static_cast<std::size_t>(j * cols_ + i)];
}

SceneTerrain SceneTerrain::generate(const PresetSpec& spec, std::uint64_t seed, const Eigen::Vector2d& lower,
                                    const Eigen::Vector2d& upper) {
  SceneTerrain t;
  t.lower_ = lower;
  t.upper_ = upper;
  t.vegetation_ = spec.vegetation;
  const Eigen::Vector2d margin_lo = lower - Eigen::Vector2d::Constant(10.0);
  const Eigen::Vector2d margin_hi = upper + Eigen::Vector2d::Constant(10.0);
  t.bump_index_ = DiscIndex(margin_lo, margin_hi, 1.0);
  t.bush_index_ = DiscIndex(margin_lo, margin_hi, 1.0);
  t.rock_index_ = DiscIndex(margin_lo, margin_hi, 1.0);
  t.trunk_index_ = DiscIndex(margin_lo, margin_hi, 1.0);

  // Ground.
  SplitMix64 g(mixSeed(seed, kStreamGround));
  const GroundSpec& gs = spec.ground;
  const double slope = radians(draw(g, gs.base_slope_deg));
  const double dir = uniformIn(g, 0.0, 2.0 * kPi);
  t.plane_gradient_ = std::tan(slope) * Eigen::Vector2d(std::cos(dir), std::sin(dir));
  for (int k = 0; k < gs.bumps; ++k) {
    const Eigen::Vector2d c = drawPoint(g, lower, upper, 0.0);
    const double amplitude = signedDraw(g, gs.bump_amplitude);
    t.bumps_.push_back({c.x(), c.y(), amplitude, draw(g, gs.bump_sigma)});
  }
  for (int k = 0; k < gs.ridges; ++k) {
    const Eigen::Vector2d c = drawPoint(g, lower, upper, 0.0);
    const double a = uniformIn(g, 0.0, kPi);
    const double amplitude = signedDraw(g, gs.ridge_amplitude);
    t.ridges_.push_back({c.x(), c.y(), std::cos(a), std::sin(a), amplitude, draw(g, gs.ridge_width)});
  }
  for (int k = 0; k < gs.steep_mounds; ++k) {
    const Eigen::Vector2d c = drawPoint(g, lower, upper, 3.0);
    const double amplitude = draw(g, gs.steep_amplitude);
    const double steepest = radians(draw(g, gs.steep_slope_deg));
    // The steepest flank of A·exp(−r²/2σ²) is at r = σ with gradient A·e^{−1/2}/σ.
    const double sigma = amplitude * std::exp(-0.5) / std::tan(steepest);
    const GroundBump mound{c.x(), c.y(), amplitude, sigma};
    t.bumps_.push_back(mound);
    t.hazards_.push_back({mound, steepest});
  }
  for (std::size_t i = 0; i < t.bumps_.size(); ++i)
    t.bump_index_.add(static_cast<std::uint32_t>(i), t.bumps_[i].x, t.bumps_[i].y, kBumpCutoff * t.bumps_[i].sigma);

  // Obstacles: trees, then rocks, with a free gap between any two footprints.
  SplitMix64 o(mixSeed(seed, kStreamObstacles));
  const ObstacleSpec& os = spec.obstacles;
  auto fits = [&](const Eigen::Vector2d& c, double r) {
    for (const auto& ob : t.obstacles_)
      if (clearance(ob, c) < r + os.min_gap) return false;
    return true;
  };
  for (int k = 0; k < os.trees; ++k) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double r = draw(o, os.trunk_radius);
      const Eigen::Vector2d c = drawPoint(o, lower, upper, 1.0 + r);
      const double height = draw(o, os.tree_height);
      const double base = std::min(draw(o, os.canopy_base), 0.6 * height);
      const double canopy = draw(o, os.canopy_radius);
      if (!fits(c, r)) continue;
      Tree tree{{"tree", c.x(), c.y(), r, height}, t.groundHeight(c.x(), c.y()), base, canopy};
      t.trunk_index_.add(static_cast<std::uint32_t>(t.trees_.size()), c.x(), c.y(), r);
      t.trees_.push_back(tree);
      t.obstacles_.push_back(tree.trunk);
      break;
    }
  }
  for (int k = 0; k < os.rocks; ++k) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const double r = draw(o, os.rock_radius);
      const Eigen::Vector2d c = drawPoint(o, lower, upper, 1.0 + r);
      const double height = draw(o, os.rock_height);
      if (!fits(c, r)) continue;
      Rock rock{{"rock", c.x(), c.y(), r, height}, t.groundHeight(c.x(), c.y())};
      t.rock_index_.add(static_cast<std::uint32_t>(t.rocks_.size()), c.x(), c.y(), r);
      t.rocks_.push_back(rock);
      t.obstacles_.push_back(rock.footprint);
      break;
    }
  }

  // Vegetation: bushes, then the grass fields' seeds and the cover threshold.
  SplitMix64 v(mixSeed(seed, kStreamVegetation));
  const VegetationSpec& vs = spec.vegetation;
  for (int k = 0; k < vs.bushes; ++k) {
    const Eigen::Vector2d c = drawPoint(v, lower, upper, 0.0);
    const Bush bush{c.x(), c.y(), draw(v, vs.bush_radius), draw(v, vs.bush_height)};
    t.bush_index_.add(static_cast<std::uint32_t>(t.bushes_.size()), bush.x, bush.y, bush.radius);
    t.bushes_.push_back(bush);
  }
  t.grass_seed_ = v.next();
  if (vs.grass_cover >= 1.0) {
    t.grass_threshold_ = -1.0;
  } else if (vs.grass_cover <= 0.0) {
    t.grass_threshold_ = 2.0;
  } else {
    // The threshold is the (1 − cover) quantile of the cover noise over a 0.25 m lattice,
    // so that the grassed share of the area is the preset's cover.
    const ValueNoise2D a(mixSeed(t.grass_seed_, 1)), b(mixSeed(t.grass_seed_, 2));
    std::vector<double> samples;
    for (double y = lower.y(); y <= upper.y(); y += 0.25)
      for (double x = lower.x(); x <= upper.x(); x += 0.25)
        samples.push_back(0.65 * a(x / vs.grass_patch_scale, y / vs.grass_patch_scale) +
                          0.35 * b(2.3 * x / vs.grass_patch_scale, 2.3 * y / vs.grass_patch_scale));
    const auto q = static_cast<std::size_t>((1.0 - vs.grass_cover) * double(samples.size() - 1));
    std::nth_element(samples.begin(), samples.begin() + static_cast<long>(q), samples.end());
    t.grass_threshold_ = samples[q];
  }
  return t;
}

void SceneTerrain::heightAndGradient(double x, double y, double& h, Eigen::Vector2d& grad) const {
  h = plane_gradient_.x() * x + plane_gradient_.y() * y;
  grad = plane_gradient_;
  for (const auto& r : ridges_) {
    // Signed distance across the ridge line.
    const double d = -(x - r.x) * r.dy + (y - r.y) * r.dx;
    const double e = r.amplitude * std::exp(-0.5 * d * d / (r.width * r.width));
    h += e;
    const double dd = -e * d / (r.width * r.width);
    grad += dd * Eigen::Vector2d(-r.dy, r.dx);
  }
  const double floor_value = std::exp(-0.5 * kBumpCutoff * kBumpCutoff);
  for (const std::uint32_t id : bump_index_.candidates(x, y)) {
    const GroundBump& b = bumps_[id];
    const double dx = x - b.x, dy = y - b.y;
    const double s2 = b.sigma * b.sigma;
    const double r2 = dx * dx + dy * dy;
    if (r2 >= kBumpCutoff * kBumpCutoff * s2) continue;
    const double e = std::exp(-0.5 * r2 / s2);
    h += b.amplitude * (e - floor_value);
    grad += (-b.amplitude * e / s2) * Eigen::Vector2d(dx, dy);
  }
}

double SceneTerrain::groundHeight(double x, double y) const {
  double h;
  Eigen::Vector2d g;
  heightAndGradient(x, y, h, g);
  return h;
}

Eigen::Vector2d SceneTerrain::groundGradient(double x, double y) const {
  double h;
  Eigen::Vector2d g;
  heightAndGradient(x, y, h, g);
  return g;
}

Eigen::Vector3d SceneTerrain::groundNormal(double x, double y) const {
  const Eigen::Vector2d g = groundGradient(x, y);
  return Eigen::Vector3d(-g.x(), -g.y(), 1.0).normalized();
}

double SceneTerrain::slope(double x, double y) const { return std::atan(groundGradient(x, y).norm()); }

int SceneTerrain::rockAt(double x, double y) const {
  for (const std::uint32_t id : rock_index_.candidates(x, y))
    if (clearance(rocks_[id].footprint, {x, y}) < 0.0) return static_cast<int>(id);
  return -1;
}

int SceneTerrain::trunkAt(double x, double y) const {
  for (const std::uint32_t id : trunk_index_.candidates(x, y))
    if (clearance(trees_[id].trunk, {x, y}) < 0.0) return static_cast<int>(id);
  return -1;
}

double SceneTerrain::rockSurface(int i, double x, double y) const {
  const Rock& r = rocks_[static_cast<std::size_t>(i)];
  const double ground = groundHeight(x, y);
  const double d2 = (Eigen::Vector2d(x, y) - Eigen::Vector2d(r.footprint.x, r.footprint.y)).squaredNorm();
  const double q = 1.0 - d2 / (r.footprint.radius * r.footprint.radius);
  if (q <= 0.0) return ground;
  return std::max(ground, r.ground_z + r.footprint.height * std::sqrt(q));
}

double SceneTerrain::grassHeight(double x, double y) const {
  const VegetationSpec& vs = vegetation_;
  if (grass_threshold_ > 1.5) return 0.0;
  double cover = 1.0;
  if (grass_threshold_ >= 0.0) {
    const ValueNoise2D a(mixSeed(grass_seed_, 1)), b(mixSeed(grass_seed_, 2));
    const double c = 0.65 * a(x / vs.grass_patch_scale, y / vs.grass_patch_scale) +
                     0.35 * b(2.3 * x / vs.grass_patch_scale, 2.3 * y / vs.grass_patch_scale);
    cover = smoothstep01((c - grass_threshold_) / 0.04);
    if (cover <= 0.0) return 0.0;
  }
  // Two octaves, so that the height varies on the preset's scale and on a third of it.
  const ValueNoise2D coarse(mixSeed(grass_seed_, 3)), fine(mixSeed(grass_seed_, 4));
  const double u = x / vs.grass_height_scale, v = y / vs.grass_height_scale;
  const double n = 0.7 * coarse(u, v) + 0.3 * fine(2.9 * u + 0.37, 2.9 * v + 0.61);
  return cover * (vs.grass_height.lo + (vs.grass_height.hi - vs.grass_height.lo) * n);
}

VegetationSample SceneTerrain::vegetation(double x, double y) const {
  VegetationSample s;
  if (rockAt(x, y) >= 0 || trunkAt(x, y) >= 0) return s;
  const double grass = grassHeight(x, y);
  if (grass > 0.0) s = {grass, vegetation_.grass_penetration, VegetationKind::kGrass};
  for (const std::uint32_t id : bush_index_.candidates(x, y)) {
    const Bush& b = bushes_[id];
    const double q = 1.0 - ((x - b.x) * (x - b.x) + (y - b.y) * (y - b.y)) / (b.radius * b.radius);
    if (q <= 0.0) continue;
    const double h = b.height * std::sqrt(q);
    if (h > s.height) s = {h, vegetation_.bush_penetration, VegetationKind::kBush};
  }
  return s;
}

}  // namespace pe_rrtstar
