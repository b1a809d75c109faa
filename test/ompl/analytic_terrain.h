#pragma once
// A hand-written analytic TerrainEstimator and a planning scene on it, for the OMPL layer's
// unit tests: a tilted plane with circular obstacles and a rectangular grass patch.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/terrain_setup.h"
#include "pe_rrtstar/ompl/traversability_objective.h"
#include "pe_rrtstar/plane/orientation.h"

#include <Eigen/Core>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <memory>
#include <utility>
#include <vector>

namespace pe_rrtstar::test {

struct Disc {
  double x, y, r;
};

/// z = gx·x + gy·y over [lo, hi], raised by terrace_height where x >= terrace_x (a step:
/// every plane has the slope of the rest); obstacles (h = 0.5 m, τ = 1) inside the discs;
/// grass (h = 0.1 m, τ raised by grass_tau) inside the rectangle [grass_lo, grass_hi].
class AnalyticTerrain : public TerrainEstimator {
 public:
  Eigen::Vector2d lo{0.0, 0.0}, hi{10.0, 6.0};
  double gx = 0.05, gy = 0.0;
  std::vector<Disc> obstacles;
  Eigen::Vector2d grass_lo{100.0, 100.0}, grass_hi{100.0, 100.0};
  double grass_tau = 0.4;
  double terrace_x = INFINITY, terrace_height = 0.0;

  TerrainEstimate estimate(double x, double y) const override {
    TerrainEstimate e;
    e.x = x;
    e.y = y;
    e.has_surface = std::isfinite(x) && std::isfinite(y) && x >= lo.x() && y >= lo.y() && x <= hi.x() && y <= hi.y();
    if (!e.has_surface) return e;
    const RollPitch rp = rollPitchFromGradient({gx, gy});
    e.support.z = gx * x + gy * y + (x >= terrace_x ? terrace_height : 0.0);
    e.support.roll = rp.roll;
    e.support.pitch = rp.pitch;
    e.slope = slopeAngle(rp);
    e.traversability = 0.5 * e.slope / 0.5236;
    if (x >= grass_lo.x() && x <= grass_hi.x() && y >= grass_lo.y() && y <= grass_hi.y()) {
      e.vegetation_height = 0.1;
      e.traversability += grass_tau;
    }
    for (const auto& d : obstacles)
      if (std::hypot(x - d.x, y - d.y) <= d.r) {
        e.vegetation_height = 0.5;
        e.obstacle = true;
        e.traversability = 1.0;
      }
    e.surf.status = SurfPlaneStatus::kOk;
    e.surf.center = Eigen::Vector3d(x, y, e.support.z + e.vegetation_height);
    return e;
  }
};

/// A wall of discs (r = 0.3 m) across x = 5 from y = 0 to 4; the gap is y in (4.3, 6].
inline std::shared_ptr<AnalyticTerrain> wallTerrain() {
  auto t = std::make_shared<AnalyticTerrain>();
  for (double y = 0.0; y <= 4.0 + 1e-9; y += 0.4) t->obstacles.push_back({5.0, y, 0.3});
  return t;
}

/// A flat 10 m × 4 m terrain and its map (points 5 cm apart) with a dead-end corridor 0.75 m
/// wide along y = 2 between walls of rigid points (columns 0.35 m tall: above h_crit, below
/// the body's top), from x = 6 to its end wall at x = 9, and `goal` inside it. The padded
/// body (0.8 × 0.6 m; no flanks, no steps) fits along the corridor but cannot turn in it.
struct DeadEndCorridor {
  std::shared_ptr<AnalyticTerrain> terrain = std::make_shared<AnalyticTerrain>();
  std::shared_ptr<const PointCloudMap> map;
  ompl_layer::RobotBodyOptions body;
  Eigen::Vector2d goal{8.6, 2.0};
};
inline DeadEndCorridor deadEndCorridor() {
  DeadEndCorridor c;
  c.terrain->gx = 0.0;
  c.terrain->hi = {10.0, 4.0};
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i <= 200; ++i)
    for (int j = 0; j <= 80; ++j) pts.emplace_back(0.05 * i, 0.05 * j, 0.0);
  const auto column = [&pts](double x, double y) {
    for (int k = 1; k <= 7; ++k) pts.emplace_back(x, y, 0.05 * k);
  };
  for (int i = 0; i <= 60; ++i) {
    column(6.0 + 0.05 * i, 2.0 - 0.375);
    column(6.0 + 0.05 * i, 2.0 + 0.375);
  }
  for (int j = 0; j <= 15; ++j) column(9.0, 2.0 - 0.375 + 0.05 * j);
  c.map = std::make_shared<const PointCloudMap>(PointCloudMap::fromPoints(pts));
  c.body.map_resolution = 0.05;
  c.body.flank_reach = 0.0;          // the walls' points alone are rigid
  c.body.step_height = c.body.h_crit;  // no steps
  return c;
}

/// SpaceInformation + ProblemDefinition over an AnalyticTerrain's bounds, with the terrain
/// checker (without a map no body check; `body` for its limits), motion validator and the
/// d/(1−τ) objective.
struct Scene {
  std::shared_ptr<const TerrainEstimator> terrain;
  std::shared_ptr<ompl_layer::ObstacleSet> obstacles = std::make_shared<ompl_layer::ObstacleSet>(0.25);
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  std::shared_ptr<ompl_layer::TerrainValidityChecker> checker;
  std::shared_ptr<ompl_layer::TraversabilityObjective> objective;

  Scene(std::shared_ptr<const AnalyticTerrain> t, Eigen::Vector2d start, Eigen::Vector2d goal,
        double goal_radius = 0.3, double motion_resolution = 0.05, const ompl_layer::RobotBodyOptions& body = {},
        std::shared_ptr<const PointCloudMap> map = nullptr)
      : terrain(t) {
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    ompl::base::RealVectorBounds b(2);
    b.setLow(0, t->lo.x());
    b.setLow(1, t->lo.y());
    b.setHigh(0, t->hi.x());
    b.setHigh(1, t->hi.y());
    space->setBounds(b);
    si = std::make_shared<ompl::base::SpaceInformation>(space);
    checker = ompl_layer::installTerrainChecking(si, terrain, obstacles, body, std::move(map), motion_resolution);
    si->setup();
    pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> s(space), g(space);
    s[0] = start.x();
    s[1] = start.y();
    g[0] = goal.x();
    g[1] = goal.y();
    pdef->setStartAndGoalStates(s, g, goal_radius);
    objective = std::make_shared<ompl_layer::TraversabilityObjective>(si, terrain);
    pdef->setOptimizationObjective(objective);
  }

  ompl::base::ScopedState<> state(double x, double y) const {
    ompl::base::ScopedState<> s(si->getStateSpace());
    s[0] = x;
    s[1] = y;
    return s;
  }
};

}  // namespace pe_rrtstar::test
