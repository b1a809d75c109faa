#include "pe_rrtstar/map/return_shape.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/map/grid_index_2d.h"

#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <string>
#include <utility>

namespace pe_rrtstar {
namespace {

using Column = std::array<std::int64_t, 2>;

// The distinct columns among those added, counted in a bitset over the columns within
// kSpan of the first one added; columns farther out share the edge's bits, which can only
// count fewer (a disc of kLayerRadius and an index cell of the usual 16 returns lie well
// within it).
class ColumnSet {
 public:
  void add(const Column& column) {
    if (empty_) {
      reference_ = column;
      empty_ = false;
    }
    const std::int64_t dx = std::clamp<std::int64_t>(column[0] - reference_[0], -kSpan, kSpan);
    const std::int64_t dy = std::clamp<std::int64_t>(column[1] - reference_[1], -kSpan, kSpan);
    bits_.set(static_cast<std::size_t>((dy + kSpan) * (2 * kSpan + 1) + dx + kSpan));
  }
  std::size_t count() const { return bits_.count(); }

 private:
  static constexpr std::int64_t kSpan = 16;
  std::bitset<(2 * kSpan + 1) * (2 * kSpan + 1)> bits_;
  Column reference_{};
  bool empty_ = true;
};

// The memoised fact `known`, computed by `compute` the first time; the same from any thread.
template <class Compute>
bool memoised(std::atomic<std::uint8_t>& known, Compute&& compute) {
  if (const std::uint8_t v = known.load(std::memory_order_relaxed); v != 0) return v == 1;
  const bool fact = compute();
  known.store(fact ? 1 : 2, std::memory_order_relaxed);
  return fact;
}

std::unique_ptr<std::atomic<std::uint8_t>[]> unknown(std::size_t n) {
  return std::make_unique<std::atomic<std::uint8_t>[]>(n);  // value-initialised: 0
}

// The grid column of a local point, in the input frame (where the voxel grid was laid).
Column columnOf(const Eigen::Vector3f& local, const Eigen::Vector3d& origin, double per_metre) {
  return {static_cast<std::int64_t>(std::floor((static_cast<double>(local.x()) + origin.x()) * per_metre)),
          static_cast<std::int64_t>(std::floor((static_cast<double>(local.y()) + origin.y()) * per_metre))};
}

}  // namespace

ReturnShape::ReturnShape(std::shared_ptr<const PointCloudMap> map, double map_resolution)
    : map_(std::move(map)), resolution_(map_resolution), columns_per_metre_(1.0 / map_resolution) {
  if (!map_) throw InputError("return shape: the map is null");
  if (!(map_resolution > 0.0) || !std::isfinite(map_resolution))
    throw InputError("return shape: map_resolution must be finite and > 0 m (got " + std::to_string(map_resolution) +
                     ")");
  solid_ = unknown(map_->size());
  layer_ = unknown(map_->size());
  layer_cells_ = unknown(map_->local().cellCount());
}

// Each cell's points are stored highest first: walking a span backwards meets the deepest
// returns first, which in vegetation ends the walk early.
bool ReturnShape::solid(std::size_t i) const {
  return memoised(solid_[i], [&] {
    const Eigen::Vector3f& t = map_->local().points()[i];
    const float rho = static_cast<float>(kSolidRadius), rho2 = rho * rho;
    const float below = t.z() - static_cast<float>(kSolidDrop);
    bool deeper = false;
    map_->local().forEachRowSpan(t.x(), t.y(), rho, [&](const Eigen::Vector3f* begin, const Eigen::Vector3f* end) {
      for (const Eigen::Vector3f* q = end; q != begin && !deeper;) {
        --q;
        const float dx = q->x() - t.x(), dy = q->y() - t.y();
        deeper = q->z() < below && dx * dx + dy * dy <= rho2;
      }
    });
    return !deeper;
  });
}

bool ReturnShape::singleLayerCell(std::size_t c) const {
  return memoised(layer_cells_[c], [&] {
    const GridIndex2D& index = map_->local();
    ColumnSet occupied;
    std::for_each(index.cellBegin(c), index.cellEnd(c),
                  [&](const Eigen::Vector3f& p) { occupied.add(columnOf(p, map_->origin(), columns_per_metre_)); });
    const auto returns = static_cast<double>(index.cellEnd(c) - index.cellBegin(c));
    return returns <= kLayerReturnsPerColumn * static_cast<double>(occupied.count());
  });
}

bool ReturnShape::singleLayer(std::size_t i) const {
  return memoised(layer_[i], [&] {
    const GridIndex2D& index = map_->local();
    const Eigen::Vector3f& t = index.points()[i];
    if (!singleLayerCell(index.cellOf(t.x(), t.y()))) return false;
    ColumnSet occupied;
    occupied.add(columnOf(t, map_->origin(), columns_per_metre_));
    std::size_t returns = 0;
    const float depth = static_cast<float>(kLayerDepth);
    index.forEachInRadius(t.x(), t.y(), static_cast<float>(kLayerRadius * resolution_), [&](const Eigen::Vector3f& q) {
      if (!(std::abs(q.z() - t.z()) <= depth)) return;
      occupied.add(columnOf(q, map_->origin(), columns_per_metre_));
      ++returns;
    });
    const auto columns = static_cast<double>(occupied.count());
    return columns >= kLayerCoverage * kPi * kLayerRadius * kLayerRadius &&
           static_cast<double>(returns) <= kLayerReturnsPerColumn * columns;
  });
}

}  // namespace pe_rrtstar
