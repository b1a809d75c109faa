#include "pe_rrtstar/estimation/traversability.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/plane/orientation.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace pe_rrtstar {
namespace {

[[noreturn]] void invalid(const char* field, double value, const char* rule) {
  std::ostringstream os;
  os << "traversability parameter '" << field << "' " << rule << " (got " << value << ")";
  throw InputError(os.str());
}

void requirePositive(const char* field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) invalid(field, v, "must be finite and > 0");
}

void requireNonNegative(const char* field, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) invalid(field, v, "must be finite and >= 0");
}

}  // namespace

void TraversabilityModel::validate() const {
  requirePositive("h_crit", h_crit);
  requirePositive("s_crit", s_crit);
  requirePositive("eps_crit", eps_crit);
  requireNonNegative("alpha_slope", alpha_slope);
  requireNonNegative("alpha_uncertainty", alpha_uncertainty);
  requireNonNegative("alpha_height", alpha_height);
  requireNonNegative("mu", mu);
  if (!(obstacle_fraction > 0.0 && obstacle_fraction <= 1.0))
    invalid("obstacle_fraction", obstacle_fraction, "must lie in (0, 1]");
  const double sum = alpha_slope + alpha_uncertainty + alpha_height;
  if (std::abs(sum - 1.0) > 1e-6) {
    std::ostringstream os;
    os << "traversability weights alpha_slope + alpha_uncertainty + alpha_height must sum to 1 (got "
       << alpha_slope << " + " << alpha_uncertainty << " + " << alpha_height << " = " << sum << ")";
    throw InputError(os.str());
  }
}

void TraversabilityModel::evaluate(TerrainEstimate& e) const {
  const PlaneEstimate& s = e.support;
  e.slope = slopeAngle({s.roll, s.pitch});
  e.uncertainty = s.var_z + mu * (s.var_roll + s.var_pitch);
  e.vegetation_height = e.surf.valid() ? e.surf.z() - s.z : 0.0;
  e.obstacle = e.vegetation_height > h_crit || e.rigid_fraction > obstacle_fraction;
  // A Surf-Plane slightly below the support (noise) is no vegetation: h counts from 0.
  const double h = std::max(0.0, e.vegetation_height);
  const double tau = alpha_slope * e.slope / s_crit + alpha_uncertainty * e.uncertainty / eps_crit +
                     alpha_height * h / h_crit;
  e.traversability = limited(tau, e.slope);
}

double TraversabilityModel::limited(double tau, double slope) const {
  if (!std::isfinite(tau)) return 1.0;
  // A non-finite slope (no orientation) fails the comparison: it must not pass either.
  return slope < s_crit ? tau : std::max(tau, 1.0);
}

}  // namespace pe_rrtstar
