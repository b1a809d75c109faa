#include "pe_rrtstar/ompl/terrain_motion_validator.h"

#include "pe_rrtstar/common/error.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace pe_rrtstar::ompl_layer {
namespace {

double heading(const ompl::base::State* s1, const ompl::base::State* s2) {
  const auto* a = s1->as<ompl::base::RealVectorStateSpace::StateType>();
  const auto* b = s2->as<ompl::base::RealVectorStateSpace::StateType>();
  return std::atan2(b->values[1] - a->values[1], b->values[0] - a->values[0]);
}

}  // namespace

TerrainMotionValidator::TerrainMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const TerrainValidityChecker> checker,
                                               double resolution)
    : ompl::base::MotionValidator(si), checker_(std::move(checker)), resolution_(resolution) {
  if (!checker_) throw InputError("terrain motion validator: the checker is null");
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("terrain motion validator: resolution must be finite and > 0 m (got " +
                     std::to_string(resolution) + ")");
}

// Two passes with the same check points: first the checks that need no estimate (bounds,
// inflation of the known obstacles) over the whole segment, then the full check, in order,
// only before the first point that failed them. The result is the sequential answer, but a
// segment through a known obstacle's inflation costs no estimate and no body check.
unsigned int TerrainMotionValidator::firstInvalidStep(const ompl::base::State* s1, const ompl::base::State* s2,
                                                      unsigned int& steps) const {
  const double length = si_->distance(s1, s2);
  steps = std::max(1u, static_cast<unsigned int>(std::ceil(length / resolution_)));
  const double yaw = heading(s1, s2);
  const ompl::base::StateSpace& space = *si_->getStateSpace();
  ompl::base::State* probe = si_->allocState();
  unsigned int quick_bad = 0;
  for (unsigned int i = 1; i <= steps && quick_bad == 0; ++i) {
    space.interpolate(s1, s2, static_cast<double>(i) / steps, probe);
    if (!checker_->passesQuickChecks(probe)) quick_bad = i;
  }
  const unsigned int last = quick_bad == 0 ? steps : quick_bad - 1;
  unsigned int bad = 0;
  for (unsigned int i = 1; i <= last && bad == 0; ++i) {
    space.interpolate(s1, s2, static_cast<double>(i) / steps, probe);
    if (!checker_->isValid(probe, yaw)) bad = i;
  }
  si_->freeState(probe);
  return bad != 0 ? bad : quick_bad;
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const {
  unsigned int steps = 0;
  return firstInvalidStep(s1, s2, steps) == 0;
}

bool TerrainMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                         std::pair<ompl::base::State*, double>& lastValid) const {
  unsigned int steps = 0;
  const unsigned int bad = firstInvalidStep(s1, s2, steps);
  if (bad == 0) return true;
  lastValid.second = static_cast<double>(bad - 1) / steps;
  if (lastValid.first != nullptr) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
  return false;
}

}  // namespace pe_rrtstar::ompl_layer
