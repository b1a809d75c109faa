#include "pe_rrtstar/metrics/metrics.h"

#include "truth_area.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/geometry.h"
#include "pe_rrtstar/common/text_io.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pe_rrtstar {
namespace {

double wrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

void requireInside(const GroundTruth& truth, double x, double y, const std::string& what, std::size_t index) {
  metrics_detail::requireInsideTruth(truth, x, y, what + " " + std::to_string(index));
}

/// Accumulates the sampled metrics of a path piece by piece.
class PathAccumulator {
 public:
  PathAccumulator(const GroundTruth& truth, const PathMetricsOptions& options) : truth_(truth), options_(options) {}

  void samplePoint(const Eigen::Vector2d& p) {
    m_.max_slope = std::max(m_.max_slope, truth_.slope(p.x(), p.y()));
    m_.max_vegetation = std::max(m_.max_vegetation, truth_.vegetationHeight(p.x(), p.y()));
  }

  /// A piece from a to b short enough to be treated as straight on the ground.
  void piece(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const double dz = truth_.groundHeight(b.x(), b.y()) - truth_.groundHeight(a.x(), a.y());
    const double len2 = (b - a).norm();
    const double len3 = std::hypot(len2, dz);
    const Eigen::Vector2d mid = 0.5 * (a + b);
    samplePoint(mid);
    samplePoint(b);
    m_.length_2d += len2;
    m_.length_3d += len3;
    slope_integral_ += len3 * truth_.slope(mid.x(), mid.y());
    if (truth_.vegetationHeight(mid.x(), mid.y()) > options_.vegetation_threshold) vegetated_ += len3;
  }

  PathMetrics finish() {
    if (m_.length_3d > 0.0) {
      m_.mean_slope = slope_integral_ / m_.length_3d;
      m_.vegetation_share = vegetated_ / m_.length_3d;
    } else {
      m_.mean_slope = m_.max_slope;
      m_.vegetation_share = m_.max_vegetation > options_.vegetation_threshold ? 1.0 : 0.0;
    }
    return m_;
  }

 private:
  const GroundTruth& truth_;
  const PathMetricsOptions& options_;
  PathMetrics m_;
  double slope_integral_ = 0.0;
  double vegetated_ = 0.0;
};

void clearanceOf(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& path, PathMetrics& m) {
  m.min_clearance = std::numeric_limits<double>::infinity();
  m.nearest_obstacle = -1;
  const auto& obstacles = truth.obstacles();
  for (std::size_t k = 0; k < obstacles.size(); ++k) {
    const double c = pathClearance(obstacles[k], path);
    if (c < m.min_clearance) {
      m.min_clearance = c;
      m.nearest_obstacle = static_cast<int>(k);
    }
  }
}

}  // namespace

ErrorSummary summarizeErrors(const std::vector<double>& errors) {
  ErrorSummary s;
  s.count = errors.size();
  if (errors.empty()) return s;
  double sum = 0.0, sum2 = 0.0;
  for (const double e : errors) {
    sum += e;
    sum2 += e * e;
    s.max_abs = std::max(s.max_abs, std::abs(e));
  }
  s.mean = sum / double(errors.size());
  s.rmse = std::sqrt(sum2 / double(errors.size()));
  return s;
}

SupportErrors supportErrors(const GroundTruth& truth, const std::vector<SupportEstimate>& estimates, bool with_z,
                            bool with_roll_pitch) {
  std::vector<double> ez, er, ep;
  for (std::size_t i = 0; i < estimates.size(); ++i) {
    const SupportEstimate& e = estimates[i];
    requireInside(truth, e.x, e.y, "estimate", i);
    if (with_z) ez.push_back(e.z - truth.groundHeight(e.x, e.y));
    if (with_roll_pitch) {
      const RollPitch t = truth.groundRollPitch(e.x, e.y);
      er.push_back(wrapAngle(e.roll - t.roll));
      ep.push_back(wrapAngle(e.pitch - t.pitch));
    }
  }
  return {summarizeErrors(ez), summarizeErrors(er), summarizeErrors(ep)};
}

PathMetrics evaluatePath(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& path,
                         const PathMetricsOptions& options) {
  if (path.empty()) throw InputError("path has no waypoint");
  if (!(options.step > 0.0)) throw InputError("path evaluation step must be > 0, got " + formatShortest(options.step));
  if (!(options.robot_radius >= 0.0))
    throw InputError("robot radius must be >= 0, got " + formatShortest(options.robot_radius));
  for (std::size_t i = 0; i < path.size(); ++i) requireInside(truth, path[i].x(), path[i].y(), "waypoint", i);

  PathAccumulator acc(truth, options);
  acc.samplePoint(path.front());
  const std::vector<Eigen::Vector2d> points = densified(path, options.step);
  for (std::size_t i = 1; i < points.size(); ++i) acc.piece(points[i - 1], points[i]);
  PathMetrics m = acc.finish();
  m.waypoints = path.size();
  clearanceOf(truth, path, m);
  m.collision = m.min_clearance < options.robot_radius;
  return m;
}

}  // namespace pe_rrtstar
