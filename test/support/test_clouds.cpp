#include "test_clouds.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/random.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pe_rrtstar::test {

double gaussian(std::uint64_t& state) {
  SplitMix64 rng(state);
  state = rng.next();
  const double u1 = 1.0 - rng.uniform();
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

std::vector<Eigen::Vector3d> tiltedPlane(double cx, double cy, double half, double spacing, double z0, double gx,
                                         double gy, double sigma, std::uint64_t seed) {
  std::vector<Eigen::Vector3d> pts;
  const int n = static_cast<int>(std::floor(2.0 * half / spacing + 1e-9));
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      const double dx = -half + i * spacing, dy = -half + j * spacing;
      const double noise = sigma > 0.0 ? sigma * gaussian(seed) : 0.0;
      pts.emplace_back(cx + dx, cy + dy, z0 + gx * dx + gy * dy + noise);
    }
  }
  return pts;
}

std::vector<Eigen::Vector3d> trunk(double cx, double cy, double radius, double z_bottom, double z_top,
                                   double spacing) {
  std::vector<Eigen::Vector3d> pts;
  const int around = std::max(8, static_cast<int>(std::ceil(2.0 * kPi * radius / spacing)));
  for (double z = z_bottom; z <= z_top; z += spacing) {
    for (int k = 0; k < around; ++k) {
      const double a = 2.0 * kPi * k / around;
      pts.emplace_back(cx + radius * std::cos(a), cy + radius * std::sin(a), z);
    }
  }
  return pts;
}

TempDir::TempDir() {
  const auto base = std::filesystem::temp_directory_path();
  std::uint64_t state = static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(this)) ^
                        static_cast<std::uint64_t>(std::filesystem::file_time_type::clock::now().time_since_epoch().count());
  for (int attempt = 0; attempt < 100; ++attempt) {
    const auto candidate = base / ("pe_rrtstar_test_" + std::to_string(SplitMix64(state + attempt).next()));
    if (std::filesystem::create_directory(candidate)) {
      dir_ = candidate.string();
      return;
    }
  }
  throw std::runtime_error("cannot create a temporary directory");
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace pe_rrtstar::test
