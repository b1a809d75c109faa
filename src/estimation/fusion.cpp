#include "pe_rrtstar/estimation/fusion.h"

#include <algorithm>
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

// NaN differences and infinite variances compare false.
bool differs(double a, double var_a, double b, double var_b, double sigmas) {
  const double d = a - b;
  return sigmas > 0.0 && d * d > sigmas * sigmas * (var_a + var_b);
}

}  // namespace

PlaneEstimate fusePlanes(const PlaneEstimate& ep, const PlaneEstimate& pro, FusionWeights* weights) {
  const Fused z = fuseComponent(ep.z, ep.var_z, pro.z, pro.var_z);
  const Fused r = fuseComponent(ep.roll, ep.var_roll, pro.roll, pro.var_roll);
  const Fused p = fuseComponent(ep.pitch, ep.var_pitch, pro.pitch, pro.var_pitch);
  if (weights) *weights = {z.weight, r.weight, p.weight};
  return {z.value, r.value, p.value, z.variance, r.variance, p.variance};
}

bool anglesDisagree(const PlaneEstimate& a, const PlaneEstimate& b, double sigmas) {
  return differs(a.roll, a.var_roll, b.roll, b.var_roll, sigmas) ||
         differs(a.pitch, a.var_pitch, b.pitch, b.var_pitch, sigmas);
}

PlaneEstimate withAnglesGated(const PlaneEstimate& pro, const PlaneEstimate& ep, double sigmas) {
  PlaneEstimate out = pro;
  if (differs(pro.roll, pro.var_roll, ep.roll, ep.var_roll, sigmas))
    out.var_roll = std::max(pro.var_roll, (pro.roll - ep.roll) * (pro.roll - ep.roll));
  if (differs(pro.pitch, pro.var_pitch, ep.pitch, ep.var_pitch, sigmas))
    out.var_pitch = std::max(pro.var_pitch, (pro.pitch - ep.pitch) * (pro.pitch - ep.pitch));
  return out;
}

}  // namespace pe_rrtstar
