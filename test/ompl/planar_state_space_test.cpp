#include "pe_rrtstar/ompl/planar_state_space.h"

#include "pe_rrtstar/common/error.h"
#include "test_clouds.h"

#include <gtest/gtest.h>

namespace pe_rrtstar {
namespace {

TEST(PlanarStateSpace, BoundsAreTheMapsShrunkByTheMargin) {
  const auto map = PointCloudMap::fromPoints(test::tiltedPlane(500000.0, 5400000.0, 5.0, 0.1, 0, 0, 0));
  const auto space = ompl_layer::makePlanarStateSpace(map, 0.5);
  ASSERT_EQ(space->getDimension(), 2u);
  const auto& b = space->getBounds();
  EXPECT_NEAR(b.low[0], 500000.0 - 4.5, 1e-6);
  EXPECT_NEAR(b.high[1], 5400000.0 + 4.5, 1e-6);
}

TEST(PlanarStateSpace, EmptyMapOrTooLargeMarginIsAnError) {
  EXPECT_THROW(ompl_layer::makePlanarStateSpace(PointCloudMap::fromPoints({}), 0.0), InputError);
  const auto map = PointCloudMap::fromPoints(test::tiltedPlane(0, 0, 1.0, 0.1, 0, 0, 0));
  EXPECT_THROW(ompl_layer::makePlanarStateSpace(map, 1.5), InputError);
  EXPECT_THROW(ompl_layer::makePlanarStateSpace(map, -0.1), InputError);
}

TEST(PlanarStateSpace, FromABox) {
  const auto space = ompl_layer::makePlanarStateSpace(Eigen::Vector2d(-1.0, 2.0), Eigen::Vector2d(3.0, 5.5));
  EXPECT_EQ(space->getBounds().low[0], -1.0);
  EXPECT_EQ(space->getBounds().high[1], 5.5);
  EXPECT_THROW(ompl_layer::makePlanarStateSpace(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 1)), InputError);
  EXPECT_THROW(ompl_layer::makePlanarStateSpace(Eigen::Vector2d(0, NAN), Eigen::Vector2d(1, 1)), InputError);
}

}  // namespace
}  // namespace pe_rrtstar
