// A separate program built against the installed pe_rrtstar package.
#include <pe_rrtstar/map/point_cloud_map.h>
#include <pe_rrtstar/ompl/planar_state_space.h>
#include <pe_rrtstar/plane/surf_plane.h>
#include <pe_rrtstar/version.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <iostream>

int main() {
  std::vector<Eigen::Vector3d> pts;
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j) pts.emplace_back(0.02 * i, 0.02 * j, 0.1 * 0.02 * i);
  const auto map = pe_rrtstar::PointCloudMap::fromPoints(pts);
  const pe_rrtstar::SurfPlaneFitter fitter(map, pe_rrtstar::SurfPlaneOptions{});
  const auto plane = fitter.fit(0.0, 0.0);
  auto space = pe_rrtstar::ompl_layer::makePlanarStateSpace(map, 0.15);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  si->setStateValidityChecker([](const ompl::base::State*) { return true; });
  si->setup();
  const bool ok = plane.valid() && std::abs(plane.pitch + std::atan(0.1)) < 1e-3 && si->isSetup();
  std::cout << "pe_rrtstar " << PE_RRTSTAR_VERSION << (ok ? ": downstream OK" : ": downstream FAILED") << "\n";
  return ok ? 0 : 1;
}
