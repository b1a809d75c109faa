#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/scene/sampling.h"
#include "pe_rrtstar/scene/terrain.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pe_rrtstar {
namespace {


SceneTerrain terrainOf(const std::string& preset, std::uint64_t seed) {
  const PresetSpec spec = presetSpec(preset);
  const Eigen::Vector2d half(0.5 * spec.size_x, 0.5 * spec.size_y);
  return SceneTerrain::generate(spec, seed, -half, half);
}

TEST(sceneSampling, BoxMullerAndExponentialHaveTheRightMoments) {
  SplitMix64 rng(42);
  const int n = 200000;
  double s = 0, s2 = 0, e = 0;
  for (int i = 0; i < n; ++i) {
    const double z = standardNormal(rng);
    s += z;
    s2 += z * z;
    e += exponential(rng, 0.03);
  }
  EXPECT_NEAR(s / n, 0.0, 0.01);
  EXPECT_NEAR(s2 / n, 1.0, 0.01);
  EXPECT_NEAR(e / n, 0.03, 0.0005);
}

TEST(sceneSampling, SameSeedSameStream) {
  SplitMix64 a(7), b(7);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(standardNormal(a), standardNormal(b));
}

TEST(sceneSampling, ValueNoiseIsBoundedAndContinuous) {
  const ValueNoise2D noise(3);
  for (double v = -3.0; v < 3.0; v += 0.0731)
    for (double u = -3.0; u < 3.0; u += 0.0731) {
      const double a = noise(u, v);
      EXPECT_GE(a, 0.0);
      EXPECT_LT(a, 1.0);
      EXPECT_NEAR(noise(u + 1e-6, v), a, 1e-4);
    }
}

TEST(sceneTerrain, GradientAndNormalMatchTheHeightField) {
  const SceneTerrain t = terrainOf("hillside", 5);
  SplitMix64 rng(1);
  const double h = 1e-5;
  for (int k = 0; k < 2000; ++k) {
    const double x = uniformIn(rng, -15, 15), y = uniformIn(rng, -15, 15);
    const Eigen::Vector2d g = t.groundGradient(x, y);
    const double gx = (t.groundHeight(x + h, y) - t.groundHeight(x - h, y)) / (2 * h);
    const double gy = (t.groundHeight(x, y + h) - t.groundHeight(x, y - h)) / (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-4) << x << " " << y;
    EXPECT_NEAR(g.y(), gy, 1e-4) << x << " " << y;
    const Eigen::Vector3d n = t.groundNormal(x, y);
    EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    EXPECT_GT(n.z(), 0.0);
    EXPECT_NEAR(std::acos(n.z()), t.slope(x, y), 1e-9);
  }
}

TEST(sceneTerrain, SteepHazardsExceed35Degrees) {
  for (const std::string preset : {"hillside", "garden", "park"}) {
    const SceneTerrain t = terrainOf(preset, 11);
    EXPECT_EQ(static_cast<int>(t.hazards().size()), presetSpec(preset).ground.steep_mounds) << preset;
    for (const SteepHazard& h : t.hazards()) {
      EXPECT_GT(h.max_slope, radians(35.0));
      double steepest = 0.0;
      for (int a = 0; a < 360; ++a)
        steepest = std::max(steepest, t.slope(h.mound.x + h.mound.sigma * std::cos(radians(a)),
                                              h.mound.y + h.mound.sigma * std::sin(radians(a))));
      EXPECT_GT(steepest, radians(35.0)) << preset;
    }
  }
}

TEST(sceneTerrain, ObstaclesAreInsideAndApart) {
  const PresetSpec spec = presetSpec("hillside");
  const SceneTerrain t = terrainOf("hillside", 2);
  EXPECT_EQ(t.trees().size() + t.rocks().size(), t.obstacles().size());
  EXPECT_GT(t.trees().size(), 0u);
  for (std::size_t i = 0; i < t.obstacles().size(); ++i) {
    const Obstacle& a = t.obstacles()[i];
    EXPECT_LE(std::abs(a.x) + a.radius, 15.0);
    EXPECT_LE(std::abs(a.y) + a.radius, 15.0);
    if (a.kind == "tree") {
      EXPECT_GE(a.radius, spec.obstacles.trunk_radius.lo);
      EXPECT_LE(a.radius, spec.obstacles.trunk_radius.hi);
    }
    for (std::size_t j = i + 1; j < t.obstacles().size(); ++j) {
      const Obstacle& b = t.obstacles()[j];
      EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y) - a.radius - b.radius, spec.obstacles.min_gap - 1e-9);
    }
    // Inside a footprint there is no vegetation.
    EXPECT_EQ(t.vegetation(a.x, a.y).height, 0.0);
  }
  for (std::size_t i = 0; i < t.rocks().size(); ++i) {
    const Rock& r = t.rocks()[i];
    EXPECT_EQ(t.rockAt(r.footprint.x, r.footprint.y), static_cast<int>(i));
    EXPECT_NEAR(t.rockSurface(static_cast<int>(i), r.footprint.x, r.footprint.y), r.ground_z + r.footprint.height, 1e-9);
  }
}

TEST(sceneTerrain, GrassCoverAndHeightFollowThePreset) {
  for (const std::string preset : {"hillside", "garden", "flat_grass"}) {
    const PresetSpec spec = presetSpec(preset);
    const SceneTerrain t = terrainOf(preset, 9);
    std::size_t grass = 0, total = 0;
    for (double y = -0.5 * spec.size_y; y <= 0.5 * spec.size_y; y += 0.1)
      for (double x = -0.5 * spec.size_x; x <= 0.5 * spec.size_x; x += 0.1) {
        const VegetationSample v = t.vegetation(x, y);
        ++total;
        if (v.kind == VegetationKind::kGrass) {
          ++grass;
          EXPECT_LE(v.height, spec.vegetation.grass_height.hi + 1e-12);
          EXPECT_EQ(v.penetration, spec.vegetation.grass_penetration);
        }
        if (v.kind == VegetationKind::kBush) {
          EXPECT_LE(v.height, spec.vegetation.bush_height.hi + 1e-12);
        }
      }
    // Bushes and obstacle footprints take a little of the grass's share.
    EXPECT_NEAR(double(grass) / double(total), spec.vegetation.grass_cover, 0.06) << preset;
  }
  const PresetSpec flat = presetSpec("flat_grass");
  const SceneTerrain t = terrainOf("flat_grass", 1);
  for (double x = -10; x <= 10; x += 0.37) {
    EXPECT_GE(t.vegetation(x, 0.3 * x).height, flat.vegetation.grass_height.lo);
    EXPECT_EQ(t.groundHeight(x, 0.3 * x), 0.0);
  }
}

TEST(sceneTerrain, DeterministicInTheSeed) {
  const SceneTerrain a = terrainOf("park", 4), b = terrainOf("park", 4), c = terrainOf("park", 5);
  EXPECT_EQ(a.groundHeight(1.234, -5.6), b.groundHeight(1.234, -5.6));
  EXPECT_EQ(a.vegetation(1.234, -5.6).height, b.vegetation(1.234, -5.6).height);
  EXPECT_NE(a.groundHeight(1.234, -5.6), c.groundHeight(1.234, -5.6));
}

}  // namespace
}  // namespace pe_rrtstar
