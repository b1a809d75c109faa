#pragma once
// Synthetic clouds and temporary files for the tests.

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pe_rrtstar::test {

/// Points of the plane z = z0 + gx·x + gy·y on a square grid of `spacing` metres covering
/// [cx−half, cx+half] × [cy−half, cy+half], with Gaussian vertical noise of `sigma` metres.
std::vector<Eigen::Vector3d> tiltedPlane(double cx, double cy, double half, double spacing, double z0, double gx,
                                         double gy, double sigma = 0.0, std::uint64_t seed = 1);

/// Points on the surface of a vertical cylinder (a trunk) of `radius` at (cx, cy), from
/// z_bottom to z_top, `spacing` metres apart around and along it.
std::vector<Eigen::Vector3d> trunk(double cx, double cy, double radius, double z_bottom, double z_top,
                                   double spacing);

/// A fresh empty directory under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string path(const std::string& name) const { return dir_ + "/" + name; }

 private:
  std::string dir_;
};

/// Writes `text` to `path` as is.
void writeText(const std::string& path, const std::string& text);

/// Standard normal sample from two uniforms (Box–Muller), for seeded test noise.
double gaussian(std::uint64_t& state);

}  // namespace pe_rrtstar::test
