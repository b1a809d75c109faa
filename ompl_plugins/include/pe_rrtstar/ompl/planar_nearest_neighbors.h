#pragma once
/// \file
/// Nearest neighbours of tree motions in the plane, on a uniform grid that follows the tree.

#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/util/Exception.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// ompl::NearestNeighbors over elements with a 2D position (x, y, metres), for the planners
/// of a 2D RealVectorStateSpace, where the planner's distance is the Euclidean distance of
/// the positions. Distances are computed from the positions (the distance function OMPL
/// sets is kept but not called): a grid visits only the cells around the query, where
/// OMPL's GNAT, a metric tree for any space, answers RRT*'s queries 2 to 10 times slower
/// (docs/benchmarks.md).
///
/// The grid covers the bounding box of the elements; it is rebuilt, in O(n), when an
/// element lands outside it (the box then grows by a quarter of its size on every side,
/// so that a tree spreading outwards rebuilds it a logarithmic number of times) and when the
/// count has doubled since the last build (cells then hold about kTargetPerCell elements).
/// Results are sorted by distance, nearest first; among equal distances the order is
/// unspecified. An element's position must not change while it is stored. Not thread-safe,
/// as OMPL's NearestNeighborsGNATNoThreadSafety.
template <class T>
class PlanarNearestNeighbors : public ompl::NearestNeighbors<T> {
 public:
  using Position = std::function<Eigen::Vector2d(const T&)>;

  /// Elements per cell the grid is sized for at a build.
  static constexpr double kTargetPerCell = 2.0;

  explicit PlanarNearestNeighbors(Position position) : position_(std::move(position)) {}

  bool reportsSortedResults() const override { return true; }

  void clear() override {
    cells_.clear();
    size_ = 0;
    built_for_ = 0;
    nx_ = ny_ = 0;
  }

  void add(const T& data) override {
    const Eigen::Vector2d p = position_(data);
    if (!p.allFinite()) throw ompl::Exception("PlanarNearestNeighbors: an element's position is not finite");
    ++size_;
    if (nx_ == 0 || !inside(p) || size_ > 2 * built_for_) rebuild(p);
    cells_[cellOf(p)].push_back({data, p});
  }

  void add(const std::vector<T>& data) override {
    for (const T& d : data) add(d);
  }

  bool remove(const T& data) override {
    if (size_ == 0) return false;
    const Eigen::Vector2d p = position_(data);
    if (!p.allFinite() || !inside(p)) return false;
    std::vector<Entry>& cell = cells_[cellOf(p)];
    const auto it = std::find_if(cell.begin(), cell.end(), [&](const Entry& e) { return e.data == data; });
    if (it == cell.end()) return false;
    *it = cell.back();
    cell.pop_back();
    --size_;
    return true;
  }

  T nearest(const T& data) const override {
    const Eigen::Vector2d q = position_(data);
    if (size_ == 0) throw ompl::Exception("PlanarNearestNeighbors: no elements to search");
    if (!q.allFinite()) throw ompl::Exception("PlanarNearestNeighbors: the query's position is not finite");
    const Entry* best = nullptr;
    double best_d2 = std::numeric_limits<double>::infinity();
    scanRings(
        q,
        [&](const std::vector<Entry>& cell) {
          for (const Entry& e : cell) {
            const double d2 = (e.p - q).squaredNorm();
            if (best == nullptr || d2 < best_d2) best_d2 = d2, best = &e;
          }
        },
        [&](double unseen2) { return best_d2 <= unseen2; });
    return best->data;  // not null: the scan ends only once an element is seen or the grid is covered
  }

  void nearestK(const T& data, std::size_t k, std::vector<T>& nbh) const override {
    nbh.clear();
    if (k == 0 || size_ == 0) return;
    const Eigen::Vector2d q = position_(data);
    if (!q.allFinite()) return;
    // Every element of the rings visited so far, by squared distance. RRT*'s k is in the
    // hundreds (k_rrt·log n, k_rrt = rewire_factor·2^(d+1)·e·(1 + 1/d) ≈ 36 in 2D), so one
    // selection at the end is cheaper than keeping a heap of the k best through the scan.
    std::vector<std::pair<double, T>>& found = found_;
    found.clear();
    scanRings(
        q,
        [&](const std::vector<Entry>& cell) {
          for (const Entry& e : cell) found.emplace_back((e.p - q).squaredNorm(), e.data);
        },
        [&](double unseen2) { return found.size() >= k && countWithin(found, unseen2) >= k; });
    const auto nearer = [](const std::pair<double, T>& a, const std::pair<double, T>& b) { return a.first < b.first; };
    const auto last = found.begin() + static_cast<std::ptrdiff_t>(std::min(k, found.size()));
    if (last != found.end()) std::nth_element(found.begin(), last, found.end(), nearer);
    std::sort(found.begin(), last, nearer);
    nbh.reserve(static_cast<std::size_t>(last - found.begin()));
    for (auto it = found.begin(); it != last; ++it) nbh.push_back(it->second);
  }

  void nearestR(const T& data, double radius, std::vector<T>& nbh) const override {
    nbh.clear();
    if (size_ == 0 || !(radius >= 0.0)) return;
    const Eigen::Vector2d q = position_(data);
    if (!q.allFinite()) return;
    std::vector<std::pair<double, T>>& found = found_;
    found.clear();
    const double r2 = radius * radius;
    const std::int64_t x0 = clampX(coordinate(q.x() - radius, lower_.x())), x1 = clampX(coordinate(q.x() + radius, lower_.x()));
    const std::int64_t y0 = clampY(coordinate(q.y() - radius, lower_.y())), y1 = clampY(coordinate(q.y() + radius, lower_.y()));
    for (std::int64_t cy = y0; cy <= y1; ++cy)
      for (std::int64_t cx = x0; cx <= x1; ++cx)
        for (const Entry& e : cells_[static_cast<std::size_t>(cy * nx_ + cx)]) {
          const double d2 = (e.p - q).squaredNorm();
          if (d2 <= r2) found.emplace_back(d2, e.data);
        }
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    nbh.reserve(found.size());
    for (const auto& f : found) nbh.push_back(f.second);
  }

  std::size_t size() const override { return size_; }

  void list(std::vector<T>& data) const override {
    data.clear();
    data.reserve(size_);
    for (const auto& cell : cells_)
      for (const Entry& e : cell) data.push_back(e.data);
  }

 private:
  struct Entry {
    T data;
    Eigen::Vector2d p;
  };

  static std::size_t countWithin(const std::vector<std::pair<double, T>>& found, double d2) {
    return static_cast<std::size_t>(
        std::count_if(found.begin(), found.end(), [d2](const std::pair<double, T>& f) { return f.first <= d2; }));
  }

  bool inside(const Eigen::Vector2d& p) const {
    return p.x() >= lower_.x() && p.y() >= lower_.y() && p.x() < upper_.x() && p.y() < upper_.y();
  }

  // Cell coordinate along one axis, unclamped (outside the grid for a query outside it),
  // limited so that far queries cannot overflow.
  std::int64_t coordinate(double v, double lower) const {
    const double c = std::floor((v - lower) / cell_);
    return static_cast<std::int64_t>(std::clamp(c, -1e12, 1e12));
  }
  std::int64_t clampX(std::int64_t c) const { return std::clamp<std::int64_t>(c, 0, nx_ - 1); }
  std::int64_t clampY(std::int64_t c) const { return std::clamp<std::int64_t>(c, 0, ny_ - 1); }
  std::size_t cellOf(const Eigen::Vector2d& p) const {
    return static_cast<std::size_t>(clampY(coordinate(p.y(), lower_.y())) * nx_ +
                                    clampX(coordinate(p.x(), lower_.x())));
  }

  // Calls visit(cell) ring by ring around q's cell until enough(u2) holds, u2 being a lower
  // bound on the squared distance from q of every element not visited yet, or the rings
  // cover the grid.
  template <class Visit, class Enough>
  void scanRings(const Eigen::Vector2d& q, Visit&& visit, Enough&& enough) const {
    const std::int64_t qx = coordinate(q.x(), lower_.x()), qy = coordinate(q.y(), lower_.y());
    for (std::int64_t ring = firstRing(qx, qy);; ++ring) {
      forEachCellOfRing(qx, qy, ring, visit);
      if (coversGrid(qx, qy, ring)) return;
      // Every element not yet visited lies outside the square of rings 0..ring.
      const double unseen = distanceOutsideSquare(q, qx, qy, ring);
      if (unseen > 0.0 && enough(unseen * unseen)) return;
    }
  }

  // Calls f(cell) for the grid's cells at Chebyshev distance `ring` from (qx, qy).
  template <class F>
  void forEachCellOfRing(std::int64_t qx, std::int64_t qy, std::int64_t ring, F&& f) const {
    const std::int64_t y0 = qy - ring, y1 = qy + ring, x0 = qx - ring, x1 = qx + ring;
    const auto visit = [&](std::int64_t cx, std::int64_t cy) { f(cells_[static_cast<std::size_t>(cy * nx_ + cx)]); };
    for (std::int64_t cy = std::max<std::int64_t>(y0, 0); cy <= std::min(y1, ny_ - 1); ++cy) {
      if (cy == y0 || cy == y1) {  // the square's bottom and top rows, whole
        for (std::int64_t cx = std::max<std::int64_t>(x0, 0); cx <= std::min(x1, nx_ - 1); ++cx) visit(cx, cy);
      } else {  // the rows between: their two end cells
        if (x0 >= 0 && x0 < nx_) visit(x0, cy);
        if (x1 >= 0 && x1 < nx_) visit(x1, cy);
      }
    }
  }

  // The first ring around (qx, qy) that reaches the grid.
  std::int64_t firstRing(std::int64_t qx, std::int64_t qy) const {
    return std::max({std::int64_t{0}, -qx, qx - (nx_ - 1), -qy, qy - (ny_ - 1)});
  }

  bool coversGrid(std::int64_t qx, std::int64_t qy, std::int64_t ring) const {
    return qx - ring <= 0 && qy - ring <= 0 && qx + ring >= nx_ - 1 && qy + ring >= ny_ - 1;
  }

  // Distance from q to the outside of the square of cells within Chebyshev distance `ring`
  // of (qx, qy) (<= 0 when q is not inside it).
  double distanceOutsideSquare(const Eigen::Vector2d& q, std::int64_t qx, std::int64_t qy, std::int64_t ring) const {
    const double xl = lower_.x() + static_cast<double>(qx - ring) * cell_;
    const double xh = lower_.x() + static_cast<double>(qx + ring + 1) * cell_;
    const double yl = lower_.y() + static_cast<double>(qy - ring) * cell_;
    const double yh = lower_.y() + static_cast<double>(qy + ring + 1) * cell_;
    return std::min({q.x() - xl, xh - q.x(), q.y() - yl, yh - q.y()});
  }

  // Re-bins every element over the bounding box of the elements and `p`, grown by a
  // quarter of its size on every side, in cells sized for kTargetPerCell elements.
  void rebuild(const Eigen::Vector2d& p) {
    std::vector<Entry> all;
    all.reserve(size_);
    for (auto& cell : cells_)
      for (Entry& e : cell) all.push_back(std::move(e));
    Eigen::Vector2d lo = p, hi = p;
    for (const Entry& e : all) {
      lo = lo.cwiseMin(e.p);
      hi = hi.cwiseMax(e.p);
    }
    const Eigen::Vector2d extent = (hi - lo).cwiseMax(1e-6 * (1.0 + lo.cwiseAbs().maxCoeff()));
    lower_ = lo - 0.25 * extent;
    upper_ = hi + 0.25 * extent;
    const Eigen::Vector2d span = upper_ - lower_;
    const double cells_wanted = std::max(1.0, static_cast<double>(size_) / kTargetPerCell);
    cell_ = std::sqrt(span.x() * span.y() / cells_wanted);
    // A thin box: no more cells along its length than elements.
    cell_ = std::max({cell_, span.maxCoeff() / (cells_wanted + 1.0), std::numeric_limits<double>::min()});
    nx_ = static_cast<std::int64_t>(std::ceil(span.x() / cell_)) + 1;
    ny_ = static_cast<std::int64_t>(std::ceil(span.y() / cell_)) + 1;
    cells_.assign(static_cast<std::size_t>(nx_ * ny_), {});
    for (Entry& e : all) cells_[cellOf(e.p)].push_back(std::move(e));
    built_for_ = size_;
  }

  Position position_;
  std::vector<std::vector<Entry>> cells_;  // row-major, ny_ rows of nx_
  Eigen::Vector2d lower_ = Eigen::Vector2d::Zero(), upper_ = Eigen::Vector2d::Zero();
  double cell_ = 1.0;
  std::int64_t nx_ = 0, ny_ = 0;
  std::size_t size_ = 0;
  std::size_t built_for_ = 0;  // size_ at the last rebuild
  mutable std::vector<std::pair<double, T>> found_;  // nearestK's / nearestR's scratch
};

}  // namespace pe_rrtstar::ompl_layer
