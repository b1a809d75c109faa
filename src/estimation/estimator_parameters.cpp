#include "pe_rrtstar/estimation/estimator_parameters.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <sstream>

namespace pe_rrtstar {
namespace {

double parseNumber(const std::string& name, const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  while (end && (*end == ' ' || *end == '\t')) ++end;
  if (text.empty() || end == begin || *end != '\0' || errno == ERANGE)
    throw InputError("estimator parameter '" + name + "': '" + text + "' is not a number");
  return v;
}

std::size_t parseCount(const std::string& name, const std::string& text) {
  const double v = parseNumber(name, text);
  if (!(v >= 0.0) || v != std::floor(v) || v > 1e12)
    throw InputError("estimator parameter '" + name + "': '" + text + "' is not a non-negative integer");
  return static_cast<std::size_t>(v);
}

bool parseSwitch(const char* name, const std::string& value) {
  if (value == "1" || value == "true" || value == "on") return true;
  if (value == "0" || value == "false" || value == "off") return false;
  throw InputError(std::string("estimator parameter '") + name + "': '" + value + "' is not 0/1, true/false or on/off");
}

std::string formatNumber(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

struct Entry {
  const char* name;
  const char* description;
  std::function<void(EstimatorParameters&, const std::string&)> set;
  std::function<std::string(const EstimatorParameters&)> get;
};

// A real-valued parameter reached through `field`.
template <class Field>
Entry real(const char* name, const char* description, Field field) {
  return {name, description,
          [name, field](EstimatorParameters& p, const std::string& v) { field(p) = parseNumber(name, v); },
          [field](const EstimatorParameters& p) { return formatNumber(field(p)); }};
}

template <class Field>
Entry count(const char* name, const char* description, Field field) {
  return {name, description,
          [name, field](EstimatorParameters& p, const std::string& v) { field(p) = parseCount(name, v); },
          [field](const EstimatorParameters& p) {
            return std::to_string(field(p));
          }};
}

// An on/off parameter reached through `field`, written 0/1.
template <class Field>
Entry toggle(const char* name, const char* description, Field field) {
  return {name, description,
          [name, field](EstimatorParameters& p, const std::string& v) { field(p) = parseSwitch(name, v); },
          [field](const EstimatorParameters& p) { return std::string(field(p) ? "1" : "0"); }};
}

const std::vector<Entry>& table() {
  using P = EstimatorParameters;
  static const std::vector<Entry> entries = {
      {"mode", "pe (fusion, the paper), pf (plane fit on the cloud) or pro (proprioception only)",
       [](P& p, const std::string& v) { p.mode = parseEstimatorMode(v); },
       [](const P& p) { return std::string(estimatorModeName(p.mode)); }},
      real("plane_radius", "radius of the Surf-Plane's disc of map points, m", [](auto& p) -> auto& { return p.surf.radius; }),
      real("inlier_threshold", "RANSAC inlier distance of the Surf-Plane, m", [](auto& p) -> auto& { return p.surf.inlier_threshold; }),
      real("refine_sigmas", "band of the Surf-Plane's final least-squares fit, in robust standard deviations of its points (0: the RANSAC band)", [](auto& p) -> auto& { return p.surf.refine_sigmas; }),
      real("tilt_radius_factor", "the Surf-Plane's tilt and density gradient (for tilt_trend) are fitted over this many plane radii (>= 1; 1: the plane's own disc)", [](auto& p) -> auto& { return p.surf.tilt_radius_factor; }),
      real("coarse_map_tilt_radius", "on a map coarser than 2 cm the tilt disc is at least this times sqrt(map_resolution / 0.02 m), the tilt noise of this disc at 2 cm, m (0: off)", [](auto& p) -> auto& { return p.coarse_map_tilt_radius; }),
      real("floor_window", "points more than overhead_clearance above the lowest return within this distance are left out before the Surf-Plane fit, m (0: off)", [](auto& p) -> auto& { return p.surf.floor_window; }),
      count("min_points", "fewer map points in the disc: no Surf-Plane", [](auto& p) -> auto& { return p.surf.min_points; }),
      real("overhead_clearance", "points higher above the Surf-Plane are overhead (canopy), ignored, m", [](auto& p) -> auto& { return p.surf.overhead_clearance; }),
      real("rigid_height", "a column of the density gradient's disc with a point higher above the Surf-Plane is rigid (a trunk's side) and left out of the gradient, m", [](auto& p) -> auto& { return p.surf.rigid_height; }),
      real("kappa_roll", "kappa_r of the Surf-Plane's roll variance, rad^2/m^2", [](auto& p) -> auto& { return p.surf.kappa_roll; }),
      real("kappa_pitch", "kappa_p of the Surf-Plane's pitch variance, rad^2/m^2", [](auto& p) -> auto& { return p.surf.kappa_pitch; }),
      real("h_crit", "vegetation height above which a location is an obstacle, m", [](auto& p) -> auto& { return p.traversability.h_crit; }),
      real("obstacle_fraction", "share of disc points above h_crit over the S-Plane that is an obstacle", [](auto& p) -> auto& { return p.traversability.obstacle_fraction; }),
      real("s_crit", "steepest traversable slope, rad", [](auto& p) -> auto& { return p.traversability.s_crit; }),
      real("eps_crit", "largest acceptable uncertainty epsilon", [](auto& p) -> auto& { return p.traversability.eps_crit; }),
      real("alpha_slope", "weight alpha_1 of the slope in tau", [](auto& p) -> auto& { return p.traversability.alpha_slope; }),
      real("alpha_uncertainty", "weight alpha_2 of the uncertainty in tau", [](auto& p) -> auto& { return p.traversability.alpha_uncertainty; }),
      real("alpha_height", "weight alpha_3 of the vegetation height in tau", [](auto& p) -> auto& { return p.traversability.alpha_height; }),
      real("mu", "weight of the angular variances in epsilon, m^2/rad^2", [](auto& p) -> auto& { return p.traversability.mu; }),
      real("base_height", "odometry origin above the ground contact, along the body z axis, m", [](auto& p) -> auto& { return p.base_height; }),
      real("pose_variance_z", "variance of a pose's contact height, m^2", [](auto& p) -> auto& { return p.pose_variance_z; }),
      count("training_size", "poses in the GP training window (the last N)", [](auto& p) -> auto& { return p.training.capacity; }),
      real("training_spacing", "path length between training poses, m", [](auto& p) -> auto& { return p.training.spacing; }),
      real("map_resolution", "map point spacing, m (pf mode's sparsity, coarse_map_tilt_radius)", [](auto& p) -> auto& { return p.map_resolution; }),
      count("cache_capacity", "estimates cached per estimator (0: no cache)", [](auto& p) -> auto& { return p.cache_capacity; }),
      toggle("calibrate_angles", "1: scale the EP-Plane's angle variances by their error against the Pro-Plane along the trajectory; 0: kappa only",
             [](auto& p) -> auto& { return p.calibrate_angles; }),
      toggle("depth_trend", "1: the vegetation depth GP rides on a line in the Surf-Plane's point count, fitted along the trajectory; 0: on a constant (the paper)",
             [](auto& p) -> auto& { return p.depth_trend; }),
      toggle("tilt_trend", "1: the EP-Plane's angles are the Surf-Plane's less the tilt its density gradient predicts, fitted along the trajectory; 0: the Surf-Plane's (the paper)",
             [](auto& p) -> auto& { return p.tilt_trend; }),
      count("support_floor_rank", "pe: the S-Plane is lowered to the N-th lowest return of its disc when that lies more than support_floor_margin below it (0: off)",
            [](auto& p) -> auto& { return p.support_floor_rank; }),
      real("support_floor_margin", "pe: how far below the S-Plane the support_floor_rank-th lowest return must lie to lower it, m", [](auto& p) -> auto& { return p.support_floor_margin; }),
      toggle("ring_tilt", "pe: 1: a steep EP-Plane over a curved top takes its tilt from the support heights on a ring of the tilt disc's radius (bush rims); 0: off",
             [](auto& p) -> auto& { return p.ring_tilt; }),
      real("ring_tilt_slope", "pe: ring_tilt applies where the EP-Plane is at least this steep, rad", [](auto& p) -> auto& { return p.ring_tilt_slope; }),
      real("ring_tilt_roughness", "pe: ring_tilt applies where the Surf-Plane's RMS height residual is at least this, m (below it, angle_gate trusts the top's tilt)", [](auto& p) -> auto& { return p.ring_tilt_roughness; }),
      real("angle_gate", "pe: where the EP- and Pro-Plane's roll or pitch differ by more than this many combined standard deviations, the tilt is re-read from the ring and, over a smooth top, the Pro-Plane is no surer of the angle than the difference (0: off)",
           [](auto& p) -> auto& { return p.angle_gate; }),
      {"seed", "seed of the RANSAC and of the GP restarts",
       [](P& p, const std::string& v) { p.surf.seed = p.gp.seed = parseCount("seed", v); },
       [](const P& p) { return std::to_string(p.surf.seed); }},
  };
  return entries;
}

const Entry& find(const std::string& name) {
  for (const Entry& e : table())
    if (name == e.name) return e;
  std::string known;
  for (const Entry& e : table()) known += std::string(known.empty() ? "" : ", ") + e.name;
  throw InputError("unknown estimator parameter '" + name + "' (known: " + known + ")");
}

}  // namespace

EstimatorMode parseEstimatorMode(const std::string& name) {
  if (name == "pe") return EstimatorMode::kPe;
  if (name == "pf") return EstimatorMode::kPf;
  if (name == "pro") return EstimatorMode::kPro;
  throw InputError("unknown estimator mode '" + name + "' (known: pe, pf, pro)");
}

const char* estimatorModeName(EstimatorMode mode) {
  switch (mode) {
    case EstimatorMode::kPe: return "pe";
    case EstimatorMode::kPf: return "pf";
    case EstimatorMode::kPro: return "pro";
  }
  return "?";
}

void EstimatorParameters::set(const std::string& name, const std::string& value) { find(name).set(*this, value); }

std::string EstimatorParameters::get(const std::string& name) const { return find(name).get(*this); }

double EstimatorParameters::minTiltRadius() const {
  constexpr double kReferenceResolution = 0.02;  // the map the defaults were chosen on, m
  if (!(map_resolution > kReferenceResolution)) return 0.0;
  return coarse_map_tilt_radius * std::sqrt(map_resolution / kReferenceResolution);
}

std::vector<std::pair<std::string, std::string>> EstimatorParameters::describe() {
  std::vector<std::pair<std::string, std::string>> out;
  for (const Entry& e : table()) out.emplace_back(e.name, e.description);
  return out;
}

void EstimatorParameters::validate() const {
  surf.validate();
  traversability.validate();
  training.validate();
  gp.validate();
  auto require = [](bool ok, const char* name, double v, const char* rule) {
    if (ok) return;
    std::ostringstream os;
    os << "estimator parameter '" << name << "' " << rule << " (got " << v << ")";
    throw InputError(os.str());
  };
  require(base_height >= 0.0 && std::isfinite(base_height), "base_height", base_height, "must be finite and >= 0 m");
  require(pose_variance_z > 0.0 && std::isfinite(pose_variance_z), "pose_variance_z", pose_variance_z,
          "must be finite and > 0 m^2");
  require(map_resolution > 0.0 && std::isfinite(map_resolution), "map_resolution", map_resolution,
          "must be finite and > 0 m");
  require(support_floor_margin >= 0.0 && std::isfinite(support_floor_margin), "support_floor_margin",
          support_floor_margin, "must be finite and >= 0 m");
  require(ring_tilt_slope >= 0.0 && ring_tilt_slope <= kPi / 2.0, "ring_tilt_slope", ring_tilt_slope,
          "must lie in [0, pi/2] rad");
  require(ring_tilt_roughness >= 0.0 && std::isfinite(ring_tilt_roughness), "ring_tilt_roughness",
          ring_tilt_roughness, "must be finite and >= 0 m");
  require(coarse_map_tilt_radius >= 0.0 && std::isfinite(coarse_map_tilt_radius), "coarse_map_tilt_radius",
          coarse_map_tilt_radius, "must be finite and >= 0 m (0: off)");
  require(angle_gate >= 0.0 && std::isfinite(angle_gate), "angle_gate", angle_gate,
          "must be finite and >= 0 standard deviations (0: off)");
  require(support_floor_rank <= kMaxSupportFloorRank, "support_floor_rank", static_cast<double>(support_floor_rank),
          ("must be at most " + std::to_string(kMaxSupportFloorRank) + " (0: off)").c_str());
}

}  // namespace pe_rrtstar
