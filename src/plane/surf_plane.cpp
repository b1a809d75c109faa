#include "pe_rrtstar/plane/surf_plane.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>
#include <cstring>
#include <iomanip>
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

// A plane's signed distance in float: enough to rank candidates, to count or bin the
// points and to select a refinement's band, all over points stored in float.
struct FloatPlane {
  explicit FloatPlane(const Plane& p)
      : a(static_cast<float>(p.n.x())), b(static_cast<float>(p.n.y())), c(static_cast<float>(p.n.z())),
        d(static_cast<float>(p.d)) {}
  float distance(float x, float y, float z) const { return a * x + b * y + c * z + d; }
  float a, b, c, d;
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

// Raw moments of a set of points in the fit's centred frame: their count, sum and Σ p pᵀ.
// About the query's centre they lose nothing to cancellation at a plane's scale.
struct Moments {
  double count = 0.0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
};

// The plane z = a x + b y + c through the moments' points with the least squared vertical
// residuals. Vertical, not orthogonal: vegetation returns scatter in depth, vertically, and
// an orthogonal (principal-component) fit of vertically scattered points on a slope comes
// out steeper than the slope (on the unit test's sloped layer 1.0° over the plane radius,
// against 0.2° for this fit). False (and `plane` left) when the points' xy positions are
// colinear.
bool planeFromMoments(const Moments& m, Plane& plane) {
  if (m.count < 3.0) return false;
  const Eigen::Vector3d mean = m.sum / m.count;
  const Eigen::Matrix3d cov = m.second / m.count - mean * mean.transpose();
  const Eigen::Matrix2d cov_xy = cov.topLeftCorner<2, 2>();
  if (!(cov_xy.determinant() > 1e-12 * cov_xy.trace() * cov_xy.trace())) return false;
  const Eigen::Vector2d slope = cov_xy.ldlt().solve(cov.topRightCorner<2, 1>());  // (a, b)
  const Eigen::Vector3d n = Eigen::Vector3d(-slope.x(), -slope.y(), 1.0).normalized();
  if (!(n.z() > 1e-6)) return false;  // nearly vertical: no usable height at (x, y)
  plane.n = n;
  plane.d = -n.dot(mean);
  return true;
}

// Points as float columns in the fit's centred frame: each refinement is a pass over a few
// hundred (the fit's disc) to a few thousand (the tilt's) of them, and Eigen's reductions
// over float columns are vectorised.
struct Columns {
  Eigen::ArrayXf x, y, z;
  // Columns of n points, the k-th being point(k) (an Eigen::Vector3f).
  template <class Point>
  void fill(Eigen::Index n, const Point& point) {
    x.resize(n);
    y.resize(n);
    z.resize(n);
    for (Eigen::Index k = 0; k < n; ++k) {
      const Eigen::Vector3f p = point(k);
      x(k) = p.x();
      y(k) = p.y();
      z(k) = p.z();
    }
  }
  void assign(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& offset) {
    fill(static_cast<Eigen::Index>(points.size()), [&](Eigen::Index k) -> Eigen::Vector3f {
      return (points[static_cast<std::size_t>(k)].cast<double>() - offset).cast<float>();
    });
  }
};

// Least-squares plane through the points within `threshold` of `plane`, accumulated in one
// pass, kLanes points at a time in Eigen's (vectorised) packets and summed lane by lane in
// float; the moments are solved in double. The points lie within a metre of the centre, so
// the sums' float rounding (about 1e-7 relative) stays far below the plane's noise (about
// 1e-2 rad of tilt, 1e-3 m of height). Returns false (and leaves `plane`) when the inliers
// do not span a plane.
bool refine(const Columns& c, double threshold, Plane& plane) {
  constexpr Eigen::Index kLanes = 4;
  constexpr float kStep = 0x1p100f;
  using Block = Eigen::Array<float, kLanes, 1>;
  const FloatPlane f(plane);
  const float t = static_cast<float>(threshold);
  // count, Σx, Σy, Σz, Σxx, Σxy, Σxz, Σyy, Σyz, Σzz, lane by lane
  std::array<Block, 10> lanes;
  for (Block& l : lanes) l.setZero();
  const auto add = [&](const Block& x, const Block& y, const Block& z) {
    // 1 within the band, else 0, in packets: (t − |d|) scaled past 1 (any float difference at
    // a band's scale is > 2⁻¹⁰⁰) and clamped; a point exactly on the edge counts as out.
    // Eigen would cast a comparison's bools one by one.
    const Block w = ((t - (f.a * x + f.b * y + f.c * z + f.d).abs()) * kStep).min(1.0f).max(0.0f);
    const Block wx = w * x, wy = w * y, wz = w * z;
    lanes[0] += w;
    lanes[1] += wx;
    lanes[2] += wy;
    lanes[3] += wz;
    lanes[4] += wx * x;
    lanes[5] += wx * y;
    lanes[6] += wx * z;
    lanes[7] += wy * y;
    lanes[8] += wy * z;
    lanes[9] += wz * z;
  };
  const Eigen::Index size = c.x.size(), full = size - size % kLanes;
  for (Eigen::Index k = 0; k < full; k += kLanes)
    add(c.x.segment<kLanes>(k), c.y.segment<kLanes>(k), c.z.segment<kLanes>(k));
  if (full < size) {  // the last points, in blocks padded with a far point (weight 0)
    Block x = Block::Zero(), y = Block::Zero(), z = Block::Constant(1e30f);
    x.head(size - full) = c.x.tail(size - full);
    y.head(size - full) = c.y.tail(size - full);
    z.head(size - full) = c.z.tail(size - full);
    add(x, y, z);
  }
  double s[10];
  for (std::size_t i = 0; i < lanes.size(); ++i) s[i] = lanes[i].cast<double>().sum();
  Moments m;
  m.count = s[0];
  m.sum = Eigen::Vector3d(s[1], s[2], s[3]);
  m.second << s[4], s[5], s[6], s[5], s[7], s[8], s[6], s[8], s[9];
  return planeFromMoments(m, plane);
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

// A cell of a disc's bounding square clipped to the disc: its area (m²) and first and
// second moments (m³, m⁴) about the disc's centre.
struct ClippedCell {
  double area = 0.0;
  Eigen::Vector2d first = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  ClippedCell& operator+=(const ClippedCell& c) {
    area += c.area;
    first += c.first;
    second += c.second;
    return *this;
  }
};

// The grid of side × side cells over a disc's bounding square (at least cell_size, at most
// kMaxSide cells across), each clipped to the disc by 8 × 8 midpoint sampling. The clipping
// depends on the radius and cell size only, so it is kept until they change.
class DiscCells {
 public:
  static constexpr int kMaxSide = 64;

  void prepare(double radius, double cell_size) {
    const double cell = std::max(cell_size, 2.0 * radius / kMaxSide);
    if (radius == radius_ && cell == cell_) return;
    radius_ = radius;
    cell_ = cell;
    inverse_cell_ = 1.0 / cell;
    side_ = std::clamp(static_cast<int>(std::ceil(2.0 * radius / cell)), 1, kMaxSide);
    clipped_.clear();  // filled on the first clipped()
  }
  int side() const { return side_; }
  // Cell index of a point at (dx, dy) from the centre, clamped to the grid. Truncation,
  // not floor: the two differ only below 0, where the clamp takes both to cell 0.
  int indexOf(double dx, double dy) const {
    const int ix = std::clamp(static_cast<int>((dx + radius_) * inverse_cell_), 0, side_ - 1);
    const int iy = std::clamp(static_cast<int>((dy + radius_) * inverse_cell_), 0, side_ - 1);
    return iy * side_ + ix;
  }
  const ClippedCell& clipped(std::size_t index) {
    if (clipped_.empty()) clip();
    return clipped_[index];
  }

 private:
  void clip() {
    constexpr int kSamples = 8;
    const double step = cell_ / kSamples, weight = step * step;
    clipped_.assign(static_cast<std::size_t>(side_) * static_cast<std::size_t>(side_), ClippedCell{});
    for (int iy = 0; iy < side_; ++iy) {
      for (int ix = 0; ix < side_; ++ix) {
        ClippedCell& out = clipped_[static_cast<std::size_t>(iy * side_ + ix)];
        for (int sy = 0; sy < kSamples; ++sy) {
          for (int sx = 0; sx < kSamples; ++sx) {
            const Eigen::Vector2d p(-radius_ + ix * cell_ + (sx + 0.5) * step,
                                    -radius_ + iy * cell_ + (sy + 0.5) * step);
            if (p.squaredNorm() > radius_ * radius_) continue;
            out.area += weight;
            out.first += weight * p;
            out.second += weight * p * p.transpose();
          }
        }
      }
    }
  }

  int side_ = 1;
  double cell_ = -1.0, inverse_cell_ = -1.0, radius_ = -1.0;
  std::vector<ClippedCell> clipped_;  // by cell index; empty until first needed
};

// ∇K of SurfPlane::density_gradient from `points` points with first moment `first` about
// the centre (m), and `covered`, the sum of the clipped cells that hold them: a density
// ρ0 + g·p (points/m²) gives first − points·mean = spread·g, and ∇K = πr²g. Zero when the
// covered part has no spread.
Eigen::Vector2d gradientFromMoments(double points, const Eigen::Vector2d& first, const ClippedCell& covered,
                                    double radius) {
  if (!(covered.area > 0.0)) return Eigen::Vector2d::Zero();
  const Eigen::Vector2d mean = covered.first / covered.area;
  const Eigen::Matrix2d spread = covered.second - covered.area * mean * mean.transpose();  // m⁴
  if (!(spread.determinant() > 1e-12 * spread.trace() * spread.trace())) return Eigen::Vector2d::Zero();
  return kPi * radius * radius * spread.ldlt().solve(first - points * mean);
}

// One cell of the ∇K grid: its points' count and first moment about the disc's centre
// (m), and whether a point in it stands more than rigid_height above the plane.
struct GradientCell {
  float count = 0.0f, x = 0.0f, y = 0.0f;
  bool rigid = false;
};

// The disc's points binned by xy cell of its bounding square. A surface seen from above
// has one height per (x, y), so RANSAC both draws its samples cell-first and scores
// candidates by the cells their inliers cover: a trunk, whose many points stack over few
// cells, then neither floods the samples nor outvotes the ground around it.
class Footprint {
 public:
  // Bins `pts`; the buffers keep their capacity from one build to the next.
  void build(const std::vector<Eigen::Vector3d>& pts, double radius, double cell_size) {
    grid_.prepare(radius, cell_size);
    side_ = grid_.side();
    cell_of_.clear();
    occupied_.clear();
    largest_span_ = 0;
    cell_of_.reserve(pts.size());
    count_.assign(static_cast<std::size_t>(side_ * side_) + 1, 0);
    for (const auto& p : pts) {
      cell_of_.push_back(static_cast<std::uint16_t>(grid_.indexOf(p.x(), p.y())));
      ++count_[cell_of_.back() + 1];
    }
    for (std::size_t c = 0; c + 1 < count_.size(); ++c) {
      if (count_[c + 1] > 0) occupied_.push_back({count_[c], count_[c + 1], static_cast<std::uint32_t>(c)});
      largest_span_ = std::max(largest_span_, count_[c + 1]);
      count_[c + 1] += count_[c];
    }
    members_.resize(pts.size());
    for (std::uint32_t i = 0; i < pts.size(); ++i) members_[count_[cell_of_[i]]++] = i;
    // The coordinates in cell order.
    points_.fill(static_cast<Eigen::Index>(pts.size()), [&](Eigen::Index k) -> Eigen::Vector3f {
      return pts[members_[static_cast<std::size_t>(k)]].cast<float>();
    });
  }

  std::size_t occupiedCells() const { return occupied_.size(); }

  // The points in cell order, centred as `pts` was, in float.
  const Columns& points() const { return points_; }

  // Signed distance to `f` of the k-th point in cell order.
  float distanceOf(const FloatPlane& f, Eigen::Index k) const {
    return f.distance(points_.x(k), points_.y(k), points_.z(k));
  }

  // A point drawn uniformly over the occupied cells, then within its cell.
  std::uint32_t sample(SplitMix64& rng) const {
    const Span& s = occupied_[rng.below(static_cast<std::uint32_t>(occupied_.size()))];
    return members_[s.begin + rng.below(s.size)];
  }

  // The median over the occupied cells of each cell's median distance to `plane`, leaving
  // out points more than `overhead` above it. A cell is one (x, y) of the surface: a trunk's
  // column of returns, or a canopy return over grass, moves its own cell's median only.
  double medianCellDistance(const Plane& plane, double overhead) {
    const FloatPlane f(plane);
    // Height above the plane along the vertical = signed distance / n.z (n.z > 0).
    const float above = static_cast<float>(overhead * plane.n.z());
    cell_medians_.resize(occupied_.size());
    cell_distances_.resize(largest_span_);
    std::size_t cells = 0;
    for (const Span& s : occupied_) {
      std::size_t n = 0;
      for (std::uint32_t k = s.begin; k < s.begin + s.size; ++k) {
        const float distance = distanceOf(f, k);
        if (distance <= above) cell_distances_[n++] = std::abs(distance);
      }
      if (n > 0) cell_medians_[cells++] = median(cell_distances_.data(), n);
    }
    return cells > 0 ? median(cell_medians_.data(), cells) : 0.0;
  }

  // (footprint cells, inlier points) of the plane. Scored in float, branch-free: a
  // candidate only has to be ranked, the chosen one is refined in double. The points are
  // stored cell by cell, so a cell is covered when its span holds an inlier.
  std::pair<std::size_t, std::size_t> score(const Plane& plane, double threshold) {
    const FloatPlane f(plane);
    const float t = static_cast<float>(threshold);
    // Inliers counted as a running sum over the cell-ordered points; a cell is covered when
    // the sum grows across its span. Both loops are branch-free.
    const Eigen::Index n = points_.x.size();
    prefix_.resize(static_cast<std::size_t>(n) + 1);
    std::uint32_t inliers = 0;
    prefix_[0] = 0;
    for (Eigen::Index k = 0; k < n; ++k) {
      inliers += std::abs(distanceOf(f, k)) <= t;
      prefix_[static_cast<std::size_t>(k) + 1] = inliers;
    }
    std::size_t cells = 0;
    for (const Span& s : occupied_) cells += prefix_[s.begin + s.size] > prefix_[s.begin];
    return {cells, inliers};
  }

 private:
  struct Span {
    std::uint32_t begin;
    std::uint32_t size;
    std::uint32_t cell;  // iy * side_ + ix
  };
  DiscCells grid_;  // of the last build()
  int side_ = 1;    // grid_.side()
  Columns points_;  // in cell order (members_'s)
  std::vector<std::uint16_t> cell_of_;
  std::vector<std::uint32_t> members_;  // point indices grouped by cell
  std::vector<Span> occupied_;
  std::uint32_t largest_span_ = 0;  // points in the fullest cell
  std::vector<std::uint32_t> count_;   // build()'s counting sort
  std::vector<std::uint32_t> prefix_;  // score()'s running inlier count
  std::vector<float> cell_distances_, cell_medians_;  // medianCellDistance()'s

  static float median(float* v, std::size_t n) {  // the upper median of v[0, n), reordered
    // Most cells hold one to three returns: those without a selection.
    if (n == 1) return v[0];
    if (n == 2) return std::max(v[0], v[1]);
    if (n == 3) return std::max(std::min(v[0], v[1]), std::min(std::max(v[0], v[1]), v[2]));
    std::nth_element(v, v + n / 2, v + n);
    return v[n / 2];
  }
};

// The band of the final least-squares fit: refine_sigmas robust standard deviations
// (1.4826 × the median over footprint cells of their median distance to `plane`), within
// [inlier_threshold, 4 inlier_threshold]. Vegetation returns scatter over a few
// centimetres; a band of one map cell keeps a thin, arbitrarily tilted slice of them, a
// band that follows their spread keeps the whole layer. The cap keeps a bush or a stone
// that fills half the disc out of the fit.
double refineBand(const Plane& plane, const SurfPlaneOptions& o, Footprint& footprint) {
  const double sigma = 1.4826 * footprint.medianCellDistance(plane, o.overhead_clearance);
  return std::clamp(o.refine_sigmas * sigma, o.inlier_threshold, 4.0 * o.inlier_threshold);
}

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
  std::vector<Eigen::Vector3f> wide;       // the map's points of the wider tilt disc
  Columns disc;                            // the tilt disc's points, centred, as columns
  DiscCells gradient_cells;                // the tilt disc's grid for ∇K (own clip cache)
  std::vector<GradientCell> gradient_sums;  // by cell of gradient_cells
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
  if (!(max_tilt > 0.0 && max_tilt < kPi / 2)) invalid("max_tilt", max_tilt, "must lie in (0, pi/2) rad");
  if (max_iterations < 1) invalid("max_iterations", static_cast<double>(max_iterations), "must be at least 1");
  if (!(confidence > 0.0 && confidence < 1.0)) invalid("confidence", confidence, "must lie in (0, 1)");
  if (!(kappa_roll >= 0.0) || !std::isfinite(kappa_roll)) invalid("kappa_roll", kappa_roll, "must be finite and >= 0");
  if (!(kappa_pitch >= 0.0) || !std::isfinite(kappa_pitch))
    invalid("kappa_pitch", kappa_pitch, "must be finite and >= 0");
  if (!(overhead_clearance > 0.0)) invalid("overhead_clearance", overhead_clearance, "must be > 0 m");
  if (!(refine_sigmas >= 0.0) || !std::isfinite(refine_sigmas))
    invalid("refine_sigmas", refine_sigmas, "must be finite and >= 0");
  if (!(tilt_radius_factor >= 1.0) || !std::isfinite(tilt_radius_factor))
    invalid("tilt_radius_factor", tilt_radius_factor, "must be finite and >= 1");
  if (!(min_tilt_radius >= 0.0) || !std::isfinite(min_tilt_radius))
    invalid("min_tilt_radius", min_tilt_radius, "must be finite and >= 0 m (0: none)");
  if (!(rigid_height > 0.0)) invalid("rigid_height", rigid_height, "must be > 0 m (infinity: off)");
  if (!(floor_window >= 0.0) || !std::isfinite(floor_window))
    invalid("floor_window", floor_window, "must be finite and >= 0 m (0: off)");
}

SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed) {
  SurfPlaneWorkspace workspace;
  return fitSurfPlane(points, x, y, options, seed, workspace);
}

namespace {

// Tilts `plane` (centred frame) to the least-squares plane of `disc`'s points within `band`
// of it, refitted until the normal moves less than 1e-4 rad, at most four times: each
// pass's band follows the last pass's plane, and the change shrinks geometrically (hillside
// far roll RMSE at tilt_radius_factor 2 after 1, 2, 3, 6 passes: 2.45, 2.10, 2.01, 1.98°;
// 3.3 passes on average). The height at the centre stays the fit's own: a plane's tilt
// noise falls about as (disc radius)⁻², while the height of a wider disc would take in the
// ground's curvature. Kept only if no steeper than max_tilt (a trunk's base in the band).
void tiltOver(const Columns& disc, double band, const SurfPlaneOptions& options, Plane& plane) {
  constexpr int kMaxPasses = 4;
  constexpr double kSettled = 1e-4;  // rad
  Plane wide = plane;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    const Eigen::Vector3d before = wide.n;
    if (!refine(disc, band, wide)) return;
    if ((wide.n - before).norm() < kSettled) break;
  }
  if (wide.n.z() < std::cos(options.max_tilt)) return;
  const double z_center = plane.heightAt(0.0, 0.0);
  plane.n = wide.n;
  plane.d = -wide.n.z() * z_center;
}

// ∇K of SurfPlane::density_gradient over `disc`'s points (radius `radius` about the fit's
// centre, centred frame) for the plane of upward normal `n` and centre height `z_center`,
// scaled to the fit's disc of options.radius: for a linear density the gradient of the
// count grows with the disc's area. The points' first moment about the mean of the covered
// part of the disc, Σ_k p_k − K x̄, divided by that part's second moment about its mean;
// the covered part is the disc clipped to the inlier_threshold-sized cells that hold points
// not more than overhead_clearance above the plane and none more than rigid_height above
// it (a rigid column is left out, points and area). On a fully covered disc this is
// 4 Σ_k p_k / r², exact for a linear density; a disc that reaches past the map's edge or
// into a hole reads no gradient from its missing side. Cells empty by chance (a cell of the
// fit is offset from the map's) count as holes, which makes it noisier and, where points are
// sparse, lower. Not spread to empty neighbours: spreading coverage one cell past the map's
// edge moves the covered mean by a third of a cell, which the tilt trend turned into 26° RMS
// there (measured).
Eigen::Vector2d densityGradientOver(const Columns& disc, double radius, const Eigen::Vector3d& n, double z_center,
                                    const SurfPlaneOptions& options, SurfPlaneWorkspace::Buffers& buffers) {
  DiscCells& cells = buffers.gradient_cells;
  cells.prepare(radius, options.inlier_threshold);
  std::vector<GradientCell>& sums = buffers.gradient_sums;
  sums.assign(static_cast<std::size_t>(cells.side()) * static_cast<std::size_t>(cells.side()), GradientCell{});
  // In float, as the columns are: the sums are of a few thousand points within a metre.
  // n·p − n_z z_center is a point's height above the plane times n_z.
  const float nx = static_cast<float>(n.x()), ny = static_cast<float>(n.y()), nz = static_cast<float>(n.z());
  const float above = static_cast<float>(n.z() * (options.overhead_clearance + z_center));
  const float rigid = static_cast<float>(n.z() * (options.rigid_height + z_center));
  for (Eigen::Index k = 0; k < disc.x.size(); ++k) {
    const float x = disc.x(k), y = disc.y(k), h = nx * x + ny * y + nz * disc.z(k);
    if (!(h <= above)) continue;
    GradientCell& cell = sums[static_cast<std::size_t>(cells.indexOf(x, y))];
    cell.count += 1.0f;
    cell.x += x;
    cell.y += y;
    cell.rigid = cell.rigid || h > rigid;
  }
  // A rigid column is a hole in the layer: its points and its area are both left out, so
  // the density of the rest is measured as if it were not there.
  float count = 0.0f, first_x = 0.0f, first_y = 0.0f;
  ClippedCell covered;
  for (std::size_t c = 0; c < sums.size(); ++c) {
    const GradientCell& cell = sums[c];
    if (cell.count == 0.0f || cell.rigid) continue;
    count += cell.count;
    first_x += cell.x;
    first_y += cell.y;
    covered += cells.clipped(c);
  }
  const double shrink = (options.radius * options.radius) / (radius * radius);
  return shrink * gradientFromMoments(count, Eigen::Vector2d(first_x, first_y), covered, radius);
}

// RANSAC and the least-squares refinements of the fit over `pts` (centred frame). False
// when the points do not span a plane; `band` receives the last refinement's band.
bool fitCentred(const std::vector<Eigen::Vector3d>& pts, const SurfPlaneOptions& options, std::uint64_t seed,
                Footprint& footprint, Plane& plane, double& band) {
  band = options.inlier_threshold;
  if (!ransac(pts, options, seed, footprint, plane)) return false;
  const Columns& points = footprint.points();
  if (!refine(points, band, plane) || !refine(points, band, plane)) return false;
  if (options.refine_sigmas > 0.0) {
    band = refineBand(plane, options, footprint);
    Plane wide = plane;
    // A trunk's base in the band can pull the wider fit up its side: keep it only as steep
    // as RANSAC's candidates may be.
    if (band > options.inlier_threshold && refine(points, band, wide) && wide.n.z() >= std::cos(options.max_tilt))
      plane = wide;
  }
  return true;
}

// The Surf-Plane of `points` around (x, y), its tilt set over `disc_points` (those within
// `disc` >= options.radius, which include `points`) when that disc is wider, and its ∇K
// measured over them if `measure_gradient`.
SurfPlane fitPlane(const std::vector<Eigen::Vector3f>& points, const std::vector<Eigen::Vector3f>& disc_points,
                   double disc, bool measure_gradient, double x, double y, const SurfPlaneOptions& options,
                   std::uint64_t seed, SurfPlaneWorkspace::Buffers& buffers) {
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
  std::vector<Eigen::Vector3d>& pts = buffers.centred;
  pts.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) pts[i] = points[i].cast<double>() - offset;

  Plane plane;
  double band = 0.0;
  if (!fitCentred(pts, options, seed, buffers.footprint, plane, band)) {
    result.status = SurfPlaneStatus::kDegenerate;
    return result;
  }
  Columns& columns = buffers.disc;
  columns.assign(disc_points, offset);
  if (disc > options.radius) tiltOver(columns, band, options, plane);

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
  if (measure_gradient)
    result.density_gradient = densityGradientOver(columns, disc, plane.n, z_center, options, buffers);
  return result;
}

}  // namespace

SurfPlane fitSurfPlane(const std::vector<Eigen::Vector3f>& points, double x, double y,
                       const SurfPlaneOptions& options, std::uint64_t seed, SurfPlaneWorkspace& workspace) {
  return fitPlane(points, points, options.radius, options.measure_density_gradient, x, y, options, seed,
                  workspace.buffers());
}

std::string sparseMapProblem(const PointCloudMap& map, const SurfPlaneOptions& options) {
  const double typical = map.typicalPointsWithin(options.radius);
  const double needed = static_cast<double>(options.min_points);
  if (typical >= needed) return "";
  const double density = typical / (kPi * options.radius * options.radius);  // points/m²
  std::ostringstream os;
  os << std::fixed << std::setprecision(1) << "its median density is " << density
     << " points/m² (over its occupied index cells): a Surf-Plane radius of " << std::setprecision(2)
     << options.radius << " m typically holds " << std::setprecision(1) << typical << " of them, fewer than min_points = "
     << options.min_points << ", so most places will have no surface";
  if (density > 0.0)
    os << "; a radius of " << std::setprecision(2) << std::ceil(100.0 * std::sqrt(needed / (kPi * density))) / 100.0
       << " m or more typically holds " << options.min_points;
  return os.str();
}

SurfPlaneFitter::SurfPlaneFitter(const PointCloudMap& map, const SurfPlaneOptions& options)
    : map_(map), options_(options) {
  options_.validate();
  if (options_.floor_window > 0.0 && std::isfinite(options_.overhead_clearance))
    floor_.emplace(map_.local(), options_.floor_window);
}

SurfPlane SurfPlaneFitter::fit(double x, double y) const {
  SurfPlaneWorkspace workspace;
  return fit(x, y, workspace);
}

namespace {

// Appends the points of [begin, end) that `keep` accepts to `out`, in order. Each point is
// written and the end advanced by the verdict, without a branch: at a disc's rim, which
// points fall inside is unpredictable.
template <class Keep>
void appendIf(const Eigen::Vector3f* begin, const Eigen::Vector3f* end, const Keep& keep,
              std::vector<Eigen::Vector3f>& out) {
  std::size_t kept = out.size();
  out.resize(kept + static_cast<std::size_t>(end - begin));
  for (const Eigen::Vector3f* p = begin; p != end; ++p) {
    out[kept] = *p;
    kept += keep(*p) ? 1 : 0;
  }
  out.resize(kept);
}

}  // namespace

SurfPlane SurfPlaneFitter::fit(double x, double y, SurfPlaneWorkspace& workspace) const {
  return fitWithin(x, y, options_.tiltRadius(), options_.measure_density_gradient, workspace);
}

SurfPlane SurfPlaneFitter::fitHeight(double x, double y, SurfPlaneWorkspace& workspace) const {
  return fitWithin(x, y, options_.radius, false, workspace);
}

SurfPlane SurfPlaneFitter::fitWithin(double x, double y, double disc, bool measure_gradient,
                                     SurfPlaneWorkspace& workspace) const {
  SurfPlaneWorkspace::Buffers& buffers = workspace.buffers();
  std::vector<Eigen::Vector3f>& cylinder = buffers.cylinder;
  cylinder.clear();
  const Eigen::Vector3d& o = map_.origin();
  const std::uint64_t seed = mixSeed(mixSeed(options_.seed, bitsOf(x)), bitsOf(y));
  const float lx = static_cast<float>(x - o.x()), ly = static_cast<float>(y - o.y());
  // Points this high above the lowest return nearby are overhead (infinite: keep all).
  const float ceiling =
      floor_ ? floor_->lowestNear(lx, ly) + static_cast<float>(options_.overhead_clearance)
             : std::numeric_limits<float>::infinity();
  // The tilt's disc (PointCloudMap::cylinderQuery's points, in the map's frame) without the
  // overhead points, and with a wider disc the plane radius's points of it as the cylinder.
  const bool wider = disc > options_.radius;
  std::vector<Eigen::Vector3f>& around = wider ? buffers.wide : cylinder;
  around.clear();
  const float disc_f = static_cast<float>(disc), disc2 = disc_f * disc_f;
  const auto within = [lx, ly](const Eigen::Vector3f& p, float r2) {
    const float dx = p.x() - lx, dy = p.y() - ly;
    return dx * dx + dy * dy <= r2;
  };
  map_.local().forEachRowSpan(lx, ly, disc_f, [&](const Eigen::Vector3f* begin, const Eigen::Vector3f* end) {
    appendIf(begin, end, [&](const Eigen::Vector3f& p) { return within(p, disc2) & (p.z() <= ceiling); }, around);
  });
  if (wider) {
    const float r2 = static_cast<float>(options_.radius * options_.radius);
    appendIf(around.data(), around.data() + around.size(), [&](const Eigen::Vector3f& p) { return within(p, r2); },
             cylinder);
  }
  SurfPlane plane = fitPlane(cylinder, around, disc, measure_gradient, x - o.x(), y - o.y(), options_, seed, buffers);
  plane.center += o;
  return plane;
}

}  // namespace pe_rrtstar
