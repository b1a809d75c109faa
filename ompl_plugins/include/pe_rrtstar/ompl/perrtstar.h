#pragma once
/// \file
/// PE-RRT* (paper Alg. 1): Informed RRT* with S-Plane estimation, ObsCheck, PurnBranch and
/// InflationCheck inside the tree expansion.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/ompl/estimate_prefetcher.h"
#include "pe_rrtstar/ompl/obstacle_set.h"
#include "pe_rrtstar/ompl/traversability_objective.h"

#include <Eigen/Core>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>

#include <atomic>
#include <cstddef>
#include <memory>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// PE-RRT* over a 2D (x, y) RealVectorStateSpace, metres.
///
/// Each iteration samples (goal-biased, a goal state at which no motion can end replaced by
/// a point uniform within the goal threshold; once a solution exists, with probability
/// `path_bias` uniformly within `path_bias_radius` of a point drawn uniformly along the best
/// path, else in the informed ellipse of the best cost), steers at most `range` metres from
/// the nearest node, and estimates the new 2D node with the planner's TerrainEstimator. An
/// obstacle estimate triggers PurnBranch (every non-start node within `inflation_radius`
/// metres (2D), or whose incoming edge passes that close, is removed with its whole
/// subtree) and joins the ObstacleSet;
/// otherwise the node is rejected if it lies within `inflation_radius` of a known obstacle
/// (InflationCheck), has τ >= 1 or fails the space's validity checker (body check). A
/// surviving node gets the cheapest parent among its neighbours (cost parent→new with
/// τ(new)), and rewires them (cost new→neighbour with τ(neighbour)); nodes in the goal
/// region become goal motions. Edges are checked with the space's motion validator.
/// A path turns at its vertices, so a vertex must pass the validity checker (the body at
/// every heading); but the robot stops at the goal: a node in the goal region that fails it
/// is still added where its edge's own end check (the body at the arrival heading) passes,
/// as a goal motion that is never a parent (an end-only motion).
/// setup() keeps the tree in a PlanarNearestNeighbors grid on a 2D RealVectorStateSpace,
/// unless a structure was set (setNearestNeighbors), and RRTstar's default elsewhere.
///
/// Uses the problem's optimisation objective (a TraversabilityObjective normally; its
/// estimator and the validity checker's should be this planner's). Tree pruning, pruned
/// measure and new-state rejection of RRT* are off: RRTstar::solutionHeuristic bounds the
/// cost-to-come with motionCost, which with d/(1−τ) is not a lower bound. Informed sampling
/// stays (it bounds with 2D length, which is admissible). The objective's
/// motionCostHeuristic must be admissible, as OMPL asks: chooseParent and rewire skip the
/// neighbours whose cost through it cannot win, which changes no choice only then.
///
/// Parameters (by name, ParamSet; the range is a suggestion, the setters below reject what
/// lies outside their limits with an InputError naming planner, parameter and value):
/// range [0, 10000] m (0: automatic), goal_bias [0, 1], rewire_factor [1, 2],
/// use_k_nearest {0,1}, number_sampling_attempts [10, 100000], informed_sampling {0,1},
/// inflation_radius [0, 10] m, path_bias [0, 0.95], path_bias_radius [0.05, 100] m,
/// prefetch_estimates {0,1}. Setters
/// are order-independent.
/// Progress properties: "best cost REAL", "iterations INTEGER", "obstacles INTEGER",
/// "pruned nodes INTEGER". Reproducible under ompl::RNG::setSeed when the estimator is
/// deterministic. clear() forgets the tree and the obstacles.
class PERRTstar : public ompl::geometric::InformedRRTstar {
 public:
  /// Default goal_bias. A goal sample is drawn only while the tree holds no goal motion,
  /// so the bias shapes the search for the first solution and nothing after it: against
  /// RRT*'s 0.05 it found the first solution two to three times sooner on the hillside,
  /// the garden and the park, at no cost at 0.5 s (docs/benchmarks.md; 0.3 was no better).
  static constexpr double kDefaultGoalBias = 0.2;
  /// Default path_bias_radius, metres: about two robot lengths. 0.5 m gave cheaper paths
  /// on the three presets, but three times as many of the soak's paths passed a rock
  /// lower than h_crit closer than the robot radius (9 of 200 against 3): d/(1−τ) does
  /// not charge such a rock, and the narrower bias pulls the path nearer it
  /// (docs/benchmarks.md).
  static constexpr double kDefaultPathBiasRadius = 1.0;

  /// `obstacles` null: setup() takes the validity checker's ObstacleSet if it is a
  /// TerrainValidityChecker, else creates one. \throws InputError if estimator is null.
  PERRTstar(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> estimator,
            std::shared_ptr<ObstacleSet> obstacles = nullptr, const std::string& name = "PERRTstar");
  ~PERRTstar() override = default;

  using ompl::base::Planner::solve;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setup() override;
  void clear() override;

  /// Inflation radius r, metres, >= 0 (default 0.25). \throws InputError if negative.
  void setInflationRadius(double radius);
  double getInflationRadius() const { return inflation_radius_; }

  /// Probability p of sampling near the best path once there is one, in [0, 1) (default
  /// 0.5): the other samples stay informed or uniform, so RRT*'s asymptotic optimality is
  /// kept. Near the path, RRT*'s rewiring moves its vertices onto cheaper ground far sooner
  /// than samples spread over the whole ellipse do (docs/benchmarks.md). 0 is the paper's
  /// Algorithm 1. \throws InputError outside [0, 1).
  void setPathBias(double probability);
  double getPathBias() const { return path_bias_; }
  /// Radius, metres, of the disc around the point on the best path that a path-biased
  /// sample is drawn from, finite and > 0 (default kDefaultPathBiasRadius).
  /// \throws InputError otherwise.
  void setPathBiasRadius(double radius);
  double getPathBiasRadius() const { return path_bias_radius_; }

  /// Whether solve() runs an EstimatePrefetcher beside the search (default false): a
  /// second thread estimates the terrain lattice's nodes where the planner samples (near
  /// the best path, within twice path_bias_radius, with probability path_bias; else over
  /// the informed ellipse of the best cost; idle until the first solution) through the
  /// space's TerrainMotionValidator, ahead of the motion checks that ask for them. The tree is the same with or without it, iteration for iteration (no verdict
  /// depends on a cache); only the wall time to it changes, on a second core, which the
  /// helper keeps busy while solve() runs (it does not idle once its region is estimated).
  /// Ignored, with a warning, when the motion validator is not a TerrainMotionValidator or
  /// the space is not a 2D RealVectorStateSpace.
  void setPrefetchEstimates(bool on) { prefetch_estimates_ = on; }
  bool getPrefetchEstimates() const { return prefetch_estimates_; }

  // These hide RRTstar's unchecked setters (which take any value: a negative range silently
  // means "automatic", a goal bias of 2 always samples the goal).
  /// Steering range, metres: 0 (automatic, from the space's extent at setup()) or finite
  /// and > 0. \throws InputError otherwise (negative, NaN, infinite).
  void setRange(double distance);
  /// Probability of sampling the goal, in [0, 1] (default kDefaultGoalBias).
  /// \throws InputError otherwise.
  void setGoalBias(double bias);
  /// Rewiring radius / k factor s (r = s·r*), finite and >= 1: below 1 RRT* loses its
  /// asymptotic optimality (OMPL asks for s > 1; 1 is kept as the boundary OMPL suggests).
  /// \throws InputError otherwise.
  void setRewireFactor(double factor);
  /// Tries of the informed sampler per sample, in [1, 1 000 000]: 0 never samples, and the
  /// sampler does not look at the termination condition while it tries (an unsigned "-1"
  /// is 4 294 967 295 tries). \throws InputError otherwise.
  void setNumSamplingAttempts(unsigned int attempts);

  std::size_t numObstacles() const { return obstacles_ ? obstacles_->size() : 0; }
  std::size_t numPrunedNodes() const { return pruned_nodes_.load(); }
  const std::shared_ptr<ObstacleSet>& obstacles() const { return obstacles_; }
  const std::shared_ptr<const TerrainEstimator>& estimator() const { return estimator_; }

 protected:
  /// Frees a Motion (state, then motion) allocated with `new Motion(si)`.
  struct MotionDeleter {
    const ompl::base::SpaceInformation* si = nullptr;
    void operator()(Motion* m) const;
  };
  using MotionPtr = std::unique_ptr<Motion, MotionDeleter>;
  MotionPtr makeMotion() const;

  /// PurnBranch around the 2D point `centre`: removes every non-start motion within
  /// inflation_radius (2D), and every motion whose edge from its parent passes within it,
  /// with its subtree (so no tree path crosses the new inflation disc unless it starts
  /// inside it), keeping the tree, nn_, goalMotions_, bestGoalMotion_ and bestCost_
  /// consistent: dead subtree roots are detached from their surviving parents; each dead
  /// motion is removed from nn_, and if any remove() fails (GNAT, equal distances) or
  /// nn_'s size differs from the live tree's, nn_ is rebuilt from the live tree; dead goal
  /// motions are erased, the best goal motion re-chosen (the problem's solutions are
  /// cleared if it died); states then motions are freed.
  /// Returns how many motions were removed.
  std::size_t purnBranch(const Eigen::Vector2d& centre);

  /// Best goal motion from goalMotions_ (bestCost_ infinite and the problem's solutions
  /// cleared if none remains).
  void updateBestGoalMotion();

  /// A state uniform in the path_bias_radius disc around a point uniform along the best
  /// path (2D); false if it falls outside the space's bounds. \pre bestGoalMotion_ is set.
  bool sampleNearBestPath(ompl::base::State* state);

 private:
  struct Scratch;
  void addStartMotions();
  /// The prefetcher of setPrefetchEstimates for this solve(), or null.
  std::unique_ptr<EstimatePrefetcher> makePrefetcher() const;
  /// Hands the prefetcher the best cost and path when the cost differs from `published`.
  void publishBest(EstimatePrefetcher& prefetcher, double& published);
  /// The best path's vertices (goal first), from bestGoalMotion_ (empty if none).
  const std::vector<Eigen::Vector2d>& bestPath();
  bool allocateSamplers();
  bool sample(ompl::base::State* state, ompl::base::GoalSampleableRegion* goal_s);
  /// Whether no motion can end at the goal sample `state`: it fails the validity checker at
  /// every heading (validAsAnEnd, with the obstacles found so far) or its own lattice
  /// cell's motion check. Such a sample is replaced by one uniform within the goal's
  /// threshold.
  bool goalSampleClosed(const ompl::base::State* state, const ompl::base::GoalRegion& goal) const;
  void extend(const ompl::base::State* candidate, Motion* nearest, Scratch& scratch);
  Motion* chooseParent(const ompl::base::State* candidate, Motion* nearest, Scratch& scratch);
  void rewire(Motion* motion, const std::vector<Motion*>& neighbours);
  /// opt_->motionCost(from->state, to->state), from the motions' remembered Supports when
  /// the objective is a TraversabilityObjective.
  ompl::base::Cost edgeCost(const Motion* from, const Motion* to);
  /// Estimates m's Support again (a freed motion's address can come back).
  void rememberSupport(const Motion* m);
  const TraversabilityObjective::Support& supportOf(const Motion* m);
  bool isStartMotion(const Motion* m) const;
  /// Non-start motions that lie within inflation_radius of `centre` or whose edge from
  /// their parent passes within it (2D). An edge from a start inside the disc counts only
  /// by its end: the start cannot be pruned, and the robot has to leave the disc somehow.
  std::vector<Motion*> motionsThroughInflation(const Eigen::Vector2d& centre) const;
  std::vector<Motion*> collectSubtrees(const std::vector<Motion*>& roots) const;
  std::vector<Motion*> liveMotions() const;
  void removeFromNearestNeighbors(const std::vector<Motion*>& dead);
  ompl::base::PlannerStatus reportSolution();
  std::shared_ptr<ompl::geometric::PathGeometric> pathTo(const Motion* end) const;

  std::shared_ptr<const TerrainEstimator> estimator_;
  std::shared_ptr<ObstacleSet> obstacles_;
  double inflation_radius_ = 0.25;
  double path_bias_ = 0.5;
  double path_bias_radius_ = kDefaultPathBiasRadius;
  bool prefetch_estimates_ = false;
  std::atomic<std::size_t> pruned_nodes_{0};
  /// bestPath()'s vertices, built on first use; emptied whenever the best goal motion or its cost
  /// changes, which is whenever the path can have changed.
  std::vector<Eigen::Vector2d> best_path_;
  /// opt_ when it is a TraversabilityObjective (set by setup()), else null.
  std::shared_ptr<const TraversabilityObjective> traversability_;
  /// Supports of the tree's motions (and the probe's): RRT* costs each vertex's edges to
  /// dozens of neighbours, and a look-up here is several times cheaper than the
  /// estimator's, which copies a whole TerrainEstimate. Erased with the motions PurnBranch
  /// frees, emptied by setup() and clear().
  std::unordered_map<const Motion*, TraversabilityObjective::Support> supports_;
  /// Goal motions that failed the validity checker (free at their arrival heading only):
  /// chooseParent never picks them and they rewire nothing. Erased with the motions
  /// PurnBranch frees, emptied by setup() and clear().
  std::unordered_set<const Motion*> end_only_;
};

}  // namespace pe_rrtstar::ompl_layer
