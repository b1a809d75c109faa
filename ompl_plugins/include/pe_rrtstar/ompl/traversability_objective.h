#pragma once
/// \file
/// The PE-RRT* edge cost d/(1−τ) as an OMPL optimisation objective.

#include "pe_rrtstar/estimation/terrain_estimate.h"

#include <Eigen/Core>

#include <ompl/base/OptimizationObjective.h>

#include <memory>

namespace pe_rrtstar::ompl_layer {

/// Cost of the motion s1→s2 over a 2D (x, y) space: d/(1 − τ(s2)), with d the 3D distance in
/// metres between the S-Plane centres (x, y, z_S) of s1 and s2 and τ the traversability of
/// the child s2; infinite when s2 has no surface, is an obstacle, or τ(s2) >= 1. When s1 has
/// no surface its height is taken equal to s2's (d is then the 2D distance). Not symmetric.
/// Costs add up along a path; stateCost is the identity (0).
///
/// motionCostHeuristic(s1, s2) is the 2D distance: admissible since the 3D distance is at
/// least the 2D one and 1/(1−τ) >= 1. The cost-to-go heuristic is goalRegionCostToGo, and
/// the informed sampler is PathLengthDirectInfSampler (valid because every path costs at
/// least its 2D length). Thread-safe (the estimator is).
class TraversabilityObjective : public ompl::base::OptimizationObjective {
 public:
  /// \throws InputError if estimator is null.
  TraversabilityObjective(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> estimator);

  /// What the cost of a motion needs to know of one of its ends: one estimator look-up.
  struct Support {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();  ///< The state, metres.
    double z = 0.0;                                ///< S-Plane height at xy, metres.
    bool has_surface = false;
    bool traversable = false;     ///< TerrainEstimate::traversable().
    double traversability = 1.0;  ///< τ.
  };

  /// The Support of a 2D state (estimated at its x, y).
  Support support(const ompl::base::State* s) const;

  ompl::base::Cost stateCost(const ompl::base::State* s) const override;
  ompl::base::Cost motionCost(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  /// motionCost from the two ends' Supports: equal to motionCost(s1, s2) for
  /// from = support(s1), to = support(s2). A planner that keeps its vertices' Supports
  /// costs an edge without asking the estimator.
  ompl::base::Cost motionCost(const Support& from, const Support& to) const;
  ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool isSymmetric() const override { return false; }
  ompl::base::InformedSamplerPtr allocInformedStateSampler(const ompl::base::ProblemDefinitionPtr& probDefn,
                                                           unsigned int maxNumberCalls) const override;

  const std::shared_ptr<const TerrainEstimator>& estimator() const { return estimator_; }

 private:
  std::shared_ptr<const TerrainEstimator> estimator_;
};

}  // namespace pe_rrtstar::ompl_layer
