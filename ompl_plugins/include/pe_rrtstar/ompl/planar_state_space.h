#pragma once
/// \file
/// The planning space of PE-RRT*: 2D positions (x, y) over a point-cloud map.

#include "pe_rrtstar/map/point_cloud_map.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Core>

#include <memory>

namespace pe_rrtstar::ompl_layer {

/// A 2D RealVectorStateSpace (x, y, metres, input frame) bounded by the map's 2D bounding
/// box shrunk by `margin` metres on every side (so that a plane of that radius around any
/// sampled state still lies inside the map).
/// \throws InputError if the map is empty or the margin leaves no area.
std::shared_ptr<ompl::base::RealVectorStateSpace> makePlanarStateSpace(const PointCloudMap& map,
                                                                       double margin);

/// The same space over the box [lower, upper] (metres, input frame).
/// \throws InputError if a corner is not finite or the box has no area.
std::shared_ptr<ompl::base::RealVectorStateSpace> makePlanarStateSpace(const Eigen::Vector2d& lower,
                                                                       const Eigen::Vector2d& upper);

/// The position (x, y) of a state of a planar space, metres, input frame.
inline Eigen::Vector2d positionOf(const ompl::base::State* state) {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

}  // namespace pe_rrtstar::ompl_layer
