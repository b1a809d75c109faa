#include "pe_rrtstar/plane/surf_plane.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <utility>
#include <cstring>
#include <sstream>

namespace pe_rrtstar {
namespace {

// A plane n·p + d = 0 in the fit's centred frame, n of unit length with n.z > 0.
struct Plane {
  Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  double signedDistance(const Eigen::Vector3d& p) const { return n.dot(p) + d; }
  double heightAt(double x, double y) const { return -(n.x() * x + n.y() * y + d) / n.z(); }
};

[[noreturn]] void invalid(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << "surf-plane option '" << field << "' " << rule << " (got " << value << ")";
  throw InputError(os.str());
}

std::uint64_t bitsOf(double v) {
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// Plane through three points; false when they are (nearly) colinear or the plane is steeper
// than max_tilt (cos_max_tilt = cos(max_tilt)).
bool planeThrough(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  double cos_max_tilt, Plane& out) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double norm = n.norm();
  const double scale = (b - a).squaredNorm() + (c - a).squaredNorm();
  if (!(norm > 1e-9 * scale) || norm == 0.0) return false;
  n /= norm;
  if (n.z() < 0.0) n = -n;
  if (n.z() < cos_max_tilt) return false;
  out.n = n;
  out.d = -n.dot(a);
  return true;
}

std::size_t countInliers(const std::vector<Eigen::Vector3d>& pts, const Plane& plane, double threshold) {
  std::size_t count = 0;
  for (const auto& p : pts) count += std::abs(plane.signedDistance(p)) <= threshold;
  return count;
}

// Least-squares plane through the points within `threshold` of `plane`: the eigenvector of
// the smallest eigenvalue of their covariance, accumulated in one pass (the points are
// centred on the query, so the raw second moments lose nothing). Returns false (and
// leaves `plane`) when the inliers do not span a plane.
bool refine(const std::vector<Eigen::Vector3d>& pts, double threshold, Plane& plane) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double xx = 0.0, xy = 0.0, xz = 0.0, yy = 0.0, yz = 0.0, zz = 0.0;  // the symmetric p pᵀ's sum
  std::size_t count = 0;
  for (const auto& p : pts) {
    // Branch-free (inliers are unpredictable in grass): an outlier adds exact zeros.
    const double w = std::abs(plane.signedDistance(p)) <= threshold ? 1.0 : 0.0;
    const Eigen::Vector3d q = w * p;
    sum += q;
    xx += q.x() * p.x();
    xy += q.x() * p.y();
    xz += q.x() * p.z();
    yy += q.y() * p.y();
    yz += q.y() * p.z();
    zz += q.z() * p.z();
    count += w > 0.0;
  }
  Eigen::Matrix3d second;
  second << xx, xy, xz, xy, yy, yz, xz, yz, zz;
  if (count < 3) return false;
  const Eigen::Vector3d mean = sum / static_cast<double>(count);
  const Eigen::Matrix3d cov = second / static_cast<double>(count) - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d& ev = eig.eigenvalues();  // ascending
  if (!(ev(1) > 1e-12 * std::max(ev(2), 1e-300))) return false;  // colinear inliers
  Eigen::Vector3d n = eig.eigenvectors().col(0);
  if (n.z() < 0.0) n = -n;
  if (!(n.z() > 1e-6)) return false;  // vertical: has no height at (x, y)
  plane.n = n;
  plane.d = -n.dot(mean);
  return true;
}

// Iterations for an all-inlier sample with probability `confidence`, at least a few so
// that one lucky early candidate does not end the search.
std::size_t requiredIterations(double inlier_ratio, double confidence, std::size_t max_iterations) {
  constexpr std::size_t kMinIterations = 8;
  const double all_inlier = inlier_ratio * inlier_ratio * inlier_ratio;
  double n = static_cast<double>(max_iterations);
  if (all_inlier >= 1.0) n = 1.0;
  else if (all_inlier > 0.0) n = std::ceil(std::log(1.0 - confidence) / std::log(1.0 - all_inlier));
  return std::min(max_iterations, std::max(kMinIterations, static_cast<std::size_t>(std::min(n, 1e9))));
}

// The disc's points binned by xy cell of its bounding square. A surface seen from above
// has one height per (x, y), so RANSAC both draws its samples cell-first and scores
// candidates by the cells their inliers cover: a trunk, whose many points stack over few
// cells, then neither floods the samples nor outvotes the ground around it.
class Footprint {
 public:
  static constexpr int kMaxSide = 64;

  // Bins `pts`; the buffers keep their capacity from one build to the next.
  void build(const std::vector<Eigen::Vector3d>& pts, double radius, double cell_size) {
    const double cell = std::max(cell_size, 2.0 * radius / kMaxSide);
    side_ = std::clamp(static_cast<int>(std::ceil(2.0 * radius / cell)), 1, kMaxSide);
    xs_.clear();
    ys_.clear();
    zs_.clear();
    cell_of_.clear();
    occupied_.clear();
    cell_of_.reserve(pts.size());
    count_.assign(static_cast<std::size_t>(side_ * side_) + 1, 0);
    for (const auto& p : pts) {
      const int ix = std::clamp(static_cast<int>(std::floor((p.x() + radius) / cell)), 0, side_ - 1);
      const int iy = std::clamp(static_cast<int>(std::floor((p.y() + radius) / cell)), 0, side_ - 1);
      cell_of_.push_back(static_cast<std::uint16_t>(iy * side_ + ix));
      ++count_[cell_of_.back() + 1];
    }
    for (std::size_t c = 0; c + 1 < count_.size(); ++c) {
      if (count_[c + 1] > 0) occupied_.push_back({count_[c], count_[c + 1]});
      count_[c + 1] += count_[c];
    }
    members_.resize(pts.size());
    for (std::uint32_t i = 0; i < pts.size(); ++i) members_[count_[cell_of_[i]]++] = i;
    for (const std::uint32_t i : members_) {  // coordinates in cell order, for score()
      xs_.push_back(static_cast<float>(pts[i].x()));
      ys_.push_back(static_cast<float>(pts[i].y()));
      zs_.push_back(static_cast<float>(pts[i].z()));
    }
  }

  std::size_t occupiedCells() const { return occupied_.size(); }

  // A point drawn uniformly over the occupied cells, then within its cell.
  std::uint32_t sample(SplitMix64& rng) const {
    const Span& s = occupied_[rng.below(static_cast<std::uint32_t>(occupied_.size()))];
    return members_[s.begin + rng.below(s.size)];
  }

  // (footprint cells, inlier points) of the plane. Scored in float, branch-free: a
  // candidate only has to be ranked, the chosen one is refined in double. The points are
  // stored cell by cell, so a cell is covered when its span holds an inlier.
  std::pair<std::size_t, std::size_t> score(const Plane& plane, double threshold) {
    const float a = static_cast<float>(plane.n.x()), b = static_cast<float>(plane.n.y());
    const float c = static_cast<float>(plane.n.z()), d = static_cast<float>(plane.d);
    const float t = static_cast<float>(threshold);
    // Inliers counted as a running sum over the cell-ordered points; a cell is covered when
    // the sum grows across its span. Both loops are branch-free.
    prefix_.resize(xs_.size() + 1);
    std::uint32_t inliers = 0;
    prefix_[0] = 0;
    for (std::size_t k = 0; k < xs_.size(); ++k) {
      inliers += std::abs(a * xs_[k] + b * ys_[k] + c * zs_[k] + d) <= t;
      prefix_[k + 1] = inliers;
    }
    std::size_t cells = 0;
    for (const Span& s : occupied_) cells += prefix_[s.begin + s.size] > prefix_[s.begin];
    return {cells, inliers};
  }

 private:
  struct Span {
    std::uint32_t begin;
    std::uint32_t size;
  };
  int side_ = 1;
  std::vector<float> xs_, ys_, zs_;  // in cell order (members_'s)
  std::vector<std::uint16_t> cell_of_;
  std::vector<std::uint32_t> members_;  // point indices grouped by cell
  std::vector<Span> occupied_;
  std::vector<std::uint32_t> count_;   // build()'s counting sort
  std::vector<std::uint32_t> prefix_;  // score()'s running inlier count
};

// RANSAC: the candidate with the largest inlier footprint (ties: more inlier points).
// Iterations adapt to the footprint ratio, the probability that a cell-first sample is an
// inlier.
bool ransac(const std::vector<Eigen::Vector3d>& pts, const SurfPlaneOptions& o, std::uint64_t seed,
            Footprint& footprint, Plane& best) {
  SplitMix64 rng(seed);
  const double cos_max_tilt = std::cos(o.max_tilt);
  footprint.build(pts, o.radius, o.inlier_threshold);
  const double cells = static_cast<double>(footprint.occupiedCells());
  std::pair<std::size_t, std::size_t> best_score{0, 0};
  std::size_t needed = o.max_iterations;
  for (std::size_t it = 0; it < needed; ++it) {
    const std::uint32_t i = footprint.sample(rng), j = footprint.sample(rng), l = footprint.sample(rng);
    Plane candidate;
    if (i == j || j == l || i == l || !planeThrough(pts[i], pts[j], pts[l], cos_max_tilt, candidate)) continue;
    const auto score = footprint.score(candidate, o.inlier_threshold);
    if (score > best_score) {
      best_score = score;
      best = candidate;
      needed = std::min(needed, requiredIterations(static_cast<double>(score.first) / cells, o.confidence,
                                                   o.max_iterations));
    }
  }
  return best_score.second >= 3;
}

}  // namespace

struct SurfPlaneWorkspace::Buffers {
  std::vector<Eigen::Vector3f> cylinder;  // the map's points of the queried cylinder
  std::vector<Eigen::Vector3d> centred;   // the same, centred on the query, in double
  Footprint footprint;
};

SurfPlaneWorkspace::SurfPlaneWorkspace() : buffers_(std::make_unique<Buffers>()) {}
SurfPlaneWorkspace::~SurfPlaneWorkspace() = default;
SurfPlaneWorkspace::SurfPlaneWorkspace(SurfPlaneWorkspace&&) noexcept = default;
SurfPlaneWorkspace& SurfPlaneWorkspace::operator=(SurfPlaneWorkspace&&) noexcept = default;

void SurfPlaneOptions::validate() const {
  if (!(radius > 0.0) || !std::isfinite(radius)) invalid("radius", radius, "must be a finite length > 0 m");
  if (min_points < 3) invalid("min_points", static_cast<double>(min_points), "must be at least 3");
  if (!(inlier_threshold > 0.0) || !std::isfinite(inlier_threshold))
    invalid("inlier_threshold", inlier_threshold, "must be a finite distance > 0 m");
  if (!(max_tilt > 0.0 && max_tilt < M_PI / 2)) invalid("max_tilt", max_tilt, "must lie in (0, pi/2) rad");
  if (max_iterations < 1) invalid("max_iterations", static_cast<double>(max_iterations), "must be at least 1");
  if (!(confidence > 0.0 && confidence < 1.0)) invalid("confidence", confidence, "must lie in (0, 1)");
  if (!(kappa_roll >= 0.0) || !std::isfinite(kappa_roll)) invalid("kappa_roll", kappa_roll, "must be finite and >= 0");
  if (!(kappa_pitch >= 0.0) || !std::isfinite(kappa_pitch))
    invalid("kappa_pitch", kappa_pitch, "must be finite and >= 0");
  if (!(overhead_clearance > 0.0)) invalid("overhead_clearance", overhead_clearance, "must be > 0 m");
}

SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed) {
  SurfPlaneWorkspace workspace;
  return fitSurfPlane(points, x, y, options, seed, workspace);
}

SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed, SurfPlaneWorkspace& workspace) {
  SurfPlane result;
  result.points = points.size();
  result.center = {x, y, 0.0};
  if (points.size() < std::max<std::size_t>(options.min_points, 3)) return result;

  // Centre on (x, y, mean z) in double: the fit's conditioning then does not depend on
  // where the map's frame is.
  double z0 = 0.0;
  for (const auto& p : points) z0 += p.z();
  z0 /= static_cast<double>(points.size());
  const Eigen::Vector3d offset(x, y, z0);
  SurfPlaneWorkspace::Buffers& buffers = workspace.buffers();
  std::vector<Eigen::Vector3d>& pts = buffers.centred;
  pts.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pts[i] = points[i].cast<double>() - offset;

  Plane plane;
  if (!ransac(pts, options, seed, buffers.footprint, plane) || !refine(pts, options.inlier_threshold, plane) ||
      !refine(pts, options.inlier_threshold, plane)) {
    result.status = SurfPlaneStatus::kDegenerate;
    return result;
  }

  // Points higher than overhead_clearance above the plane (a canopy) are above the robot:
  // they are neither ground nor obstacle, and stay out of K and the variances.
  const double z_center = plane.heightAt(0.0, 0.0);
  double sum_dz2 = 0.0, sum_dn2 = 0.0;
  std::size_t k = 0;
  for (const auto& p : pts) {
    const double dz = p.z() - plane.heightAt(p.x(), p.y());
    if (dz > options.overhead_clearance) continue;
    const double dn = plane.n.dot(p - Eigen::Vector3d(0.0, 0.0, z_center));
    sum_dz2 += dz * dz;
    sum_dn2 += dn * dn;
    ++k;
  }
  result.points = k;
  result.overhead = pts.size() - k;
  if (k < std::max<std::size_t>(options.min_points, 3)) {
    result.status = SurfPlaneStatus::kTooFewPoints;
    return result;
  }
  const double k_minus_1 = static_cast<double>(k - 1);
  const RollPitch rp = rollPitchFromNormal(plane.n);
  result.status = SurfPlaneStatus::kOk;
  result.center = {x, y, z0 + z_center};
  result.normal = plane.n;
  result.roll = rp.roll;
  result.pitch = rp.pitch;
  result.var_z = sum_dz2 / k_minus_1;
  result.var_roll = options.kappa_roll * sum_dn2 / k_minus_1;
  result.var_pitch = options.kappa_pitch * sum_dn2 / k_minus_1;
  result.inliers = countInliers(pts, plane, options.inlier_threshold);
  return result;
}

SurfPlaneFitter::SurfPlaneFitter(const PointCloudMap& map, const SurfPlaneOptions& options)
    : map_(map), options_(options) {
  options_.validate();
}

SurfPlane SurfPlaneFitter::fit(double x, double y) const {
  SurfPlaneWorkspace workspace;
  return fit(x, y, workspace);
}

SurfPlane SurfPlaneFitter::fit(double x, double y, SurfPlaneWorkspace& workspace) const {
  std::vector<Eigen::Vector3f>& cylinder = workspace.buffers().cylinder;
  cylinder.clear();
  map_.cylinderQuery(x, y, options_.radius, cylinder);
  const Eigen::Vector3d& o = map_.origin();
  const std::uint64_t seed = mixSeed(mixSeed(options_.seed, bitsOf(x)), bitsOf(y));
  SurfPlane plane = fitSurfPlane(cylinder, x - o.x(), y - o.y(), options_, seed, workspace);
  plane.center += o;
  return plane;
}

}  // namespace pe_rrtstar
