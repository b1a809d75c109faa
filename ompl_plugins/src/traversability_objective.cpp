#include "pe_rrtstar/ompl/traversability_objective.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/ompl/planar_state_space.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <utility>

namespace pe_rrtstar::ompl_layer {

TraversabilityObjective::TraversabilityObjective(const ompl::base::SpaceInformationPtr& si,
                                                 std::shared_ptr<const TerrainEstimator> estimator)
    : ompl::base::OptimizationObjective(si), estimator_(std::move(estimator)) {
  if (!estimator_) throw InputError("traversability objective: the estimator is null");
  description_ = "Traversability-weighted 3D length d/(1-tau)";
  setCostToGoHeuristic(&ompl::base::goalRegionCostToGo);
}

ompl::base::Cost TraversabilityObjective::stateCost(const ompl::base::State* /*s*/) const { return identityCost(); }

TraversabilityObjective::Support TraversabilityObjective::support(const ompl::base::State* s) const {
  Support out;
  out.xy = positionOf(s);
  const TerrainEstimate e = estimator_->estimate(out.xy.x(), out.xy.y());
  out.z = e.support.z;
  out.has_surface = e.has_surface;
  out.traversable = e.traversable();
  out.traversability = e.traversability;
  return out;
}

ompl::base::Cost TraversabilityObjective::motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const {
  const Support child = support(s2);
  if (!child.traversable) return infiniteCost();  // s1 need not be estimated
  return motionCost(support(s1), child);
}

ompl::base::Cost TraversabilityObjective::motionCost(const Support& from, const Support& to) const {
  if (!to.traversable) return infiniteCost();
  const double dz = from.has_surface ? to.z - from.z : 0.0;
  const double d = std::sqrt((to.xy - from.xy).squaredNorm() + dz * dz);
  return ompl::base::Cost(d / (1.0 - to.traversability));
}

ompl::base::Cost TraversabilityObjective::motionCostHeuristic(const ompl::base::State* s1,
                                                              const ompl::base::State* s2) const {
  return ompl::base::Cost((positionOf(s2) - positionOf(s1)).norm());
}

ompl::base::InformedSamplerPtr TraversabilityObjective::allocInformedStateSampler(
    const ompl::base::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const {
  return std::make_shared<ompl::base::PathLengthDirectInfSampler>(probDefn, maxNumberCalls);
}

}  // namespace pe_rrtstar::ompl_layer
