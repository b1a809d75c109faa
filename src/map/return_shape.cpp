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
#include <vector>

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

// The mean resultant length of the fractional columns above which they cluster.
constexpr double kClusteredPhase = 0.5;
constexpr std::size_t kPhaseSamples = 1 << 16;
// Columns across the map beyond which their indices would lose integer precision.
constexpr double kMaxColumnsAcross = 1e12;

std::unique_ptr<std::atomic<std::uint8_t>[]> unknown(std::size_t n) {
  return std::make_unique<std::atomic<std::uint8_t>[]>(n);  // value-initialised: 0
}

// The grid's phase along one axis of the input frame, as a share of a column in [0, 1): the
// circular mean of the coordinates' fractional columns where they cluster (a voxel filter's
// centroids near 0.5, a lattice's points at its columns' corners near 0), else 0.5.
double phaseOf(const std::vector<double>& coordinates, double per_metre) {
  double c = 0.0, s = 0.0;
  for (const double x : coordinates) {
    const double angle = 2.0 * kPi * (x * per_metre - std::floor(x * per_metre));
    c += std::cos(angle);
    s += std::sin(angle);
  }
  const auto n = static_cast<double>(std::max<std::size_t>(1, coordinates.size()));
  if (std::hypot(c, s) < kClusteredPhase * n) return 0.5;
  const double turn = std::atan2(s, c) / (2.0 * kPi);
  return turn - std::floor(turn);
}

}  // namespace

ReturnShape::ReturnShape(std::shared_ptr<const PointCloudMap> map, double map_resolution)
    : map_(std::move(map)), resolution_(map_resolution), columns_per_metre_(1.0 / map_resolution) {
  if (!map_) throw InputError("return shape: the map is null");
  if (!(map_resolution > 0.0) || !std::isfinite(map_resolution))
    throw InputError("return shape: map_resolution must be finite and > 0 m (got " + std::to_string(map_resolution) +
                     ")");
  const GridIndex2D& index = map_->local();
  const double extent = std::max(index.upper().x() - index.lower().x(), index.upper().y() - index.lower().y());
  if (!(extent * columns_per_metre_ <= kMaxColumnsAcross))
    throw InputError("return shape: map_resolution " + std::to_string(map_resolution) + " m is too small for a map " +
                     std::to_string(extent) + " m across");
  alignGrid();
  occupancy_ = medianOccupancy();
  solid_ = unknown(map_->size());
  layer_ = unknown(map_->size());
  layer_cells_ = unknown(index.cellCount());
  first_tile_ = tileOf(Eigen::Vector3f(index.lower().x(), index.lower().y(), 0.0f));
  const Column last = tileOf(Eigen::Vector3f(index.upper().x(), index.upper().y(), 0.0f));
  tiles_ = {last[0] - first_tile_[0] + 1, last[1] - first_tile_[1] + 1};
  // A tile's fact saves reading its window again for each of its cells; where the tiles
  // outnumber the cells (a grid much finer than the map) each cell reads its own.
  if (static_cast<double>(tiles_[0]) * static_cast<double>(tiles_[1]) <= static_cast<double>(index.cellCount()))
    filled_tiles_ = unknown(static_cast<std::size_t>(tiles_[0] * tiles_[1]));
}

void ReturnShape::alignGrid() {
  const auto& points = map_->local().points();
  const std::size_t stride = std::max<std::size_t>(1, points.size() / kPhaseSamples);
  std::vector<double> xs, ys;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3d p = map_->toInput(points[i]);
    xs.push_back(p.x());
    ys.push_back(p.y());
  }
  // Shift the grid so that the points' phase lies at the columns' centres.
  const Eigen::Vector2d offset((phaseOf(xs, columns_per_metre_) - 0.5) * resolution_,
                               (phaseOf(ys, columns_per_metre_) - 0.5) * resolution_);
  shift_ = map_->origin().head<2>() - offset;
  offset_ = offset;
}

// The share of occupied columns among the kFillWindow × kFillWindow grid columns from
// `corner` up: a window of the grid has no edge bias, which a share of an index cell's
// columns would have (the cell cuts columns).
double ReturnShape::fillFrom(const Column& corner) const {
  std::bitset<kFillWindow * kFillWindow> occupied;
  // The window's square, local frame.
  const double half = 0.5 * kFillWindow * resolution_;
  const double x = static_cast<double>(corner[0]) * resolution_ - shift_.x() + half;
  const double y = static_cast<double>(corner[1]) * resolution_ - shift_.y() + half;
  map_->local().forEachRowSpan(static_cast<float>(x), static_cast<float>(y), static_cast<float>(half),
                               [&](const Eigen::Vector3f* begin, const Eigen::Vector3f* end) {
                                 for (const Eigen::Vector3f* q = begin; q != end; ++q) {
                                   const Column c = columnOf(*q);
                                   const std::int64_t i = c[0] - corner[0], j = c[1] - corner[1];
                                   if (i >= 0 && i < kFillWindow && j >= 0 && j < kFillWindow)
                                     occupied.set(static_cast<std::size_t>(i * kFillWindow + j));
                                 }
                               });
  return static_cast<double>(occupied.count()) / static_cast<double>(kFillWindow * kFillWindow);
}

ReturnShape::Column ReturnShape::tileOf(const Eigen::Vector3f& local) const {
  const Column c = columnOf(local);
  const auto floorDiv = [](std::int64_t v) { return v >= 0 ? v / kFillWindow : -((-v + kFillWindow - 1) / kFillWindow); };
  return {floorDiv(c[0]), floorDiv(c[1])};
}

// The windows of the grid's tiles, one fact a tile: an index cell holds about 16 returns,
// a tile some 64 columns, so that far fewer windows are read than cells are asked.
bool ReturnShape::filledTile(const Eigen::Vector3f& local) const {
  const Column t = tileOf(local);
  const std::int64_t i = std::clamp<std::int64_t>(t[0] - first_tile_[0], 0, tiles_[0] - 1);
  const std::int64_t j = std::clamp<std::int64_t>(t[1] - first_tile_[1], 0, tiles_[1] - 1);
  const auto filled = [&] {
    return fillFrom({(first_tile_[0] + i) * kFillWindow, (first_tile_[1] + j) * kFillWindow}) >= kLayerFill;
  };
  if (!filled_tiles_) return filled();
  return memoised(filled_tiles_[static_cast<std::size_t>(j * tiles_[0] + i)], filled);
}

// Around the highest return of every stride-th occupied index cell.
double ReturnShape::medianOccupancy() const {
  const GridIndex2D& index = map_->local();
  std::vector<std::size_t> occupied_cells;
  for (std::size_t c = 0; c < index.cellCount(); ++c)
    if (index.cellBegin(c) != index.cellEnd(c)) occupied_cells.push_back(c);
  if (occupied_cells.empty()) return 1.0;  // no returns: nothing to read wrongly
  const std::size_t stride = std::max<std::size_t>(1, occupied_cells.size() / kOccupancySamples);
  std::vector<double> shares;
  for (std::size_t k = 0; k < occupied_cells.size(); k += stride) {
    const Column centre = columnOf(*index.cellBegin(occupied_cells[k]));
    shares.push_back(fillFrom({centre[0] - kFillWindow / 2, centre[1] - kFillWindow / 2}));
  }
  const auto middle = shares.begin() + static_cast<std::ptrdiff_t>(shares.size() / 2);
  std::nth_element(shares.begin(), middle, shares.end());
  return *middle;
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
                  [&](const Eigen::Vector3f& p) { occupied.add(columnOf(p)); });
    const auto returns = static_cast<double>(index.cellEnd(c) - index.cellBegin(c));
    return returns <= kLayerReturnsPerColumn * static_cast<double>(occupied.count()) &&
           filledTile(*index.cellBegin(c));
  });
}

bool ReturnShape::singleLayer(std::size_t i) const {
  return memoised(layer_[i], [&] {
    const GridIndex2D& index = map_->local();
    const Eigen::Vector3f& t = index.points()[i];
    if (!singleLayerCell(index.cellOf(t.x(), t.y()))) return false;
    ColumnSet occupied;
    occupied.add(columnOf(t));
    std::size_t returns = 0;
    const float depth = static_cast<float>(kLayerDepth);
    index.forEachInRadius(t.x(), t.y(), static_cast<float>(kLayerRadius * resolution_), [&](const Eigen::Vector3f& q) {
      if (!(std::abs(q.z() - t.z()) <= depth)) return;
      occupied.add(columnOf(q));
      ++returns;
    });
    const auto columns = static_cast<double>(occupied.count());
    return columns >= kLayerCoverage * kPi * kLayerRadius * kLayerRadius &&
           static_cast<double>(returns) <= kLayerReturnsPerColumn * columns;
  });
}

}  // namespace pe_rrtstar
