#include "pe_rrtstar/common/geometry.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace pe_rrtstar {
namespace {

constexpr double kTol = 1e-12;

TEST(DistanceToSegment, InteriorEndsAndADegenerateSegment) {
  const Eigen::Vector2d a(0.0, 0.0), b(2.0, 0.0);
  EXPECT_NEAR(distanceToSegment({1.0, 0.5}, a, b), 0.5, kTol);
  EXPECT_NEAR(distanceToSegment({3.0, 0.0}, a, b), 1.0, kTol);  // past b: distance to b
  EXPECT_NEAR(distanceToSegment({-3.0, 4.0}, a, b), 5.0, kTol);
  EXPECT_NEAR(distanceToSegment({3.0, 4.0}, a, a), 5.0, kTol);
}

// An L of lengths 1 and 3: the fraction is of the whole length, not per segment.
TEST(PointAlongPolyline, FractionsOfTheWholeLength) {
  const std::vector<Eigen::Vector2d> l = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 3.0}};
  EXPECT_TRUE(pointAlongPolyline(l, 0.0).isApprox(Eigen::Vector2d(0.0, 0.0)));
  EXPECT_NEAR((pointAlongPolyline(l, 0.125) - Eigen::Vector2d(0.5, 0.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((pointAlongPolyline(l, 0.25) - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((pointAlongPolyline(l, 0.5) - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((pointAlongPolyline(l, 1.0) - Eigen::Vector2d(1.0, 3.0)).norm(), 0.0, kTol);
}

TEST(PointAlongPolyline, ClampsTheFractionAndSkipsRepeatedVertices) {
  const std::vector<Eigen::Vector2d> l = {{0.0, 0.0}, {0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}};
  EXPECT_NEAR((pointAlongPolyline(l, -1.0) - Eigen::Vector2d(0.0, 0.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((pointAlongPolyline(l, 0.5) - Eigen::Vector2d(1.0, 0.0)).norm(), 0.0, kTol);
  EXPECT_NEAR((pointAlongPolyline(l, 7.0) - Eigen::Vector2d(2.0, 0.0)).norm(), 0.0, kTol);
}

TEST(PointAlongPolyline, OneVertexOrZeroLengthGivesTheFirstVertex) {
  const Eigen::Vector2d p(3.0, 4.0);
  EXPECT_TRUE(pointAlongPolyline(std::vector<Eigen::Vector2d>(1, p), 0.7).isApprox(p));
  EXPECT_TRUE(pointAlongPolyline(std::vector<Eigen::Vector2d>(2, p), 0.7).isApprox(p));
}

TEST(Densified, NoPieceLongerThanTheStepAndTheVerticesKeptExactly) {
  const std::vector<Eigen::Vector2d> l = {{0.0, 0.0}, {1.0, 0.0}, {1.0, 0.0}, {1.0, 0.25}, {0.3, 0.25}};
  const std::vector<Eigen::Vector2d> d = densified(l, 0.1);
  // 10 + 1 (the repeated vertex) + 3 + 7 pieces, and the last vertex.
  ASSERT_EQ(d.size(), 22u);
  for (std::size_t i = 1; i < d.size(); ++i) EXPECT_LE((d[i] - d[i - 1]).norm(), 0.1 + kTol) << "piece " << i;
  EXPECT_EQ(d[0], l[0]);
  EXPECT_EQ(d[10], l[1]);
  EXPECT_EQ(d[11], l[2]);
  EXPECT_EQ(d[14], l[3]);
  EXPECT_EQ(d.back(), l.back());
  EXPECT_TRUE(densified({}, 0.1).empty());
  EXPECT_EQ(densified({l[3]}, 0.1), std::vector<Eigen::Vector2d>{l[3]});
}

TEST(SegmentMeetsBox, FacesCornersAndDegenerateSegments) {
  const Eigen::Vector3d half(1.0, 0.5, 0.25);
  EXPECT_TRUE(segmentMeetsBox({-2.0, 0.0, 0.0}, {2.0, 0.0, 0.0}, half));   // through
  EXPECT_TRUE(segmentMeetsBox({0.1, 0.1, 0.1}, {0.2, 0.1, 0.1}, half));    // inside
  EXPECT_TRUE(segmentMeetsBox({1.0, 0.6, 0.0}, {1.0, -0.6, 0.0}, half));   // along a face: closed box
  EXPECT_FALSE(segmentMeetsBox({1.01, 0.6, 0.0}, {1.01, -0.6, 0.0}, half));
  EXPECT_FALSE(segmentMeetsBox({-2.0, 0.0, 0.0}, {-1.5, 0.0, 0.0}, half));  // stops short
  EXPECT_TRUE(segmentMeetsBox({2.0, 1.0, 0.0}, {0.0, 0.0, 0.0}, half));    // ends inside
  EXPECT_FALSE(segmentMeetsBox({1.6, 0.0, 0.0}, {0.0, 1.6, 0.0}, half));   // passes the corner (1, 0.5) by 0.1 in x
  EXPECT_TRUE(segmentMeetsBox({1.5, 0.0, 0.0}, {0.0, 1.5, 0.0}, {1.0, 1.0, 0.25}));  // a wider box: through (0.75, 0.75)
  EXPECT_TRUE(segmentMeetsBox({0.5, 0.0, 0.1}, {0.5, 0.0, 0.1}, half));    // a point inside
  EXPECT_FALSE(segmentMeetsBox({0.5, 0.0, 0.3}, {0.5, 0.0, 0.3}, half));   // a point above
  EXPECT_TRUE(segmentMeetsBox({0.5, 0.2, 1.0}, {0.5, 0.2, -1.0}, half));   // a vertical column through
}

// Against a dense walk of random segments: a sample inside the box means the segment meets
// it; a segment said to meet it has a sample within 1e-3 of it (samples 4e-4 apart at most).
TEST(SegmentMeetsBox, AgreesWithADenseWalk) {
  const Eigen::Vector3d half(0.3, 0.3, 0.2);
  std::uint64_t state = 12345;
  const auto uniform = [&state](double lo, double hi) {  // a small LCG: enough for test data
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  const auto inside = [&](const Eigen::Vector3d& p, double margin) {
    return (p.cwiseAbs().array() <= (half.array() + margin)).all();
  };
  int met = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d a(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    const Eigen::Vector3d b(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
    constexpr int kSamples = 10000;
    bool strictly = false, nearly = false;
    for (int i = 0; i <= kSamples; ++i) {
      const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(i) / kSamples);
      strictly = strictly || inside(p, 0.0);
      nearly = nearly || inside(p, 1e-3);
    }
    const bool meets = segmentMeetsBox(a, b, half);
    met += meets;
    if (strictly) {
      EXPECT_TRUE(meets) << a.transpose() << " – " << b.transpose();
    }
    if (meets) {
      EXPECT_TRUE(nearly) << a.transpose() << " – " << b.transpose();
    }
  }
  EXPECT_GT(met, 100);  // both outcomes exercised
  EXPECT_LT(met, 1900);
}

}  // namespace
}  // namespace pe_rrtstar
