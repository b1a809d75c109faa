#pragma once
/// \file
/// The support-plane (S-Plane) estimator of PE-RRT* and its baselines' views.

#include "pe_rrtstar/estimation/estimator_parameters.h"
#include "pe_rrtstar/estimation/external_perception.h"
#include "pe_rrtstar/estimation/proprioception.h"
#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/map/point_cloud_map.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <memory>
#include <optional>
#include <vector>

namespace pe_rrtstar {

class EstimateCache;
template <class Workspace>
class WorkspacePool;

/// Estimates the rigid ground under vegetation at 2D locations from a point-cloud map and
/// the robot's previous trajectory (paper IV-C), in one of three modes:
/// - pe: Surf-Plane on the map; Pro-Plane from the trajectory's MV-GPR; EP-Plane = Surf-Plane
///   minus the vegetation depth GP; S-Plane = their uncertainty-weighted fusion; then
///   ObsCheck (h = z_Surf − z_S > h_crit) and τ. Where the EP-Plane's tilt is not to be
///   trusted (ring_tilt) or the two planes' tilts disagree (angle_gate) the tilt is re-read
///   from the support heights around first (EstimatorParameters says when).
/// - pf: the Surf-Plane is taken as the ground (PF-RRT*); τ from slope, roughness and
///   sparsity (PUTN-style); never an obstacle by height, since h = 0.
/// - pro: the Pro-Plane is the ground; the map is not used (no obstacles are seen).
/// estimate() is thread-safe and caches every result by its exact (x, y): a repeated query
/// costs a lock and a hash look-up. updateTrajectory() refits both GPs (warm-started) and
/// empties the cache; it must not run concurrently with estimate().
class SPlaneEstimator : public TerrainEstimator {
 public:
  /// \param map  may be null only in pro mode.
  /// \throws InputError on invalid parameters, an empty trajectory, or a missing map.
  SPlaneEstimator(std::shared_ptr<const PointCloudMap> map, const std::vector<Pose>& trajectory,
                  const EstimatorParameters& parameters);
  ~SPlaneEstimator() override;

  TerrainEstimate estimate(double x, double y) const override;

  /// The estimate without the cache (what estimate() computes on a miss).
  TerrainEstimate compute(double x, double y) const;

  /// Offers further poses (time order), refits both GPs and clears the cache.
  void updateTrajectory(const std::vector<Pose>& poses);

  /// The parameters given, with SurfPlaneOptions::min_tilt_radius set from the map's
  /// resolution (EstimatorParameters::minTiltRadius()).
  const EstimatorParameters& parameters() const { return params_; }
  const Proprioception& proprioception() const { return *pro_; }
  /// The vegetation-depth model; only in pe mode.
  const VegetationDepth* vegetationDepth() const { return depth_ ? &*depth_ : nullptr; }
  const PointCloudMap* map() const { return map_.get(); }

 private:
  void fitDepth();
  TerrainEstimate computePe(double x, double y) const;
  TerrainEstimate computePf(double x, double y) const;
  TerrainEstimate computePro(double x, double y) const;
  template <class F>
  void forEachDiscHeight(const TerrainEstimate& e, F&& f) const;
  void boundAndRigidFraction(TerrainEstimate& e) const;
  // The Surf-Plane's RMS residual is below ring_tilt_roughness: a layer, not a curved top.
  bool smoothTop(const SurfPlane& surf) const;
  // ring_tilt's limits: a steep EP-Plane over a top that is not smooth.
  bool ringTiltApplies(const TerrainEstimate& e) const;
  // The EP-Plane's tilt from the support heights around; false (kept) without a plane.
  bool tiltFromRing(TerrainEstimate& e) const;
  void fuseAndEvaluate(TerrainEstimate& e, bool gate_angles) const;
  PlaneEstimate proWithMapPrior(double x, double y) const;

  static constexpr int kRingPoints = 6;  // tiltFromRing's ring

  std::shared_ptr<const PointCloudMap> map_;
  EstimatorParameters params_;
  std::optional<SurfPlaneFitter> fitter_;
  std::optional<Proprioception> pro_;
  std::optional<VegetationDepth> depth_;
  double map_height_variance_ = 0.0;  // m², 0 without a map
  std::unique_ptr<EstimateCache> cache_;
  std::unique_ptr<WorkspacePool<SurfPlaneWorkspace>> workspaces_;  // of the Surf-Plane fits
};

}  // namespace pe_rrtstar
