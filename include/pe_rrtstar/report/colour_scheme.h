#pragma once
/// \file
/// The colours shared by the plan pictures (renderPlanPng) and the 3D output (writePathPly),
/// so that a τ or a vegetation height reads the same in both.

namespace pe_rrtstar {

/// A colour with red, green, blue and opacity in [0, 1] (not premultiplied).
struct Rgba {
  double r = 0.0;
  double g = 0.0;
  double b = 0.0;
  double a = 1.0;
};

/// Colour of traversability τ: blue (τ = 0, easy) through violet to red (τ = 1, hard),
/// piecewise linear in τ. τ is clamped to [0, 1]; NaN gives grey. Always opaque. Along
/// the ramp red never decreases and blue never increases.
Rgba traversabilityColour(double tau);

/// Colour of vegetation height h, metres, over ground: fully transparent for h ≤ 0.01 m
/// (bare ground) or NaN (unknown); otherwise light green (low grass) through dark green
/// to brown at h ≥ `full_scale` (metres, > 0; 0.6 m by default in PlanImageOptions). The
/// opacity ramps from 0 to 0.6 over the first 10 % of full_scale, so the hill shading stays
/// visible beneath.
Rgba vegetationColour(double height, double full_scale);

}  // namespace pe_rrtstar
