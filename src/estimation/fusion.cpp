#include "pe_rrtstar/estimation/fusion.h"

#include <cmath>

namespace pe_rrtstar {
namespace {

struct Fused {
  double value;
  double variance;
  double weight;  // of the Pro-Plane
};

Fused fuseComponent(double ep, double var_ep, double pro, double var_pro) {
  // An infinite variance (no information) gives all weight to the other plane.
  if (std::isinf(var_ep) && !std::isinf(var_pro)) return {pro, var_pro, 1.0};
  if (std::isinf(var_pro) && !std::isinf(var_ep)) return {ep, var_ep, 0.0};
  const double total = var_ep + var_pro;
  const double w = total > 0.0 ? var_ep / total : 0.5;
  const double var = total > 0.0 ? var_ep * var_pro / total : 0.0;
  return {w * pro + (1.0 - w) * ep, var, w};
}

}  // namespace

PlaneEstimate fusePlanes(const PlaneEstimate& ep, const PlaneEstimate& pro, FusionWeights* weights) {
  const Fused z = fuseComponent(ep.z, ep.var_z, pro.z, pro.var_z);
  const Fused r = fuseComponent(ep.roll, ep.var_roll, pro.roll, pro.var_roll);
  const Fused p = fuseComponent(ep.pitch, ep.var_pitch, pro.pitch, pro.var_pitch);
  if (weights) *weights = {z.weight, r.weight, p.weight};
  return {z.value, r.value, p.value, z.variance, r.variance, p.variance};
}

}  // namespace pe_rrtstar
