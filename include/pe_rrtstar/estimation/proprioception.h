#pragma once
/// \file
/// Proprioception (paper IV-C.1): the Pro-Plane from an MV-GPR over the robot's trajectory.

#include "pe_rrtstar/estimation/terrain_estimate.h"
#include "pe_rrtstar/gp/training_window.h"
#include "pe_rrtstar/trajectory/trajectory.h"

#include <Eigen/Core>

#include <vector>

namespace pe_rrtstar {

/// Where a pose touches the ground: its base moved down by base_height along the body z
/// axis (the ground normal), with the ground's roll/pitch read from that axis (REP-103 at
/// yaw 0, so independent of the heading; see orientation.h).
struct GroundContact {
  Eigen::Vector2d xy = Eigen::Vector2d::Zero();  ///< Input frame, m.
  double z = 0.0;                                ///< m.
  double roll = 0.0;                             ///< rad.
  double pitch = 0.0;                            ///< rad.
};

/// The ground contact of a pose whose base is `base_height` metres above the ground.
GroundContact groundContact(const Pose& pose, double base_height);

/// A 3-output MV-GPR (z, roll, pitch over x, y) trained on the ground contacts of the last
/// poses of a trajectory, subsampled by distance travelled. Refitting after new poses
/// starts from the previous optimum. predict() is const and thread-safe.
class Proprioception {
 public:
  /// \throws InputError if `poses` is empty or an option is invalid.
  Proprioception(const std::vector<Pose>& poses, double base_height, const TrainingWindowOptions& window,
                 const GpFitOptions& fit);

  /// Offers further poses (time order) and refits, warm-started. Returns true if it refitted.
  bool update(const std::vector<Pose>& poses);

  /// The Pro-Plane at (x, y): GP means and latent variances Ω_jj σ̂²(x*).
  PlaneEstimate predict(double x, double y) const;

  const GpModel& model() const { return *gp_.model(); }
  const GpFitResult& fit() const { return *gp_.lastFit(); }
  /// The training window's ground contacts, oldest first (inputs n×2, outputs n×3).
  Eigen::MatrixXd trainingInputs() const { return gp_.window().inputs(); }
  Eigen::MatrixXd trainingOutputs() const { return gp_.window().outputs(); }

 private:
  void offer(const std::vector<Pose>& poses);

  double base_height_;
  OnlineMvGpr gp_;
};

}  // namespace pe_rrtstar
