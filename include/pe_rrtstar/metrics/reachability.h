#pragma once
/// \file
/// Whether a scene's ground truth holds any path between two points: what tells a planner
/// that found none from a problem that has none.

#include "pe_rrtstar/scene/ground_truth.h"

#include <Eigen/Core>

#include <cstddef>

namespace pe_rrtstar {

/// What a true path may cross. Defaults: a robot 0.4 m wide, s_crit = 30°, h_crit = 0.3 m.
struct ReachabilityOptions {
  double clearance = 0.2;       ///< Least distance from a cell centre to an obstacle's surface, m (half the width).
  double max_slope = 0.5236;    ///< Steepest true slope, rad.
  double max_vegetation = 0.3;  ///< Tallest vegetation, m.
  double cell = 0.05;           ///< Spacing of the cells searched, m.
};

/// The search's answer. A cell passes when its centre meets every limit of the options.
struct Reachability {
  bool start_passes = false;      ///< The start's own cell passes.
  bool goal_region_passes = false;///< Some cell centred within the goal radius passes.
  bool reachable = false;         ///< A passing cell within the goal radius is reached.
  std::size_t cells = 0;          ///< Cells of the search grid.
  std::size_t passing = 0;        ///< ... that pass.
  std::size_t reached = 0;        ///< ... reached from the start (the start's own cell included).
  /// The least max_slope (rad) at which the goal region would be reached with the other
  /// limits held: the steepest cell of the gentlest walk; +infinity when vegetation or
  /// obstacles close it whatever the slope.
  double bottleneck_slope = 0.0;
};

/// Searches the cells of spacing options.cell over the truth's rectangle, 8-connected, from
/// the start's cell (entered even if it fails: the robot is there) through passing cells,
/// for a cell whose centre lies within `goal_radius` m of `goal` (or that holds the goal),
/// and finds the gentlest such walk's steepest slope on the way. Judged at cell
/// centres: a limit crossed between two centres less than a cell apart is not seen, so an
/// answer of "reachable" is a necessary condition for a safe path at the cell's scale, not
/// a path.
/// \throws InputError if start or goal lie outside the truth's area, goal_radius is not
///         finite and >= 0, an option is not finite or a limit not > 0, or the grid would
///         exceed 10^8 cells.
Reachability trueReachability(const GroundTruth& truth, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                              double goal_radius, const ReachabilityOptions& options = {});

}  // namespace pe_rrtstar
