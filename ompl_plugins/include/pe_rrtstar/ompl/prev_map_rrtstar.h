#pragma once
/// \file
/// The RRT*+PrevMap baseline: build a full traversability grid first, then plain RRT* on it.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/ompl/grid_terrain_estimator.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/perrtstar.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <memory>

namespace pe_rrtstar::ompl_layer {

/// What the PrevMap baseline's internal RRT* checks on (lengths in metres).
struct PrevMapOptions {
  double grid_resolution = 0.1;     ///< Cell side of the prebuilt grid.
  double inflation_radius = 0.25;   ///< Obstacle cells of the grid are inflated by this.
  double motion_resolution = 0.15;  ///< Edge check step of the internal motion validator.
  RobotBodyOptions body;            ///< Body check (needs `map`).
  std::shared_ptr<const PointCloudMap> map;  ///< Optional; null skips the body check.
};

/// RRT*+PrevMap (paper Table 1): on the first solve() after construction or clear() it
/// estimates a full GridTerrainEstimator over the space's bounds with the given estimator
/// (the time counts as planning time; the build polls the termination condition once a
/// row), registers every obstacle cell in an ObstacleSet inflated by inflation_radius, and
/// then runs OMPL's RRTstar on a private SpaceInformation whose TerrainValidityChecker,
/// TerrainMotionValidator and TraversabilityObjective all read the grid. The solution is
/// copied into this planner's problem definition (exact only if the goal region is reached).
///
/// Parameters: grid_resolution [0.01, 10] m, inflation_radius [0, 10] m, range [0, 10000] m,
/// goal_bias [0, 1] (default PERRTstar's), rewire_factor [1, 2]; applied at solve(), so
/// order-independent.
/// Progress properties: "best cost REAL", "iterations INTEGER", "grid cells INTEGER".
class PrevMapRRTstar : public ompl::base::Planner {
 public:
  /// \throws InputError if estimator is null or the options are invalid.
  PrevMapRRTstar(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> estimator,
                 PrevMapOptions options = {});

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  void setGridResolution(double resolution);
  double getGridResolution() const { return options_.grid_resolution; }
  void setInflationRadius(double radius);
  double getInflationRadius() const { return options_.inflation_radius; }
  void setRange(double range);
  double getRange() const { return range_; }
  void setGoalBias(double bias);
  double getGoalBias() const { return goal_bias_; }
  void setRewireFactor(double factor);
  double getRewireFactor() const { return rewire_factor_; }

  /// The estimator the grid is built from.
  const std::shared_ptr<const TerrainEstimator>& estimator() const { return estimator_; }
  /// The prebuilt grid (null before the first solve()).
  const std::shared_ptr<GridTerrainEstimator>& grid() const { return grid_; }

 private:
  bool buildGrid(const ompl::base::PlannerTerminationCondition& ptc);
  void prepareInnerProblem();
  ompl::base::PlannerStatus copySolution(const ompl::base::PlannerStatus& inner_status);

  std::shared_ptr<const TerrainEstimator> estimator_;
  PrevMapOptions options_;
  double range_ = 0.0;
  double goal_bias_ = PERRTstar::kDefaultGoalBias;  // the same search for the first solution
  double rewire_factor_ = 1.1;
  std::shared_ptr<GridTerrainEstimator> grid_;
  std::shared_ptr<ObstacleSet> grid_obstacles_;
  ompl::base::SpaceInformationPtr inner_si_;
  ompl::base::ProblemDefinitionPtr inner_pdef_;
  std::shared_ptr<ompl::geometric::RRTstar> inner_;
};

}  // namespace pe_rrtstar::ompl_layer
