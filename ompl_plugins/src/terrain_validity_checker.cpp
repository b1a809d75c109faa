#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/grid_index_2d.h"
#include "pe_rrtstar/map/near_points_2d.h"
#include "pe_rrtstar/map/return_shape.h"
#include "pe_rrtstar/ompl/body_collision.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/plane/orientation.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

void requirePositive(const char* field, double value) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw InputError(std::string("robot body: ") + field + " must be finite and > 0 (got " + std::to_string(value) + ")");
}

Eigen::Vector3d supportNormal(const TerrainEstimate& e) {
  return normalFromRollPitch(RollPitch{e.support.roll, e.support.pitch});
}

// Orientation of the body on the plane: REP-103 roll/pitch at yaw 0, then the heading as a
// rotation about the plane's normal (so the body's z axis stays the normal).
Eigen::Matrix3d bodyRotation(const TerrainEstimate& e, double yaw) {
  const Eigen::Matrix3d level = (Eigen::AngleAxisd(e.support.pitch, Eigen::Vector3d::UnitY()) *
                                 Eigen::AngleAxisd(e.support.roll, Eigen::Vector3d::UnitX()))
                                    .toRotationMatrix();
  return Eigen::AngleAxisd(yaw, supportNormal(e)).toRotationMatrix() * level;
}

// On a map whose returns lie farther apart than map_resolution the single-layer test would
// read vegetation as a surface (its returns scatter over the finer columns one each);
// ReturnShape's fill bound keeps most of it out, and a gross mismatch is refused: the 5 cm
// scenes read at 2 cm fill 23-34% of the columns, at 3 cm 47-66%, and a map sampled at
// map_resolution all of them (docs/design.md, "Steps").
constexpr double kMinColumnOccupancy = 0.5;

void requireMapSampledAtResolution(const ReturnShape& shape, const RobotBodyOptions& body) {
  const double occupancy = shape.columnOccupancy();
  if (occupancy >= kMinColumnOccupancy) return;
  throw InputError("robot body: map_resolution " + std::to_string(body.map_resolution) +
                   " m is finer than the map's point spacing: its returns fill " +
                   std::to_string(static_cast<int>(std::lround(100.0 * occupancy))) +
                   "% of the map_resolution grid's columns (a map sampled at it fills nearly all), and the "
                   "step test would read vegetation as rigid; set [estimator] map_resolution to the map's voxel "
                   "size, or [robot] step_height to h_crit or more to turn steps off");
}

}  // namespace

void RobotBodyOptions::validate() const {
  requirePositive("length", length);
  requirePositive("width", width);
  requirePositive("height", height);
  requirePositive("h_crit", h_crit);
  if (!(s_crit > 0.0))
    throw InputError("robot body: s_crit must be > 0 rad (got " + std::to_string(s_crit) + ")");
  requirePositive("point_radius", point_radius);
  if (!(padding >= 0.0) || !std::isfinite(padding))
    throw InputError("robot body: padding must be finite and >= 0 (got " + std::to_string(padding) + ")");
  // The bound keeps the flank's reach a finite float (the map's local frame is float).
  if (!(flank_reach >= 0.0 && flank_reach <= 1000.0))
    throw InputError("robot body: flank_reach must lie in [0, 1000] m (got " + std::to_string(flank_reach) + ")");
  if (!(flank_height >= 0.0 && flank_height < h_crit))
    throw InputError("robot body: flank_height must lie in [0, h_crit) m (got " + std::to_string(flank_height) +
                     ", h_crit " + std::to_string(h_crit) + ")");
  if (!(step_height > 0.0))
    throw InputError("robot body: step_height must be > 0 m (h_crit or more: off; got " + std::to_string(step_height) +
                     ")");
  if (!(solid_height >= 0.0))
    throw InputError("robot body: solid_height must be >= 0 m (got " + std::to_string(solid_height) + ")");
  if (!(map_resolution > 0.0) || !std::isfinite(map_resolution))
    throw InputError("robot body: map_resolution must be finite and > 0 m (got " + std::to_string(map_resolution) +
                     ")");
  if (yaw_samples == 0) throw InputError("robot body: yaw_samples must be >= 1 (got 0)");
}

TerrainValidityChecker::TerrainValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const TerrainEstimator> estimator,
                                               std::shared_ptr<ObstacleSet> obstacles, const RobotBodyOptions& body,
                                               std::shared_ptr<const PointCloudMap> map)
    : ompl::base::StateValidityChecker(si),
      estimator_(std::move(estimator)),
      obstacles_(std::move(obstacles)),
      body_(body),
      map_(std::move(map)) {
  if (!estimator_) throw InputError("terrain validity checker: the estimator is null");
  if (!obstacles_) throw InputError("terrain validity checker: the obstacle set is null");
  body_.validate();
  for (unsigned int i = 0; i < body_.yaw_samples; ++i) all_yaws_.push_back(kPi * i / body_.yaw_samples);
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
  if (body_.rigid_cache_capacity > 0) rigid_cache_ = std::make_unique<RigidCache>(body_.rigid_cache_capacity);
  steps_ = body_.step_height < body_.h_crit && checksBody();
  caps_ = body_.solid_height > bodyTop() && checksBody();
  if (steps_ || caps_ || (body_.flank_reach > 0.0 && checksBody()))
    shape_ = std::make_unique<const ReturnShape>(map_, body_.map_resolution);
  if (steps_) requireMapSampledAtResolution(*shape_, body_);
}

bool TerrainValidityChecker::terrainAdmissible(const TerrainEstimate& e) const {
  return e.traversable() && !obstacles_->inInflation(e.x, e.y);
}

bool TerrainValidityChecker::isValid(const ompl::base::State* state) const {
  return checkState(state, all_yaws_.data(), all_yaws_.size());
}

bool TerrainValidityChecker::isValid(const ompl::base::State* state, double yaw) const {
  return checkState(state, &yaw, 1);
}

bool TerrainValidityChecker::isValidAtSomeHeading(const ompl::base::State* state) const {
  return std::any_of(all_yaws_.begin(), all_yaws_.end(), [&](double yaw) { return checkState(state, &yaw, 1); });
}

bool validAsAnEnd(const ompl::base::SpaceInformation& si, const ompl::base::State* state) {
  const auto* terrain = dynamic_cast<const TerrainValidityChecker*>(si.getStateValidityChecker().get());
  return terrain ? terrain->isValidAtSomeHeading(state) : si.isValid(state);
}

bool TerrainValidityChecker::isValidAlongMotion(const ompl::base::State* state, double yaw,
                                                const Eigen::Vector2d& terrain_at, bool check_body,
                                                double reach) const {
  if (!passesQuickChecks(state) || !terrain_at.allFinite()) return false;
  const TerrainEstimate e = estimator_->estimate(terrain_at.x(), terrain_at.y());
  if (!e.traversable()) return false;
  return !check_body || bodyFreeAlongMotion(state, yaw, e, reach);
}

void TerrainValidityChecker::prefetchRigidPoints(const TerrainEstimate& node, double reach) const {
  if (rigid_cache_ && checksBody() && std::isfinite(reach)) rigidPointsNear(node, reach);
}

bool TerrainValidityChecker::bodyFreeAlongMotion(const ompl::base::State* state, double yaw,
                                                 const TerrainEstimate& node, double reach) const {
  return !bodyCollidesOnNodePlane(node, positionOf(state), &yaw, 1, reach);
}

bool TerrainValidityChecker::passesQuickChecks(const ompl::base::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const Eigen::Vector2d p = positionOf(state);
  return p.allFinite() && !obstacles_->inInflation(p.x(), p.y());
}

bool TerrainValidityChecker::checkState(const ompl::base::State* state, const double* yaws, std::size_t count) const {
  if (!si_->satisfiesBounds(state)) return false;
  const Eigen::Vector2d p = positionOf(state);
  if (!p.allFinite()) return false;
  const TerrainEstimate e = estimator_->estimate(p.x(), p.y());
  // Through the rigid-point cache with reach 0: the planner checks a tree vertex again at
  // every edge that ends there, at the edge's heading.
  return terrainAdmissible(e) && !bodyCollidesOnNodePlane(e, p, yaws, count, 0.0);
}

double TerrainValidityChecker::clearance(const ompl::base::State* state) const {
  const Eigen::Vector2d p = positionOf(state);
  const double d = obstacles_->nearestDistance(p.x(), p.y());
  return std::isfinite(d) ? d : kNoObstacleClearance;
}

double TerrainValidityChecker::footprintRadius(const Eigen::Vector3d& n) const {
  // The box's circumscribed circle, plus how far its top leans out on a slope.
  return 0.5 * std::hypot(body_.length, body_.width + 2.0 * body_.padding) +
         body_.height * std::sqrt(std::max(0.0, 1.0 - n.z() * n.z())) + body_.point_radius;
}


// Filters the map's points in place (no copy of the candidates) and, in each grid cell,
// touches only the points that may stand between h_crit (step_height in a cell that may
// hold a step) and the body's top above the S-Plane (bounded over the cell's box): the
// planner pays this query at every lattice node and vertex it checks, and in grass a
// cell's few tallest returns are all that can be rigid. With flanks, the rigid points within radius + flank_reach are found first (a
// solid one outside the disc may have its rim inside), and only if some are solid are the
// disc's lower points scanned.

template <class F>
void TerrainValidityChecker::forEachRigidPoint(const TerrainEstimate& e, double radius, F&& f) const {
  const Eigen::Vector3d n = supportNormal(e);
  const Eigen::Vector3d centre(e.x, e.y, e.support.z);
  const Eigen::Vector3d& origin = map_->origin();
  const Eigen::Vector3d local_centre = centre - origin;
  const double top = bodyTop();
  const bool caps = checksCaps();
  const double ceiling = caps ? body_.solid_height : top;
  // The points of each cell that may stand between lowest_of_cell(cell) (no lower than
  // `lowest`) and `highest` above the S-Plane (margins for the frame change's rounding).
  const auto scan = [&](double r, double lowest, auto&& lowest_of_cell, double highest, auto&& g) {
    // The same local-frame query as PointCloudMap::cylinderQuery.
    map_->local().forEachInRadiusNearPlaneByCell(
        static_cast<float>(e.x - origin.x()), static_cast<float>(e.y - origin.y()), static_cast<float>(r),
        local_centre, n, lowest - 1e-6, [&](std::size_t cell) { return lowest_of_cell(cell) - 1e-6; }, highest + 1e-6,
        [&](const Eigen::Vector3f& local) {
          const Eigen::Vector3d p = map_->toInput(local);
          g(local, p, n.dot(p - centre));  // height above the S-Plane
        });
  };
  const Eigen::Vector3f* const first = map_->local().points().data();
  // A rigid top: above h_crit up to the body's top, a solid cap above it (up to
  // solid_height), or a step's single surface layer above step_height (only in cells that
  // may hold one: inside vegetation the band below h_crit is not even read).
  const bool steps = checksSteps();
  const double step = steps ? std::min(body_.step_height, body_.h_crit) : body_.h_crit;
  const auto topFloor = [&](std::size_t cell) { return steps && shape_->singleLayerCell(cell) ? step : body_.h_crit; };
  const auto rigidTop = [&](const Eigen::Vector3f& local, double h) {
    const auto index = static_cast<std::size_t>(&local - first);
    if (!(h < top)) return caps && h <= ceiling && shape_->solid(index);
    if (h > body_.h_crit) return true;
    return steps && h > step && shape_->singleLayer(index);
  };
  const double reach = body_.flank_reach;
  if (!(reach > 0.0)) {
    scan(radius, step, topFloor, ceiling, [&](const Eigen::Vector3f& local, const Eigen::Vector3d& p, double h) {
      if (rigidTop(local, h)) f(local, p);
    });
    return;
  }
  // Rigid points whose flank may reach into the disc: within radius + reach.
  const float qx = static_cast<float>(e.x - origin.x()), qy = static_cast<float>(e.y - origin.y());
  const float r2 = static_cast<float>(radius) * static_cast<float>(radius);
  const auto inside = [&](const Eigen::Vector3f& local) {
    const float dx = local.x() - qx, dy = local.y() - qy;
    return dx * dx + dy * dy <= r2;
  };
  // Only solid ones have a flank: in grass and bushes (the common case near rigid points)
  // none is, and that ends the query.
  std::vector<Eigen::Vector2f> solid_tops;
  scan(radius + reach, step, topFloor, ceiling, [&](const Eigen::Vector3f& local, const Eigen::Vector3d& p, double h) {
    if (!rigidTop(local, h)) return;
    if (shape_->solid(static_cast<std::size_t>(&local - first))) solid_tops.push_back(local.head<2>());
    if (inside(local)) f(local, p);
  });
  if (solid_tops.empty()) return;
  const NearPoints2D near_top(solid_tops, static_cast<float>(reach));
  // The disc itself, and in it only the cells within reach of a solid top: a trunk's or a
  // rock's flank covers a small part of the disc, the low vegetation around it the rest.
  const GridIndex2D& index = map_->local();
  const auto flankFloor = [&](std::size_t cell) {
    const auto [lower, upper] = index.cellBox(cell);
    return near_top.mayReach(lower, upper) ? body_.flank_height : std::numeric_limits<double>::infinity();
  };
  const auto flankPoint = [&](const Eigen::Vector3f& local, const Eigen::Vector3d& p, double h) {
    // A step's own points inside the disc were passed on by the first scan.
    if (h > body_.flank_height && h <= body_.h_crit && !rigidTop(local, h) && near_top.near(local.x(), local.y()))
      f(local, p);
  };
  scan(radius, body_.flank_height, flankFloor, body_.h_crit, flankPoint);
}

std::vector<Eigen::Vector3d> TerrainValidityChecker::rigidPoints(const TerrainEstimate& e) const {
  std::vector<Eigen::Vector3d> rigid;
  if (!checksBody()) return rigid;
  forEachRigidPoint(e, footprintRadius(supportNormal(e)),
                    [&](const Eigen::Vector3f&, const Eigen::Vector3d& p) { rigid.push_back(p); });
  return rigid;
}

// A point within the footprint of a state within `reach` of the node is within footprint +
// reach of the node; the millimetre covers the float rounding of the map-local frame.
TerrainValidityChecker::LocalPoints TerrainValidityChecker::rigidPointsNear(const TerrainEstimate& node,
                                                                            double reach) const {
  const ExactKey<6> key =
      ExactKey<6>::of({node.x, node.y, node.support.z, node.support.roll, node.support.pitch, reach});
  LocalPoints near;
  if (rigid_cache_->find(key, near)) return near;
  std::vector<Eigen::Vector3f> found;
  forEachRigidPoint(node, footprintRadius(supportNormal(node)) + reach + 1e-3,
                    [&](const Eigen::Vector3f& local, const Eigen::Vector3d&) { found.push_back(local); });
  if (!found.empty()) near = std::make_shared<const std::vector<Eigen::Vector3f>>(std::move(found));
  rigid_cache_->insert(key, near);
  return near;
}

bool TerrainValidityChecker::bodyCollidesOnNodePlane(const TerrainEstimate& node, const Eigen::Vector2d& at,
                                                     const double* yaws, std::size_t count, double reach) const {
  if (!rigid_cache_ || !std::isfinite(reach) || !((at - Eigen::Vector2d(node.x, node.y)).norm() <= reach))
    return bodyCollides(movedAlongSupport(node, at.x(), at.y()), yaws, count);
  if (!checksBody()) return false;
  const LocalPoints near = rigidPointsNear(node, reach);
  if (!near) return false;  // the common case: no estimate is posed, no point filtered
  // The uncached query's own disc test, in the same float map-local coordinates.
  const Eigen::Vector3d& origin = map_->origin();
  const float x = static_cast<float>(at.x() - origin.x()), y = static_cast<float>(at.y() - origin.y());
  const float r = static_cast<float>(footprintRadius(supportNormal(node)));
  std::vector<Eigen::Vector3d> rigid;
  for (const Eigen::Vector3f& local : *near) {
    const float dx = local.x() - x, dy = local.y() - y;
    if (dx * dx + dy * dy <= r * r) rigid.push_back(map_->toInput(local));
  }
  return collidesWith(movedAlongSupport(node, at.x(), at.y()), rigid, yaws, count);
}

bool TerrainValidityChecker::bodyCollides(const TerrainEstimate& e, const std::vector<double>& yaws) const {
  return bodyCollides(e, yaws.data(), yaws.size());
}

bool TerrainValidityChecker::bodyCollides(const TerrainEstimate& e, const double* yaws, std::size_t count) const {
  return collidesWith(e, rigidPoints(e), yaws, count);
}

bool TerrainValidityChecker::collidesWith(const TerrainEstimate& e, const std::vector<Eigen::Vector3d>& rigid,
                                          const double* yaws, std::size_t count) const {
  if (rigid.empty()) return false;  // the common case: nothing to test
  const Eigen::Vector3d half(0.5 * body_.length, 0.5 * body_.width + body_.padding, 0.5 * body_.height);
  const Eigen::Vector3d n = supportNormal(e);
  const Eigen::Vector3d ground(e.x, e.y, e.support.z);
  const Eigen::Vector3d centre = ground + n * (0.5 * body_.height);
  // A rigid point stands for the structure under it down to the S-Plane (a trunk's base,
  // a rock's flank lower than h_crit): a vertical capsule of the point's radius. On a
  // slope the box leans, and a sphere per point would let the box's low uphill edge slip
  // under a trunk's rigid part.
  std::vector<std::pair<Eigen::Vector3d, double>> columns;  // (point, vertical drop to the S-Plane > 0)
  columns.reserve(rigid.size());
  for (const auto& p : rigid) {
    const double drop = n.dot(p - ground) / n.z();
    if (!(drop > 0.0) || !std::isfinite(drop)) continue;  // only a vertical plane (n.z = 0) gets here
    columns.emplace_back(p, drop);
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Matrix3d rotation = bodyRotation(e, yaws[i]);
    for (const auto& [top, drop] : columns)
      if (boxMeetsColumn(half, rotation, centre, top, drop, body_.point_radius)) return true;
  }
  return false;
}

}  // namespace pe_rrtstar::ompl_layer
