#include "pe_rrtstar/ompl/planner_factory.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/estimation/lattice_terrain_estimator.h"
#include "pe_rrtstar/ompl/perrtstar.h"
#include "pe_rrtstar/ompl/pf_rrtstar.h"
#include "pe_rrtstar/ompl/pro_rrtstar.h"
#include "pe_rrtstar/ompl/terrain_validity_checker.h"

#include <ompl/base/GenericParam.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <stdexcept>
#include <utility>

namespace pe_rrtstar::ompl_layer {
namespace {

const std::shared_ptr<const TerrainEstimator>& requireEstimator(const std::string& name,
                                                                const PlannerContext& context) {
  if (!context.estimator) throw InputError("planner " + name + ": the planner context has no terrain estimator");
  return context.estimator;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// PrevMap's internal checker takes the body and map of the space's checker unless the
// context gives a map. Its grid is built from the estimates at its own cell centres: from
// a lattice's inner estimator, not from the lattice's nodes.
ompl::base::PlannerPtr allocatePrevMap(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const TerrainEstimator> estimator, PrevMapOptions options) {
  if (const auto* lattice = dynamic_cast<const LatticeTerrainEstimator*>(estimator.get())) estimator = lattice->inner();
  const auto checker = std::dynamic_pointer_cast<const TerrainValidityChecker>(si->getStateValidityChecker());
  if (!options.map && checker) {
    options.body = checker->body();
    options.map = checker->map();
  }
  return std::make_shared<PrevMapRRTstar>(si, estimator, std::move(options));
}

}  // namespace

std::vector<std::string> knownPlannerNames() {
  return {"PERRTstar", "PFRRTstar", "ProRRTstar", "PrevMapRRTstar", "RRTstar", "InformedRRTstar", "BITstar"};
}

ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ompl::base::SpaceInformationPtr& si,
                                       const PlannerContext& context) {
  if (!si) throw InputError("planner " + name + ": the space information is null");
  if (name == "PERRTstar") return std::make_shared<PERRTstar>(si, requireEstimator(name, context), context.obstacles);
  if (name == "PFRRTstar") return std::make_shared<PFRRTstar>(si, requireEstimator(name, context), context.obstacles);
  if (name == "ProRRTstar")
    return std::make_shared<ProRRTstar>(si, requireEstimator(name, context), context.obstacles);
  if (name == "PrevMapRRTstar") return allocatePrevMap(si, requireEstimator(name, context), context.prev_map);
  if (name == "RRTstar") return std::make_shared<ompl::geometric::RRTstar>(si);
  if (name == "InformedRRTstar") {
    auto planner = std::make_shared<ompl::geometric::InformedRRTstar>(si);
    planner->setTreePruning(false);
    planner->setPrunedMeasure(false);
    return planner;
  }
  if (name == "BITstar") {
    auto planner = std::make_shared<ompl::geometric::BITstar>(si);
    planner->setUseKNearest(false);  // the r-disc version: OMPL renames a k-nearest BIT* to "kBITstar"
    return planner;
  }
  throw InputError("unknown planner '" + name + "'; known planners: " + joined(knownPlannerNames()));
}

namespace {

// Sets one declared parameter. \throws InputError naming the entry for a value that does
// not parse or that the planner rejects.
void setDeclaredParameter(ompl::base::Planner& planner, const IniEntry& e) {
  auto& params = planner.params();
  // OMPL reads every bool but "", "0" and "false" (some spellings) as true: "2", "yes" and
  // "flase" would all switch an option on.
  if (dynamic_cast<const ompl::base::SpecificParam<bool>*>(params.getParams().at(e.key).get()) != nullptr)
    entryBoolean(e, "planner '" + planner.getName() + "'");  // OMPL reads those four as meant
  bool accepted = false;
  try {
    accepted = params.setParam(e.key, e.value);
  } catch (const InputError& error) {  // a checking setter: its message names the limits
    throwEntryError(e, error.what());
  } catch (const std::runtime_error& error) {  // OMPL's parser: not a number it reads ("nan", "x")
    throwEntryError(e, "not a value planner '" + planner.getName() + "' reads (" + error.what() + ")");
  }
  if (!accepted)
    throwEntryError(e, "rejected by planner '" + planner.getName() + "' (range " +
                           params[e.key].getRangeSuggestion() + ")");
}

}  // namespace

void setPlannerParameters(ompl::base::Planner& planner, const std::vector<IniEntry>& entries) {
  for (const IniEntry& e : entries) {  // in order: the first bad entry is the one reported
    if (!planner.params().hasParam(e.key)) {
      std::vector<std::string> names;
      planner.params().getParamNames(names);
      throwEntryError(e, "unknown parameter of planner '" + planner.getName() + "' (known: " + joined(names) + ")");
    }
    setDeclaredParameter(planner, e);
  }
}

std::vector<IniEntry> setDeclaredPlannerParameters(ompl::base::Planner& planner,
                                                   const std::vector<IniEntry>& entries) {
  std::vector<IniEntry> undeclared;
  for (const IniEntry& e : entries) {
    if (planner.params().hasParam(e.key)) setDeclaredParameter(planner, e);
    else undeclared.push_back(e);
  }
  return undeclared;
}

}  // namespace pe_rrtstar::ompl_layer
