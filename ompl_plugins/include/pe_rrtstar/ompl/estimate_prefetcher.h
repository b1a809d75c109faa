#pragma once
/// \file
/// A helper thread that estimates terrain ahead of a planner's motion checks.

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/geometry.h"

#include <Eigen/Core>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// Runs `visit(p)` on a helper thread for points p drawn as the planner draws its samples,
/// widened to where their edges run: with probability `corridor_share`, once a best path
/// is set, uniformly in the disc of `corridor_radius` around a point uniform along it;
/// otherwise uniformly from the informed set, the 2D ellipse {p : |p − start| + |p − goal|
/// <= bound} clipped to the space's bounds (metres), or the whole bounds while the bound
/// is infinite or there is no goal point. PERRTstar's `prefetch_estimates` makes `visit`
/// estimate the lattice node of p's cell, so that the motion checks the planner runs next
/// find it in the estimator's cache; since no verdict depends on the cache, the planner
/// grows the same tree with or without it, only sooner. The draws are seeded by `seed`
/// alone and touch no shared random state (ompl::RNG's seed sequence is left as it is).
///
/// The thread starts in the constructor (idle until a finite bound with
/// Region::wait_for_bound) and stops, joined, in stop() or the destructor; it checks for
/// the stop after every visit. An exception thrown by `visit` ends the thread; error()
/// then holds its message. setBound() and setPath() may be called from any thread.
class EstimatePrefetcher {
 public:
  /// Where the points are drawn from (see the class).
  struct Region {
    Eigen::Vector2d low, high;           ///< The space's bounds, metres.
    Eigen::Vector2d start;               ///< The ellipse's first focus.
    std::optional<Eigen::Vector2d> goal;  ///< Its second; none: the bounds only.
    double corridor_radius = 2.0;        ///< Metres, finite and > 0.
    double corridor_share = 0.5;         ///< In [0, 1].
    /// Idle until setBound() gives a finite bound (the planner's first solution): before
    /// it the bounds are the set, far too wide for a few hundred nodes to be of use.
    bool wait_for_bound = false;
  };
  /// \throws InputError if the bounds are not finite with low < high, start or goal is
  /// not finite, the corridor is out of range or visit is empty.
  EstimatePrefetcher(const Region& region, std::uint64_t seed, std::function<void(const Eigen::Vector2d&)> visit);
  ~EstimatePrefetcher();
  EstimatePrefetcher(const EstimatePrefetcher&) = delete;
  EstimatePrefetcher& operator=(const EstimatePrefetcher&) = delete;

  /// Sets the ellipse's bound (the best path cost, which is at least its 2D length),
  /// metres; infinity (the initial value) or NaN samples the whole bounds.
  void setBound(double bound);
  /// Sets the best path (2D vertices, metres, in order); empty: none.
  void setPath(std::vector<Eigen::Vector2d> path);
  /// Stops and joins the thread; idempotent.
  void stop();
  /// Points visited so far.
  std::uint64_t visits() const { return visits_.load(std::memory_order_relaxed); }
  /// The message of the exception that ended the thread, empty if none.
  std::string error() const;

  /// The point the thread would draw from two uniform numbers per try in [0, 1): the
  /// rejection sampler over the ellipse's bounding box clipped to the bounds, falling back
  /// to that box after `kMaxTries` rejected tries. Exposed for tests.
  template <class Uniform>
  Eigen::Vector2d draw(double bound, Uniform&& uniform01) const;
  /// A point uniform within corridor_radius of a point uniform along `path` (non-empty),
  /// clamped to the bounds. Exposed for tests.
  template <class Uniform>
  Eigen::Vector2d drawNearPath(const std::vector<Eigen::Vector2d>& path, Uniform&& uniform01) const;

  static constexpr int kMaxTries = 64;

 private:
  void run();

  Region region_;
  std::uint64_t seed_;
  std::function<void(const Eigen::Vector2d&)> visit_;
  std::atomic<double> bound_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> visits_{0};
  mutable std::mutex mutex_;  // guards path_ and error_, and wake_'s waits
  std::condition_variable wake_;
  std::shared_ptr<const std::vector<Eigen::Vector2d>> path_;
  std::string error_;
  std::thread thread_;  // last: started once every member above is set
};

template <class Uniform>
Eigen::Vector2d EstimatePrefetcher::draw(double bound, Uniform&& uniform01) const {
  const Eigen::Vector2d& start = region_.start;
  Eigen::Vector2d lo = region_.low, hi = region_.high;
  const bool ellipse = region_.goal && std::isfinite(bound);
  if (ellipse) {
    // The ellipse's axis-aligned box: semi-axes a = bound/2 along start→goal, b across.
    const Eigen::Vector2d centre = 0.5 * (start + *region_.goal), axis = *region_.goal - start;
    const double focal = 0.5 * axis.norm(), a = 0.5 * bound;
    const double b = std::sqrt(std::max(0.0, a * a - focal * focal));
    const double c = focal > 0.0 ? axis.x() / (2.0 * focal) : 1.0, s = focal > 0.0 ? axis.y() / (2.0 * focal) : 0.0;
    const Eigen::Vector2d half(std::hypot(a * c, b * s), std::hypot(a * s, b * c));
    lo = lo.cwiseMax(centre - half);
    hi = hi.cwiseMin(centre + half);
    if (!(lo.array() < hi.array()).all()) {  // a bound below the foci's distance
      lo = region_.low;
      hi = region_.high;
    }
  }
  Eigen::Vector2d p;
  for (int attempt = 0; attempt < kMaxTries; ++attempt) {
    p = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(uniform01(), uniform01()));
    if (!ellipse || (p - start).norm() + (p - *region_.goal).norm() <= bound) return p;
  }
  return p;
}

template <class Uniform>
Eigen::Vector2d EstimatePrefetcher::drawNearPath(const std::vector<Eigen::Vector2d>& path, Uniform&& uniform01) const {
  const Eigen::Vector2d on = pointAlongPolyline(path, uniform01());
  const double r = region_.corridor_radius * std::sqrt(uniform01()), angle = 2.0 * kPi * uniform01();
  const Eigen::Vector2d p = on + r * Eigen::Vector2d(std::cos(angle), std::sin(angle));
  return p.cwiseMax(region_.low).cwiseMin(region_.high);
}

}  // namespace pe_rrtstar::ompl_layer
