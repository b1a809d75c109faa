#include "pe_rrtstar/plane/height_plane.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace pe_rrtstar {
namespace {

// The least-squares plane (c0, c1, c2), z = c0 + c1 x + c2 y, through the samples `use`
// marks; none if they are colinear (the normal matrix singular).
std::optional<Eigen::Vector3d> leastSquares(const std::vector<Eigen::Vector3d>& samples, const std::vector<bool>& use) {
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!use[i]) continue;
    const Eigen::Vector3d row(1.0, samples[i].x(), samples[i].y());
    normal += row * row.transpose();
    rhs += row * samples[i].z();
  }
  const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
  if (solver.info() != Eigen::Success || !(std::abs(solver.vectorD().minCoeff()) > 1e-12 * normal.trace()))
    return std::nullopt;
  return Eigen::Vector3d(solver.solve(rhs));
}

double residual(const Eigen::Vector3d& s, const Eigen::Vector3d& c) { return s.z() - c(0) - c(1) * s.x() - c(2) * s.y(); }

}  // namespace

std::optional<HeightPlane> fitHeightPlane(const std::vector<Eigen::Vector3d>& samples, double outlier) {
  if (!(outlier > 0.0) || !std::isfinite(outlier))
    throw InputError("height plane: outlier must be finite and > 0 m (got " + formatShortest(outlier) + ")");
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (!samples[i].allFinite()) throw InputError("height plane: sample " + std::to_string(i) + " is not finite");
  const std::size_t n = samples.size();
  if (n < 4) return std::nullopt;
  // Every plane through three samples, the consensus that holds the centre and the most
  // samples: several ring points on one rock agree with each other, which a fit that drops
  // its worst residual in turn would not see. Ties go to the gentler plane: what stands on
  // the ground (a rock, a bush's dome) raises samples, and a ring cannot tell one side
  // raised from the other lowered; then to the smaller squared residual.
  std::vector<bool> best(n, false), use(n, false);
  std::size_t best_count = 0;
  double best_slope = std::numeric_limits<double>::infinity(), best_squares = best_slope;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      for (std::size_t c = b + 1; c < n; ++c) {
        std::fill(use.begin(), use.end(), false);
        use[a] = use[b] = use[c] = true;
        const auto through = leastSquares(samples, use);
        if (!through) continue;
        std::size_t count = 0;
        double squares = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          const double r = residual(samples[i], *through);
          use[i] = std::abs(r) <= outlier;
          count += use[i];
          squares += use[i] ? r * r : 0.0;
        }
        const double slope = through->tail<2>().squaredNorm();
        if (!use[0] || count < best_count) continue;
        if (count == best_count && (slope > best_slope || (slope == best_slope && squares >= best_squares))) continue;
        best = use;
        best_count = count;
        best_slope = slope;
        best_squares = squares;
      }
    }
  }
  if (best_count < 4) return std::nullopt;  // three fix a plane and leave nothing to check it by
  const auto fit = leastSquares(samples, best);
  if (!fit) return std::nullopt;
  return HeightPlane{(*fit)(0), fit->tail<2>(), best_count};
}

}  // namespace pe_rrtstar
