#include "pe_rrtstar/ompl/perrtstar.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/geometry.h"
#include "pe_rrtstar/ompl/planar_nearest_neighbors.h"
#include "pe_rrtstar/ompl/planar_state_space.h"
#include "pe_rrtstar/ompl/terrain_motion_validator.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <unordered_set>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

void setXY(ompl::base::State* state, const Eigen::Vector2d& p) {
  auto* s = state->as<ompl::base::RealVectorStateSpace::StateType>();
  s->values[0] = p.x();
  s->values[1] = p.y();
}

}  // namespace

/// Per-solve scratch: a probe motion for nearest-neighbour queries and reusable buffers.
struct PERRTstar::Scratch {
  /// A neighbour as the new vertex's parent: the cost to come through it, exact or a lower
  /// bound (its cost plus the objective's motionCostHeuristic, admissible).
  struct Candidate {
    ompl::base::Cost cost;
    std::size_t index;  ///< into neighbours
    bool exact;
  };
  MotionPtr probe;
  std::vector<Motion*> neighbours;
  std::vector<Candidate> candidates;  ///< chooseParent's heap
};

void PERRTstar::MotionDeleter::operator()(Motion* m) const {
  if (m == nullptr) return;
  if (si != nullptr && m->state != nullptr) si->freeState(m->state);
  delete m;
}

PERRTstar::MotionPtr PERRTstar::makeMotion() const { return MotionPtr(new Motion(si_), MotionDeleter{si_.get()}); }

PERRTstar::PERRTstar(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TerrainEstimator> estimator,
                     std::shared_ptr<ObstacleSet> obstacles, const std::string& name)
    : ompl::geometric::InformedRRTstar(si), estimator_(std::move(estimator)), obstacles_(std::move(obstacles)) {
  if (!estimator_) throw InputError(name + ": the terrain estimator is null");
  setName(name);
  // RRTstar's pruning bounds the cost-to-come with motionCost (not admissible for d/(1-tau)).
  setTreePruning(false);
  setPrunedMeasure(false);
  setNewStateRejection(false);
  setSampleRejection(false);
  setInformedSampling(true);
  setAdmissibleCostToCome(true);
  ompl::geometric::InformedRRTstar::setGoalBias(kDefaultGoalBias);
  // Parameters this solve() does not honour.
  params_.remove("delay_collision_checking");
  params_.remove("prune_threshold");
  params_.remove("ordered_sampling");
  params_.remove("ordering_batch_size");
  declareParam<bool>("informed_sampling", this, &PERRTstar::setInformedSampling, &PERRTstar::getInformedSampling,
                     "0,1");
  declareParam<double>("inflation_radius", this, &PERRTstar::setInflationRadius, &PERRTstar::getInflationRadius,
                       "0.:0.05:10.");
  declareParam<double>("path_bias", this, &PERRTstar::setPathBias, &PERRTstar::getPathBias, "0.:.05:.95");
  declareParam<bool>("prefetch_estimates", this, &PERRTstar::setPrefetchEstimates, &PERRTstar::getPrefetchEstimates,
                     "0,1");
  declareParam<double>("path_bias_radius", this, &PERRTstar::setPathBiasRadius, &PERRTstar::getPathBiasRadius,
                       "0.05:0.05:100.");
  // Re-declared so that setting them by name goes through the checking setters.
  declareParam<double>("range", this, &PERRTstar::setRange, &PERRTstar::getRange, "0.:1.:10000.");
  declareParam<double>("goal_bias", this, &PERRTstar::setGoalBias, &PERRTstar::getGoalBias, "0.:.05:1.");
  declareParam<unsigned int>("number_sampling_attempts", this, &PERRTstar::setNumSamplingAttempts,
                             &PERRTstar::getNumSamplingAttempts, "10:10:100000");
  declareParam<double>("rewire_factor", this, &PERRTstar::setRewireFactor, &PERRTstar::getRewireFactor,
                       "1.0:0.01:2.0");
  addPlannerProgressProperty("obstacles INTEGER", [this] { return std::to_string(numObstacles()); });
  addPlannerProgressProperty("pruned nodes INTEGER", [this] { return std::to_string(numPrunedNodes()); });
}

void PERRTstar::setInflationRadius(double radius) {
  if (!(radius >= 0.0) || !std::isfinite(radius))
    throw InputError(getName() + ": inflation_radius must be finite and >= 0 m (got " + std::to_string(radius) + ")");
  inflation_radius_ = radius;
  if (obstacles_) obstacles_->setInflationRadius(radius);
}

void PERRTstar::setPathBias(double probability) {
  if (!(probability >= 0.0 && probability < 1.0))
    throw InputError(getName() + ": path_bias must be in [0, 1) (got " + std::to_string(probability) + ")");
  path_bias_ = probability;
}

void PERRTstar::setPathBiasRadius(double radius) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(getName() + ": path_bias_radius must be finite and > 0 m (got " + std::to_string(radius) + ")");
  path_bias_radius_ = radius;
}

void PERRTstar::setRange(double distance) {
  if (!(distance >= 0.0) || !std::isfinite(distance))
    throw InputError(getName() + ": range must be 0 (automatic) or finite and > 0 m (got " +
                     std::to_string(distance) + ")");
  ompl::geometric::InformedRRTstar::setRange(distance);
}

void PERRTstar::setGoalBias(double bias) {
  if (!(bias >= 0.0 && bias <= 1.0))
    throw InputError(getName() + ": goal_bias must be in [0, 1] (got " + std::to_string(bias) + ")");
  ompl::geometric::InformedRRTstar::setGoalBias(bias);
}

void PERRTstar::setNumSamplingAttempts(unsigned int attempts) {
  constexpr unsigned int kMaxAttempts = 1000000;
  if (attempts < 1 || attempts > kMaxAttempts)
    throw InputError(getName() + ": number_sampling_attempts must be in [1, " + std::to_string(kMaxAttempts) +
                     "] (got " + std::to_string(attempts) + ")");
  ompl::geometric::InformedRRTstar::setNumSamplingAttempts(attempts);
}

void PERRTstar::setRewireFactor(double factor) {
  if (!(factor >= 1.0) || !std::isfinite(factor))
    throw InputError(getName() + ": rewire_factor must be finite and >= 1 (got " + std::to_string(factor) + ")");
  ompl::geometric::InformedRRTstar::setRewireFactor(factor);
}

void PERRTstar::setup() {
  // RRTstar::setup() keeps a structure that is already set. Positions are the planar
  // space's only coordinates, so the grid's Euclidean distance is the space's.
  const ompl::base::StateSpace& space = *si_->getStateSpace();
  if (!nn_ && space.getType() == ompl::base::STATE_SPACE_REAL_VECTOR && space.getDimension() == 2)
    nn_ = std::make_shared<PlanarNearestNeighbors<Motion*>>([](Motion* const& m) { return positionOf(m->state); });
  ompl::geometric::InformedRRTstar::setup();
  traversability_ = std::dynamic_pointer_cast<const TraversabilityObjective>(opt_);
  supports_.clear();
  end_only_.clear();
  const auto checker = std::dynamic_pointer_cast<const TerrainValidityChecker>(si_->getStateValidityChecker());
  if (!obstacles_) obstacles_ = checker ? checker->obstacles() : std::make_shared<ObstacleSet>(inflation_radius_);
  obstacles_->setInflationRadius(inflation_radius_);
  if (!checker) {
    OMPL_WARN("%s: the validity checker is not a TerrainValidityChecker; it does not see the obstacle set.",
              getName().c_str());
  } else {
    if (checker->obstacles() != obstacles_)
      OMPL_WARN("%s: the validity checker uses another obstacle set than the planner.", getName().c_str());
    if (checker->estimator() != estimator_)
      OMPL_WARN("%s: the validity checker uses another terrain estimator than the planner.", getName().c_str());
  }
}

void PERRTstar::clear() {
  ompl::geometric::InformedRRTstar::clear();
  if (obstacles_) obstacles_->clear();
  pruned_nodes_ = 0;
  best_path_.clear();
  supports_.clear();
  end_only_.clear();
}

bool PERRTstar::isStartMotion(const Motion* m) const {
  return std::find(startMotions_.begin(), startMotions_.end(), m) != startMotions_.end();
}

void PERRTstar::addStartMotions() {
  if (!pis_.haveMoreStartStates()) return;
  const ompl::base::Goal* goal = pdef_->getGoal().get();
  while (const ompl::base::State* st = pis_.nextStart()) {
    MotionPtr motion = makeMotion();
    si_->copyState(motion->state, st);
    motion->cost = opt_->identityCost();
    motion->inGoal = goal->isSatisfied(motion->state);
    Motion* raw = motion.release();  // owned by the tree from here on (freed by RRTstar::freeMemory)
    rememberSupport(raw);
    nn_->add(raw);
    startMotions_.push_back(raw);
    if (raw->inGoal) goalMotions_.push_back(raw);
  }
  infSampler_.reset();  // the informed set depends on the starts
}

bool PERRTstar::allocateSamplers() {
  if (!sampler_) sampler_ = si_->allocStateSampler();
  if (useInformedSampling_ && !infSampler_) {
    try {
      infSampler_ = opt_->allocInformedStateSampler(pdef_, numSampleAttempts_);
    } catch (const ompl::Exception& e) {
      OMPL_WARN("%s: no informed sampler for this problem (%s); sampling uniformly.", getName().c_str(), e.what());
      useInformedSampling_ = false;
    }
  }
  return static_cast<bool>(sampler_);
}

bool PERRTstar::sample(ompl::base::State* state, ompl::base::GoalSampleableRegion* goal_s) {
  if (goal_s != nullptr && goalMotions_.size() < goal_s->maxSampleCount() && rng_.uniform01() < goalBias_ &&
      goal_s->canSample()) {
    goal_s->sampleGoal(state);
    if (!goalSampleClosed(state, *goal_s)) return true;
    // No motion can end at that goal state (it is in an obstacle's inflation disc, say),
    // but a path may end anywhere within the threshold: aim at the region instead.
    std::vector<double> offset(2);
    rng_.uniformInBall(goal_s->getThreshold(), offset);
    setXY(state, positionOf(state) + Eigen::Vector2d(offset[0], offset[1]));
    return si_->satisfiesBounds(state);
  }
  if (bestGoalMotion_ != nullptr && path_bias_ > 0.0 && rng_.uniform01() < path_bias_ && sampleNearBestPath(state))
    return true;
  if (useInformedSampling_ && bestGoalMotion_ != nullptr && infSampler_ && opt_->isFinite(bestCost_))
    return infSampler_->sampleUniform(state, bestCost_);
  sampler_->sampleUniform(state);
  return true;
}

bool PERRTstar::goalSampleClosed(const ompl::base::State* state, const ompl::base::GoalRegion& goal) const {
  // A zero-length motion checks the state's own lattice cell, which every motion into it
  // crosses last.
  return goal.getThreshold() > 0.0 && (!validAsAnEnd(*si_, state) || !si_->checkMotion(state, state));
}

const std::vector<Eigen::Vector2d>& PERRTstar::bestPath() {
  if (best_path_.empty())
    for (const Motion* m = bestGoalMotion_; m != nullptr; m = m->parent) best_path_.push_back(positionOf(m->state));
  return best_path_;
}

bool PERRTstar::sampleNearBestPath(ompl::base::State* state) {
  std::vector<double> offset(2);
  rng_.uniformInBall(path_bias_radius_, offset);
  setXY(state, pointAlongPolyline(bestPath(), rng_.uniform01()) + Eigen::Vector2d(offset[0], offset[1]));
  return si_->satisfiesBounds(state);
}

ompl::base::PlannerStatus PERRTstar::solve(const ompl::base::PlannerTerminationCondition& ptc) {
  if (!pdef_ || !pdef_->getGoal()) {
    OMPL_ERROR("%s: no problem definition or goal", getName().c_str());
    return ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
  }
  if (!isSetup()) setup();
  checkValidity();
  addStartMotions();
  if (nn_->size() == 0) {
    OMPL_ERROR("%s: there is no valid start state", getName().c_str());
    return ompl::base::PlannerStatus::INVALID_START;
  }
  if (!allocateSamplers()) return ompl::base::PlannerStatus::ABORT;
  updateBestGoalMotion();
  auto* goal_s = dynamic_cast<ompl::base::GoalSampleableRegion*>(pdef_->getGoal().get());

  Scratch scratch{makeMotion(), {}, {}};
  const MotionPtr target = makeMotion();
  const MotionPtr steer = makeMotion();  // only its state is used
  const std::unique_ptr<EstimatePrefetcher> prefetcher = makePrefetcher();  // stopped on return
  double published = std::numeric_limits<double>::infinity();  // the best cost the prefetcher has
  while (!ptc && !opt_->isSatisfied(bestCost_)) {
    if (prefetcher) publishBest(*prefetcher, published);
    ++iterations_;
    if (!sample(target->state, goal_s)) continue;
    Motion* nearest = nn_->nearest(target.get());
    const double d = si_->distance(nearest->state, target->state);
    if (!(d > 0.0)) continue;
    const ompl::base::State* candidate = target->state;
    if (d > maxDistance_) {
      si_->getStateSpace()->interpolate(nearest->state, target->state, maxDistance_ / d, steer->state);
      candidate = steer->state;
    }
    extend(candidate, nearest, scratch);
  }
  supports_.erase(scratch.probe.get());  // the probe is freed on return
  if (prefetcher && !prefetcher->error().empty())  // the search met the same error itself, or did not need that cell
    OMPL_WARN("%s: the estimate prefetcher stopped early: %s", getName().c_str(), prefetcher->error().c_str());
  return reportSolution();
}

std::unique_ptr<EstimatePrefetcher> PERRTstar::makePrefetcher() const {
  if (!prefetch_estimates_ || startMotions_.empty()) return nullptr;
  const auto validator = std::dynamic_pointer_cast<const TerrainMotionValidator>(si_->getMotionValidator());
  const ompl::base::StateSpace& space = *si_->getStateSpace();
  if (!validator || space.getType() != ompl::base::STATE_SPACE_REAL_VECTOR || space.getDimension() != 2) {
    OMPL_WARN("%s: prefetch_estimates needs a TerrainMotionValidator on a 2D real vector space; not prefetching.",
              getName().c_str());
    return nullptr;
  }
  const ompl::base::RealVectorBounds& bounds = space.as<ompl::base::RealVectorStateSpace>()->getBounds();
  EstimatePrefetcher::Region region;
  region.low = Eigen::Vector2d(bounds.low[0], bounds.low[1]);
  region.high = Eigen::Vector2d(bounds.high[0], bounds.high[1]);
  // The ellipse's foci are the first start and the goal state, as the informed sampler's.
  region.start = positionOf(startMotions_.front()->state);
  if (const auto* g = dynamic_cast<const ompl::base::GoalState*>(pdef_->getGoal().get()))
    region.goal = positionOf(g->getState());
  // The path-biased samples, widened by as much again: their edges run to neighbours
  // beside the path.
  region.corridor_radius = 2.0 * path_bias_radius_;
  region.corridor_share = path_bias_;
  region.wait_for_bound = true;  // the first solution takes tens of milliseconds; the bounds are too wide to help
  constexpr std::uint64_t kSeed = 0x7072656665746368ULL;  // any fixed seed: the draws change no verdict
  return std::make_unique<EstimatePrefetcher>(region, kSeed,
                                              [validator](const Eigen::Vector2d& p) { validator->prefetchCell(p); });
}

void PERRTstar::publishBest(EstimatePrefetcher& prefetcher, double& published) {
  if (bestCost_.value() == published) return;
  published = bestCost_.value();
  prefetcher.setBound(published);
  prefetcher.setPath(bestPath());
}

void PERRTstar::extend(const ompl::base::State* candidate, Motion* nearest, Scratch& scratch) {
  const Eigen::Vector2d p = positionOf(candidate);
  const TerrainEstimate e = estimator_->estimate(p.x(), p.y());
  if (!e.has_surface) return;
  if (e.obstacle) {  // ObsCheck
    pruned_nodes_ += purnBranch(p);
    obstacles_->add(p.x(), p.y());
    return;
  }
  if (obstacles_->inInflation(p.x(), p.y())) return;  // InflationCheck
  if (!(e.traversability < 1.0)) return;               // TraEvaluation
  // The body and the checker's own rules, at every heading; in the goal region the
  // motion's end check at its arrival heading suffices (an end-only motion).
  const bool turns_here = si_->isValid(candidate);
  const bool in_goal = pdef_->getGoal()->isSatisfied(candidate);
  if (!turns_here && !in_goal) return;
  Motion* parent = chooseParent(candidate, nearest, scratch);
  if (parent == nullptr) return;

  MotionPtr owned = makeMotion();
  si_->copyState(owned->state, candidate);
  Motion* motion = owned.release();  // owned by the tree from here on
  motion->parent = parent;
  rememberSupport(motion);
  motion->incCost = edgeCost(parent, motion);
  motion->cost = opt_->combineCosts(parent->cost, motion->incCost);
  nn_->add(motion);
  parent->children.push_back(motion);
  if (turns_here)
    rewire(motion, scratch.neighbours);
  else
    end_only_.insert(motion);
  if (in_goal) {  // motion->state is a copy of the candidate
    motion->inGoal = true;
    goalMotions_.push_back(motion);
  }
  updateBestGoalMotion();
}

PERRTstar::Motion* PERRTstar::chooseParent(const ompl::base::State* candidate, Motion* nearest,
                                          Scratch& scratch) {
  si_->copyState(scratch.probe->state, candidate);
  rememberSupport(scratch.probe.get());
  getNeighbors(scratch.probe.get(), scratch.neighbours);
  auto& nbh = scratch.neighbours;
  if (std::find(nbh.begin(), nbh.end(), nearest) == nbh.end()) nbh.push_back(nearest);
  // The neighbours are tried cheapest first (ties in neighbour order), as a stable sort by
  // the exact costs would try them. Only a handful is tried, so a heap keyed by lower
  // bounds costs an edge only when its bound comes to the top: a bound is below its exact
  // cost, hence the first exact cost on top is the least of those not yet tried.
  auto& heap = scratch.candidates;
  heap.clear();
  const bool any_end_only = !end_only_.empty();  // most trees hold none: no look-up then
  for (std::size_t i = 0; i < nbh.size(); ++i) {
    if (any_end_only && end_only_.count(nbh[i]) != 0) continue;  // no parent (rewire() may still move it)
    heap.push_back({opt_->combineCosts(nbh[i]->cost, opt_->motionCostHeuristic(nbh[i]->state, candidate)), i, false});
  }
  const auto after = [this](const Scratch::Candidate& a, const Scratch::Candidate& b) {
    if (opt_->isCostBetterThan(b.cost, a.cost)) return true;
    return !opt_->isCostBetterThan(a.cost, b.cost) && a.index > b.index;
  };
  std::make_heap(heap.begin(), heap.end(), after);
  const double reach = maxDistance_ * (1.0 + 1e-9);
  while (!heap.empty()) {
    std::pop_heap(heap.begin(), heap.end(), after);
    const Scratch::Candidate top = heap.back();
    heap.pop_back();
    Motion* m = nbh[top.index];
    if (!top.exact) {
      const ompl::base::Cost cost = opt_->combineCosts(m->cost, edgeCost(m, scratch.probe.get()));
      if (!opt_->isFinite(cost)) continue;  // no edge: never tried
      heap.push_back({cost, top.index, true});
      std::push_heap(heap.begin(), heap.end(), after);
    } else if ((m == nearest || si_->distance(m->state, candidate) <= reach) && si_->checkMotion(m->state, candidate)) {
      return m;
    }
  }
  return nullptr;
}

void PERRTstar::rewire(Motion* motion, const std::vector<Motion*>& neighbours) {
  const double reach = maxDistance_ * (1.0 + 1e-9);
  for (Motion* n : neighbours) {
    if (n == motion->parent || n->parent == nullptr) continue;  // never give a start a parent
    if (si_->distance(motion->state, n->state) > reach) continue;
    // Most neighbours are already cheaper than any edge from motion could make them.
    if (!opt_->isCostBetterThan(opt_->combineCosts(motion->cost, opt_->motionCostHeuristic(motion->state, n->state)),
                                n->cost))
      continue;
    const ompl::base::Cost inc = edgeCost(motion, n);  // τ of the neighbour
    const ompl::base::Cost through = opt_->combineCosts(motion->cost, inc);
    if (!opt_->isCostBetterThan(through, n->cost)) continue;
    if (!si_->checkMotion(motion->state, n->state)) continue;
    removeFromParent(n);
    n->parent = motion;
    n->incCost = inc;
    n->cost = through;
    motion->children.push_back(n);
    updateChildCosts(n);
  }
}

ompl::base::Cost PERRTstar::edgeCost(const Motion* from, const Motion* to) {
  if (!traversability_) return opt_->motionCost(from->state, to->state);
  return traversability_->motionCost(supportOf(from), supportOf(to));
}

void PERRTstar::rememberSupport(const Motion* m) {
  if (traversability_) supports_[m] = traversability_->support(m->state);
}

const TraversabilityObjective::Support& PERRTstar::supportOf(const Motion* m) {
  auto it = supports_.find(m);
  if (it == supports_.end()) it = supports_.emplace(m, traversability_->support(m->state)).first;
  return it->second;
}

void PERRTstar::updateBestGoalMotion() {
  Motion* best = nullptr;
  for (Motion* m : goalMotions_)
    if (best == nullptr || opt_->isCostBetterThan(m->cost, best->cost)) best = m;
  const bool lost = bestGoalMotion_ != nullptr && best == nullptr;
  const ompl::base::Cost cost = best != nullptr ? best->cost : opt_->infiniteCost();
  // A rewiring that changes the best path lowers its cost; a pruning of it kills its goal
  // motion (bestGoalMotion_ is then null here).
  if (best != bestGoalMotion_ || cost.value() != bestCost_.value()) best_path_.clear();
  bestGoalMotion_ = best;
  bestCost_ = cost;
  if (lost) pdef_->clearSolutionPaths();
}

std::vector<PERRTstar::Motion*> PERRTstar::collectSubtrees(const std::vector<Motion*>& roots) const {
  std::vector<Motion*> dead;
  std::unordered_set<const Motion*> seen;
  for (Motion* root : roots) {
    if (seen.count(root) != 0) continue;
    std::vector<Motion*> stack{root};
    while (!stack.empty()) {
      Motion* m = stack.back();
      stack.pop_back();
      if (!seen.insert(m).second) continue;
      dead.push_back(m);
      for (auto it = m->children.rbegin(); it != m->children.rend(); ++it) stack.push_back(*it);
    }
  }
  return dead;
}

std::vector<PERRTstar::Motion*> PERRTstar::liveMotions() const {
  std::vector<Motion*> live;
  std::vector<Motion*> stack(startMotions_.rbegin(), startMotions_.rend());
  while (!stack.empty()) {
    Motion* m = stack.back();
    stack.pop_back();
    live.push_back(m);
    for (auto it = m->children.rbegin(); it != m->children.rend(); ++it) stack.push_back(*it);
  }
  return live;
}

void PERRTstar::removeFromNearestNeighbors(const std::vector<Motion*>& dead) {
  bool all_removed = true;
  for (Motion* m : dead) all_removed = nn_->remove(m) && all_removed;
  const std::vector<Motion*> live = liveMotions();
  if (all_removed && nn_->size() == live.size()) return;
  // GNAT's remove can miss an element among equal distances: rebuild from the live tree.
  nn_->clear();
  nn_->add(live);
}

std::vector<PERRTstar::Motion*> PERRTstar::motionsThroughInflation(const Eigen::Vector2d& centre) const {
  // An edge is at most `range` long (steering and rewiring keep to it), so a motion whose
  // incoming edge passes within r of the centre lies within r + range of it.
  MotionPtr probe = makeMotion();
  setXY(probe->state, centre);
  std::vector<Motion*> near;
  nn_->nearestR(probe.get(), inflation_radius_ + maxDistance_ * (1.0 + 1e-6), near);
  std::vector<Motion*> hit;
  for (Motion* m : near) {
    if (isStartMotion(m) || m->parent == nullptr) continue;
    const Eigen::Vector2d from = positionOf(m->parent->state);
    const Eigen::Vector2d to = positionOf(m->state);
    // No pruning moves a start out of the disc, so its edges are judged by their end only.
    const bool from_inside_start = isStartMotion(m->parent) && (from - centre).norm() <= inflation_radius_;
    const double distance = from_inside_start ? (to - centre).norm() : distanceToSegment(centre, from, to);
    if (distance <= inflation_radius_) hit.push_back(m);
  }
  return hit;
}

std::size_t PERRTstar::purnBranch(const Eigen::Vector2d& centre) {
  if (!nn_ || nn_->size() == 0) return 0;
  const std::vector<Motion*> roots = motionsThroughInflation(centre);
  if (roots.empty()) return 0;
  const std::vector<Motion*> dead = collectSubtrees(roots);
  const std::unordered_set<const Motion*> dead_set(dead.begin(), dead.end());
  for (Motion* m : dead)
    if (m->parent != nullptr && dead_set.count(m->parent) == 0) removeFromParent(m);
  removeFromNearestNeighbors(dead);
  goalMotions_.erase(std::remove_if(goalMotions_.begin(), goalMotions_.end(),
                                    [&](const Motion* m) { return dead_set.count(m) != 0; }),
                     goalMotions_.end());
  if (bestGoalMotion_ != nullptr && dead_set.count(bestGoalMotion_) != 0) {
    bestGoalMotion_ = nullptr;
    pdef_->clearSolutionPaths();
  }
  updateBestGoalMotion();
  const MotionDeleter deleter{si_.get()};
  for (Motion* m : dead) {
    supports_.erase(m);
    end_only_.erase(m);
    deleter(m);
  }
  return dead.size();
}

std::shared_ptr<ompl::geometric::PathGeometric> PERRTstar::pathTo(const Motion* end) const {
  std::vector<const Motion*> chain;
  for (const Motion* m = end; m != nullptr; m = m->parent) chain.push_back(m);
  auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) path->append((*it)->state);
  return path;
}

ompl::base::PlannerStatus PERRTstar::reportSolution() {
  if (bestGoalMotion_ != nullptr) {
    ompl::base::PlannerSolution solution(pathTo(bestGoalMotion_));
    solution.setPlannerName(getName());
    solution.setOptimized(opt_, bestCost_, opt_->isSatisfied(bestCost_));
    pdef_->addSolutionPath(solution);
    OMPL_INFORM("%s: %u motions, %zu obstacles, best cost %.5f", getName().c_str(), nn_->size(), numObstacles(),
                bestCost_.value());
    return {true, false};
  }
  const ompl::base::Goal* goal = pdef_->getGoal().get();
  std::vector<Motion*> motions;
  nn_->list(motions);
  const Motion* closest = nullptr;
  double closest_distance = std::numeric_limits<double>::infinity();
  for (const Motion* m : motions) {
    if (isStartMotion(m)) continue;
    double distance = std::numeric_limits<double>::infinity();
    goal->isSatisfied(m->state, &distance);
    if (distance < closest_distance) {
      closest_distance = distance;
      closest = m;
    }
  }
  if (closest == nullptr) return ompl::base::PlannerStatus::TIMEOUT;
  pdef_->addSolutionPath(pathTo(closest), true, closest_distance, getName());
  return {true, true};
}

}  // namespace pe_rrtstar::ompl_layer
