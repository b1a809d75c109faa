#pragma once
/// \file
/// The PF-RRT* baseline (PUTN): PE-RRT* driven by a plane-fit-only estimator.

#include "pe_rrtstar/ompl/perrtstar.h"

namespace pe_rrtstar::ompl_layer {

/// PF-RRT*: the PE-RRT* loop given a pf-mode TerrainEstimator (plane fit directly on the
/// cloud, so vegetation tops are taken as ground). Same parameters as PERRTstar; the name is
/// "PFRRTstar". Give the validity checker and objective the same estimator.
class PFRRTstar : public PERRTstar {
 public:
  PFRRTstar(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> pf_estimator,
            std::shared_ptr<ObstacleSet> obstacles = nullptr)
      : PERRTstar(si, std::move(pf_estimator), std::move(obstacles), "PFRRTstar") {}
};

}  // namespace pe_rrtstar::ompl_layer
