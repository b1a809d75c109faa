#include "run_command.h"
#include "test_clouds.h"

#include <Eigen/Cholesky>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pe_rrtstar {
namespace {

std::string readText(const std::string& file) {
  std::ifstream in(file);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

const std::string kPerrt = PERRT_EXECUTABLE;

test::CommandResult perrt(const std::string& args) { return test::runCommand("'" + kPerrt + "' " + args); }

class PerrtEstimate : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = std::make_unique<test::TempDir>();
    const auto r = perrt("scene --preset flat_grass --seed 4 --size 10 10 --resolution 0.04 --out '" +
                         dir_->path("s") + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    test::writeText(dir_->path("q.csv"), "x,y\n0,0\n1.5,-2\n-3,3.25\n100,100\n");
  }
  static void TearDownTestSuite() { dir_.reset(); }
  static std::string inputs() {
    return "--map '" + dir_->path("s/map.pcd") + "' --trajectory '" + dir_->path("s/trajectory.tum") +
           "' --queries '" + dir_->path("q.csv") + "'";
  }
  static std::string path(const std::string& n) { return dir_->path(n); }
  static std::unique_ptr<test::TempDir> dir_;
};
std::unique_ptr<test::TempDir> PerrtEstimate::dir_;

TEST_F(PerrtEstimate, WritesOneRowPerQueryWithTheDocumentedHeader) {
  const auto r = perrt("estimate " + inputs() + " --out '" + path("e.csv") + "' --hyper-out '" + path("h.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(path("e.csv"));
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "x,y,z,roll,pitch,var_z,var_roll,var_pitch,z_surf,h,tau,obstacle");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 4);
  std::ifstream h(path("h.json"));
  const auto j = nlohmann::json::parse(h);
  for (const char* k : {"l", "sf2", "sn2", "Omega", "nlml", "X", "Y", "Y_mean"}) EXPECT_TRUE(j["pro"].contains(k)) << k;
  for (const char* k : {"l", "sf2", "noise", "nlml", "X", "Y", "Y_mean"}) EXPECT_TRUE(j["depth"].contains(k)) << k;
  EXPECT_EQ(j["pro"]["Omega"].size(), 3u);
  EXPECT_EQ(j["depth"]["noise"].size(), j["depth"]["Y"].size());
  // calibrate_angles is off by default: the factors are neutral and measured on nothing.
  EXPECT_EQ(j["depth"]["angle_variance_scale"]["roll"].get<double>(), 1.0);
  EXPECT_EQ(j["depth"]["angle_variance_scale"]["contacts"].get<int>(), 0);
  // depth_trend is on by default: the line and the point count of every contact.
  const auto& trend = j["depth"]["trend"];
  ASSERT_TRUE(trend.is_object()) << j["depth"].dump();
  for (const char* k : {"intercept", "slope", "residual_variance", "unscaled_covariance", "contacts", "K"})
    EXPECT_TRUE(trend.contains(k)) << k;
  EXPECT_EQ(trend["K"].size(), j["depth"]["Y"].size());
  const auto on = perrt("estimate " + inputs() + " --set estimator.calibrate_angles=1 --out '" + path("e1.csv") +
                        "' --hyper-out '" + path("h1.json") + "'");
  ASSERT_EQ(on.exit_code, 0) << on.err;
  std::ifstream h1(path("h1.json"));
  const auto scale = nlohmann::json::parse(h1)["depth"]["angle_variance_scale"];
  EXPECT_GE(scale["roll"].get<double>(), 1.0);
  EXPECT_GE(scale["pitch"].get<double>(), 1.0);
  EXPECT_EQ(scale["contacts"].get<std::size_t>(), j["depth"]["Y"].size());
  ASSERT_NE(readText(path("e1.csv")), readText(path("e.csv"))) << "the switch shows in E.csv";
  // The bare form of issue 5 (NAME=VALUE) is the estimator's parameter: the same output.
  const auto bare = perrt("estimate " + inputs() + " --set calibrate_angles=1 --out '" + path("e2.csv") + "'");
  ASSERT_EQ(bare.exit_code, 0) << bare.err;
  EXPECT_EQ(readText(path("e2.csv")), readText(path("e1.csv")));
  const auto flat = perrt("estimate " + inputs() + " --set depth_trend=0 --out '" + path("e3.csv") +
                          "' --hyper-out '" + path("h3.json") + "'");
  ASSERT_EQ(flat.exit_code, 0) << flat.err;
  std::ifstream h3(path("h3.json"));
  const auto flat_json = nlohmann::json::parse(h3);
  EXPECT_TRUE(flat_json["depth"]["trend"].is_null());
  // tilt_trend: an object when its slope passed the significance test, else null; never
  // without the switch.
  ASSERT_TRUE(j["depth"].contains("tilt_trend"));
  if (!j["depth"]["tilt_trend"].is_null()) {
    for (const char* k : {"slope", "slope_variance", "radius", "max_gradient", "contacts"}) {
      EXPECT_TRUE(j["depth"]["tilt_trend"].contains(k)) << k;
    }
  }
  const auto untilted = perrt("estimate " + inputs() + " --set tilt_trend=0 --out '" + path("e4.csv") +
                              "' --hyper-out '" + path("h4.json") + "'");
  ASSERT_EQ(untilted.exit_code, 0) << untilted.err;
  std::ifstream h4(path("h4.json"));
  EXPECT_TRUE(nlohmann::json::parse(h4)["depth"]["tilt_trend"].is_null());
}

// H.json is enough to recompute the predictions: in pro mode E.csv's z and var_z are the
// Pro-Plane's, m = k*ᵀK′⁻¹(Y − Ȳ) + Ȳ and var = Ω_zz (sf2 − k*ᵀK′⁻¹k*).
TEST_F(PerrtEstimate, HyperparametersRecomputeTheProPrediction) {
  const auto r = perrt("estimate " + inputs() + " --mode pro --out '" + path("p.csv") + "' --hyper-out '" +
                       path("p.json") + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream h(path("p.json"));
  const auto pro = nlohmann::json::parse(h)["pro"];
  const auto n = static_cast<Eigen::Index>(pro["X"].size());
  const double l = pro["l"], sf2 = pro["sf2"], sn2 = pro["sn2"];
  Eigen::MatrixXd x(n, 2), k(n, n);
  Eigen::VectorXd y(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    x(i, 0) = pro["X"][i][0];
    x(i, 1) = pro["X"][i][1];
    y(i) = pro["Y"][i][0].get<double>() - pro["Y_mean"][0].get<double>();
  }
  auto kernel = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return sf2 * std::exp(-(a - b).squaredNorm() / (2 * l * l));
  };
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) k(i, j) = kernel(x.row(i), x.row(j)) + (i == j ? sn2 : 0.0);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(k);
  // E.csv has nan where a mode has no value (z_surf in pro mode): read it field by field.
  std::ifstream csv(path("p.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<std::vector<double>> rows;
  while (std::getline(csv, line)) {
    std::vector<double> values;
    std::stringstream fields(line);
    for (std::string f; std::getline(fields, f, ',');) values.push_back(std::strtod(f.c_str(), nullptr));
    rows.push_back(values);
  }
  ASSERT_EQ(rows.size(), 4u);
  for (std::size_t row = 0; row < 3; ++row) {
    const Eigen::Vector2d q(rows[row][0], rows[row][1]);
    Eigen::VectorXd ks(n);
    for (Eigen::Index i = 0; i < n; ++i) ks(i) = kernel(x.row(i), q);
    const double mean = ks.dot(ldlt.solve(y)) + pro["Y_mean"][0].get<double>();
    const double var = pro["Omega"][0][0].get<double>() * std::max(0.0, sf2 - ks.dot(ldlt.solve(ks)));
    EXPECT_NEAR(rows[row][2], mean, 1e-6) << row;
    EXPECT_NEAR(rows[row][5], var, 1e-6 + 1e-4 * var) << row;
  }
}

TEST_F(PerrtEstimate, BadArgumentsAreClearErrors) {
  // Each bad option on an otherwise good command: exit 1 and a message containing `text`.
  const auto fails_with = [&](const std::string& option, const std::string& text) {
    const auto result = perrt("estimate " + inputs() + " --out '" + path("x.csv") + "' " + option);
    EXPECT_EQ(result.exit_code, 1) << option;
    EXPECT_NE(result.err.find(text), std::string::npos) << option << ": " << result.err;
  };
  fails_with("--mode magic", "unknown estimator mode 'magic'");
  fails_with("--set estimator.plane_radius=-1", "radius");
  fails_with("--set estimator.alpha_slope=0.9", "sum to 1");
  fails_with("--set estimator.nonsense=1", "--set: estimator.nonsense");
  fails_with("--set plane_radius=-0.5", "radius");
  fails_with("--set =1", "expected section.key=value");
  test::writeText(path("bad.csv"), "x,y\n1,2\n3,oops\n");
  auto r = perrt("estimate --map '" + path("s/map.pcd") + "' --trajectory '" + path("s/trajectory.tum") + "' --queries '" +
            path("bad.csv") + "' --out '" + path("x.csv") + "'");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find(path("bad.csv")), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("3"), std::string::npos) << "names the line: " << r.err;
  r = perrt("estimate --trajectory '" + path("s/trajectory.tum") + "' --queries '" + path("q.csv") + "' --out '" +
            path("x.csv") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--map is required"), std::string::npos) << r.err;
  EXPECT_FALSE(std::ifstream(path("x.csv")).good()) << "no output from a failed run";
}

}  // namespace
}  // namespace pe_rrtstar
