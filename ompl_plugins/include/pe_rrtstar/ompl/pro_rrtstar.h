#pragma once
/// \file
/// The Pro-RRT* baseline: PE-RRT* driven by a proprioception-only estimator.

#include "pe_rrtstar/ompl/perrtstar.h"

namespace pe_rrtstar::ompl_layer {

/// Pro-RRT*: the PE-RRT* loop given a pro-mode TerrainEstimator (S-Plane from the robot's
/// trajectory only, so it does not see trees). Same parameters as PERRTstar; the name is
/// "ProRRTstar". Give the validity checker and objective the same estimator.
class ProRRTstar : public PERRTstar {
 public:
  ProRRTstar(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> pro_estimator,
             std::shared_ptr<ObstacleSet> obstacles = nullptr)
      : PERRTstar(si, std::move(pro_estimator), std::move(obstacles), "ProRRTstar") {}
};

}  // namespace pe_rrtstar::ompl_layer
