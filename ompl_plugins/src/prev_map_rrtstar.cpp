#include "pe_rrtstar/ompl/prev_map_rrtstar.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/ompl/terrain_motion_validator.h"
#include "pe_rrtstar/ompl/traversability_objective.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

bool isPlanar(const ompl::base::SpaceInformation& si) {
  return dynamic_cast<const ompl::base::RealVectorStateSpace*>(si.getStateSpace().get()) != nullptr &&
         si.getStateDimension() == 2;
}

void requireInRange(const char* name, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi))
    throw InputError(std::string("PrevMapRRTstar: ") + name + " must be in [" + std::to_string(lo) + ", " +
                     std::to_string(hi) + "] (got " + std::to_string(value) + ")");
}

}  // namespace

PrevMapRRTstar::PrevMapRRTstar(const ompl::base::SpaceInformationPtr& si,
                               std::shared_ptr<const TerrainEstimator> estimator, PrevMapOptions options)
    : ompl::base::Planner(si, "PrevMapRRTstar"), estimator_(std::move(estimator)), options_(std::move(options)) {
  if (!estimator_) throw InputError("PrevMapRRTstar: the terrain estimator is null");
  setGridResolution(options_.grid_resolution);
  setInflationRadius(options_.inflation_radius);
  options_.body.validate();
  if (!(options_.motion_resolution > 0.0) || !std::isfinite(options_.motion_resolution))
    throw InputError("PrevMapRRTstar: motion_resolution must be finite and > 0 m");
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  declareParam<double>("grid_resolution", this, &PrevMapRRTstar::setGridResolution,
                       &PrevMapRRTstar::getGridResolution, "0.01:0.01:10.");
  declareParam<double>("inflation_radius", this, &PrevMapRRTstar::setInflationRadius,
                       &PrevMapRRTstar::getInflationRadius, "0.:0.05:10.");
  declareParam<double>("range", this, &PrevMapRRTstar::setRange, &PrevMapRRTstar::getRange, "0.:1.:10000.");
  declareParam<double>("goal_bias", this, &PrevMapRRTstar::setGoalBias, &PrevMapRRTstar::getGoalBias, "0.:.05:1.");
  declareParam<double>("rewire_factor", this, &PrevMapRRTstar::setRewireFactor, &PrevMapRRTstar::getRewireFactor,
                       "1.0:0.01:2.0");
  addPlannerProgressProperty("best cost REAL", [this] {
    return std::to_string(inner_ ? inner_->bestCost().value() : std::numeric_limits<double>::infinity());
  });
  addPlannerProgressProperty("iterations INTEGER",
                             [this] { return std::to_string(inner_ ? inner_->numIterations() : 0u); });
  addPlannerProgressProperty("grid cells INTEGER",
                             [this] { return std::to_string(grid_ ? grid_->cols() * grid_->rows() : 0u); });
}

void PrevMapRRTstar::setGridResolution(double resolution) {
  requireInRange("grid_resolution", resolution, 1e-3, 1e3);
  if (resolution != options_.grid_resolution) grid_.reset();
  options_.grid_resolution = resolution;
}

void PrevMapRRTstar::setInflationRadius(double radius) {
  requireInRange("inflation_radius", radius, 0.0, 1e3);
  options_.inflation_radius = radius;
  if (grid_obstacles_) grid_obstacles_->setInflationRadius(radius);
}

void PrevMapRRTstar::setRange(double range) {
  requireInRange("range", range, 0.0, 1e9);
  range_ = range;
}

void PrevMapRRTstar::setGoalBias(double bias) {
  requireInRange("goal_bias", bias, 0.0, 1.0);
  goal_bias_ = bias;
}

void PrevMapRRTstar::setRewireFactor(double factor) {
  requireInRange("rewire_factor", factor, 1.0, 1e3);
  rewire_factor_ = factor;
}

void PrevMapRRTstar::setup() {
  ompl::base::Planner::setup();
  if (!isPlanar(*si_))
    OMPL_WARN("%s: expects a 2D RealVectorStateSpace", getName().c_str());
}

void PrevMapRRTstar::clear() {
  ompl::base::Planner::clear();
  grid_.reset();
  grid_obstacles_.reset();
  inner_.reset();
  inner_pdef_.reset();
  inner_si_.reset();
}

bool PrevMapRRTstar::buildGrid(const ompl::base::PlannerTerminationCondition& ptc) {
  const auto& bounds = si_->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
  auto grid = std::make_shared<GridTerrainEstimator>(Eigen::Vector2d(bounds.low[0], bounds.low[1]),
                                                     Eigen::Vector2d(bounds.high[0], bounds.high[1]),
                                                     options_.grid_resolution);
  if (!grid->build(*estimator_, [&ptc] { return static_cast<bool>(ptc); })) return false;
  auto obstacles = std::make_shared<ObstacleSet>(options_.inflation_radius,
                                                 std::max(options_.inflation_radius, options_.grid_resolution));
  const double res = options_.grid_resolution;
  for (std::size_t r = 0; r < grid->rows(); ++r)
    for (std::size_t c = 0; c < grid->cols(); ++c) {
      const double x = bounds.low[0] + (static_cast<double>(c) + 0.5) * res;
      const double y = bounds.low[1] + (static_cast<double>(r) + 0.5) * res;
      if (grid->estimate(x, y).obstacle) obstacles->add(x, y);
    }
  grid_ = std::move(grid);
  grid_obstacles_ = std::move(obstacles);
  inner_.reset();
  return true;
}

void PrevMapRRTstar::prepareInnerProblem() {
  if (!inner_) {
    inner_si_ = std::make_shared<ompl::base::SpaceInformation>(si_->getStateSpace());
    auto checker = std::make_shared<TerrainValidityChecker>(inner_si_, grid_, grid_obstacles_, options_.body,
                                                            options_.map);
    inner_si_->setStateValidityChecker(checker);
    inner_si_->setMotionValidator(
        std::make_shared<TerrainMotionValidator>(inner_si_, checker, options_.motion_resolution));
    inner_si_->setup();
    inner_pdef_ = std::make_shared<ompl::base::ProblemDefinition>(inner_si_);
    for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i) inner_pdef_->addStartState(pdef_->getStartState(i));
    inner_pdef_->setGoal(pdef_->getGoal());
    auto objective = std::make_shared<TraversabilityObjective>(inner_si_, grid_);
    if (pdef_->hasOptimizationObjective())
      objective->setCostThreshold(pdef_->getOptimizationObjective()->getCostThreshold());
    inner_pdef_->setOptimizationObjective(objective);
    inner_ = std::make_shared<ompl::geometric::RRTstar>(inner_si_);
    inner_->setProblemDefinition(inner_pdef_);
  }
  inner_->setRange(range_);
  inner_->setGoalBias(goal_bias_);
  inner_->setRewireFactor(rewire_factor_);
  if (!inner_->isSetup()) inner_->setup();
}

ompl::base::PlannerStatus PrevMapRRTstar::copySolution(const ompl::base::PlannerStatus& inner_status) {
  const ompl::base::PathPtr inner_path = inner_pdef_->getSolutionPath();
  if (!inner_path) return inner_status;
  const auto& geometric = static_cast<const ompl::geometric::PathGeometric&>(*inner_path);
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i) path->append(geometric.getState(i));
  const bool approximate = inner_pdef_->hasApproximateSolution();
  if (approximate) {
    pdef_->addSolutionPath(path, true, inner_pdef_->getSolutionDifference(), getName());
  } else {
    ompl::base::PlannerSolution solution(path);
    solution.setPlannerName(getName());
    pdef_->addSolutionPath(solution);
  }
  return inner_status;
}

ompl::base::PlannerStatus PrevMapRRTstar::solve(const ompl::base::PlannerTerminationCondition& ptc) {
  if (!pdef_ || !pdef_->getGoal()) return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  if (!isSetup()) setup();
  checkValidity();
  if (!isPlanar(*si_)) {
    OMPL_ERROR("%s: needs a 2D RealVectorStateSpace", getName().c_str());
    return ompl::base::PlannerStatus::ABORT;
  }
  if (pdef_->getStartStateCount() == 0) return ompl::base::PlannerStatus::INVALID_START;
  if (!grid_ && !buildGrid(ptc)) {
    OMPL_INFORM("%s: stopped while building the traversability grid", getName().c_str());
    return ompl::base::PlannerStatus::TIMEOUT;
  }
  prepareInnerProblem();
  inner_pdef_->clearSolutionPaths();
  return copySolution(inner_->solve(ptc));
}

void PrevMapRRTstar::getPlannerData(ompl::base::PlannerData& data) const {
  ompl::base::Planner::getPlannerData(data);
  if (inner_) inner_->getPlannerData(data);
}

}  // namespace pe_rrtstar::ompl_layer
