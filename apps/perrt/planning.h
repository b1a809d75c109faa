#pragma once
// Shared by `perrt plan` and `perrt benchmark`: the estimator, space, problem and planner
// of a configuration, and one planning run with its report.

#include "pe_rrtstar/config/plan_config.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/planner_registry.h"
#include "pe_rrtstar/ompl/terrain_problem.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace perrt {

/// The estimator mode a planner plans with: pf for PFRRTstar, pro for ProRRTstar, else pe.
pe_rrtstar::EstimatorMode modeOfPlanner(const std::string& planner);

/// Map and trajectory of a configuration, loaded once and shared by every planner.
struct PlanningInputs {
  std::shared_ptr<const pe_rrtstar::PointCloudMap> map;
  std::vector<pe_rrtstar::Pose> trajectory;
  double estimator_seconds = 0.0;  ///< Time to fit the estimators' GPs (last one built).
};

/// Loads the configuration's map and trajectory. \throws InputError naming the file.
PlanningInputs loadInputs(const pe_rrtstar::PlanConfig& config);

/// Everything one planning run needs; built by makeProblem().
struct PlanningProblem {
  std::shared_ptr<pe_rrtstar::SPlaneEstimator> estimator;
  std::shared_ptr<pe_rrtstar::ompl_layer::ObstacleSet> obstacles;
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  ompl::base::PlannerPtr planner;
  double estimator_seconds = 0.0;  ///< Fitting the estimator's GPs.
  /// Set when pdef plans from a point near the configured start (TerrainProblem's).
  std::optional<pe_rrtstar::ompl_layer::StartEscape> start_escape;
  /// [planner] entries the planner does not declare (only with UndeclaredParameters::kSkip).
  std::vector<pe_rrtstar::IniEntry> undeclared_parameters;
};

/// What makeProblem does with a [planner] key the planner does not declare: `perrt plan`
/// reports it; `perrt benchmark`, which gives one configuration to several planners,
/// leaves it to the planners that declare it.
enum class UndeclaredParameters { kError, kSkip };

/// Builds the estimator of `planner_name`'s mode, the space (bounds from [problem] or the
/// map's), checker, objective d/(1−τ), start and goal, and the planner from the registry
/// with the configuration's parameters set by name.
/// \throws InputError for a start or goal outside the bounds or not traversable, an unknown
///         planner or (with kError) parameter (naming the origin), a bad parameter value.
PlanningProblem makeProblem(const pe_rrtstar::PlanConfig& config, const PlanningInputs& inputs,
                            const pe_rrtstar::ompl_layer::PlannerRegistry& registry, const std::string& planner_name,
                            UndeclaredParameters undeclared = UndeclaredParameters::kError);

/// The registry with the plugins of the search path and the configuration's plugin_path.
pe_rrtstar::ompl_layer::PlannerRegistry loadRegistry(const pe_rrtstar::PlanConfig& config);

}  // namespace perrt
