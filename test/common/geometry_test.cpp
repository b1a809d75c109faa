#include "pe_rrtstar/common/geometry.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace pe_rrtstar
