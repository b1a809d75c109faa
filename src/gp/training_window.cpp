#include "pe_rrtstar/gp/training_window.h"

#include "gp_internal.h"
#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <sstream>

namespace pe_rrtstar {
namespace {

void requireSize(const char* what, Eigen::Index got, std::size_t expected) {
  if (got != static_cast<Eigen::Index>(expected)) {
    std::ostringstream os;
    os << what << " has " << got << " values, expected " << expected;
    throw InputError(os.str());
  }
}

void requireDim(const char* what, std::size_t dim) {
  if (dim == 0) throw InputError(std::string(what) + " must be at least 1 (got 0)");
}

template <typename Rows>
Eigen::MatrixXd stack(const Rows& rows, std::size_t cols) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  Eigen::Index i = 0;
  for (const auto& r : rows) m.row(i++) = r.transpose();
  return m;
}

}  // namespace

void TrainingWindowOptions::validate() const {
  if (capacity < 1) gp_detail::fail("training window option 'capacity'", "must be at least 1", 0.0);
  if (!(spacing >= 0.0) || !std::isfinite(spacing))
    gp_detail::fail("training window option 'spacing'", "must be a finite length >= 0 m", spacing);
}

TrainingWindow::TrainingWindow(std::size_t input_dim, std::size_t output_dim, const TrainingWindowOptions& options)
    : options_(options), input_dim_(input_dim), output_dim_(output_dim) {
  options_.validate();
  requireDim("training window input dimension", input_dim);
  requireDim("training window output dimension", output_dim);
}

bool TrainingWindow::add(const Eigen::Ref<const Eigen::VectorXd>& position,
                         const Eigen::Ref<const Eigen::VectorXd>& output) {
  requireSize("training window position", position.size(), input_dim_);
  requireSize("training window output", output.size(), output_dim_);
  gp_detail::requireFinite(position, "training window position");
  gp_detail::requireFinite(output, "training window output");
  if (last_offered_) travelled_since_kept_ += (position - *last_offered_).norm();
  last_offered_ = position;
  if (!positions_.empty() && travelled_since_kept_ < options_.spacing) return false;
  positions_.emplace_back(position);
  outputs_.emplace_back(output);
  if (positions_.size() > options_.capacity) {
    positions_.pop_front();
    outputs_.pop_front();
  }
  travelled_since_kept_ = 0.0;
  ++kept_count_;
  return true;
}

Eigen::MatrixXd TrainingWindow::inputs() const { return stack(positions_, input_dim_); }

Eigen::MatrixXd TrainingWindow::outputs() const { return stack(outputs_, output_dim_); }

OnlineMvGpr::OnlineMvGpr(std::size_t input_dim, std::size_t output_dim, const TrainingWindowOptions& window,
                         const GpFitOptions& fit)
    : window_(input_dim, output_dim, window), fit_options_(fit) {
  fit_options_.validate();
}

bool OnlineMvGpr::add(const Eigen::Ref<const Eigen::VectorXd>& position,
                      const Eigen::Ref<const Eigen::VectorXd>& output) {
  return window_.add(position, output);
}

bool OnlineMvGpr::refit() {
  if (window_.empty()) throw InputError("OnlineMvGpr::refit: the training window is empty (add a pose first)");
  if (fit_ && fitted_kept_count_ == window_.keptCount()) return false;
  const GpHyperparameters* warm = fit_ ? &fit_->model.hyperparameters() : nullptr;
  GpFitResult result = fitMvGpr(window_.inputs(), window_.outputs(), fit_options_, warm);
  fit_.emplace(std::move(result));
  fitted_kept_count_ = window_.keptCount();
  return true;
}

}  // namespace pe_rrtstar
