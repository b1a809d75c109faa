// A separate program built against the installed pe_rrtstar package, as an existing OMPL
// pipeline would use it: core types, the OMPL layer, and planners loaded by name from the
// installed plugin.
#include <pe_rrtstar/map/point_cloud_map.h>
#include <pe_rrtstar/ompl/planar_state_space.h>
#include <pe_rrtstar/ompl/planner_registry.h>
#include <pe_rrtstar/ompl/terrain_setup.h>
#include <pe_rrtstar/plane/surf_plane.h>
#include <pe_rrtstar/version.h>

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <iostream>

namespace {

// A flat field, everywhere traversable: enough for a planner to be allocated and set up.
class FlatTerrain : public pe_rrtstar::TerrainEstimator {
 public:
  pe_rrtstar::TerrainEstimate estimate(double x, double y) const override {
    pe_rrtstar::TerrainEstimate e;
    e.x = x;
    e.y = y;
    e.has_surface = true;
    e.traversability = 0.1;
    return e;
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: downstream_demo PLUGIN_DIR\n";
    return 2;
  }
  std::vector<Eigen::Vector3d> pts;
  for (int i = -50; i <= 50; ++i)
    for (int j = -50; j <= 50; ++j) pts.emplace_back(0.02 * i, 0.02 * j, 0.1 * 0.02 * i);
  const auto map = pe_rrtstar::PointCloudMap::fromPoints(pts);
  const pe_rrtstar::SurfPlaneFitter fitter(map, pe_rrtstar::SurfPlaneOptions{});
  const auto plane = fitter.fit(0.0, 0.0);
  auto space = pe_rrtstar::ompl_layer::makePlanarStateSpace(map, 0.15);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  auto terrain = std::make_shared<FlatTerrain>();
  pe_rrtstar::ompl_layer::installTerrainChecking(si, terrain);
  si->setup();

  pe_rrtstar::ompl_layer::PlannerRegistry registry;
  registry.loadSearchPath({argv[1]});
  pe_rrtstar::ompl_layer::PlannerContext context;
  context.estimator = terrain;
  const auto planner = registry.allocate("PERRTstar", si, context);

  const bool ok = plane.valid() && std::abs(plane.pitch + std::atan(0.1)) < 1e-3 && si->isSetup() &&
                  planner && planner->getName() == "PERRTstar";
  std::cout << "pe_rrtstar " << PE_RRTSTAR_VERSION << ": " << registry.plannerNames().size()
            << " planners from the installed plugin; downstream " << (ok ? "OK" : "FAILED") << "\n";
  return ok ? 0 : 1;
}
