#pragma once
// The metrics' shared input check: a point they evaluate must lie in the ground truth's area.

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/scene/ground_truth.h"

#include <cmath>
#include <string>

namespace pe_rrtstar::metrics_detail {

/// \throws InputError naming `what` (e.g. "waypoint 3"), the point and the truth's area if
///         (x, y) is not finite or lies outside it.
inline void requireInsideTruth(const GroundTruth& truth, double x, double y, const std::string& what) {
  if (!std::isfinite(x) || !std::isfinite(y)) throw InputError(what + " has a non-finite coordinate");
  if (truth.contains(x, y)) return;
  const Eigen::Vector2d lo = truth.lower(), hi = truth.upper();
  throw InputError(what + " at (" + formatShortest(x) + ", " + formatShortest(y) +
                   ") lies outside the ground truth's area [" + formatShortest(lo.x()) + ", " +
                   formatShortest(hi.x()) + "] x [" + formatShortest(lo.y()) + ", " + formatShortest(hi.y()) + "]");
}

}  // namespace pe_rrtstar::metrics_detail
