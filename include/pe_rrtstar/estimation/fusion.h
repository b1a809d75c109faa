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

/// Whether the two planes' roll, or their pitch, differ by more than `sigmas` standard
/// deviations of the two combined: (a − b)² > sigmas² (σ²_a + σ²_b). A NaN angle or an
/// infinite variance never differs; `sigmas` <= 0 compares nothing (false).
bool anglesDisagree(const PlaneEstimate& a, const PlaneEstimate& b, double sigmas);

/// `pro` with the variance of its roll, and of its pitch, raised to at least the squared
/// difference from `ep`'s where the two differ by more than `sigmas` combined standard
/// deviations (as anglesDisagree tests each): so fused, the Pro-Plane is not more certain
/// of that angle than its disagreement with the EP-Plane. Heights and the other angle are
/// kept.
PlaneEstimate withAnglesGated(const PlaneEstimate& pro, const PlaneEstimate& ep, double sigmas);

}  // namespace pe_rrtstar
