#include "pe_rrtstar/ompl/estimate_prefetcher.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

std::string text(const Eigen::Vector2d& p) {
  std::ostringstream os;
  os << "(" << p.x() << ", " << p.y() << ")";
  return os.str();
}

}  // namespace

EstimatePrefetcher::EstimatePrefetcher(const Region& region, std::uint64_t seed,
                                       std::function<void(const Eigen::Vector2d&)> visit)
    : region_(region), seed_(seed), visit_(std::move(visit)), bound_(std::numeric_limits<double>::infinity()) {
  const Region& r = region_;
  if (!r.low.allFinite() || !r.high.allFinite() || !(r.low.array() < r.high.array()).all())
    throw InputError("estimate prefetcher: the bounds " + text(r.low) + " to " + text(r.high) +
                     " must be finite with low < high");
  if (!r.start.allFinite()) throw InputError("estimate prefetcher: the start " + text(r.start) + " is not finite");
  if (r.goal && !r.goal->allFinite())
    throw InputError("estimate prefetcher: the goal " + text(*r.goal) + " is not finite");
  if (!(r.corridor_radius > 0.0) || !std::isfinite(r.corridor_radius))
    throw InputError("estimate prefetcher: corridor_radius must be finite and > 0 m (got " +
                     std::to_string(r.corridor_radius) + ")");
  if (!(r.corridor_share >= 0.0 && r.corridor_share <= 1.0))
    throw InputError("estimate prefetcher: corridor_share must lie in [0, 1] (got " +
                     std::to_string(r.corridor_share) + ")");
  if (!visit_) throw InputError("estimate prefetcher: no visit function");
  thread_ = std::thread([this] { run(); });
}

EstimatePrefetcher::~EstimatePrefetcher() { stop(); }

void EstimatePrefetcher::stop() {
  stop_.store(true, std::memory_order_relaxed);
  { const std::lock_guard<std::mutex> lock(mutex_); }  // a waiting thread sees the flag
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void EstimatePrefetcher::setBound(double bound) {
  bound_.store(bound, std::memory_order_relaxed);
  if (!std::isfinite(bound)) return;
  { const std::lock_guard<std::mutex> lock(mutex_); }
  wake_.notify_all();
}

std::string EstimatePrefetcher::error() const {
  const std::lock_guard<std::mutex> lock(mutex_);
  return error_;
}

void EstimatePrefetcher::setPath(std::vector<Eigen::Vector2d> path) {
  auto shared = path.empty() ? nullptr : std::make_shared<const std::vector<Eigen::Vector2d>>(std::move(path));
  const std::lock_guard<std::mutex> lock(mutex_);
  path_ = std::move(shared);
}

void EstimatePrefetcher::run() {
  SplitMix64 rng(seed_);
  const auto uniform01 = [&rng] { return rng.uniform(); };
  if (region_.wait_for_bound) {
    std::unique_lock<std::mutex> lock(mutex_);
    wake_.wait(lock, [this] {
      return stop_.load(std::memory_order_relaxed) || std::isfinite(bound_.load(std::memory_order_relaxed));
    });
  }
  try {
    std::shared_ptr<const std::vector<Eigen::Vector2d>> path;
    while (!stop_.load(std::memory_order_relaxed)) {
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        path = path_;
      }
      const bool near_path = path && rng.uniform() < region_.corridor_share;
      visit_(near_path ? drawNearPath(*path, uniform01) : draw(bound_.load(std::memory_order_relaxed), uniform01));
      visits_.fetch_add(1, std::memory_order_relaxed);
    }
  } catch (const std::exception& e) {
    const std::lock_guard<std::mutex> lock(mutex_);
    error_ = e.what();
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex_);
    error_ = "an exception of unknown type";
  }
}

}  // namespace pe_rrtstar::ompl_layer
