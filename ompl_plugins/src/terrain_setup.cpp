#include "pe_rrtstar/ompl/terrain_setup.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/ompl/terrain_motion_validator.h"

#include <utility>

namespace pe_rrtstar::ompl_layer {

std::shared_ptr<TerrainValidityChecker> installTerrainChecking(const ompl::base::SpaceInformationPtr& si,
                                                               std::shared_ptr<const TerrainEstimator> estimator,
                                                               std::shared_ptr<ObstacleSet> obstacles,
                                                               const RobotBodyOptions& body,
                                                               std::shared_ptr<const PointCloudMap> map,
                                                               double motion_resolution) {
  if (!si) throw InputError("installTerrainChecking: the space information is null");
  if (!obstacles) obstacles = std::make_shared<ObstacleSet>();
  auto checker = std::make_shared<TerrainValidityChecker>(si, std::move(estimator), std::move(obstacles), body,
                                                          std::move(map));
  auto validator = std::make_shared<TerrainMotionValidator>(si, checker, motion_resolution);
  si->setStateValidityChecker(checker);
  si->setMotionValidator(validator);
  return checker;
}

}  // namespace pe_rrtstar::ompl_layer
