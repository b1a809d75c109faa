#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/estimation/external_perception.h"
#include "pe_rrtstar/plane/orientation.h"
#include "test_clouds.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace pe_rrtstar {
namespace {

// Density gradients ∇K of about ±500 points/m per component, as 0.15 m discs show at the
// edge of a grass patch, and tilts slope·∇K + N(0, sd²) per component.
struct TiltData {
  std::vector<Eigen::Vector2d> gradient, tilt;
};

TiltData tiltData(int n, double slope, double sd, std::uint64_t seed) {
  TiltData d;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d g(500.0 * test::gaussian(seed), 500.0 * test::gaussian(seed));
    d.gradient.push_back(g);
    d.tilt.push_back(slope * g + sd * Eigen::Vector2d(test::gaussian(seed), test::gaussian(seed)));
  }
  return d;
}

TEST(TiltTrend, RecoversTheSlopeAndItsVariance) {
  const TiltData d = tiltData(300, 4.5e-4, 0.03, 5);
  const TiltTrend t = fitTiltTrend(d.gradient, d.tilt);
  ASSERT_EQ(t.contacts, 300u);
  EXPECT_NEAR(t.slope, 4.5e-4, 0.05 * 4.5e-4);
  double gg = 0.0;
  for (const auto& g : d.gradient) gg += g.squaredNorm();
  EXPECT_NEAR(t.slope_variance, 0.03 * 0.03 / gg, 0.2 * 0.03 * 0.03 / gg);
  EXPECT_TRUE(t.tilt(Eigen::Vector2d(100.0, -200.0), 0.0).isApprox(t.slope * Eigen::Vector2d(100.0, -200.0)))
      << "no radius: no bound";
}

// A layer of depth H over a disc of radius r cannot tilt by more than H/r and stay above
// the ground; within that the line applies unchanged.
TEST(TiltTrend, FourTimesTheDepthOverTheRadiusBoundsTheTilt) {
  TiltTrend t;
  t.slope = 4e-4;
  t.radius = 0.15;
  t.contacts = 100;
  const Eigen::Vector2d g(3000.0, -1000.0), line = 4e-4 * g;  // |line| = 1.265
  EXPECT_TRUE(t.tilt(g, 0.06).isApprox(line));                 // bound 1.6: not reached
  const Eigen::Vector2d bounded = t.tilt(g, 0.015);            // bound 0.4
  EXPECT_NEAR(bounded.norm(), 0.4, 1e-12);
  EXPECT_NEAR(bounded.normalized().dot(line.normalized()), 1.0, 1e-12) << "same direction";
  EXPECT_EQ(t.tilt(g, -0.05), Eigen::Vector2d::Zero()) << "a negative depth is none";
  EXPECT_EQ(t.tilt(g, 0.0), Eigen::Vector2d::Zero());
}

// The bound's two facts, on the least-squares plane z = c + gᵀp of a depth field sampled on
// a fine grid over the disc: a step of depth D over half the disc (mean Ĥ = D/2) tilts it by
// 16Ĥ/(3πr), more than Ĥ/r; depth on a short arc of the rim alone comes near 4Ĥ/r.
TEST(TiltTrend, TheBoundIsTheSteepestLeastSquaresTiltOfALayer) {
  const double r = 0.15;
  auto fit = [r](auto depth) {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    double mean = 0.0;
    int n = 0;
    for (double x = -r; x <= r; x += r / 400.0) {
      for (double y = -r; y <= r; y += r / 400.0) {
        if (x * x + y * y > r * r) continue;
        const Eigen::Vector3d a(1.0, x, y);
        const double d = depth(x, y);
        normal += a * a.transpose();
        rhs += a * d;
        mean += d;
        ++n;
      }
    }
    const Eigen::Vector3d c = normal.ldlt().solve(rhs);
    return std::make_pair(Eigen::Vector2d(c(1), c(2)).norm(), mean / n);
  };
  const auto [step_tilt, step_mean] = fit([](double x, double) { return x > 0.0 ? 0.2 : 0.0; });
  EXPECT_NEAR(step_tilt, 16.0 * step_mean / (3.0 * kPi * r), 0.01 * step_tilt);
  EXPECT_GT(step_tilt, 1.6 * step_mean / r);
  const auto [rim_tilt, rim_mean] =
      fit([r](double x, double y) { return std::hypot(x, y) > 0.97 * r && std::abs(std::atan2(y, x)) < 0.3 ? 1.0 : 0.0; });
  EXPECT_GT(rim_tilt, 0.9 * 4.0 * rim_mean / r) << "an arc of the rim comes near the bound";
  EXPECT_LT(rim_tilt, 4.0 * rim_mean / r);
}

// A ∇K measured with noise of the same spread as its signal: least squares halves the slope
// (var g / (var g + var e)), which is the slope that best predicts the tilt from what is
// measured.
TEST(TiltTrend, NoisyGradientsShrinkTheSlopeToTheBestPredictor) {
  std::uint64_t seed = 17;
  TiltData d = tiltData(4000, 4.5e-4, 0.0, 9);
  for (auto& g : d.gradient) g += 500.0 * Eigen::Vector2d(test::gaussian(seed), test::gaussian(seed));
  const TiltTrend t = fitTiltTrend(d.gradient, d.tilt);
  ASSERT_GT(t.contacts, 0u);
  EXPECT_NEAR(t.slope, 0.5 * 4.5e-4, 0.05 * 4.5e-4);
}

TEST(TiltTrend, NoTrendWithoutEvidence) {
  const TiltData d = tiltData(50, 4.5e-4, 0.03, 8);
  const std::vector<Eigen::Vector2d> few_g(d.gradient.begin(), d.gradient.begin() + 9);
  const std::vector<Eigen::Vector2d> few_t(d.tilt.begin(), d.tilt.begin() + 9);
  EXPECT_EQ(fitTiltTrend(few_g, few_t).contacts, 0u);  // below min_contacts
  const std::vector<Eigen::Vector2d> zero(50, Eigen::Vector2d::Zero());
  const TiltTrend flat = fitTiltTrend(zero, d.tilt);  // a uniform density says nothing
  EXPECT_EQ(flat.contacts, 0u);
  EXPECT_EQ(flat.tilt(Eigen::Vector2d(300.0, 0.0), 1.0), Eigen::Vector2d::Zero());
  int fitted = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const TiltData noise = tiltData(60, 0.0, 0.05, seed);
    fitted += fitTiltTrend(noise.gradient, noise.tilt).contacts > 0;
  }
  EXPECT_LE(fitted, 1) << "|t| >= 3 by chance: about 0.3% of the seeds";
}

TEST(TiltTrend, BadInputIsAnError) {
  const TiltData d = tiltData(20, 4.5e-4, 0.03, 3);
  EXPECT_THROW(fitTiltTrend(d.gradient, std::vector<Eigen::Vector2d>(d.tilt.begin(), d.tilt.end() - 1)), InputError);
  TiltData bad = d;
  bad.tilt[4].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    fitTiltTrend(bad.gradient, bad.tilt);
    FAIL() << "a NaN tilt was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("contact 4"), std::string::npos) << e.what();
  }
}

// The EP-Plane takes the Surf-Plane's gradient less the predicted tilt, and the slope's
// variance times |∇K|² on top of the Surf-Plane's angle variances.
TEST(TiltTrend, EpPlaneTakesTheTiltOffTheSurfPlane) {
  const Eigen::MatrixXd xy = (Eigen::MatrixXd(3, 2) << 0, 0, 1, 0, 2, 0).finished();
  const Eigen::VectorXd depth = Eigen::VectorXd::Constant(3, 0.1), noise = Eigen::VectorXd::Constant(3, 1e-4);
  TiltTrend tilt;
  tilt.slope = 4e-4;
  tilt.slope_variance = 1e-10;
  tilt.contacts = 100;
  const VegetationDepth with(xy, depth, noise, GpFitOptions{}, nullptr, {}, {}, tilt);
  const VegetationDepth without(xy, depth, noise, GpFitOptions{});
  SurfPlane surf;
  surf.status = SurfPlaneStatus::kOk;
  const Eigen::Vector2d g(0.25, -0.1), density(300.0, 150.0);
  surf.normal = normalFromRollPitch(rollPitchFromGradient(g));
  const RollPitch rp = rollPitchFromNormal(surf.normal);
  surf.roll = rp.roll;
  surf.pitch = rp.pitch;
  surf.var_roll = 1e-3;
  surf.var_pitch = 2e-3;
  surf.density_gradient = density;
  const PlaneEstimate a = with.epPlane(surf), b = without.epPlane(surf);
  const RollPitch want = rollPitchFromGradient(g - 4e-4 * density);
  EXPECT_NEAR(a.roll, want.roll, 1e-12);
  EXPECT_NEAR(a.pitch, want.pitch, 1e-12);
  EXPECT_NEAR(a.var_roll, 1e-3 + 1e-10 * density.squaredNorm(), 1e-15);
  EXPECT_NEAR(a.var_pitch, 2e-3 + 1e-10 * density.squaredNorm(), 1e-15);
  EXPECT_EQ(b.roll, surf.roll);
  EXPECT_EQ(b.pitch, surf.pitch);
  EXPECT_EQ(b.var_roll, surf.var_roll);
  EXPECT_EQ(a.z, b.z) << "the tilt moves the angles only";

  // The same with the bound of a 0.15 m disc and a gradient whose line would tilt by more
  // than the predicted depth allows: the correction is shortened to 4 depth / r.
  tilt.radius = 0.15;
  const VegetationDepth bounded(xy, depth, noise, GpFitOptions{}, nullptr, {}, {}, tilt);
  surf.density_gradient = 40.0 * density;
  const PlaneEstimate c = bounded.epPlane(surf);
  const double h = surf.z() - c.z;  // the predicted depth there, about 0.1 m
  ASSERT_GT(h, 0.05);
  const Eigen::Vector2d line = 4e-4 * surf.density_gradient;
  ASSERT_GT(line.norm(), 4.0 * h / 0.15);
  const RollPitch short_want = rollPitchFromGradient(g - line * ((4.0 * h / 0.15) / line.norm()));
  EXPECT_NEAR(c.roll, short_want.roll, 1e-12);
  EXPECT_NEAR(c.pitch, short_want.pitch, 1e-12);
}

}  // namespace
}  // namespace pe_rrtstar
