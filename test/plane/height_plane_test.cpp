#include "pe_rrtstar/plane/height_plane.h"

#include "pe_rrtstar/common/error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace pe_rrtstar {
namespace {

// The centre and six points on a ring of radius 0.225 m, heights on z = 1 + 0.2x − 0.1y.
std::vector<Eigen::Vector3d> ringOnAPlane() {
  std::vector<Eigen::Vector3d> s{{0.0, 0.0, 1.0}};
  for (int k = 0; k < 6; ++k) {
    const double a = k * M_PI / 3.0, x = 0.225 * std::cos(a), y = 0.225 * std::sin(a);
    s.emplace_back(x, y, 1.0 + 0.2 * x - 0.1 * y);
  }
  return s;
}

TEST(HeightPlane, SamplesOnAPlaneGiveItsGradientAndHeight) {
  const auto p = fitHeightPlane(ringOnAPlane(), 0.04);
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->z0, 1.0, 1e-12);
  EXPECT_NEAR(p->gradient.x(), 0.2, 1e-12);
  EXPECT_NEAR(p->gradient.y(), -0.1, 1e-12);
  EXPECT_EQ(p->used, 7u);
}

// Ring points on a rock's top, 0.3 m up, are outvoted: one alone would tilt the plane by
// about 0.3/(3·0.225) = 0.44, two side by side agree with each other, and dropping the
// worst residual in turn (an earlier version) then dropped ground points instead and kept
// a plane 50 deg steep beside a hillside's rock. Two raised on a ring of six also fit a
// plane through the centre tilted toward them, holding as many samples as the ground's:
// the tie goes to the gentler plane (what stands on the ground raises samples).
TEST(HeightPlane, RingPointsOnARockAreOutvoted) {
  for (const std::vector<int>& raised : {std::vector<int>{2}, std::vector<int>{2, 3}}) {
    auto s = ringOnAPlane();
    for (int k : raised) s[k].z() += 0.3;
    const auto p = fitHeightPlane(s, 0.04);
    ASSERT_TRUE(p) << raised.size() << " raised";
    EXPECT_NEAR(p->gradient.x(), 0.2, 1e-12) << raised.size() << " raised";
    EXPECT_NEAR(p->gradient.y(), -0.1, 1e-12) << raised.size() << " raised";
    EXPECT_EQ(p->used, 7u - raised.size());
  }
}

// The consensus must hold the centre's own height: 0.5 m off the ring's plane, no plane
// through it holds four samples.
TEST(HeightPlane, TheCentreIsKeptAndFewerThanFourSamplesGiveNone) {
  auto s = ringOnAPlane();
  s[0].z() += 0.5;
  EXPECT_FALSE(fitHeightPlane(s, 0.04));
  s.resize(3);
  s[0].z() = 1.0;
  EXPECT_FALSE(fitHeightPlane(s, 0.04)) << "three samples fix a plane and leave nothing to check it";
}

TEST(HeightPlane, ColinearSamplesGiveNone) {
  std::vector<Eigen::Vector3d> s;
  for (int k = -3; k <= 3; ++k) s.emplace_back(0.1 * k, 0.05 * k, 0.2 * k);
  EXPECT_FALSE(fitHeightPlane(s, 0.04));
}

TEST(HeightPlane, BadInputNamesTheProblem) {
  auto s = ringOnAPlane();
  EXPECT_THROW(fitHeightPlane(s, 0.0), InputError);
  EXPECT_THROW(fitHeightPlane(s, std::numeric_limits<double>::quiet_NaN()), InputError);
  s[3].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    fitHeightPlane(s, 0.04);
    FAIL() << "a NaN sample was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace pe_rrtstar
