#include "pe_rrtstar/scene/ground_truth.h"

#include "pe_rrtstar/config/ini_file.h"
#include "pe_rrtstar/common/error.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace pe_rrtstar {
namespace {

namespace fs = std::filesystem;

std::vector<Obstacle> readObstacles(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open obstacle file '" + path + "'");
  nlohmann::json j;
  try {
    in >> j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError("'" + path + "' is not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("obstacles") || !j["obstacles"].is_array())
    throw InputError("'" + path + "': expected an object with an array 'obstacles'");
  std::vector<Obstacle> out;
  std::size_t index = 0;
  for (const auto& o : j["obstacles"]) {
    const std::string where = "'" + path + "': obstacles[" + std::to_string(index++) + "]";
    Obstacle ob;
    try {
      ob.kind = o.at("kind").get<std::string>();
      ob.x = o.at("x").get<double>();
      ob.y = o.at("y").get<double>();
      ob.radius = o.at("radius").get<double>();
      ob.height = o.at("height").get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(where + ": needs kind (string), x, y, radius, height (numbers): " + e.what());
    }
    if (!std::isfinite(ob.x) || !std::isfinite(ob.y) || !(ob.radius >= 0.0) || !std::isfinite(ob.height))
      throw InputError(where + ": non-finite coordinate or negative radius");
    out.push_back(ob);
  }
  return out;
}

}  // namespace

GroundTruth::GroundTruth(Grid2D ground_height, Grid2D normal_x, Grid2D normal_y, Grid2D normal_z,
                         Grid2D vegetation_height, std::vector<Obstacle> obstacles)
    : height_(std::move(ground_height)),
      nx_(std::move(normal_x)),
      ny_(std::move(normal_y)),
      nz_(std::move(normal_z)),
      vegetation_(std::move(vegetation_height)),
      obstacles_(std::move(obstacles)) {
  if (!height_.sameLayout(nx_) || !height_.sameLayout(ny_) || !height_.sameLayout(nz_) ||
      !height_.sameLayout(vegetation_))
    throw InputError("ground-truth grids differ in size, origin or cell size");
}

GroundTruth GroundTruth::load(const std::string& path) {
  fs::path cfg(path);
  if (fs::is_directory(cfg)) cfg /= "scene.cfg";
  if (!fs::is_regular_file(cfg))
    throw InputError("scene '" + path + "' not found: expected a scene directory written by 'perrt scene' or its scene.cfg");
  const std::string cfg_name = cfg.string();
  const IniFile ini = IniFile::read(cfg_name);
  const fs::path base = cfg.parent_path();
  auto file = [&](const std::string& key) {
    const IniEntry* e = ini.find("scene", key);
    if (!e) throw InputError("'" + cfg_name + "': missing key 'scene." + key + "'");
    return (base / e->value).string();
  };
  return GroundTruth(readAsciiGrid(file("ground_height")), readAsciiGrid(file("ground_normal_x")),
                     readAsciiGrid(file("ground_normal_y")), readAsciiGrid(file("ground_normal_z")),
                     readAsciiGrid(file("vegetation_height")), readObstacles(file("obstacles")));
}

GroundTruth GroundTruth::sample(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper, double cell,
                                const std::function<double(double, double)>& height,
                                const std::function<Eigen::Vector3d(double, double)>& normal,
                                const std::function<double(double, double)>& vegetation_height,
                                std::vector<Obstacle> obstacles) {
  if (!(cell > 0.0)) throw InputError("ground-truth cell must be > 0");
  const auto cols = static_cast<std::size_t>(std::llround((upper.x() - lower.x()) / cell)) + 1;
  const auto rows = static_cast<std::size_t>(std::llround((upper.y() - lower.y()) / cell)) + 1;
  std::vector<Grid2D> g(5, Grid2D(cols, rows, lower.x(), lower.y(), cell));
  const double h = 1e-4;
  for (std::size_t j = 0; j < rows; ++j)
    for (std::size_t i = 0; i < cols; ++i) {
      const Eigen::Vector2d p = g[0].nodePosition(i, j);
      Eigen::Vector3d n;
      if (normal) {
        n = normal(p.x(), p.y()).normalized();
      } else {
        const double dx = (height(p.x() + h, p.y()) - height(p.x() - h, p.y())) / (2 * h);
        const double dy = (height(p.x(), p.y() + h) - height(p.x(), p.y() - h)) / (2 * h);
        n = Eigen::Vector3d(-dx, -dy, 1.0).normalized();
      }
      g[0].at(i, j) = height(p.x(), p.y());
      g[1].at(i, j) = n.x();
      g[2].at(i, j) = n.y();
      g[3].at(i, j) = n.z();
      g[4].at(i, j) = vegetation_height ? vegetation_height(p.x(), p.y()) : 0.0;
    }
  return GroundTruth(g[0], g[1], g[2], g[3], g[4], std::move(obstacles));
}

Eigen::Vector3d GroundTruth::groundNormal(double x, double y) const {
  Eigen::Vector3d n(nx_.bilinear(x, y), ny_.bilinear(x, y), nz_.bilinear(x, y));
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
}

double GroundTruth::slope(double x, double y) const {
  return std::acos(std::clamp(groundNormal(x, y).z(), -1.0, 1.0));
}

double GroundTruth::vegetationHeight(double x, double y) const { return std::max(0.0, vegetation_.bilinear(x, y)); }

}  // namespace pe_rrtstar
