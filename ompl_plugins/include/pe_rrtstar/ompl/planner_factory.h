#pragma once
/// \file
/// Planners by name: PE-RRT*, its baselines and OMPL's own, on the same checker and objective.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/prev_map_rrtstar.h"

#include <ompl/base/Planner.h>

#include <memory>
#include <string>
#include <vector>

namespace pe_rrtstar {
struct IniEntry;
}  // namespace pe_rrtstar

namespace pe_rrtstar::ompl_layer {

/// What a terrain planner needs beyond the SpaceInformation.
struct PlannerContext {
  /// The estimator of the planner's mode: pe for "PERRTstar", pf for "PFRRTstar", pro for
  /// "ProRRTstar"; "PrevMapRRTstar" builds its grid from it. Unused by OMPL's planners,
  /// which see the terrain only through the space's checker and the problem's objective.
  std::shared_ptr<const TerrainEstimator> estimator;
  /// Shared with the space's TerrainValidityChecker; null: the planner takes the checker's.
  std::shared_ptr<ObstacleSet> obstacles;
  /// PrevMapRRTstar's grid, inflation and body settings (its internal checker). With no
  /// map here, the body and map of the space's TerrainValidityChecker (if any) are used.
  PrevMapOptions prev_map;
};

/// The names allocatePlanner() knows: PERRTstar, PFRRTstar, ProRRTstar, PrevMapRRTstar,
/// RRTstar, InformedRRTstar, BITstar.
std::vector<std::string> knownPlannerNames();

/// A new planner by name on `si`. OMPL's InformedRRTstar gets tree pruning and pruned
/// measure switched off (its solutionHeuristic bounds the cost-to-come with motionCost,
/// which overestimates d/(1−τ) and would prune wrongly); BITstar is the r-disc version
/// (OMPL renames the k-nearest one "kBITstar"); RRTstar is as OMPL ships it.
/// \throws InputError for an unknown name (the message lists the known ones) or when a
/// terrain planner's context has no estimator.
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                       const PlannerContext& context);

/// Sets each entry's key to its value through the planner's ParamSet (its declared
/// parameters, e.g. range, goal_bias). \throws InputError naming the entry's origin, key and
/// value for an unknown name (listing the known ones), a value that does not parse, or one
/// the planner rejects (with its range).
void setPlannerParameters(ompl::base::Planner& planner, const std::vector<IniEntry>& entries);

/// As setPlannerParameters, for one configuration given to several planners: sets the
/// entries whose key the planner declares and returns the others, in order.
/// \throws InputError as setPlannerParameters for a value that does not parse or is rejected.
std::vector<IniEntry> setDeclaredPlannerParameters(ompl::base::Planner& planner,
                                                   const std::vector<IniEntry>& entries);

}  // namespace pe_rrtstar::ompl_layer
