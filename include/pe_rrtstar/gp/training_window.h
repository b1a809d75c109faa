#pragma once
/// \file
/// The training set of a moving robot (paper IV-C.1): the last N poses of its trajectory,
/// subsampled by distance travelled, and an MV-GPR refitted on it with warm starts.

#include "pe_rrtstar/gp/fit.h"
#include "pe_rrtstar/gp/mvgpr.h"

#include <Eigen/Core>

#include <cstddef>
#include <deque>
#include <optional>

namespace pe_rrtstar {

/// Options of a TrainingWindow. Defaults suit a ground robot: 200 poses 0.1 m apart cover
/// the last 20 m of path, and a 200-point fit stays within a planning cycle's budget.
struct TrainingWindowOptions {
  std::size_t capacity = 200;  ///< N: poses kept; the oldest is dropped beyond it. At least 1.
  double spacing = 0.1;        ///< Path length, metres, between consecutive kept poses. ≥ 0.

  /// \throws InputError naming the first invalid field and its value.
  void validate() const;
};

/// The last `capacity` poses of a trajectory, subsampled by path length: a pose is kept when
/// the path travelled since the previously kept pose (summed over every pose offered, kept or
/// not) is at least `spacing`; the first pose is always kept. Independent of any pose type:
/// a pose is a position (p values, metres, any frame) and an output row (d values).
class TrainingWindow {
 public:
  /// \throws InputError if the options are invalid or a dimension is 0.
  TrainingWindow(std::size_t input_dim, std::size_t output_dim, const TrainingWindowOptions& options = {});

  /// Offers the next pose in time order. Returns true if it was kept.
  /// \throws InputError if a size is wrong or a value is not finite.
  bool add(const Eigen::Ref<const Eigen::VectorXd>& position, const Eigen::Ref<const Eigen::VectorXd>& output);

  std::size_t size() const { return positions_.size(); }
  bool empty() const { return positions_.empty(); }
  std::size_t inputDim() const { return input_dim_; }
  std::size_t outputDim() const { return output_dim_; }
  /// Number of poses kept since construction (grows by one per kept pose; drops don't count).
  std::size_t keptCount() const { return kept_count_; }
  Eigen::MatrixXd inputs() const;   ///< size()×p, oldest first.
  Eigen::MatrixXd outputs() const;  ///< size()×d, oldest first.
  const TrainingWindowOptions& options() const { return options_; }

 private:
  TrainingWindowOptions options_;
  std::size_t input_dim_;
  std::size_t output_dim_;
  std::deque<Eigen::VectorXd> positions_;
  std::deque<Eigen::VectorXd> outputs_;
  std::optional<Eigen::VectorXd> last_offered_;
  double travelled_since_kept_ = 0.0;
  std::size_t kept_count_ = 0;
};

/// An MV-GPR over a TrainingWindow that is refitted as poses arrive: the first fit is cold
/// (seeded restarts), each later one starts from the previous optimum (a few ms at N = 200).
/// Not thread-safe itself (add/refit mutate it); the GpModel it exposes is immutable, and a
/// copy of it may be queried from any thread.
class OnlineMvGpr {
 public:
  /// \throws InputError if an option is invalid or a dimension is 0.
  OnlineMvGpr(std::size_t input_dim, std::size_t output_dim, const TrainingWindowOptions& window = {},
              const GpFitOptions& fit = {});

  /// Offers a pose (see TrainingWindow::add); does not refit. Returns true if it was kept.
  bool add(const Eigen::Ref<const Eigen::VectorXd>& position, const Eigen::Ref<const Eigen::VectorXd>& output);

  /// Refits if a pose was kept since the last fit (warm start from it, if any). Returns
  /// true if it refitted. \throws InputError if the window is empty.
  bool refit();

  /// The current model; nullptr before the first refit().
  const GpModel* model() const { return fit_ ? &fit_->model : nullptr; }
  /// The last fit's diagnostics; nullptr before the first refit().
  const GpFitResult* lastFit() const { return fit_ ? &*fit_ : nullptr; }
  const TrainingWindow& window() const { return window_; }

 private:
  TrainingWindow window_;
  GpFitOptions fit_options_;
  std::optional<GpFitResult> fit_;
  std::size_t fitted_kept_count_ = 0;
};

}  // namespace pe_rrtstar
