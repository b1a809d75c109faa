#pragma once
/// \file
/// One call that equips a SpaceInformation with the terrain checker and motion validator.

#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/SpaceInformation.h>

#include <memory>

namespace pe_rrtstar::ompl_layer {

/// Sets a TerrainValidityChecker(estimator, obstacles, body, map) and a
/// TerrainMotionValidator with `motion_resolution` metres on `si`, and returns the checker.
/// `obstacles` null creates a fresh ObstacleSet (radius 0.25 m; the planner sets its own).
/// \throws InputError on null si/estimator or invalid options.
std::shared_ptr<TerrainValidityChecker> installTerrainChecking(const ompl::base::SpaceInformationPtr& si,
                                                               std::shared_ptr<const TerrainEstimator> estimator,
                                                               std::shared_ptr<ObstacleSet> obstacles = nullptr,
                                                               const RobotBodyOptions& body = {},
                                                               std::shared_ptr<const PointCloudMap> map = nullptr,
                                                               double motion_resolution = 0.15);

}  // namespace pe_rrtstar::ompl_layer
