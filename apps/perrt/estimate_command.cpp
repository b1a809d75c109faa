// perrt estimate: S-Plane estimates at query points, as CSV, and the fitted GPs as JSON.

#include "cli.h"

#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/config/estimator_config.h"
#include "pe_rrtstar/estimation/splane_estimator.h"
#include "pe_rrtstar/gp/likelihood.h"
#include "pe_rrtstar/metrics/path_csv.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>

namespace po = boost::program_options;

namespace perrt {
namespace {

using pe_rrtstar::formatShortest;

std::string csvRow(const pe_rrtstar::TerrainEstimate& e) {
  const double nan = std::nan("");
  const bool s = e.has_surface;
  const auto& p = e.support;
  const double values[] = {e.x, e.y, s ? p.z : nan, s ? p.roll : nan, s ? p.pitch : nan,
                           s ? p.var_z : nan, s ? p.var_roll : nan, s ? p.var_pitch : nan,
                           e.surf.valid() ? e.surf.z() : nan, s ? e.vegetation_height : nan,
                           s ? e.traversability : 1.0};
  std::string row;
  for (double v : values) row += formatShortest(v) + ",";
  row += e.obstacle ? "1\n" : "0\n";
  return row;
}

nlohmann::json matrixJson(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json vectorJson(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// The full NLML (with the 2π term) of the Pro MV-GPR at its hyperparameters.
double proNegLogLikelihood(const pe_rrtstar::Proprioception& pro) {
  const auto& model = pro.model();
  const auto& h = model.hyperparameters();
  const Eigen::MatrixXd y = pro.trainingOutputs().rowwise() - model.outputMean();
  Eigen::VectorXd params(3 + pe_rrtstar::phiParameterCount(y.cols()));
  params << std::log(h.length_scale), std::log(h.signal_variance), std::log(h.noise_variance),
      pe_rrtstar::phiParametersFromOmega(h.omega);
  return pe_rrtstar::mvgprNegLogLikelihood(pro.trainingInputs(), y, params, nullptr);
}

double depthNegLogLikelihood(const pe_rrtstar::VegetationDepth& depth) {
  const auto& model = depth.fit().model;
  const auto& h = model.hyperparameters();
  const Eigen::VectorXd y = depth.gpTargets().array() - model.outputMean()(0);
  const Eigen::Vector3d params(std::log(h.length_scale), std::log(h.signal_variance),
                               std::log(h.noise_variance / h.signal_variance));
  return pe_rrtstar::heteroscedasticNegLogLikelihood(depth.inputs(), y, depth.noise(), params, nullptr);
}

// The depth's line in the Surf-Plane point count K (null without one): the GP's targets are
// Y − (intercept + slope·K) − Y_mean, and Ĥ(x) = intercept + slope·K(x) + Y_mean + k*ᵀK′⁻¹(…).
nlohmann::json trendJson(const pe_rrtstar::VegetationDepth& depth) {
  const pe_rrtstar::DepthTrend& t = depth.trend();
  if (t.contacts == 0) return nullptr;
  return {{"intercept", t.intercept},
          {"slope", t.slope},
          {"residual_variance", t.residual_variance},
          {"unscaled_covariance", matrixJson(t.unscaled_covariance)},
          {"contacts", t.contacts},
          {"K", vectorJson(depth.features())}};
}

// The Surf-Plane's tilt in its density gradient (null without one): the EP-Plane's
// gradient is the Surf-Plane's less slope·∇K, shortened to at most 4Ĥ/radius.
nlohmann::json tiltJson(const pe_rrtstar::TiltTrend& t) {
  if (t.contacts == 0) return nullptr;
  return {{"slope", t.slope}, {"slope_variance", t.slope_variance}, {"radius", t.radius},
          {"max_gradient", t.max_gradient}, {"contacts", t.contacts}};
}

nlohmann::json hyperJson(const pe_rrtstar::SPlaneEstimator& est) {
  nlohmann::json out;
  const auto& pro = est.proprioception();
  const auto& h = pro.model().hyperparameters();
  out["pro"] = {{"l", h.length_scale},       {"sf2", h.signal_variance},
                {"sn2", h.noise_variance},   {"Omega", matrixJson(h.omega)},
                {"nlml", proNegLogLikelihood(pro)}, {"X", matrixJson(pro.trainingInputs())},
                {"Y", matrixJson(pro.trainingOutputs())}, {"Y_mean", matrixJson(pro.model().outputMean())[0]}};
  const auto* depth = est.vegetationDepth();
  if (depth && depth->trained()) {
    const auto& d = depth->fit().model.hyperparameters();
    Eigen::VectorXd noise = depth->noise().array() + d.noise_variance;
    out["depth"] = {{"l", d.length_scale},       {"sf2", d.signal_variance},
                    {"noise", vectorJson(noise)}, {"nlml", depthNegLogLikelihood(*depth)},
                    {"X", matrixJson(depth->inputs())}, {"Y", vectorJson(depth->depth())},
                    {"Y_mean", depth->fit().model.outputMean()(0)},
                    {"angle_variance_scale",
                     {{"roll", depth->angleScale().roll}, {"pitch", depth->angleScale().pitch},
                      {"contacts", depth->angleScale().contacts}}},
                    {"trend", trendJson(*depth)},
                    {"tilt_trend", tiltJson(depth->tiltTrend())}};
  } else {
    out["depth"] = nullptr;
  }
  return out;
}

}  // namespace

int runEstimate(const std::vector<std::string>& args) {
  std::string map_path, trajectory_path, queries_path, out_path, mode, config_path, hyper_path;
  std::vector<std::string> sets;
  po::options_description options("options");
  options.add_options()
      ("map", po::value(&map_path), "point-cloud map, PCD or PLY (not needed in pro mode)")
      ("trajectory", po::value(&trajectory_path)->required(), "the robot's previous trajectory, TUM")
      ("queries", po::value(&queries_path)->required(), "CSV with header x,y: the query points")
      ("out", po::value(&out_path)->required(),
       "CSV written: x,y,z,roll,pitch,var_z,var_roll,var_pitch,z_surf,h,tau,obstacle (nan where no surface)")
      ("mode", po::value(&mode), "pe (default), pf or pro; overrides the configuration")
      ("config", po::value(&config_path), "configuration file; its [estimator] section is read")
      ("set", po::value(&sets)->composing(), "NAME=VALUE (or estimator.NAME=VALUE) override, repeatable")
      ("hyper-out", po::value(&hyper_path), "JSON written with both fitted GPs");
  po::variables_map vm;
  if (!parseOptions("estimate", "--trajectory T.tum --queries Q.csv --out E.csv [--map M] [options]", options, {},
                    args, vm, std::cout))
    return kOk;

  pe_rrtstar::IniFile config = config_path.empty() ? pe_rrtstar::IniFile() : pe_rrtstar::IniFile::read(config_path);
  // `perrt estimate` reads only [estimator]: a bare NAME=VALUE is estimator.NAME=VALUE.
  for (const auto& s : sets) config.override(s, "estimator");
  if (!mode.empty()) config.override("estimator.mode=" + mode);
  pe_rrtstar::EstimatorParameters params;
  pe_rrtstar::applyEstimatorConfig(config, params);

  std::shared_ptr<const pe_rrtstar::PointCloudMap> map;
  if (params.mode != pe_rrtstar::EstimatorMode::kPro) {
    if (map_path.empty()) throw UsageError("--map is required in mode '" + std::string(estimatorModeName(params.mode)) + "'");
    map = std::make_shared<const pe_rrtstar::PointCloudMap>(pe_rrtstar::PointCloudMap::load(map_path));
    warnIfMapTooSparse("estimate", map_path, *map, params.surf);
  }
  const auto trajectory = pe_rrtstar::readTumFile(trajectory_path);
  const auto queries = pe_rrtstar::readPathCsv(queries_path).xy();
  const pe_rrtstar::SPlaneEstimator estimator(map, trajectory, params);

  std::string csv = "x,y,z,roll,pitch,var_z,var_roll,var_pitch,z_surf,h,tau,obstacle\n";
  for (const auto& q : queries) csv += csvRow(estimator.estimate(q.x(), q.y()));
  pe_rrtstar::writeTextFileAtomically(out_path, csv);
  if (!hyper_path.empty()) pe_rrtstar::writeTextFileAtomically(hyper_path, hyperJson(estimator).dump(1) + "\n");
  std::cerr << "perrt estimate: " << queries.size() << " estimates (" << estimatorModeName(params.mode) << ") to "
            << out_path << "\n";
  return kOk;
}

}  // namespace perrt
