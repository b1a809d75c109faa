#pragma once
/// \file
/// Uncertainty-weighted fusion of the Pro-Plane and the EP-Plane (paper IV-C.4).

#include "pe_rrtstar/estimation/terrain_estimate.h"

namespace pe_rrtstar {

/// Weights of the Pro-Plane, per component: w = σ²_EP / (σ²_EP + σ²_Pro).
struct FusionWeights {
  double z = 0.0;
  double roll = 0.0;
  double pitch = 0.0;
};

/// The fused S-Plane: per component c ∈ {z, roll, pitch},
///   ĉ_S = w_c ĉ_Pro + (1 − w_c) ĉ_EP,  σ²_S,c = σ²_EP,c σ²_Pro,c / (σ²_EP,c + σ²_Pro,c).
/// Two zero variances (both certain) weigh them equally; one zero variance wins outright; an
/// infinite variance (no information) loses outright.
/// Writes the weights to `weights` when it is not null.
PlaneEstimate fusePlanes(const PlaneEstimate& ep, const PlaneEstimate& pro, FusionWeights* weights = nullptr);

}  // namespace pe_rrtstar
