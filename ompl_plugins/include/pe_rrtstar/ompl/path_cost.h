#pragma once
/// \file
/// Recomputes a path's PE-RRT* cost from its states alone.

#include "pe_rrtstar/estimation/terrain_estimate.h"

#include <Eigen/Core>

#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace pe_rrtstar::ompl_layer {

/// Σ_i d_i/(1 − τ_{i+1}) over consecutive waypoints (x, y, metres): d_i is the 3D distance
/// between the S-Plane centres of waypoints i and i+1, τ_{i+1} the child's traversability.
/// +infinity if a child is not traversable (no surface, obstacle, τ >= 1); 0 for fewer than
/// two waypoints. Written independently of TraversabilityObjective so that each checks the
/// other; equals a planner's reported cost for the path it returned.
double recomputePathCost(const TerrainEstimator& estimator, const std::vector<Eigen::Vector2d>& waypoints);

/// Likewise for an OMPL path over a 2D RealVectorStateSpace.
double recomputePathCost(const TerrainEstimator& estimator, const ompl::geometric::PathGeometric& path);

/// The (x, y) waypoints of a path over a 2D RealVectorStateSpace.
std::vector<Eigen::Vector2d> waypoints(const ompl::geometric::PathGeometric& path);

}  // namespace pe_rrtstar::ompl_layer
