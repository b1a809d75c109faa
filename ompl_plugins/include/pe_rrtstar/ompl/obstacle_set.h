#pragma once
/// \file
/// The obstacle set Ξ of PE-RRT* (paper IV-B): 2D centres of the nodes found to be obstacles.

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <shared_mutex>
#include <unordered_map>
#include <vector>

namespace pe_rrtstar::ompl_layer {

/// The 2D centres (x, y, metres, input frame) of the obstacles a planner has found, with the
/// inflation radius r (metres) around each. Shared by the planner (which adds obstacles) and
/// the validity checker (which rejects states inside the inflation of any of them).
///
/// Thread-safe: every member may be called concurrently (a shared_mutex guards the data).
/// Points are hashed into square cells of `cell_size` metres, so an inflation query touches
/// only the cells within r of the query; the nearest-obstacle query scans linearly (it serves
/// clearance(), which planners call rarely).
class ObstacleSet {
 public:
  /// \throws InputError if inflation_radius < 0 or cell_size <= 0 or either is not finite.
  explicit ObstacleSet(double inflation_radius = 0.25, double cell_size = 0.5);

  /// Inflation radius r in metres, >= 0. \throws InputError if negative or not finite.
  void setInflationRadius(double radius);
  double inflationRadius() const;

  /// Adds an obstacle centre. Non-finite coordinates are ignored.
  void add(double x, double y);
  /// Forgets every obstacle (the radius is kept).
  void clear();
  std::size_t size() const;

  /// True if some obstacle lies within 2D distance <= r of (x, y): InflationCheck fails.
  bool inInflation(double x, double y) const;
  /// 2D distance in metres from (x, y) to the nearest obstacle centre; +infinity if none.
  double nearestDistance(double x, double y) const;
  /// Every obstacle centre, in insertion order.
  std::vector<Eigen::Vector2d> points() const;

 private:
  using CellKey = std::int64_t;
  CellKey key(double x, double y) const;
  static CellKey pack(std::int64_t ix, std::int64_t iy);
  bool anyWithin(double x, double y, double radius) const;  // caller holds the lock

  double cell_size_;
  double radius_;
  std::vector<Eigen::Vector2d> points_;
  std::unordered_map<CellKey, std::vector<Eigen::Vector2d>> cells_;
  mutable std::shared_mutex mutex_;
};

}  // namespace pe_rrtstar::ompl_layer
