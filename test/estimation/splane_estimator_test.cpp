#include "pe_rrtstar/estimation/splane_estimator.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

namespace pe_rrtstar {
namespace {

// A field on the plane z = 0.1 x: bare for x < 3, grass 0.15 m tall (top returns only, the
// ground hidden) for x >= 3, a trunk of radius 0.15 m at (7, 1.5). The robot drove along
// y = 0 from x = 0.5 to 9 at 0.05 m a pose with its base 0.15 m above the ground.
constexpr double kSlope = 0.1, kGrass = 0.15, kBase = 0.15;
const Eigen::Vector2d kTrunk(7.0, 1.5);

double ground(double x) { return kSlope * x; }

std::shared_ptr<const PointCloudMap> fieldMap() {
  std::vector<Eigen::Vector3d> pts;
  std::uint64_t seed = 17;
  for (int i = 0; i <= 500; ++i) {
    for (int j = 0; j <= 250; ++j) {
      const double x = 0.02 * i, y = -2.0 + 0.02 * j;
      if ((Eigen::Vector2d(x, y) - kTrunk).norm() < 0.15) continue;
      const double top = ground(x) + (x >= 3.0 ? kGrass : 0.0);
      pts.emplace_back(x, y, top + 0.01 * test::gaussian(seed));
    }
  }
  for (const auto& p : test::trunk(kTrunk.x(), kTrunk.y(), 0.15, ground(kTrunk.x()), ground(kTrunk.x()) + 3.0, 0.02))
    pts.push_back(p);
  return std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(pts));
}

std::vector<Pose> drive(double from, double to) {
  const Eigen::Vector3d n = Eigen::Vector3d(-kSlope, 0.0, 1.0).normalized();
  const Eigen::Vector3d forward = Eigen::Vector3d(1.0, 0.0, kSlope).normalized();
  Eigen::Matrix3d r;
  r << forward, n.cross(forward), n;
  std::vector<Pose> poses;
  for (double x = from; x <= to + 1e-9; x += 0.05) {
    Pose p;
    p.t = x;
    p.position = Eigen::Vector3d(x, 0.0, ground(x)) + kBase * n;
    p.orientation = Eigen::Quaterniond(r);
    poses.push_back(p);
  }
  return poses;
}

EstimatorParameters parameters(EstimatorMode mode) {
  EstimatorParameters p;
  p.mode = mode;
  p.base_height = kBase;
  return p;
}

class SPlaneEstimatorTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { map_ = fieldMap(); }
  static void TearDownTestSuite() { map_.reset(); }
  static std::shared_ptr<const PointCloudMap> map_;
};
std::shared_ptr<const PointCloudMap> SPlaneEstimatorTest::map_;

TEST_F(SPlaneEstimatorTest, FindsTheGroundUnderGrass) {
  const SPlaneEstimator pe(map_, drive(0.5, 9.0), parameters(EstimatorMode::kPe));
  const SPlaneEstimator pf(map_, drive(0.5, 9.0), parameters(EstimatorMode::kPf));
  for (double x : {4.0, 5.0, 6.0, 8.5}) {
    for (double y : {-1.0, 0.5, 1.0}) {
      const TerrainEstimate e = pe.estimate(x, y);
      ASSERT_TRUE(e.has_surface) << x << " " << y;
      EXPECT_NEAR(e.support.z, ground(x), 0.03) << x << " " << y;
      EXPECT_NEAR(e.support.pitch, -std::atan(kSlope), radians(2.0)) << x << " " << y;
      EXPECT_NEAR(e.vegetation_height, kGrass, 0.03);
      EXPECT_FALSE(e.obstacle) << x << " " << y;
      EXPECT_TRUE(e.traversable()) << x << " " << y << " tau " << e.traversability;
      EXPECT_NEAR(pf.estimate(x, y).support.z, ground(x) + kGrass, 0.03) << "pf takes the grass top as ground";
    }
  }
}

TEST_F(SPlaneEstimatorTest, TrunkAndItsSurroundingsAreObstacles) {
  const SPlaneEstimator pe(map_, drive(0.5, 9.0), parameters(EstimatorMode::kPe));
  for (double dx : {-0.25, -0.1, 0.0, 0.1, 0.2, 0.25}) {
    for (double dy : {-0.2, 0.0, 0.25}) {
      if (std::hypot(dx, dy) > 0.15 + 0.15 - 0.02) continue;  // the disc must reach the trunk
      const TerrainEstimate e = pe.estimate(kTrunk.x() + dx, kTrunk.y() + dy);
      EXPECT_TRUE(e.obstacle || !e.has_surface) << dx << " " << dy;
    }
  }
}

// The field with a hollow away from the drive, its floor 0.1 m below the field's plane and
// under vegetation whose tops stand 0.35 m above that floor; one cell in four has its return
// from the floor instead (as many returns as in the grass, so the depth trend in the point
// count sees no difference). The drive knows neither the hollow nor the depth, and the
// fused support stays inside the layer; the floor's returns bring it down to the margin
// above them.
TEST(SPlaneEstimatorGround, TheSupportIsNoHigherThanTheGroundsOwnReturns) {
  const Eigen::Vector2d hollow(6.0, 1.2);
  const auto inHollow = [&](double x, double y) { return (Eigen::Vector2d(x, y) - hollow).norm() < 0.5; };
  const auto floorAt = [&](double x, double y) { return ground(x) - (inHollow(x, y) ? 0.1 : 0.0); };
  std::vector<Eigen::Vector3d> pts;
  std::uint64_t seed = 23;
  for (int i = 0; i <= 500; ++i) {
    for (int j = 0; j <= 250; ++j) {
      const double x = 0.02 * i, y = -2.0 + 0.02 * j;
      const bool deep = inHollow(x, y), seen = deep && i % 2 == 0 && j % 2 == 0;  // the floor through a gap
      const double top = floorAt(x, y) + (seen ? 0.0 : deep ? 0.35 : x >= 3.0 ? kGrass : 0.0);
      pts.emplace_back(x, y, top + 0.01 * test::gaussian(seed));
    }
  }
  const auto map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(pts));
  EstimatorParameters off = parameters(EstimatorMode::kPe);
  off.support_floor_rank = 0;
  const SPlaneEstimator bounded(map, drive(0.5, 9.0), parameters(EstimatorMode::kPe)), unbounded(map, drive(0.5, 9.0), off);
  for (const Eigen::Vector2d& d : {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.15, -0.1), Eigen::Vector2d(-0.1, 0.15)}) {
    const Eigen::Vector2d q = hollow + d;
    const TerrainEstimate e = bounded.estimate(q.x(), q.y()), u = unbounded.estimate(q.x(), q.y());
    ASSERT_TRUE(e.has_surface && u.has_surface);
    const double floor = floorAt(q.x(), q.y());
    EXPECT_GT(u.support.z - floor, 0.06) << "the case this guards against: the support inside the layer";
    EXPECT_NEAR(e.support.z, floor, 0.03) << q.transpose();  // the margin above the floor's returns
    EXPECT_EQ(e.support.roll, u.support.roll);             // the tilt is kept
    EXPECT_GT(e.vegetation_height, u.vegetation_height + 0.04);
  }
  // Where the ground is hidden (the 0.15 m grass, tops only) and on bare ground nothing moves.
  for (const double x : {1.5, 4.0, 5.0, 8.5}) {
    const TerrainEstimate e = bounded.estimate(x, -1.0), u = unbounded.estimate(x, -1.0);
    EXPECT_EQ(e.support.z, u.support.z) << x;
  }
}

TEST_F(SPlaneEstimatorTest, ProprioceptionOnlySeesNoTrunk) {
  const SPlaneEstimator pro(nullptr, drive(0.5, 9.0), parameters(EstimatorMode::kPro));
  const TerrainEstimate e = pro.estimate(kTrunk.x(), kTrunk.y());
  EXPECT_TRUE(e.has_surface);
  EXPECT_FALSE(e.obstacle);
  EXPECT_NEAR(pro.estimate(5.0, 0.0).support.z, ground(5.0), 0.01);
}

TEST_F(SPlaneEstimatorTest, CachedAnswersAreIdenticalAndThreadsAgree) {
  const SPlaneEstimator pe(map_, drive(0.5, 9.0), parameters(EstimatorMode::kPe));
  std::vector<Eigen::Vector2d> queries;
  for (int i = 0; i < 200; ++i) queries.emplace_back(0.3 + 0.047 * i, -1.5 + 0.0151 * i);
  auto run = [&](std::vector<double>& out) {
    for (const auto& q : queries) out.push_back(pe.estimate(q.x(), q.y()).support.z);
  };
  std::vector<double> a, b;
  std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
  t1.join();
  t2.join();
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    const TerrainEstimate fresh = pe.compute(queries[i].x(), queries[i].y());
    EXPECT_EQ(a[i], b[i]);
    EXPECT_EQ(a[i], fresh.support.z);
  }
}

TEST_F(SPlaneEstimatorTest, UpdatingTheTrajectoryRefits) {
  SPlaneEstimator pe(map_, drive(0.5, 4.0), parameters(EstimatorMode::kPe));
  const double before = pe.estimate(8.5, 0.0).pro.var_z;
  pe.updateTrajectory(drive(4.05, 9.0));
  const double after = pe.estimate(8.5, 0.0).pro.var_z;
  EXPECT_LT(after, 0.1 * before) << "the robot has now been there";
}

// A bare plane z = tan(slope)·x and a drive along its contour (y) with the base 0.15 m
// above it along the normal, as a robot standing on that slope.
std::shared_ptr<const PointCloudMap> slopeMap(double slope) {
  return std::make_shared<const PointCloudMap>(
      PointCloudMap::fromPoints(test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, std::tan(slope), 0.0, 0.002)));
}

std::vector<Pose> contourDrive(double slope) {
  const Eigen::Vector3d n = Eigen::Vector3d(-std::tan(slope), 0.0, 1.0).normalized();
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitY();
  Eigen::Matrix3d r;
  r << forward, n.cross(forward), n;
  std::vector<Pose> poses;
  for (double y = -1.5; y <= 1.5 + 1e-9; y += 0.05) {
    Pose p;
    p.t = y;
    p.position = Eigen::Vector3d(0.0, y, 0.0) + kBase * n;
    p.orientation = Eigen::Quaterniond(r);
    poses.push_back(p);
  }
  return poses;
}

// s_crit (30°) is a limit in every mode that sees the slope: a bare, smooth, well-known 35°
// plane is not traversable, a 20° one is (its τ is then the paper's weighted sum).
TEST(SPlaneEstimatorSlope, SteeperThanSCritIsNotTraversable) {
  const TraversabilityModel limits;
  for (const EstimatorMode mode : {EstimatorMode::kPe, EstimatorMode::kPf, EstimatorMode::kPro}) {
    for (const double deg : {20.0, 35.0}) {
      const double slope = radians(deg);
      const SPlaneEstimator est(mode == EstimatorMode::kPro ? nullptr : slopeMap(slope), contourDrive(slope),
                                parameters(mode));
      const TerrainEstimate e = est.estimate(0.3, 0.2);
      SCOPED_TRACE(std::string(estimatorModeName(mode)) + " " + std::to_string(deg) + " deg");
      EXPECT_NEAR(e.slope, slope, 0.03);
      EXPECT_EQ(e.traversable(), slope < limits.s_crit);
      EXPECT_EQ(e.traversability >= 1.0, slope >= limits.s_crit);
    }
  }
}

// ring_tilt re-reads a steep tilt only over a rough top, and the support heights of a steep
// ground are as steep: on a 25 deg plane with 5 cm of scatter (RMS residual above
// ring_tilt_roughness) the ring runs and finds the slope; on a smooth one it does not run.
TEST(SPlaneEstimatorSlope, TheRingKeepsASteepSlopeAndLeavesASmoothOne) {
  const double slope = radians(25.0);
  EstimatorParameters off = parameters(EstimatorMode::kPe);
  off.ring_tilt = false;
  for (const double scatter : {0.05, 0.002}) {
    const auto map = std::make_shared<const PointCloudMap>(
        PointCloudMap::fromPoints(test::tiltedPlane(0.0, 0.0, 2.0, 0.02, 0.0, std::tan(slope), 0.0, scatter)));
    const SPlaneEstimator ring(map, contourDrive(slope), parameters(EstimatorMode::kPe)),
        plain(map, contourDrive(slope), off);
    for (const Eigen::Vector2d& q : {Eigen::Vector2d(0.3, 0.2), Eigen::Vector2d(-0.6, 0.9), Eigen::Vector2d(-0.3, -0.5)}) {
      const TerrainEstimate e = ring.estimate(q.x(), q.y()), u = plain.estimate(q.x(), q.y());
      SCOPED_TRACE("scatter " + std::to_string(scatter) + " at " + std::to_string(q.x()) + ", " + std::to_string(q.y()));
      ASSERT_TRUE(e.has_surface && u.has_surface);
      ASSERT_FALSE(e.obstacle) << "an obstacle's tilt is not re-read";
      // The EP-Plane's own (the drive knows this plane well, so the fused S-Plane is the Pro-Plane's).
      EXPECT_NEAR(slopeAngle({e.ep.roll, e.ep.pitch}), slope, radians(2.0));
      EXPECT_NEAR(e.slope, slope, radians(2.0));
      if (scatter > ring.parameters().ring_tilt_roughness)
        EXPECT_NE(e.ep.pitch, u.ep.pitch) << "the ring ran (its plane is not the Surf-Plane's)";
      else
        EXPECT_EQ(e.ep.pitch, u.ep.pitch) << "a smooth top keeps its own tilt";
      EXPECT_EQ(e.tilt_from_ring, scatter > ring.parameters().ring_tilt_roughness);
      EXPECT_FALSE(u.tilt_from_ring);
    }
  }
}

// coarse_map_tilt_radius: on a 5 cm map the tilt disc widens from 0.225 m to 0.356 m, where
// a least-squares tilt's noise (the cell over the radius squared) is the default disc's on
// a 2 cm map; on a 2 cm map the disc stays the factor's. On a 10 deg plane with 3 cm of
// scatter per return, 5 cm apart (pf: the Surf-Plane as it is), the tilt error's RMS over
// 121 points falls about as the radius squared (0.225² / 0.356² = 0.40); the height, fitted
// over the plane radius, does not move.
TEST(SPlaneEstimatorSlope, ACoarseMapWidensTheTiltDisc) {
  const double slope = radians(10.0), cell = 0.05;
  const auto map = std::make_shared<const PointCloudMap>(
      PointCloudMap::fromPoints(test::tiltedPlane(0.0, 0.0, 2.0, cell, 0.0, std::tan(slope), 0.0, 0.03)));
  EstimatorParameters coarse = parameters(EstimatorMode::kPf);
  coarse.map_resolution = coarse.surf.inlier_threshold = cell;  // as `perrt scene` writes them
  EstimatorParameters narrow = coarse;
  narrow.coarse_map_tilt_radius = 0.0;
  const SPlaneEstimator wide(map, contourDrive(slope), coarse), plain(map, contourDrive(slope), narrow),
      fine(map, contourDrive(slope), parameters(EstimatorMode::kPf));
  EXPECT_NEAR(wide.parameters().surf.tiltRadius(), 0.225 * std::sqrt(cell / 0.02), 1e-12);
  EXPECT_DOUBLE_EQ(plain.parameters().surf.tiltRadius(), 1.5 * 0.15);
  EXPECT_DOUBLE_EQ(fine.parameters().surf.tiltRadius(), 1.5 * 0.15);
  double tilt_wide = 0.0, tilt_plain = 0.0, z_wide = 0.0, z_plain = 0.0;
  int n = 0;
  for (int i = -5; i <= 5; ++i) {
    for (int j = -5; j <= 5; ++j) {
      const double x = 0.1 * i + 0.013, y = 0.1 * j + 0.007;  // off the grid's rows
      const TerrainEstimate w = wide.estimate(x, y), u = plain.estimate(x, y);
      ASSERT_TRUE(w.has_surface && u.has_surface);
      const auto sq = [](double v) { return v * v; };
      tilt_wide += sq(w.support.roll) + sq(w.support.pitch + slope);
      tilt_plain += sq(u.support.roll) + sq(u.support.pitch + slope);
      z_wide += sq(w.support.z - std::tan(slope) * x);
      z_plain += sq(u.support.z - std::tan(slope) * x);
      ++n;
    }
  }
  const double ratio = std::sqrt(tilt_wide / tilt_plain);
  std::cout << "  tilt error RMS " << degrees(std::sqrt(tilt_wide / n)) << " deg (without the floor "
            << degrees(std::sqrt(tilt_plain / n)) << "), ratio " << ratio << "\n";
  EXPECT_LT(ratio, 0.55);
  EXPECT_GT(ratio, 0.25);
  EXPECT_NEAR(std::sqrt(z_wide / n), std::sqrt(z_plain / n), 0.002);
}

// Level ground for x < 1, a bank rising at `bank` beyond it, smooth (1 cm of scatter).
std::shared_ptr<const PointCloudMap> bankMap(double bank) {
  std::vector<Eigen::Vector3d> pts;
  std::uint64_t seed = 5;
  for (int i = 0; i <= 200; ++i) {
    for (int j = 0; j <= 200; ++j) {
      const double x = -1.5 + 0.02 * i, y = -2.0 + 0.02 * j;
      pts.emplace_back(x, y, std::max(0.0, x - 1.0) * std::tan(bank) + 0.01 * test::gaussian(seed));
    }
  }
  return std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(pts));
}

// angle_gate: a drive along the foot of a bank (level, along x = 0) predicts level ground
// 1.5-1.8 m away, up the bank, and the GP is sure of it there (its length scale is metres).
// The smooth bank's own tilt disagrees by many standard deviations: with the gate the
// support reads the bank; without it the Pro-Plane's level tilt wins most of the fusion.
TEST(SPlaneEstimatorSlope, TheAngleGateReadsABankBesideALevelDrive) {
  const double bank = radians(25.0);
  const auto map = bankMap(bank);
  EstimatorParameters off = parameters(EstimatorMode::kPe);
  off.angle_gate = 0.0;
  const SPlaneEstimator gated(map, contourDrive(0.0), parameters(EstimatorMode::kPe)), plain(map, contourDrive(0.0), off);
  for (const Eigen::Vector2d& q : {Eigen::Vector2d(1.5, -0.5), Eigen::Vector2d(1.8, 0.0), Eigen::Vector2d(1.6, 0.7)}) {
    const TerrainEstimate e = gated.estimate(q.x(), q.y()), u = plain.estimate(q.x(), q.y());
    SCOPED_TRACE("at " + std::to_string(q.x()) + ", " + std::to_string(q.y()));
    ASSERT_TRUE(e.has_surface && u.has_surface);
    EXPECT_NEAR(slopeAngle({e.ep.roll, e.ep.pitch}), bank, radians(2.0)) << "the EP-Plane reads the bank";
    EXPECT_LT(std::abs(e.pro.pitch), radians(3.0)) << "the GP predicts the drive's level ground";
    EXPECT_NEAR(e.slope, bank, radians(2.0));
    EXPECT_LT(u.slope, 0.5 * bank) << "without the gate the GP's tilt wins";
    EXPECT_EQ(e.pro.var_pitch, u.pro.var_pitch) << "the estimate reports the GP's own variance";
    EXPECT_TRUE(e.angles_gated && e.tilt_from_ring);
    EXPECT_FALSE(u.angles_gated || u.tilt_from_ring) << "a smooth top: ring_tilt's limits keep it out";
  }
  // Level ground by the drive: the planes agree and the gate changes nothing.
  const TerrainEstimate e = gated.estimate(0.4, 0.3), u = plain.estimate(0.4, 0.3);
  EXPECT_EQ(e.support.pitch, u.support.pitch);
  EXPECT_EQ(e.support.roll, u.support.roll);
  EXPECT_FALSE(e.angles_gated || e.tilt_from_ring);
}

TEST_F(SPlaneEstimatorTest, OutsideTheMapHasNoSurface) {
  const SPlaneEstimator pe(map_, drive(0.5, 9.0), parameters(EstimatorMode::kPe));
  EXPECT_FALSE(pe.estimate(50.0, 50.0).has_surface);
  EXPECT_FALSE(pe.estimate(NAN, 0.0).has_surface);
}

TEST_F(SPlaneEstimatorTest, BadConstructionIsAClearError) {
  EXPECT_THROW(SPlaneEstimator(nullptr, drive(0.5, 9.0), parameters(EstimatorMode::kPe)), InputError);
  EXPECT_THROW(SPlaneEstimator(map_, {}, parameters(EstimatorMode::kPe)), InputError);
  EstimatorParameters bad = parameters(EstimatorMode::kPe);
  bad.surf.radius = -1.0;
  EXPECT_THROW(SPlaneEstimator(map_, drive(0.5, 9.0), bad), InputError);
}

TEST_F(SPlaneEstimatorTest, ASinglePoseStillGivesFiniteEstimates) {
  const SPlaneEstimator pe(map_, drive(5.0, 5.0), parameters(EstimatorMode::kPe));
  const TerrainEstimate e = pe.estimate(5.5, 0.5);
  EXPECT_TRUE(std::isfinite(e.support.z));
  EXPECT_TRUE(std::isfinite(e.traversability));
}

}  // namespace
}  // namespace pe_rrtstar
