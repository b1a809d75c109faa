#include "pe_rrtstar/estimation/splane_estimator.h"

#include "estimate_cache.h"
#include "workspace_pool.h"
#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/lowest.h"
#include "pe_rrtstar/estimation/fusion.h"
#include "pe_rrtstar/plane/height_plane.h"
#include "pe_rrtstar/plane/orientation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace pe_rrtstar {
namespace {

PlaneEstimate planeOf(const SurfPlane& s) { return {s.z(), s.roll, s.pitch, s.var_z, s.var_roll, s.var_pitch}; }

// Variance of the map's heights, from at most ~100k evenly strided points.
double heightVariance(const PointCloudMap& map) {
  const auto& pts = map.local().points();
  if (pts.size() < 2) return 0.0;
  const std::size_t stride = std::max<std::size_t>(1, pts.size() / 100000);
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < pts.size(); i += stride, ++n) {
    sum += pts[i].z();
    sum2 += static_cast<double>(pts[i].z()) * pts[i].z();
  }
  const double mean = sum / static_cast<double>(n);
  return std::max(0.0, sum2 / static_cast<double>(n) - mean * mean);
}

}  // namespace

SPlaneEstimator::SPlaneEstimator(std::shared_ptr<const PointCloudMap> map, const std::vector<Pose>& trajectory,
                                 const EstimatorParameters& parameters)
    : map_(std::move(map)), params_(parameters), workspaces_(std::make_unique<WorkspacePool<SurfPlaneWorkspace>>()) {
  params_.validate();
  params_.surf.min_tilt_radius = params_.minTiltRadius();  // every reader of the tilt disc sees it
  if (!map_ && params_.mode != EstimatorMode::kPro)
    throw InputError(std::string("estimator: mode '") + estimatorModeName(params_.mode) + "' needs a map");
  if (trajectory.empty()) throw InputError("estimator: the trajectory has no pose");
  if (map_) {
    SurfPlaneOptions surf = params_.surf;
    surf.measure_density_gradient = params_.mode == EstimatorMode::kPe && params_.tilt_trend;  // its only reader
    fitter_.emplace(*map_, surf);
  }
  pro_.emplace(trajectory, params_.base_height, params_.training, params_.gp);
  if (map_) map_height_variance_ = heightVariance(*map_);
  if (params_.mode == EstimatorMode::kPe) fitDepth();
  if (params_.cache_capacity > 0) cache_ = std::make_unique<EstimateCache>(params_.cache_capacity);
}

SPlaneEstimator::~SPlaneEstimator() = default;

// H_i = z_Surf,i − z_Pro,i at every training contact that has a Surf-Plane, with
// σ²_H,i = σ²_Pro,z,i + σ²_Surf,z,i and, with depth_trend, the Surf-Plane's K_i; with
// tilt_trend, the Surf-Plane's ∇K_i and its tilt against the pose's ground plane; and, with
// calibrate_angles, how much the Surf-Plane's angle variances understate its error against
// the Pro-Plane there.
void SPlaneEstimator::fitDepth() {
  const Eigen::MatrixXd xy = pro_->trainingInputs();
  const Eigen::MatrixXd y = pro_->trainingOutputs();
  Eigen::MatrixXd inputs(xy.rows(), 2);
  Eigen::VectorXd depth(xy.rows()), noise(xy.rows()), points(xy.rows());
  std::vector<SurfPlane> surfs;
  std::vector<PlaneEstimate> pros;
  std::vector<Eigen::Vector2d> density_gradients, tilts;
  Eigen::Index n = 0;
  SurfPlaneWorkspace workspace;
  for (Eigen::Index i = 0; i < xy.rows(); ++i) {
    const SurfPlane surf = fitter_->fit(xy(i, 0), xy(i, 1), workspace);
    if (!surf.valid()) continue;
    inputs.row(n) = xy.row(i);
    depth(n) = surf.z() - y(i, 0);
    noise(n) = params_.pose_variance_z + surf.var_z;
    points(n) = static_cast<double>(surf.points);
    ++n;
    if (params_.tilt_trend) {
      density_gradients.push_back(surf.density_gradient);
      tilts.push_back(gradientFromNormal(surf.normal) - gradientFromNormal(normalFromRollPitch({y(i, 1), y(i, 2)})));
    }
    if (!params_.calibrate_angles) continue;  // the Pro-Plane predictions serve only that
    surfs.push_back(surf);
    pros.push_back(pro_->predict(xy(i, 0), xy(i, 1)));
  }
  const AngleVarianceScale angle_scale = params_.calibrate_angles ? measureAngleVarianceScale(surfs, pros)
                                                                  : AngleVarianceScale{};
  TiltTrend tilt;
  if (params_.tilt_trend) {
    tilt = fitTiltTrend(density_gradients, tilts);
    tilt.radius = params_.surf.tiltRadius();  // the bound's: the disc the tilt is fitted over
  }
  std::optional<GpHyperparameters> previous;  // copied: emplace() destroys the old model
  if (depth_ && depth_->trained()) previous = depth_->fit().model.hyperparameters();
  depth_.emplace(inputs.topRows(n), depth.head(n), noise.head(n), params_.gp, previous ? &*previous : nullptr,
                 angle_scale, params_.depth_trend ? Eigen::VectorXd(points.head(n)) : Eigen::VectorXd(), tilt);
}

void SPlaneEstimator::updateTrajectory(const std::vector<Pose>& poses) {
  if (pro_->update(poses) && params_.mode == EstimatorMode::kPe) fitDepth();
  if (cache_) cache_->clear();
}

TerrainEstimate SPlaneEstimator::estimate(double x, double y) const {
  if (!cache_) return compute(x, y);
  const ExactKey<2> key = EstimateCache::keyOf(x, y);
  TerrainEstimate e;
  if (cache_->find(key, e)) return e;
  e = compute(x, y);
  cache_->insert(key, e);
  return e;
}

TerrainEstimate SPlaneEstimator::compute(double x, double y) const {
  if (!std::isfinite(x) || !std::isfinite(y)) {
    TerrainEstimate e;
    e.x = x;
    e.y = y;
    return e;
  }
  switch (params_.mode) {
    case EstimatorMode::kPe: return computePe(x, y);
    case EstimatorMode::kPf: return computePf(x, y);
    case EstimatorMode::kPro: return computePro(x, y);
  }
  return {};
}

TerrainEstimate SPlaneEstimator::computePe(double x, double y) const {
  TerrainEstimate e;
  e.x = x;
  e.y = y;
  e.pro = proWithMapPrior(x, y);
  e.surf = fitter_->fit(x, y, *workspaces_->lease());
  if (!e.surf.valid()) return e;  // no map here: nothing to stand on that we know of
  e.has_surface = true;
  e.ep = depth_->epPlane(e.surf);
  // Where the two planes' tilts disagree, one of them is wrong: the support heights around
  // arbitrate, and over a smooth layer the measured tilt outweighs the GP's extrapolation.
  if (anglesDisagree(e.ep, e.pro, params_.angle_gate)) {
    if (params_.ring_tilt) e.tilt_from_ring = tiltFromRing(e);
    fuseAndEvaluate(e, smoothTop(e.surf));
    return e;
  }
  fuseAndEvaluate(e, false);
  // An obstacle is refused whatever its tilt: only other estimates have a steep tilt re-read.
  if (params_.ring_tilt && !e.obstacle && ringTiltApplies(e) && tiltFromRing(e)) {
    e.tilt_from_ring = true;
    fuseAndEvaluate(e, false);
  }
  return e;
}

bool SPlaneEstimator::smoothTop(const SurfPlane& surf) const {
  const double roughness = params_.ring_tilt_roughness;
  return surf.var_z < roughness * roughness;
}

// With `gate_angles`, the Pro-Plane's angles are gated by the EP-Plane's (withAnglesGated);
// e.pro keeps the GP's own.
void SPlaneEstimator::fuseAndEvaluate(TerrainEstimate& e, bool gate_angles) const {
  FusionWeights w;
  e.angles_gated = gate_angles && anglesDisagree(e.pro, e.ep, params_.angle_gate);
  e.support = fusePlanes(e.ep, e.angles_gated ? withAnglesGated(e.pro, e.ep, params_.angle_gate) : e.pro, &w);
  e.w_z = w.z;
  e.w_roll = w.roll;
  e.w_pitch = w.pitch;
  boundAndRigidFraction(e);
  params_.traversability.evaluate(e);
}

// The EP-Plane's tilt leans on the vegetation's top being parallel to the ground, less
// the tilt trend. Over a bush's rim it is not: the disc holds the dome's flank beside open
// ground and the top reads 30-48 deg where the ground has 10. The support heights z − h
// around (each Surf-Plane's height less the depth model's h at its own K) follow the ground
// there, so where the EP-Plane is steep and its Surf-Plane no plane (ring_tilt_slope,
// ring_tilt_roughness) the tilt is read from them instead: six points on the tilt disc's
// radius and the centre, a plane through them robust to a ring point on a rock or a trunk.
bool SPlaneEstimator::ringTiltApplies(const TerrainEstimate& e) const {
  return slopeAngle({e.ep.roll, e.ep.pitch}) >= params_.ring_tilt_slope && !smoothTop(e.surf);
}

bool SPlaneEstimator::tiltFromRing(TerrainEstimate& e) const {
  const double rho = params_.surf.tiltRadius();
  std::vector<Eigen::Vector3d> samples{{0.0, 0.0, e.ep.z}};
  samples.reserve(1 + kRingPoints);
  auto workspace = workspaces_->lease();
  for (int k = 0; k < kRingPoints; ++k) {
    const double angle = 2.0 * kPi * k / kRingPoints;
    const double dx = rho * std::cos(angle), dy = rho * std::sin(angle);
    const SurfPlane s = fitter_->fitHeight(e.x + dx, e.y + dy, *workspace);
    if (s.valid()) samples.emplace_back(dx, dy, depth_->supportHeight(s));
  }
  // Two RANSAC bands: further off than that, a ring point stands on something else.
  const std::optional<HeightPlane> plane = fitHeightPlane(samples, 2.0 * params_.surf.inlier_threshold);
  if (!plane) return false;
  const RollPitch rp = rollPitchFromGradient(plane->gradient);
  e.ep.roll = rp.roll;
  e.ep.pitch = rp.pitch;
  return true;
}

// The MV-GPR's height variance far from the drive is its Ω_zz, the spread of heights the
// drive saw: a short drive sees far less than the terrain has, and the GP would then be
// confidently wrong away from it. The map shows the spread: its height variance is the
// prior variance of the Pro-Plane's height wherever it exceeds Ω_zz.
PlaneEstimate SPlaneEstimator::proWithMapPrior(double x, double y) const {
  PlaneEstimate p = pro_->predict(x, y);
  const double omega_zz = pro_->model().hyperparameters().omega(0, 0);
  if (omega_zz > 0.0 && map_height_variance_ > omega_zz) p.var_z *= map_height_variance_ / omega_zz;
  return p;
}

// Calls f(height) for each point of the plane's disc (PointCloudMap::cylinderQuery's points,
// visited in place) with its height above the fused S-Plane, along the vertical there.
template <class F>
void SPlaneEstimator::forEachDiscHeight(const TerrainEstimate& e, F&& f) const {
  const PlaneEstimate& support = e.support;
  const Eigen::Vector3d n = normalFromRollPitch({support.roll, support.pitch});
  const Eigen::Vector3d c = map_->toLocal(Eigen::Vector3d(e.x, e.y, support.z)).cast<double>();
  const Eigen::Vector3d& o = map_->origin();
  map_->local().forEachInRadius(static_cast<float>(e.x - o.x()), static_cast<float>(e.y - o.y()),
                                static_cast<float>(params_.surf.radius), [&](const Eigen::Vector3f& p) {
                                  const Eigen::Vector3d d = p.cast<double>() - c;
                                  f(d.z() + (n.x() * d.x() + n.y() * d.y()) / n.z());
                                });
}

// The rigid fraction (the share of the disc's points more than h_crit above the S-Plane,
// among those not overhead of the Surf-Plane) and EstimatorParameters::support_floor_rank's
// bound, in one pass over the disc for the common case. When the rank-th lowest return lies
// more than the margin below the S-Plane, the plane comes down to the margin above it; not
// onto it: on bare ground the lowest returns are the noise's tail, and lowering the plane
// onto them would bias it down by as much. On the generator's 16 m scenes at 5 cm that moved
// 1.6% of the vegetated points' supports, mostly under vegetation deeper than the drive saw
// (docs/accuracy.md); only then is the disc passed again, for the rigid share.
void SPlaneEstimator::boundAndRigidFraction(TerrainEstimate& e) const {
  const std::size_t rank = params_.support_floor_rank;
  const double h_crit = params_.traversability.h_crit;
  // Lowering the S-Plane lifts every height and the overhead limit alike.
  const double overhead = e.surf.z() - e.support.z + params_.surf.overhead_clearance;
  std::array<double, kMaxSupportFloorRank> lowest;  // ascending, the first `rank` used
  lowest.fill(std::numeric_limits<double>::infinity());
  std::size_t below = 0, rigid = 0;
  forEachDiscHeight(e, [&](double h) {
    if (h <= overhead) {
      ++below;
      rigid += h > h_crit;
    }
    if (rank > 0) offerLowest(lowest.data(), rank, h);
  });
  const double margin = params_.support_floor_margin;
  // Fewer than `rank` points leave lowest[rank - 1] infinite: no bound.
  if (rank > 0 && lowest[rank - 1] < -margin) {
    const double lowered = lowest[rank - 1] + margin;  // < 0
    rigid = 0;
    forEachDiscHeight(e, [&](double h) { rigid += h <= overhead && h > h_crit + lowered; });
    e.support.z += lowered;
  }
  e.rigid_fraction = below > 0 ? static_cast<double>(rigid) / static_cast<double>(below) : 0.0;
}

// PUTN's view: the fitted plane is the ground. τ weighs the slope, the roughness of the
// fit (ε of the Surf-Plane) and the sparsity of its points with the same α's, the last in
// place of the vegetation height, which this view cannot see.
TerrainEstimate SPlaneEstimator::computePf(double x, double y) const {
  TerrainEstimate e;
  e.x = x;
  e.y = y;
  e.surf = fitter_->fit(x, y, *workspaces_->lease());
  if (!e.surf.valid()) return e;
  e.has_surface = true;
  e.support = planeOf(e.surf);
  e.ep = e.support;
  const TraversabilityModel& t = params_.traversability;
  e.slope = slopeAngle({e.support.roll, e.support.pitch});
  e.uncertainty = e.support.var_z + t.mu * (e.support.var_roll + e.support.var_pitch);
  const double cell = params_.map_resolution;
  const double expected = kPi * params_.surf.radius * params_.surf.radius / (cell * cell);
  const double sparsity = std::clamp(1.0 - static_cast<double>(e.surf.points) / expected, 0.0, 1.0);
  const double tau = t.alpha_slope * e.slope / t.s_crit + t.alpha_uncertainty * e.uncertainty / t.eps_crit +
                     t.alpha_height * sparsity;
  e.traversability = t.limited(tau, e.slope);
  return e;
}

TerrainEstimate SPlaneEstimator::computePro(double x, double y) const {
  TerrainEstimate e;
  e.x = x;
  e.y = y;
  e.has_surface = true;
  e.pro = pro_->predict(x, y);
  e.support = e.pro;
  e.w_z = e.w_roll = e.w_pitch = 1.0;
  params_.traversability.evaluate(e);  // surf is invalid: h = 0, never an obstacle
  return e;
}

}  // namespace pe_rrtstar
