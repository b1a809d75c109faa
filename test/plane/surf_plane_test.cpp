#include "pe_rrtstar/plane/surf_plane.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace pe_rrtstar {
namespace {

// Expected roll/pitch of z = z0 + gx·x + gy·y.
RollPitch expectedOrientation(double gx, double gy) { return rollPitchFromGradient({gx, gy}); }

SurfPlane fitAt(const std::vector<Eigen::Vector3d>& pts, double x, double y, const SurfPlaneOptions& o = {}) {
  const auto map = PointCloudMap::fromPoints(pts);
  return SurfPlaneFitter(map, o).fit(x, y);
}

TEST(SurfPlane, NoiseFreeTiltedPlanesAreExact) {
  for (double gx : {0.0, 0.2, -0.45, 0.577}) {
    for (double gy : {0.0, -0.3, 0.5}) {
      const double cx = 3.01, cy = -2.02;
      const auto pts = test::tiltedPlane(cx, cy, 0.5, 0.02, 1.5, gx, gy);
      const SurfPlane p = fitAt(pts, cx + 0.013, cy - 0.007);
      ASSERT_TRUE(p.valid()) << gx << " " << gy;
      const RollPitch want = expectedOrientation(gx, gy);
      EXPECT_NEAR(p.roll, want.roll, radians(0.1));
      EXPECT_NEAR(p.pitch, want.pitch, radians(0.1));
      EXPECT_NEAR(p.z(), 1.5 + gx * 0.013 - gy * 0.007, 1e-3);
      EXPECT_NEAR(p.center.x(), cx + 0.013, 1e-12);
      EXPECT_GT(p.normal.z(), 0.0);
      EXPECT_LT(p.var_z, 1e-8);
      EXPECT_GT(p.points, 150u);
    }
  }
}

TEST(SurfPlane, UtmScaleCloudFitsAsAccuratelyAsNearTheOrigin) {
  const double gx = 0.3, gy = -0.2;
  const auto near = test::tiltedPlane(1.0, 2.0, 0.5, 0.02, 10.0, gx, gy, 0.005, 3);
  auto far = near;
  const Eigen::Vector3d shift(512345.0, 5403210.0, 300.0);
  for (auto& p : far) p += shift;
  const SurfPlane a = fitAt(near, 1.004, 1.998);
  const SurfPlane b = fitAt(far, 1.004 + shift.x(), 1.998 + shift.y());
  ASSERT_TRUE(a.valid() && b.valid());
  EXPECT_NEAR(a.roll, b.roll, radians(0.01));
  EXPECT_NEAR(a.pitch, b.pitch, radians(0.01));
  EXPECT_NEAR(a.z() + shift.z(), b.z(), 1e-4);
  EXPECT_NEAR(a.var_z, b.var_z, 1e-3 * a.var_z);
  EXPECT_EQ(a.points, b.points);
}

TEST(SurfPlane, TrunkFillingThirtyPercentOfTheDiscDoesNotTiltThePlane) {
  const double r = 0.15, gx = 0.25, gy = 0.1;
  const double trunk_radius = std::sqrt(0.3) * r;  // 30% of the disc's area
  for (const Eigen::Vector2d& offset : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.07, 0.0), Eigen::Vector2d(-0.05, 0.06)}) {
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : test::tiltedPlane(0, 0, 0.5, 0.02, 0.0, gx, gy, 0.0))
      if ((p.head<2>() - offset).norm() > trunk_radius) pts.push_back(p);
    const double base = gx * offset.x() + gy * offset.y();
    for (const auto& p : test::trunk(offset.x(), offset.y(), trunk_radius, base - 0.05, base + 2.0, 0.02))
      pts.push_back(p);
    SurfPlaneOptions o;
    o.radius = r;
    const SurfPlane p = fitAt(pts, 0.0, 0.0, o);
    ASSERT_TRUE(p.valid());
    const RollPitch want = expectedOrientation(gx, gy);
    EXPECT_NEAR(p.roll, want.roll, radians(1.0)) << offset.transpose();
    EXPECT_NEAR(p.pitch, want.pitch, radians(1.0)) << offset.transpose();
    EXPECT_NEAR(p.z(), 0.0, 0.01);
    EXPECT_GT(p.var_z, 0.01) << "the trunk shows in the roughness";
  }
}

TEST(SurfPlane, VariancesGrowWithTheNoise) {
  double last_z = -1.0, last_r = -1.0;
  for (double sigma : {0.0, 0.003, 0.01, 0.03}) {
    const auto pts = test::tiltedPlane(0, 0, 0.5, 0.02, 0.0, 0.1, 0.2, sigma, 11);
    SurfPlaneOptions o;
    o.inlier_threshold = std::max(0.02, 2.5 * sigma);
    const SurfPlane p = fitAt(pts, 0.0, 0.0, o);
    ASSERT_TRUE(p.valid());
    EXPECT_GT(p.var_z, last_z) << sigma;
    EXPECT_GT(p.var_roll, last_r) << sigma;
    if (sigma > 0.0) {
      EXPECT_NEAR(std::sqrt(p.var_z), sigma, 0.35 * sigma);
    }
    last_z = p.var_z;
    last_r = p.var_roll;
  }
}

TEST(SurfPlane, KappaScalesTheAngularVariances) {
  const auto pts = test::tiltedPlane(0, 0, 0.5, 0.02, 0.0, 0.1, 0.2, 0.01, 11);
  SurfPlaneOptions o;
  const SurfPlane a = fitAt(pts, 0, 0, o);
  o.kappa_roll = 4.0;
  o.kappa_pitch = 0.5;
  const SurfPlane b = fitAt(pts, 0, 0, o);
  EXPECT_NEAR(b.var_roll, 4.0 * a.var_roll, 1e-12);
  EXPECT_NEAR(b.var_pitch, 0.5 * a.var_pitch, 1e-12);
  EXPECT_DOUBLE_EQ(a.var_z, b.var_z);
}

TEST(SurfPlane, EmptyOrTooFewPointsGiveNoSurface) {
  const SurfPlane none = fitSurfPlane({}, 0.0, 0.0, SurfPlaneOptions{}, 1);
  EXPECT_FALSE(none.valid());
  EXPECT_EQ(none.status, SurfPlaneStatus::kTooFewPoints);
  EXPECT_EQ(none.points, 0u);
  const std::vector<Eigen::Vector3f> few = {{0, 0, 0}, {0.1f, 0, 0}, {0, 0.1f, 0}, {0.1f, 0.1f, 0}};
  EXPECT_EQ(fitSurfPlane(few, 0.0, 0.0, SurfPlaneOptions{}, 1).status, SurfPlaneStatus::kTooFewPoints);
  // Far from any point of the map.
  EXPECT_FALSE(fitAt(test::tiltedPlane(0, 0, 0.5, 0.02, 0, 0, 0), 10.0, 10.0).valid());
}

TEST(SurfPlane, ColinearOrVerticalPointsAreDegenerate) {
  std::vector<Eigen::Vector3f> line;
  for (int i = 0; i < 30; ++i) line.emplace_back(0.01f * i, 0.005f * i, 0.002f * i);
  EXPECT_EQ(fitSurfPlane(line, 0.0, 0.0, SurfPlaneOptions{}, 1).status, SurfPlaneStatus::kDegenerate);
  std::vector<Eigen::Vector3f> wall;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j) wall.emplace_back(0.01f * i, 0.0f, 0.01f * j);
  EXPECT_EQ(fitSurfPlane(wall, 0.0, 0.0, SurfPlaneOptions{}, 1).status, SurfPlaneStatus::kDegenerate);
}

TEST(SurfPlane, SameQueryGivesTheSameResultInAnyOrder) {
  const auto pts = test::tiltedPlane(0, 0, 1.0, 0.02, 0.0, 0.1, 0.2, 0.02, 5);
  const auto map = PointCloudMap::fromPoints(pts);
  const SurfPlaneFitter fitter(map, SurfPlaneOptions{});
  const SurfPlane a = fitter.fit(0.1, 0.2);
  fitter.fit(-0.3, 0.4);
  const SurfPlane b = fitter.fit(0.1, 0.2);
  EXPECT_EQ(a.z(), b.z());
  EXPECT_EQ(a.roll, b.roll);
  EXPECT_EQ(a.var_pitch, b.var_pitch);
}

TEST(SurfPlane, InvalidOptionsAreRejectedByName) {
  const auto map = PointCloudMap::fromPoints({{0, 0, 0}});
  auto expectInvalid = [&map](SurfPlaneOptions o, const std::string& field) {
    try {
      SurfPlaneFitter fitter(map, o);
      FAIL() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos) << e.what();
    }
  };
  SurfPlaneOptions o;
  o.radius = -0.1;
  expectInvalid(o, "radius");
  o = {};
  o.radius = NAN;
  expectInvalid(o, "radius");
  o = {};
  o.min_points = 2;
  expectInvalid(o, "min_points");
  o = {};
  o.inlier_threshold = 0.0;
  expectInvalid(o, "inlier_threshold");
  o = {};
  o.confidence = 1.0;
  expectInvalid(o, "confidence");
  o = {};
  o.kappa_roll = -1.0;
  expectInvalid(o, "kappa_roll");
  o = {};
  o.max_tilt = 2.0;
  expectInvalid(o, "max_tilt");
  o = {};
  o.refine_sigmas = -1.0;
  expectInvalid(o, "refine_sigmas");
  o = {};
  o.refine_sigmas = INFINITY;
  expectInvalid(o, "refine_sigmas");
  o = {};
  o.floor_window = -0.5;
  expectInvalid(o, "floor_window");
  o.floor_window = NAN;
  expectInvalid(o, "floor_window");
  o = {};
  o.tilt_radius_factor = 0.5;
  expectInvalid(o, "tilt_radius_factor");
  o.tilt_radius_factor = NAN;
  expectInvalid(o, "tilt_radius_factor");
  o = {};
  o.min_tilt_radius = -0.1;
  expectInvalid(o, "min_tilt_radius");
  o.min_tilt_radius = INFINITY;
  expectInvalid(o, "min_tilt_radius");
  o = {};
  o.rigid_height = 0.0;
  expectInvalid(o, "rigid_height");
  o.rigid_height = NAN;
  expectInvalid(o, "rigid_height");
}

// Returns in 2 cm cells (one jittered point each, like a voxelised map) over a 0.6 m square
// on z = gx·x + gy·y: `returns(x)` of them per cell on average (fractions drawn), each at an
// exponential depth of mean `depth` below the surface plus vertical noise `sigma`, as a
// LiDAR sees the top of grass.
template <class Returns>
std::vector<Eigen::Vector3d> layer(double gx, double gy, Returns returns, double depth, double sigma,
                                   std::uint64_t seed) {
  std::vector<Eigen::Vector3d> pts;
  const double cell = 0.02;
  auto uniform = [&seed] { return 0.5 + 0.5 * std::erf(test::gaussian(seed) / std::sqrt(2.0)); };
  for (double x = -0.3; x < 0.3; x += cell) {
    for (double y = -0.3; y < 0.3; y += cell) {
      const double expected = returns(x);
      const int n = static_cast<int>(expected) + (uniform() < expected - std::floor(expected) ? 1 : 0);
      for (int k = 0; k < n; ++k) {
        const double px = x + cell * uniform(), py = y + cell * uniform();
        const double d = depth > 0.0 ? -depth * std::log(1.0 - uniform()) : 0.0;
        pts.emplace_back(px, py, gx * px + gy * py - d + sigma * test::gaussian(seed));
      }
    }
  }
  return pts;
}

// ∇K: about 0 on a uniform density; on a density linear in x (2.5 + 10 x returns a cell:
// ∇ρ = 10 / (0.02 m)² per m³) up to πr²·∇ρ, less what the fit's cells that are empty by
// chance take (the layer's cells are offset from the fit's by half a cell: 11% here); and
// no gradient from a disc half past the map's edge, where the plain first moment of the
// points would read a steep one.
TEST(SurfPlane, DensityGradientFollowsTheChangeOfPointDensity) {
  const double expected = kPi * 0.15 * 0.15 * 10.0 / (0.02 * 0.02);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), uniform_sum = Eigen::Vector2d::Zero();
  const int seeds = 10;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const SurfPlane linear = fitAt(layer(0.1, 0.0, [](double x) { return 2.5 + 10.0 * x; }, 0.0, 0.005, seed), 0, 0);
    const SurfPlane uniform = fitAt(layer(0.1, 0.0, [](double) { return 2.5; }, 0.0, 0.005, seed), 0, 0);
    ASSERT_TRUE(linear.valid() && uniform.valid());
    sum += linear.density_gradient;
    uniform_sum += uniform.density_gradient;
  }
  EXPECT_LT(sum.x() / seeds, 1.02 * expected);
  EXPECT_GT(sum.x() / seeds, 0.8 * expected);
  EXPECT_LT(std::abs(sum.y() / seeds), 0.1 * expected);
  EXPECT_LT((uniform_sum / seeds).norm(), 0.1 * expected);
  // The map ends at x = 0.05 (on a cell boundary of the fit's grid) or 0.06 (inside a cell,
  // which then counts as covered though it is partly empty); the fit's own disc and the
  // wider default one. Measured: 0.03 / 0.10 and 0.25 / 0.14 of `expected`, against 1.17
  // and 1.07 for the plain first moment 4 Σ p_k / r² over the fit's disc (computed below).
  SurfPlaneOptions own;
  own.tilt_radius_factor = 1.0;
  for (const double end : {0.05, 0.06}) {
    for (const SurfPlaneOptions& o : {own, SurfPlaneOptions{}}) {
      Eigen::Vector2d edge_sum = Eigen::Vector2d::Zero(), plain_sum = Eigen::Vector2d::Zero();
      for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
        auto pts = layer(0.1, 0.0, [](double) { return 2.5; }, 0.0, 0.005, seed);
        pts.erase(std::remove_if(pts.begin(), pts.end(), [end](const Eigen::Vector3d& p) { return p.x() > end; }),
                  pts.end());
        const SurfPlane edge = fitAt(pts, 0, 0, o);
        ASSERT_TRUE(edge.valid());
        edge_sum += edge.density_gradient;
        for (const auto& p : pts)
          if (p.head<2>().norm() <= 0.15) plain_sum += 4.0 * p.head<2>() / (0.15 * 0.15);
      }
      std::cout << "map edge at x = " << end << ", tilt_radius_factor " << o.tilt_radius_factor
                << ": mean |dK| " << (edge_sum / seeds).norm() / expected << " of the linear layer's, plain moment "
                << (plain_sum / seeds).norm() / expected << "\n";
      EXPECT_LT((edge_sum / seeds).norm(), 0.3 * expected) << "the map's edge is not a change of density";
      EXPECT_LT((edge_sum / seeds).norm(), 0.3 * (plain_sum / seeds).norm());
    }
  }
}

// Without measure_density_gradient the fit is the same plane, with ∇K left zero.
TEST(SurfPlane, NotMeasuringTheDensityGradientLeavesTheRestOfTheFit) {
  const auto pts = layer(0.1, 0.0, [](double x) { return 2.5 + 10.0 * x; }, 0.05, 0.005, 3);
  SurfPlaneOptions skip;
  skip.measure_density_gradient = false;
  const SurfPlane with = fitAt(pts, 0.01, -0.02), without = fitAt(pts, 0.01, -0.02, skip);
  ASSERT_TRUE(with.valid() && without.valid());
  EXPECT_GT(with.density_gradient.x(), 0.0) << "the layer's density grows along x";
  EXPECT_EQ(without.density_gradient, Eigen::Vector2d::Zero());
  EXPECT_EQ(without.center, with.center);
  EXPECT_EQ(without.normal, with.normal);
  EXPECT_EQ(without.var_z, with.var_z);
  EXPECT_EQ(without.var_roll, with.var_roll);
  EXPECT_EQ(without.points, with.points);
  EXPECT_EQ(without.inliers, with.inliers);
}

// A trunk outside the fit's disc but inside the wider ∇K disc: its side, a metre of points
// stacked over a few cells, would read as a steep change of density. Its columns reach
// higher than rigid_height above the plane, so they are left out with their area, and ∇K
// stays the grass's.
TEST(SurfPlane, ATrunkInTheWiderDiscIsLeftOutOfTheDensityGradient) {
  const double expected = kPi * 0.15 * 0.15 * 10.0 / (0.02 * 0.02);  // as in the test above
  const Eigen::Vector2d at(0.19, 0.0);  // the trunk's side is 0.16-0.22 m from the query
  SurfPlaneOptions keep_all;
  keep_all.rigid_height = INFINITY;
  const int seeds = 10;
  Eigen::Vector2d shift = Eigen::Vector2d::Zero(), shift_kept = Eigen::Vector2d::Zero();
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto grass = layer(0.1, 0.0, [](double) { return 2.5; }, 0.0, 0.005, seed);
    std::vector<Eigen::Vector3d> pts;
    for (const auto& p : grass)
      if ((p.head<2>() - at).norm() > 0.03) pts.push_back(p);
    for (const auto& p : test::trunk(at.x(), at.y(), 0.03, 0.1 * at.x() - 0.05, 0.1 * at.x() + 1.0, 0.02))
      pts.push_back(p);
    const SurfPlane free = fitAt(grass, 0, 0), with = fitAt(pts, 0, 0), kept = fitAt(pts, 0, 0, keep_all);
    ASSERT_TRUE(free.valid() && with.valid() && kept.valid());
    EXPECT_EQ(with.points, free.points) << "the trunk is outside the fit's disc";
    shift += with.density_gradient - free.density_gradient;
    shift_kept += kept.density_gradient - free.density_gradient;
  }
  std::cout << "trunk in the wider disc: mean dK shift " << (shift / seeds).norm() / expected
            << " of the linear layer's, with every column kept " << (shift_kept / seeds).norm() / expected << "\n";
  EXPECT_LT((shift / seeds).norm(), 0.1 * expected);
  EXPECT_GT(shift_kept.x() / seeds, 0.5 * expected) << "the test's trunk is not one ∇K would see";
}

// The fitter measures ∇K over a disc tilt_radius_factor times wider and scales it to
// the fit's disc: the same mean on a linear density, with the noise about (1/1.5)² as
// large at 1.5 (a gradient's noise falls as the disc's radius squared).
TEST(SurfPlane, AWiderTiltDiscKeepsTheGradientsMeanAndLowersItsNoise) {
  SurfPlaneOptions own;
  own.tilt_radius_factor = 1.0;
  const SurfPlaneOptions wide;  // the default, 1.5
  ASSERT_DOUBLE_EQ(wide.tilt_radius_factor, 1.5);
  const int seeds = 20;
  Eigen::Vector2d sum_own = Eigen::Vector2d::Zero(), sum_wide = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> g_own, g_wide;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto pts = layer(0.1, 0.0, [](double x) { return 2.5 + 5.0 * x; }, 0.0, 0.005, seed);
    const SurfPlane a = fitAt(pts, 0, 0, own), b = fitAt(pts, 0, 0, wide);
    ASSERT_TRUE(a.valid() && b.valid());
    EXPECT_NEAR(a.z(), b.z(), 1e-12) << "the height is the fit disc's";
    g_own.push_back(a.density_gradient);
    g_wide.push_back(b.density_gradient);
    sum_own += a.density_gradient;
    sum_wide += b.density_gradient;
  }
  const Eigen::Vector2d mean_own = sum_own / seeds, mean_wide = sum_wide / seeds;
  const double expected = kPi * 0.15 * 0.15 * 5.0 / (0.02 * 0.02);
  EXPECT_NEAR(mean_wide.x(), mean_own.x(), 0.15 * expected);
  EXPECT_GT(mean_wide.x(), 0.8 * expected);
  double var_own = 0.0, var_wide = 0.0;
  for (int i = 0; i < seeds; ++i) {
    var_own += (g_own[i] - mean_own).squaredNorm();
    var_wide += (g_wide[i] - mean_wide).squaredNorm();
  }
  EXPECT_LT(std::sqrt(var_wide), 0.7 * std::sqrt(var_own)) << "expected about 0.44";
}

// The fitter tilts the plane to the band's points of the wider disc: on a sloped layer of
// vegetation returns (exponential depth, 3 cm mean) the tilt error's RMS falls about as
// the disc radius⁻² (0.44 at 1.5 radii; measured 1.13° → 0.48°), while the height at the
// centre stays the fit disc's.
TEST(SurfPlane, AWiderTiltDiscLowersTheTiltNoiseAndKeepsTheHeight) {
  SurfPlaneOptions own;
  own.tilt_radius_factor = 1.0;
  const SurfPlaneOptions wide;  // the default, 1.5
  const Eigen::Vector3d truth = Eigen::Vector3d(-0.2, 0.1, 1.0).normalized();  // z = 0.2 x − 0.1 y
  const int seeds = 40;
  double sq_own = 0.0, sq_wide = 0.0;
  Eigen::Vector3d sum_own = Eigen::Vector3d::Zero(), sum_wide = Eigen::Vector3d::Zero();
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    const auto pts = layer(0.2, -0.1, [](double) { return 2.5; }, 0.03, 0.005, seed);
    const SurfPlane a = fitAt(pts, 0, 0, own), b = fitAt(pts, 0, 0, wide);
    ASSERT_TRUE(a.valid() && b.valid());
    EXPECT_NEAR(a.z(), b.z(), 1e-12) << "the height is the fit disc's";
    sq_own += std::pow(std::acos(std::min(1.0, a.normal.dot(truth))), 2);
    sq_wide += std::pow(std::acos(std::min(1.0, b.normal.dot(truth))), 2);
    sum_own += a.normal - truth;
    sum_wide += b.normal - truth;
  }
  const double rms_own = std::sqrt(sq_own / seeds), rms_wide = std::sqrt(sq_wide / seeds);
  std::cout << "tilt error RMS: own disc " << degrees(rms_own) << "°, 1.5 radii " << degrees(rms_wide)
            << "°; bias own " << (sum_own / seeds).transpose() << ", wide " << (sum_wide / seeds).transpose() << "\n";
  EXPECT_LT(rms_wide, 0.7 * rms_own);
  // The refits take vertical residuals, as the returns scatter: no bias beyond a third of
  // the noise (measured 0.18 and 0.16 of it; an orthogonal fit over-tilted by 0.65 and 0.69).
  EXPECT_LT((sum_own / seeds).norm(), rms_own / 3.0) << "the own disc's tilt is biased";
  EXPECT_LT((sum_wide / seeds).norm(), rms_wide / 3.0) << "the wider disc's tilt is biased";
}

// fitHeight() is fit() without the wider tilt disc and ∇K: the same height and K (the
// estimator's ring of support heights reads only those), the own disc's tilt, no gradient.
TEST(SurfPlane, HeightOnlyFitKeepsTheHeightAndCountOfTheFullFit) {
  const auto pts = layer(0.2, -0.1, [](double x) { return 2.0 + 3.0 * x; }, 0.03, 0.005, 7);
  const auto map = PointCloudMap::fromPoints(pts);
  const SurfPlaneFitter fitter(map, SurfPlaneOptions{});
  SurfPlaneOptions own;
  own.tilt_radius_factor = 1.0;
  own.measure_density_gradient = false;
  const SurfPlaneFitter own_disc(map, own);
  SurfPlaneWorkspace workspace;
  const std::vector<std::pair<double, double>> queries{{0.0, 0.0}, {0.05, -0.04}, {-0.06, 0.03}};
  for (const auto& [x, y] : queries) {
    const SurfPlane full = fitter.fit(x, y, workspace), height = fitter.fitHeight(x, y, workspace);
    ASSERT_TRUE(full.valid() && height.valid());
    EXPECT_NEAR(height.z(), full.z(), 1e-12);
    EXPECT_EQ(height.points, full.points);
    EXPECT_EQ(height.density_gradient, Eigen::Vector2d::Zero());
    EXPECT_NE(full.density_gradient, Eigen::Vector2d::Zero()) << "the layer thickens along x";
    const SurfPlane reference = own_disc.fit(x, y, workspace);
    EXPECT_NEAR(height.normal.dot(reference.normal), 1.0, 1e-12) << "the plane radius's own tilt";
  }
}

// Inside a trunk the map has no ground, only the canopy 4 m up: measured from the lowest
// return nearby (outside the trunk) the canopy is overhead, so there is no surface; without
// the floor (floor_window 0) the fit took the canopy for a surface.
// A map of 100 points/m²: a 0.15 m disc typically holds 7.1 of them, fewer than
// min_points = 10, which a 0.18 m disc (10.2) holds; 0.2 m is enough.
TEST(SurfPlane, AMapTooSparseForThePlaneRadiusIsNamedWithTheRadiusThatWouldDo) {
  std::vector<Eigen::Vector3d> pts = {{0.0, 0.0, 0.0}};  // the index's corner: points between its cells' edges
  for (int i = 0; i < 50; ++i)
    for (int j = 0; j < 50; ++j) pts.emplace_back(0.1 * i + 0.05, 0.1 * j + 0.05, 0.0);
  const auto map = PointCloudMap::fromPoints(pts, PointCloudMapOptions{0.2});
  EXPECT_NEAR(map.typicalPointsWithin(0.15), kPi * 0.15 * 0.15 * 100.0, 1e-9);
  SurfPlaneOptions o;
  o.radius = 0.15;
  o.min_points = 10;
  const std::string problem = sparseMapProblem(map, o);
  for (const char* part : {"its median density is 100.0 points/m²", "a Surf-Plane radius of 0.15 m typically holds 7.1",
                           "fewer than min_points = 10", "a radius of 0.18 m or more typically holds 10"})
    EXPECT_NE(problem.find(part), std::string::npos) << "want '" << part << "' in: " << problem;
  o.radius = 0.2;
  EXPECT_EQ(sparseMapProblem(map, o), "");
  EXPECT_NE(sparseMapProblem(PointCloudMap(), o).find("its median density is 0.0"), std::string::npos);
}

// One stray return 2 m below the ground (multipath): with the lowest return as the floor
// everything above it was overhead and the ground had no surface for a metre around.
TEST(SurfPlane, AStrayReturnBelowTheGroundLeavesTheSurface) {
  std::vector<Eigen::Vector3d> pts = test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, 0.1, 0.0);
  const auto clean = PointCloudMap::fromPoints(pts);
  pts.emplace_back(0.2, 0.1, -2.0);
  const auto stray = PointCloudMap::fromPoints(pts);
  const SurfPlaneOptions o;  // floor_window 0.5 m, overhead_clearance 1.5 m
  for (const auto& [x, y] : {std::pair{0.0, 0.0}, std::pair{0.5, -0.3}, std::pair{-0.2, 0.4}}) {
    const SurfPlane a = SurfPlaneFitter(clean, o).fit(x, y), b = SurfPlaneFitter(stray, o).fit(x, y);
    ASSERT_TRUE(b.valid()) << x << ", " << y;
    EXPECT_EQ(b.points, a.points);
    EXPECT_NEAR(b.z(), a.z(), 1e-6);  // the map is re-centred on another box: float rounding
  }
}

TEST(SurfPlane, InsideATrunkTheCanopyIsOverheadAndThereIsNoSurface) {
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, 0.1, 0.0))
    if (p.head<2>().norm() > 0.35) pts.push_back(p);
  for (const auto& p : test::tiltedPlane(0.0, 0.0, 1.0, 0.04, 4.0, 0.0, 0.0, 0.1, 3)) pts.push_back(p);
  SurfPlaneOptions no_floor;
  no_floor.floor_window = 0.0;
  const SurfPlane canopy = fitAt(pts, 0.05, 0.0, no_floor);
  ASSERT_TRUE(canopy.valid());
  EXPECT_GT(canopy.z(), 3.0);
  const SurfPlane inside = fitAt(pts, 0.05, 0.0);
  EXPECT_FALSE(inside.valid());
  EXPECT_EQ(inside.status, SurfPlaneStatus::kTooFewPoints);
  // Beside the trunk, under the same canopy, the ground is found as before.
  const SurfPlane beside = fitAt(pts, 0.6, 0.0), beside_no_floor = fitAt(pts, 0.6, 0.0, no_floor);
  ASSERT_TRUE(beside.valid() && beside_no_floor.valid());
  EXPECT_NEAR(beside.z(), 0.06, 0.01);
  EXPECT_NEAR(beside.z(), beside_no_floor.z(), 1e-3) << "the canopy was overhead of the ground's plane anyway";
}

// Returns scattered over a few centimetres below the top, as in grass: the final fit over a
// band that follows their spread gives a less tilted plane than the one-cell RANSAC band.
TEST(SurfPlane, RefineBandFollowingTheSpreadLowersTheTiltError) {
  const double gx = 0.2, gy = -0.1;
  const RollPitch want = expectedOrientation(gx, gy);
  double wide2 = 0.0, narrow2 = 0.0;
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    const auto pts = layer(gx, gy, [](double) { return 3.0; }, 0.025, 0.015, seed);
    SurfPlaneOptions narrow;
    narrow.refine_sigmas = 0.0;
    const SurfPlane a = fitAt(pts, 0, 0), b = fitAt(pts, 0, 0, narrow);
    ASSERT_TRUE(a.valid() && b.valid());
    wide2 += std::pow(a.roll - want.roll, 2) + std::pow(a.pitch - want.pitch, 2);
    narrow2 += std::pow(b.roll - want.roll, 2) + std::pow(b.pitch - want.pitch, 2);
  }
  EXPECT_LT(wide2, 0.5 * narrow2) << "RMS tilt error " << degrees(std::sqrt(wide2 / 30)) << " against "
                                  << degrees(std::sqrt(narrow2 / 30)) << " deg";
}

}  // namespace
}  // namespace pe_rrtstar
