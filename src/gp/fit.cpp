#include "pe_rrtstar/gp/fit.h"

#include "gp_internal.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/random.h"
#include "pe_rrtstar/gp/likelihood.h"

#include <Eigen/Cholesky>
#include <LBFGSB.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <functional>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>
#include <vector>

namespace pe_rrtstar {
namespace {

using Objective = std::function<double(const Eigen::VectorXd&, Eigen::VectorXd*)>;

// Noise-ratio range of cold-fit start points.
constexpr double kRatioStartLow = 1e-4;
constexpr double kRatioStartHigh = 1.0;

// Stand-in for +inf (K′ not positive definite) that keeps the line search's arithmetic finite.
constexpr double kPenalty = 1e100;

// A box-constrained minimisation problem.
struct Problem {
  Objective objective;
  Eigen::VectorXd lower, upper;
  double scale = 1.0;  // the optimiser sees scale·L: 1/(n·d), so that its Hessian is O(1)
  // The optimiser sees the parameters divided by this. L-BFGS-B's first step has unit length,
  // so a warm start (optimum expected nearby) uses a small one.
  double step = 1.0;
  int max_iterations = 50;  // L-BFGS-B iterations per optimised start
  bool newton = false;      // warm refit with few parameters: runNewton instead of L-BFGS-B
};

// Warm refits with at most this many parameters use Newton steps (runNewton).
constexpr Eigen::Index kNewtonMaxParameters = 3;

// Warm starts: first step of 0.1 in the log-parameters (10% in l).
constexpr double kWarmStep = 0.1;

struct Optimum {
  Eigen::VectorXd x;
  double value = std::numeric_limits<double>::infinity();
  int evaluations = 0;
};

// Counts and tracks evaluations of a Problem in its own coordinates; returns scale·L and
// scale·∇L (+kPenalty and a zero gradient where K′ is not positive definite).
double evaluate(const Problem& p, const Eigen::VectorXd& x, Eigen::VectorXd& grad, Optimum& best) {
  ++best.evaluations;
  double value = p.objective(x, &grad);
  if (!std::isfinite(value) || !grad.allFinite()) {
    grad.setZero(x.size());
    value = kPenalty;
  }
  if (value < best.value) {
    best.value = value;
    best.x = x;
  }
  grad *= p.scale;
  return p.scale * value;
}

// LBFGSpp functor on the optimiser's coordinates u = x/step (see evaluate), so that a
// line-search failure (LBFGSpp throws) still leaves the best iterate in `best`.
class TrackedObjective {
 public:
  TrackedObjective(const Problem& p, Optimum& best) : p_(p), best_(best) {}

  double operator()(const Eigen::VectorXd& u, Eigen::VectorXd& grad) {
    const double value = evaluate(p_, p_.step * u, grad, best_);
    grad *= p_.step;
    return value;
  }

 private:
  const Problem& p_;
  Optimum& best_;
};

// Cold fits: unit first step, max_iterations. Warm fits: a short first step and at most
// warm_max_iterations, since the optimum is expected close to the start.
void configureSteps(Problem& p, bool warm, const GpFitOptions& o) {
  p.step = warm ? kWarmStep : 1.0;
  p.max_iterations = warm ? o.warm_max_iterations : o.max_iterations;
  p.newton = warm && p.lower.size() <= kNewtonMaxParameters;
}

Eigen::VectorXd clamp(const Eigen::VectorXd& x, const Problem& p) { return x.cwiseMax(p.lower).cwiseMin(p.upper); }

void runLbfgsb(const Problem& p, const Eigen::VectorXd& start, const GpFitOptions& o, Optimum& best) {
  LBFGSpp::LBFGSBParam<double> param;
  param.m = 6;
  param.epsilon = o.gradient_tolerance * p.step;
  param.epsilon_rel = 0.0;
  param.past = 1;
  param.delta = o.relative_tolerance;
  param.max_iterations = p.max_iterations;
  LBFGSpp::LBFGSBSolver<double> solver(param);
  TrackedObjective f(p, best);
  Eigen::VectorXd u = clamp(start, p) / p.step;
  const Eigen::VectorXd lower = p.lower / p.step, upper = p.upper / p.step;
  double fu = 0.0;
  try {
    solver.minimize(f, u, fu, lower, upper);
  } catch (const std::exception&) {
    // Line search gave up (flat or noisy objective near the optimum): keep the best iterate.
  }
}

// Symmetrised forward-difference Hessian of the analytic gradient (one evaluation a
// parameter), stepping inwards at a bound.
Eigen::MatrixXd differenceHessian(const Problem& p, const Eigen::VectorXd& x, const Eigen::VectorXd& g,
                                  Optimum& best) {
  constexpr double kH = 1e-4;
  const Eigen::Index k = x.size();
  Eigen::MatrixXd h(k, k);
  Eigen::VectorXd gi;
  for (Eigen::Index i = 0; i < k; ++i) {
    Eigen::VectorXd xi = x;
    const double step = x(i) + kH <= p.upper(i) ? kH : -kH;
    xi(i) += step;
    evaluate(p, xi, gi, best);
    h.col(i) = (gi - g) / step;
  }
  return 0.5 * (h + h.transpose());
}

// Warm refits of problems with few parameters: Newton steps on a finite-difference Hessian
// (BFGS-updated after each step), Armijo backtracking, coordinates held at a bound while
// the gradient pushes them out. From a nearby optimum this needs 1 + k + 2…3 evaluations
// where L-BFGS-B, starting from an identity Hessian in a curved valley of (ln l, ln sn2),
// needed 9–10.
void runNewton(const Problem& p, const Eigen::VectorXd& start, const GpFitOptions& o, Optimum& best) {
  Eigen::VectorXd x = clamp(start, p), g, gn;
  double f = evaluate(p, x, g, best);
  Eigen::MatrixXd h = differenceHessian(p, x, g, best);
  const Eigen::Index k = x.size();
  for (int it = 0; it < o.warm_max_iterations; ++it) {
    Eigen::VectorXd free_mask(k);
    for (Eigen::Index i = 0; i < k; ++i)
      free_mask(i) = (x(i) <= p.lower(i) && g(i) > 0.0) || (x(i) >= p.upper(i) && g(i) < 0.0) ? 0.0 : 1.0;
    const Eigen::VectorXd gf = g.cwiseProduct(free_mask);
    if (gf.cwiseAbs().maxCoeff() <= o.gradient_tolerance) break;
    // Newton direction on the free coordinates; steepest descent if H is not positive there.
    Eigen::MatrixXd hf = h;
    for (Eigen::Index i = 0; i < k; ++i) {
      if (free_mask(i) == 0.0) {
        hf.row(i).setZero();
        hf.col(i).setZero();
        hf(i, i) = 1.0;
      }
    }
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(hf);
    Eigen::VectorXd d = ldlt.isPositive() ? Eigen::VectorXd(-ldlt.solve(gf)) : Eigen::VectorXd(-gf);
    if (!d.allFinite() || !(d.dot(gf) < 0.0)) d = -gf;
    const double length = d.cwiseAbs().maxCoeff();
    if (length > 1.0) d /= length;  // at most a factor e in any hyperparameter a step
    double t = 1.0, fn = f;
    Eigen::VectorXd xn = x;
    bool accepted = false;
    for (int ls = 0; ls < 8 && !accepted; ++ls, t *= 0.5) {
      xn = clamp(x + t * d, p);
      fn = evaluate(p, xn, gn, best);
      accepted = fn <= f + 1e-4 * g.dot(xn - x);
    }
    if (!accepted) break;
    const Eigen::VectorXd s = xn - x, y = gn - g;
    const double sy = s.dot(y);
    if (sy > 1e-12 * s.norm() * y.norm()) {
      const Eigen::VectorXd hs = h * s;
      h += y * y.transpose() / sy - hs * hs.transpose() / s.dot(hs);
    }
    const bool flat = std::abs(f - fn) <= o.relative_tolerance * std::max({std::abs(f), std::abs(fn), 1.0});
    x = xn;
    f = fn;
    g = gn;
    if (flat) break;
  }
}

// Indices of `starts` sorted by objective value (a value-only evaluation each, counted in
// `evaluations`); a single start is not evaluated.
std::vector<std::size_t> screen(const Problem& p, const std::vector<Eigen::VectorXd>& starts, int& evaluations) {
  std::vector<std::size_t> order(starts.size());
  std::iota(order.begin(), order.end(), 0);
  if (starts.size() < 2) return order;
  std::vector<double> values(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    values[i] = p.objective(clamp(starts[i], p), nullptr);
    if (!std::isfinite(values[i])) values[i] = kPenalty;
    ++evaluations;
  }
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return values[a] < values[b]; });
  return order;
}

// Screens `starts`, then runs L-BFGS-B from the best `optimised_starts` of them.
Optimum minimise(const Problem& p, const std::vector<Eigen::VectorXd>& starts, const GpFitOptions& o) {
  Optimum best;
  const std::vector<std::size_t> order = screen(p, starts, best.evaluations);
  const std::size_t runs = std::min(starts.size(), static_cast<std::size_t>(o.optimised_starts));
  for (std::size_t r = 0; r < runs; ++r) {
    if (p.newton)
      runNewton(p, starts[order[r]], o, best);
    else
      runLbfgsb(p, starts[order[r]], o, best);
  }
  if (best.x.size() == 0) best.x = clamp(starts[order[0]], p);  // every evaluation failed
  return best;
}

// Centred training data and the quantities every objective needs.
struct Data {
  Eigen::MatrixXd d2;     // squared distances of the inputs, n×n
  Eigen::MatrixXd y;      // centred outputs, n×d
  Eigen::VectorXd var;    // per-output sample variance, floored
  double log_l_lo = 0.0, log_l_hi = 0.0;
};

double medianNearestNeighbourDistance(const Eigen::MatrixXd& d2) {
  const Eigen::Index n = d2.rows();
  if (n < 2) return 0.0;
  std::vector<double> nn(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) {
    double m = std::numeric_limits<double>::infinity();
    for (Eigen::Index j = 0; j < n; ++j)
      if (j != i) m = std::min(m, d2(j, i));
    nn[static_cast<std::size_t>(i)] = m;
  }
  std::nth_element(nn.begin(), nn.begin() + n / 2, nn.end());
  return std::sqrt(nn[static_cast<std::size_t>(n / 2)]);
}

void lengthScaleBounds(const GpFitOptions& o, Data& data) {
  const double extent = std::sqrt(data.d2.maxCoeff());
  const double scale = extent > 0.0 ? extent : 1.0;
  const double nn = medianNearestNeighbourDistance(data.d2);
  const double lo = o.min_length_scale > 0.0 ? o.min_length_scale : (nn > 0.0 ? 0.5 * nn : 1e-3 * scale);
  double hi = o.max_length_scale > 0.0 ? o.max_length_scale : 10.0 * scale;
  if (!(hi > lo)) hi = 10.0 * lo;
  data.log_l_lo = std::log(lo);
  data.log_l_hi = std::log(hi);
}

void checkTrainingData(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs) {
  gp_detail::requireNonEmpty(inputs, "GP training inputs");
  gp_detail::requireNonEmpty(outputs, "GP training outputs");
  if (outputs.rows() != inputs.rows()) {
    std::ostringstream os;
    os << "GP training outputs have " << outputs.rows() << " rows, expected " << inputs.rows()
       << " (one per training input)";
    throw InputError(os.str());
  }
  gp_detail::requireFinite(inputs, "GP training input");
  gp_detail::requireFinite(outputs, "GP training output");
}

Data prepare(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs, const GpFitOptions& o) {
  checkTrainingData(inputs, outputs);
  Data data;
  const Eigen::RowVectorXd x_mean = inputs.colwise().mean();
  data.d2 = gp_detail::squaredDistances(inputs.rowwise() - x_mean);  // full: bounds read all of it
  data.y = outputs.rowwise() - outputs.colwise().mean();
  data.var = (data.y.colwise().squaredNorm() / static_cast<double>(outputs.rows())).transpose();
  data.var = data.var.cwiseMax(o.output_variance_floor);
  lengthScaleBounds(o, data);
  return data;
}

// Box from which cold-fit start points are drawn: ln l over [lower bound, ln(extent)], the
// noise ratio (last coordinate) over [1e-4, 1] (clamped to the bounds), anything else over
// the bounds.
Problem startBox(const Problem& p, const Data& data) {
  Problem box = p;
  box.upper(0) = std::clamp(0.5 * std::log(std::max(data.d2.maxCoeff(), 1e-300)), p.lower(0), p.upper(0));
  const Eigen::Index last = p.lower.size() - 1;
  box.lower(last) = std::clamp(std::log(kRatioStartLow), p.lower(last), p.upper(last));
  box.upper(last) = std::clamp(std::log(kRatioStartHigh), p.lower(last), p.upper(last));
  return box;
}

// The start points of a cold fit: the default, then `restarts` seeded random points
// stratified over a grid of cells (⌈restarts/3⌉ along ln l × 3 along the noise ratio, one
// point uniform in each cell; other coordinates uniform over the box), so that every part
// of the likely region is tried whatever the seed.
std::vector<Eigen::VectorXd> coldStarts(const Eigen::VectorXd& default_start, const Problem& p, const Problem& box,
                                        const GpFitOptions& o) {
  std::vector<Eigen::VectorXd> starts{clamp(default_start, p)};
  SplitMix64 rng(mixSeed(o.seed, 0x6770u));
  constexpr int kRatioCells = 3;
  const int length_cells = (o.restarts + kRatioCells - 1) / kRatioCells;
  const Eigen::Index last = p.lower.size() - 1;
  for (int r = 0; r < o.restarts; ++r) {
    Eigen::VectorXd x(p.lower.size());
    for (Eigen::Index k = 0; k < x.size(); ++k) x(k) = box.lower(k) + rng.uniform() * (box.upper(k) - box.lower(k));
    const int length_cell = r / kRatioCells, ratio_cell = r % kRatioCells;  // this start's cell
    const double cell_l = (length_cell + rng.uniform()) / length_cells;
    const double cell_r = (ratio_cell + rng.uniform()) / kRatioCells;
    x(0) = box.lower(0) + cell_l * (box.upper(0) - box.lower(0));
    x(last) = box.lower(last) + cell_r * (box.upper(last) - box.lower(last));
    starts.push_back(x);
  }
  return starts;
}

// Kernel part of a problem's start: ln l at the bounds' geometric mean, or the warm start.
double logLengthStart(const Data& data, const GpHyperparameters* warm) {
  if (warm != nullptr && warm->length_scale > 0.0) return std::log(warm->length_scale);
  return 0.5 * (data.log_l_lo + data.log_l_hi);
}

double logRatioStart(const GpFitOptions& o, double ratio) {
  return std::log(std::clamp(ratio, o.min_noise_ratio, o.max_noise_ratio));
}

// The kernel parameters [ln l, ln(sn2/sf2)] on the profiled likelihood (Ω in closed
// form): the whole fit of fitProfiled, and fitJoint's screening of kernel starts.
Problem profiledKernelProblem(const Data& data, const Eigen::MatrixXd& reg, const GpFitOptions& o,
                              gp_detail::Workspace& ws) {
  Problem p;
  p.objective = [&data, &reg, &ws](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    return gp_detail::mvgprProfiledNll(data.d2, data.y, reg, x, g, nullptr, ws);
  };
  p.lower = Eigen::Vector2d(data.log_l_lo, std::log(o.min_noise_ratio));
  p.upper = Eigen::Vector2d(data.log_l_hi, std::log(o.max_noise_ratio));
  return p;
}

// The first kernel start: the warm fit's, else ln l at the bounds' geometric mean and a noise
// ratio of 1%.
Eigen::VectorXd kernelStart(const Data& data, const GpFitOptions& o, const GpHyperparameters* warm) {
  const double ratio = warm != nullptr ? warm->noise_variance / warm->signal_variance : 1e-2;
  return Eigen::Vector2d(logLengthStart(data, warm), logRatioStart(o, ratio));
}

GpFitResult fitProfiled(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs, const Data& data,
                        const Eigen::MatrixXd& reg, const GpFitOptions& o, const GpHyperparameters* warm) {
  gp_detail::Workspace ws;
  Problem p = profiledKernelProblem(data, reg, o, ws);
  p.scale = 1.0 / static_cast<double>(data.y.size());
  const Eigen::VectorXd start = kernelStart(data, o, warm);
  configureSteps(p, warm != nullptr, o);
  const Optimum best = minimise(
      p, warm != nullptr ? std::vector<Eigen::VectorXd>{start} : coldStarts(start, p, startBox(p, data), o),
      o);

  GpHyperparameters h;
  h.length_scale = std::exp(best.x(0));
  h.signal_variance = 1.0;
  h.noise_variance = std::exp(best.x(1));
  const double value = gp_detail::mvgprProfiledNll(data.d2, data.y, reg, best.x, nullptr, &h.omega, ws);
  if (h.omega.size() == 0) h.omega = reg / static_cast<double>(outputs.rows());  // K′ failed: floor only
  return GpFitResult{GpModel(inputs, outputs, h, Eigen::VectorXd(), o.variance_solve), value, best.evaluations + 1,
                     warm != nullptr};
}

GpFitResult fitJoint(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs, const Data& data,
                     const Eigen::MatrixXd& reg, const GpFitOptions& o, const GpHyperparameters* warm) {
  const Eigen::Index d = data.y.cols(), np = phiParameterCount(d);
  // Kernel start as in the profiled fit (screened cheaply on the profiled likelihood).
  gp_detail::Workspace ws;
  const Problem kernel = profiledKernelProblem(data, reg, o, ws);
  Eigen::VectorXd kstart = kernelStart(data, o, warm);
  int evaluations = 0;
  if (warm == nullptr) {
    const std::vector<Eigen::VectorXd> starts = coldStarts(kstart, kernel, startBox(kernel, data), o);
    kstart = clamp(starts[screen(kernel, starts, evaluations).front()], kernel);
  }
  Eigen::MatrixXd omega0;
  if (warm != nullptr && warm->omega.rows() == d && warm->omega.cols() == d) {
    omega0 = warm->omega;
  } else {
    gp_detail::mvgprProfiledNll(data.d2, data.y, reg, clamp(kstart, kernel), nullptr, &omega0, ws);
    ++evaluations;
    if (omega0.size() == 0) omega0 = reg / static_cast<double>(data.y.rows());
  }

  // Full parameters [ln l, ln sf2 = 0, ln sn2, Φ]; the optimiser sees them without ln sf2.
  const auto full = [np](const Eigen::VectorXd& x) {
    Eigen::VectorXd t(3 + np);
    t << x(0), 0.0, x.tail(1 + np);
    return t;
  };
  Problem p;
  p.objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    Eigen::VectorXd gf;
    const double v = gp_detail::mvgprNll(data.d2, data.y, full(x), g != nullptr ? &gf : nullptr, ws);
    if (g != nullptr && gf.size() != 0) {
      g->resize(x.size());
      *g << gf(0), gf.tail(1 + np);
    }
    return v;
  };
  p.scale = 1.0 / static_cast<double>(data.y.size());
  p.lower.resize(2 + np);
  p.upper.resize(2 + np);
  p.lower.head(2) = kernel.lower;
  p.upper.head(2) = kernel.upper;
  for (Eigen::Index i = 0, k = 2; i < d; ++i) {
    for (Eigen::Index j = 0; j < i; ++j, ++k) {
      p.lower(k) = -1e10;
      p.upper(k) = 1e10;
    }
    p.lower(k) = -50.0;
    p.upper(k) = 50.0;
    ++k;
  }
  Eigen::VectorXd start(2 + np);
  start << clamp(kstart, kernel), phiParametersFromOmega(omega0);
  configureSteps(p, warm != nullptr, o);
  const Optimum best = minimise(p, {start}, o);

  GpHyperparameters h;
  h.length_scale = std::exp(best.x(0));
  h.signal_variance = 1.0;
  h.noise_variance = std::exp(best.x(1));
  const Eigen::MatrixXd phi = phiFromParameters(best.x.tail(np), d);
  h.omega = phi * phi.transpose();
  return GpFitResult{GpModel(inputs, outputs, h, Eigen::VectorXd(), o.variance_solve), best.value,
                     evaluations + best.evaluations, warm != nullptr};
}

}  // namespace

void GpFitOptions::validate() const {
  const auto nonNegative = [](const char* f, double v) {
    if (!(v >= 0.0) || !std::isfinite(v)) gp_detail::fail(std::string("GP fit option '") + f + "'", "must be finite and >= 0", v);
  };
  const auto positive = [](const char* f, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) gp_detail::fail(std::string("GP fit option '") + f + "'", "must be finite and > 0", v);
  };
  nonNegative("min_length_scale", min_length_scale);
  nonNegative("max_length_scale", max_length_scale);
  if (min_length_scale > 0.0 && max_length_scale > 0.0 && !(max_length_scale > min_length_scale))
    gp_detail::fail("GP fit option 'max_length_scale'", "must exceed min_length_scale", max_length_scale);
  positive("min_noise_ratio", min_noise_ratio);
  positive("max_noise_ratio", max_noise_ratio);
  if (!(max_noise_ratio > min_noise_ratio))
    gp_detail::fail("GP fit option 'max_noise_ratio'", "must exceed min_noise_ratio", max_noise_ratio);
  positive("min_signal_ratio", min_signal_ratio);
  positive("max_signal_ratio", max_signal_ratio);
  if (!(max_signal_ratio > min_signal_ratio))
    gp_detail::fail("GP fit option 'max_signal_ratio'", "must exceed min_signal_ratio", max_signal_ratio);
  positive("output_variance_floor", output_variance_floor);
  if (restarts < 0) gp_detail::fail("GP fit option 'restarts'", "must be >= 0", restarts);
  if (optimised_starts < 1) gp_detail::fail("GP fit option 'optimised_starts'", "must be >= 1", optimised_starts);
  if (max_iterations < 1) gp_detail::fail("GP fit option 'max_iterations'", "must be >= 1", max_iterations);
  if (warm_max_iterations < 1)
    gp_detail::fail("GP fit option 'warm_max_iterations'", "must be >= 1", warm_max_iterations);
  nonNegative("gradient_tolerance", gradient_tolerance);
  nonNegative("relative_tolerance", relative_tolerance);
}

GpFitResult fitMvGpr(const Eigen::MatrixXd& inputs, const Eigen::MatrixXd& outputs, const GpFitOptions& options,
                     const GpHyperparameters* warm_start) {
  options.validate();
  const Data data = prepare(inputs, outputs, options);
  const Eigen::MatrixXd reg = (static_cast<double>(inputs.rows()) * 1e-8 * data.var).asDiagonal();
  if (options.omega == GpOmegaEstimate::kJoint) return fitJoint(inputs, outputs, data, reg, options, warm_start);
  return fitProfiled(inputs, outputs, data, reg, options, warm_start);
}

GpFitResult fitHeteroscedasticGp(const Eigen::MatrixXd& inputs, const Eigen::VectorXd& output,
                                 const Eigen::VectorXd& noise, const GpFitOptions& options,
                                 const GpHyperparameters* warm_start) {
  options.validate();
  const Data data = prepare(inputs, output, options);
  if (noise.size() != inputs.rows()) {
    std::ostringstream os;
    os << "GP per-point noise has " << noise.size() << " entries, expected " << inputs.rows();
    throw InputError(os.str());
  }
  gp_detail::requireFinite(noise, "GP per-point noise");
  if (!(noise.minCoeff() >= 0.0)) gp_detail::fail("GP per-point noise", "must be >= 0: min", noise.minCoeff());

  const double var = data.var(0);
  const Eigen::VectorXd y = data.y.col(0);
  gp_detail::Workspace ws;
  Problem p;
  p.objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    return gp_detail::heteroscedasticNll(data.d2, y, noise, x, g, ws);
  };
  p.lower = Eigen::Vector3d(data.log_l_lo, std::log(options.min_signal_ratio * var), std::log(options.min_noise_ratio));
  p.upper = Eigen::Vector3d(data.log_l_hi, std::log(options.max_signal_ratio * var), std::log(options.max_noise_ratio));
  p.scale = 1.0 / static_cast<double>(y.size());
  const bool warm = warm_start != nullptr && warm_start->signal_variance > 0.0;
  const double sf2 = warm ? warm_start->signal_variance : var;
  const double ratio = warm ? warm_start->noise_variance / warm_start->signal_variance : 1e-2;
  const Eigen::VectorXd start =
      Eigen::Vector3d(logLengthStart(data, warm ? warm_start : nullptr), std::log(sf2), logRatioStart(options, ratio));
  Problem box = startBox(p, data);
  box.lower(1) = std::log(0.05 * var);  // sf2 starts: the output's variance shared with the noise
  box.upper(1) = std::log(2.0 * var);
  configureSteps(p, warm, options);
  const Optimum best =
      minimise(p, warm ? std::vector<Eigen::VectorXd>{start} : coldStarts(start, p, box, options), options);

  GpHyperparameters h;
  h.length_scale = std::exp(best.x(0));
  h.signal_variance = std::exp(best.x(1));
  h.noise_variance = std::exp(best.x(2)) * h.signal_variance;
  h.omega = Eigen::MatrixXd::Identity(1, 1);
  return GpFitResult{GpModel(inputs, output, h, noise, options.variance_solve), best.value, best.evaluations, warm};
}

}  // namespace pe_rrtstar
