#include "pe_rrtstar/ompl/traversability_objective.h"

#include "pe_rrtstar/common/error.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

Eigen::Vector2d xy(const ompl::base::State* state) {
  const auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1]};
}

}  // namespace

TraversabilityObjective::TraversabilityObjective(const ompl::base::SpaceInformationPtr& si,
                                                 std::shared_ptr<const TerrainEstimator> estimator)
    : ompl::base::OptimizationObjective(si), estimator_(std::move(estimator)) {
  if (!estimator_) throw InputError("traversability objective: the estimator is null");
  description_ = "Traversability-weighted 3D length d/(1-tau)";
  setCostToGoHeuristic(&ompl::base::goalRegionCostToGo);
}

ompl::base::Cost TraversabilityObjective::stateCost(const ompl::base::State* /*s*/) const { return identityCost(); }

ompl::base::Cost TraversabilityObjective::motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const Eigen::Vector2d a = xy(s1);
  const Eigen::Vector2d b = xy(s2);
  const TerrainEstimate child = estimator_->estimate(b.x(), b.y());
  if (!child.traversable()) return infiniteCost();
  const TerrainEstimate parent = estimator_->estimate(a.x(), a.y());
  const double dz = parent.has_surface ? child.support.z - parent.support.z : 0.0;
  const double d = std::sqrt((b - a).squaredNorm() + dz * dz);
  return ompl::base::Cost(d / (1.0 - child.traversability));
}

ompl::base::Cost TraversabilityObjective::motionCostHeuristic(const ompl::base::State* s1,
                                                              const ompl::base::State* s2) const {
  return ompl::base::Cost((xy(s2) - xy(s1)).norm());
}

ompl::base::InformedSamplerPtr TraversabilityObjective::allocInformedStateSampler(
    const ompl::base::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const {
  return std::make_shared<ompl::base::PathLengthDirectInfSampler>(probDefn, maxNumberCalls);
}

}  // namespace pe_rrtstar::ompl_layer
