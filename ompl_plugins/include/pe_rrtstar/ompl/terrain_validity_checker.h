#pragma once
/// \file
/// State validity on estimated terrain: surface, obstacle, τ, inflation and the robot body.

#include "pe_rrtstar/common/sharded_cache.h"
#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/map/return_shape.h"
#include "pe_rrtstar/ompl/obstacle_set.h"

#include <ompl/base/StateValidityChecker.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// The robot body and the rigid-point test (all lengths in metres).
struct RobotBodyOptions {
  double length = 0.6;   ///< Along the heading.
  double width = 0.4;    ///< Across the heading.
  /// Above the S-Plane; points higher than this pass over the body (unless solid, up to
  /// solid_height). The defaults are
  /// RobotConfig's (perrt's [robot] section); a test keeps them equal.
  double height = 0.4;
  /// Map points more than h_crit above the S-Plane are rigid (vegetation below it is
  /// penetrable). Keep it equal to the estimator's TraversabilityModel::h_crit (default
  /// equal, by test).
  double h_crit = 0.3;
  /// Steepest slope the robot climbs, rad: along a motion the S-Planes of two neighbouring
  /// lattice nodes may differ in height by at most the nodes' distance times tan(s_crit)
  /// (TerrainMotionValidator). Each plane's own slope is limited by the estimator; this
  /// limits the rise between planes, where a rock's flank or a bank stands. Keep it equal
  /// to the estimator's TraversabilityModel::s_crit (default equal, by test); >= π/2 turns
  /// the check off.
  double s_crit = 0.5236;
  /// Also bound the rise from each node a motion walks to its side neighbours on the
  /// lattice (the cells beside the segment, under the padded body): a rock's flank beside
  /// the centre line. It estimates those nodes too (issue 6's convergence about a tenth
  /// later, the first solution twice as late; docs/benchmarks.md) and halves the paths that
  /// meet a rock on unseen scenes (docs/reliability.md, "Unseen scenes").
  bool rise_across = true;
  /// Added to both sides of the box across the heading for the rigid-point test (the box
  /// tested is length × (width + 2·padding) × height): room for the sideways
  /// path-following error, where a motion passes rigid structure. Along the heading the
  /// next check point's box covers. With the defaults the tested half-width, 0.3 m, is
  /// `perrt eval`'s default robot radius. >= 0.
  double padding = 0.1;
  /// The flank below h_crit of a solid rigid structure (a rock's rim, which a rounded rock
  /// has all around its part above h_crit): map points more than flank_height above the
  /// S-Plane and within flank_reach, horizontally, of a solid rigid point are rigid too.
  /// A rigid point is solid (ReturnShape::solid) when no return within 0.1 m of it lies
  /// more than 0.1 m below it: vegetation (a bush's top, a tall blade of grass) scatters
  /// its returns in depth, a rock's cap does not. Metres, at most 1000; 0 turns it off.
  /// On 200 unseen scenes it cut the paths within 0.3 m of a rock from 34 to 12
  /// (docs/reliability.md).
  double flank_reach = 0.2;
  /// Returns lower than this above the S-Plane are the ground itself, not a flank. In
  /// [0, h_crit), metres.
  double flank_height = 0.05;
  /// Solid structure lower than h_crit is rigid too from this height above the S-Plane up,
  /// metres: map points more than step_height (and at most h_crit) above it that lie in a
  /// single surface layer (ReturnShape::singleLayer on the map's grid of map_resolution:
  /// at most 1.5 returns per occupied column nearby). A low rock or a step shows one
  /// return a column, vegetation scatters several through its depth. Such points
  /// are tops with flanks (flank_reach) as those above h_crit. h_crit or more turns it
  /// off. > 0.
  double step_height = 0.15;
  /// A solid return (as for flank_reach) higher than the body's top and at most
  /// solid_height above the S-Plane is the cap of a structure taller than the body, a
  /// boulder's: rigid, a column down to the S-Plane like the rest, and a flank's top. A
  /// tall rock's cap is solid where its shoulder between h_crit and the body's top is
  /// often too steep to be; an overhang or a canopy that the body passes under has the
  /// ground's returns beneath it and is not. robotBody() sets the estimator's
  /// overhead_clearance (returns higher above the floor are overhead to the Surf-Plane fit
  /// too; default equal, by test). Metres, >= 0 (infinity: every height); the body's
  /// height plus point_radius or less turns it off.
  double solid_height = 1.5;
  /// The map's point spacing, metres (the estimator's map_resolution): one surface layer
  /// holds one return per map_resolution² of area. With steps on, a map whose returns fill
  /// less than half of this grid's columns (ReturnShape::columnOccupancy) is refused. > 0.
  double map_resolution = 0.02;
  double point_radius = 0.01;   ///< Radius of the capsule standing for one rigid map point.
  unsigned int yaw_samples = 8; ///< Headings tried for a state alone, evenly over [0, π).
  bool enabled = true;          ///< False skips the body check (also skipped without a map).
  /// Lattice nodes and checked states whose nearby rigid points TerrainValidityChecker
  /// keeps (an empty set, the common case, costs one entry of about 0.1 KiB); 0 disables
  /// that cache. Verdicts do not depend on it.
  std::size_t rigid_cache_capacity = 1u << 17;

  /// \throws InputError naming the first invalid field and value.
  void validate() const;
};

/// StateValidityChecker over a 2D RealVectorStateSpace (x, y metres, input frame).
///
/// A state is valid when its TerrainEstimate has a surface, is no obstacle, has τ < 1,
/// lies farther than the inflation radius from every obstacle of the shared ObstacleSet,
/// and the robot body hits no rigid point. The body is a length × width × height box,
/// widened by `padding` on both sides, whose bottom rests on the S-Plane: centre at
/// (x, y, z_S) + n·height/2 with n the S-Plane normal, rotated by the heading about n.
/// Rigid points are map points within the box's circumscribed footprint circle (widened by
/// the lean of its top on a slope) that stand more than h_crit above the S-Plane, or more
/// than step_height in a single surface layer (a low rock), or that are solid above the
/// body's top up to solid_height (a tall rock's cap); each stands for the structure
/// under it down to the S-Plane (a trunk's base, a rock's flank), and with `flank_reach`
/// the returns beside a solid one are rigid too (its rim below that): only when some exist
/// (rare) is the box tested against a vertical capsule of
/// `point_radius` from each point down to the plane (boxMeetsColumn: FCL where the segment
/// alone does not decide). isValid(state) is
/// yaw-independent and conservative: it requires every one of `yaw_samples` headings to be
/// collision-free (the robot may turn in place there);
/// isValid(state, yaw) tests one heading (used along motions); isValidAtSomeHeading(state)
/// asks for one of the `yaw_samples` headings (where the robot arrives and stops: a goal).
///
/// clearance(state) is the 2D distance in metres from the state to the nearest known
/// obstacle centre (nothing subtracted: not the inflation radius, not the body), or
/// kNoObstacleClearance when no obstacle is known. Thread-safe: its only mutable state is
/// the locked rigid-point cache; the estimator, map and ObstacleSet are thread-safe.
class TerrainValidityChecker : public ompl::base::StateValidityChecker {
 public:
  /// Clearance reported when no obstacle is known, metres.
  static constexpr double kNoObstacleClearance = 1e6;

  /// `map` may be null (no body check). \throws InputError if estimator or obstacles is
  /// null or the body options are invalid.
  TerrainValidityChecker(const ompl::base::SpaceInformationPtr& si,
                         std::shared_ptr<const TerrainEstimator> estimator,
                         std::shared_ptr<ObstacleSet> obstacles, const RobotBodyOptions& body = {},
                         std::shared_ptr<const PointCloudMap> map = nullptr);

  bool isValid(const ompl::base::State* state) const override;
  /// Validity with the body at heading `yaw` (rad, about the S-Plane normal).
  bool isValid(const ompl::base::State* state, double yaw) const;
  /// Validity with the body at one of the yaw_samples headings at least.
  bool isValidAtSomeHeading(const ompl::base::State* state) const;
  /// Validity of a point inside a motion (TerrainMotionValidator): the terrain is judged by
  /// the estimate at `terrain_at` (a lattice node whose Surf-Plane disc holds the state,
  /// input frame, metres), and, if `check_body`, the body at heading `yaw` is posed at the
  /// state on that estimate's S-Plane. Motions through the same ground then share their
  /// estimates, which the estimator caches by location. `reach` (metres) is the caller's
  /// bound on the distance from `terrain_at` to the states it asks about with it: the rigid
  /// points within the body's footprint plus `reach` of the node, heights taken above its
  /// S-Plane (the same from any point of that plane), are fetched once and cached, and each
  /// state's body check takes those within the footprint of the state. That is the set the
  /// uncached query finds, up to the rounding of a height at h_crit. A state farther than
  /// `reach` from `terrain_at` is checked without the cache.
  bool isValidAlongMotion(const ompl::base::State* state, double yaw, const Eigen::Vector2d& terrain_at,
                          bool check_body, double reach) const;
  /// The body check of isValidAlongMotion alone, on the S-Plane of `node`, the estimate of
  /// the lattice node that judges the state's terrain: true when the body at the state,
  /// heading `yaw`, hits no rigid point. For a caller that has judged the node's terrain
  /// and passed the quick checks itself.
  bool bodyFreeAlongMotion(const ompl::base::State* state, double yaw, const TerrainEstimate& node,
                           double reach) const;
  /// Fills the rigid-point cache for bodies posed on `node`'s S-Plane within `reach`
  /// metres of it, the look-up bodyFreeAlongMotion makes, when the cache and the body check
  /// are on: work done ahead (TerrainMotionValidator::prefetchCell), no verdict changes.
  void prefetchRigidPoints(const TerrainEstimate& node, double reach) const;
  double clearance(const ompl::base::State* state) const override;

  /// The checks that need no estimate: bounds, finite coordinates, inflation. False means
  /// isValid() is false too (at any heading); true decides nothing.
  bool passesQuickChecks(const ompl::base::State* state) const;

  /// Terrain checks only (surface, obstacle, τ, inflation) of an estimate.
  bool terrainAdmissible(const TerrainEstimate& e) const;
  /// True if the body posed on e's S-Plane at one of `yaws` hits a rigid map point.
  bool bodyCollides(const TerrainEstimate& e, const std::vector<double>& yaws) const;

  const std::shared_ptr<const TerrainEstimator>& estimator() const { return estimator_; }
  const std::shared_ptr<ObstacleSet>& obstacles() const { return obstacles_; }
  const std::shared_ptr<const PointCloudMap>& map() const { return map_; }
  const RobotBodyOptions& body() const { return body_; }

 private:
  /// Rigid points near a lattice node, map-local (null: none).
  using LocalPoints = std::shared_ptr<const std::vector<Eigen::Vector3f>>;
  using RigidCache = ShardedCache<ExactKey<6>, LocalPoints>;

  bool checkState(const ompl::base::State* state, const double* yaws, std::size_t count) const;
  /// Whether the body is checked at all: enabled, with a non-empty map.
  bool checksBody() const { return body_.enabled && map_ && !map_->empty(); }
  /// Height above the S-Plane above which a return passes over the body unless it is a
  /// solid cap: the body's height plus a rigid point's radius, metres.
  double bodyTop() const { return body_.height + body_.point_radius; }
  bool bodyCollides(const TerrainEstimate& e, const double* yaws, std::size_t count) const;
  /// Whether the body at `at`, at one of `yaws`, on the S-Plane of `node` hits a rigid
  /// point, through the cache when `at` is within `reach` of the node (a state checked on
  /// its own estimate: reach 0).
  bool bodyCollidesOnNodePlane(const TerrainEstimate& node, const Eigen::Vector2d& at, const double* yaws,
                               std::size_t count, double reach) const;
  /// Whether the body posed on e's S-Plane at one of `yaws` hits one of `rigid` (input frame).
  bool collidesWith(const TerrainEstimate& e, const std::vector<Eigen::Vector3d>& rigid, const double* yaws,
                    std::size_t count) const;
  /// Radius of the body's footprint circle on a plane of normal n, metres.
  double footprintRadius(const Eigen::Vector3d& n) const;
  /// Calls f(local, input) for every map point within 2D `radius` of e's centre standing
  /// between h_crit and the body's top above e's S-Plane, for the steps' points
  /// (RobotBodyOptions::step_height), the solid caps above the body (solid_height) and
  /// the flank points (flank_reach) within it.
  template <class F>
  void forEachRigidPoint(const TerrainEstimate& e, double radius, F&& f) const;
  std::vector<Eigen::Vector3d> rigidPoints(const TerrainEstimate& e) const;
  LocalPoints rigidPointsNear(const TerrainEstimate& node, double reach) const;
  /// Whether steps lower than h_crit are rigid (RobotBodyOptions::step_height).
  bool checksSteps() const { return steps_; }
  /// Whether solid caps above the body are rigid (RobotBodyOptions::solid_height).
  bool checksCaps() const { return caps_; }

  std::shared_ptr<const TerrainEstimator> estimator_;
  std::shared_ptr<ObstacleSet> obstacles_;
  RobotBodyOptions body_;
  std::shared_ptr<const PointCloudMap> map_;
  std::vector<double> all_yaws_;
  std::unique_ptr<RigidCache> rigid_cache_;  ///< Null when body_.rigid_cache_capacity is 0.
  /// The map's solid and single-layer returns. Null without flanks, steps and caps.
  std::unique_ptr<const ReturnShape> shape_;
  bool steps_ = false;  ///< See checksSteps().
  bool caps_ = false;   ///< See checksCaps().
};

/// Whether a path may end at `state` as far as si's validity checker tells: a
/// TerrainValidityChecker's isValidAtSomeHeading (the robot arrives at one heading and need
/// not turn there), any other checker's isValid.
bool validAsAnEnd(const ompl::base::SpaceInformation& si, const ompl::base::State* state);

}  // namespace pe_rrtstar::ompl_layer
