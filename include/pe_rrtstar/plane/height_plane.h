#pragma once
/// \file
/// A plane through a handful of heights, robust to a few that are not the plane's.

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <vector>

namespace pe_rrtstar {

/// A plane z = z0 + g·(x, y) through heights around a common centre, as fitHeightPlane fits it.
struct HeightPlane {
  double z0 = 0.0;                                    ///< Height at the common centre, m.
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< (∂z/∂x, ∂z/∂y), m/m.
  std::size_t used = 0;                               ///< Samples the final fit kept.
};

/// The least-squares plane z = z0 + g·(x, y) through the consensus of `samples` (x, y, z:
/// offsets from a common centre and heights, metres): of the planes through any three
/// samples, the one with the most samples within `outlier` metres of it, sample 0 (the
/// centre's own height) among them, ties to the gentler plane (what stands on the ground
/// raises samples) and then the smaller squared residual; then refitted on
/// those samples. None when the consensus holds fewer than four (three fix a plane and
/// leave nothing to check it by) or only colinear ones. Meant for a handful of samples: it
/// tries every triple, C(n, 3) 3 × 3 solves (35 for seven).
/// \throws InputError if `outlier` is not finite and > 0 or a sample is not finite.
std::optional<HeightPlane> fitHeightPlane(const std::vector<Eigen::Vector3d>& samples, double outlier);

}  // namespace pe_rrtstar
