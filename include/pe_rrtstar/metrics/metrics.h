#pragma once
/// \file
/// Evaluation against a scene's ground truth: errors of support-plane estimates, and the
/// quality and safety of a path (length on the true ground, clearance — the paper's
/// "safety degree" —, slope, vegetation, collision).

#include "pe_rrtstar/plane/orientation.h"
#include "pe_rrtstar/scene/ground_truth.h"

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// Summary of signed errors (estimate − truth): count, root mean square, largest absolute
/// value and mean (the bias). Units of the errors (m or rad). All zero when count is 0.
struct ErrorSummary {
  std::size_t count = 0;
  double rmse = 0.0;
  double max_abs = 0.0;
  double mean = 0.0;
};

/// Summarises a list of signed errors.
ErrorSummary summarizeErrors(const std::vector<double>& errors);

/// A support-plane estimate at (x, y): ground-contact height z (m) and REP-103 roll/pitch
/// (rad) of the estimated plane.
struct SupportEstimate {
  double x = 0.0, y = 0.0, z = 0.0, roll = 0.0, pitch = 0.0;
};

/// Errors of support estimates: z against the true ground height, roll and pitch against
/// the roll/pitch of the true ground normal (angle differences wrapped to (−π, π]).
struct SupportErrors {
  ErrorSummary z;
  ErrorSummary roll;
  ErrorSummary pitch;
};

/// Compares estimates with the truth; `with_z` / `with_roll_pitch` select what is compared
/// (the other summaries stay empty).
/// \throws InputError naming the index and position of an estimate outside the truth's area.
SupportErrors supportErrors(const GroundTruth& truth, const std::vector<SupportEstimate>& estimates,
                            bool with_z = true, bool with_roll_pitch = true);

/// Parameters of path evaluation.
struct PathMetricsOptions {
  double robot_radius = 0.3;          ///< a clearance below this is a collision (m)
  double vegetation_threshold = 0.05; ///< vegetation taller than this counts as "in vegetation" (m)
  double step = 0.02;                 ///< densification step along each segment (m)
};

/// Metrics of a 2D path (waypoints joined by straight segments) on the true ground.
/// Sampled quantities use points every `step` m along each segment, endpoints included.
struct PathMetrics {
  std::size_t waypoints = 0;
  double length_2d = 0.0;        ///< horizontal length (m)
  double length_3d = 0.0;        ///< length on the true ground surface (m)
  double min_clearance = 0.0;    ///< smallest centre distance − radius to any obstacle (m), exact per segment; +inf without obstacles
  int nearest_obstacle = -1;     ///< index of the obstacle at min_clearance, −1 without obstacles
  bool collision = false;        ///< min_clearance < robot_radius
  double max_slope = 0.0;        ///< steepest true slope crossed (rad)
  double mean_slope = 0.0;       ///< true slope averaged over the 3D length (rad)
  double max_vegetation = 0.0;   ///< tallest vegetation crossed (m)
  double vegetation_share = 0.0; ///< share of the 3D length over vegetation > threshold, in [0, 1]
};

/// Evaluates a path given as (x, y) waypoints (any z the caller has is ignored: the
/// metrics use the true ground).
/// \throws InputError if the path is empty, a waypoint is not finite, lies outside the
///         truth's area (naming its index and position), or options are invalid.
PathMetrics evaluatePath(const GroundTruth& truth, const std::vector<Eigen::Vector2d>& path,
                         const PathMetricsOptions& options = {});

}  // namespace pe_rrtstar
