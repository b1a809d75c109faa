// writePathPly(): the path and its S-Plane discs as an ASCII PLY mesh.

#include "pe_rrtstar/report/path_ply.h"

#include "pe_rrtstar/common/text_io.h"

#include "pe_rrtstar/common/angles.h"
#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/report/colour_scheme.h"

#include <Eigen/Geometry>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>

namespace pe_rrtstar {
namespace {

constexpr std::size_t kSegments = static_cast<std::size_t>(kPlyDiscSegments);
constexpr std::size_t kVerticesPerDisc = kSegments + 1;

void validateDisc(const PlyPlaneDisc& d, std::size_t k) {
  const std::string which = "path PLY: disc " + std::to_string(k);
  if (!d.center.allFinite() || !std::isfinite(d.orientation.roll) || !std::isfinite(d.orientation.pitch))
    throw InputError(which + " has a non-finite centre or roll/pitch");
  if (!std::isfinite(d.radius) || d.radius <= 0.0)
    throw InputError(which + " radius must be finite and > 0, got " + std::to_string(d.radius));
  if (!(d.tau >= 0.0 && d.tau <= 1.0)) throw InputError(which + " tau must be in [0, 1], got " + std::to_string(d.tau));
}

/// Appends v in the shortest form that reads back exactly, then a separator.
template <typename T>
void append(std::string& out, T v, char separator = ' ') {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
  out.push_back(separator);
}

void appendHeader(std::string& out, std::size_t discs) {
  out += "ply\nformat ascii 1.0\n";
  out += "comment PE-RRT* path: waypoint k owns vertices 17k (centre) .. 17k+16 (rim of its S-Plane disc)\n";
  out += "comment coordinates are absolute input-frame metres as doubles; colour is traversability tau, blue 0 .. red 1\n";
  out += "element vertex " + std::to_string(discs * kVerticesPerDisc) + "\n";
  out += "property double x\nproperty double y\nproperty double z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(discs * kSegments) + "\n";
  out += "property list uchar int vertex_indices\n";
  out += "element edge " + std::to_string(discs - 1) + "\n";
  out += "property int vertex1\nproperty int vertex2\n";
  out += "end_header\n";
}

void appendVertex(std::string& out, const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Rgba& c) {
  for (int i = 0; i < 3; ++i) append(out, p[i]);
  for (int i = 0; i < 3; ++i) append(out, static_cast<float>(n[i]));
  const auto byte = [](double v) { return static_cast<int>(std::lround(v * 255.0)); };
  append(out, byte(c.r));
  append(out, byte(c.g));
  append(out, byte(c.b), '\n');
}

/// Centre and rim vertices of one disc: rim i at angle 2πi/16 from the plane's forward
/// direction, counter-clockwise seen from above the plane.
void appendDiscVertices(std::string& out, const PlyPlaneDisc& d) {
  const Eigen::Vector3d n = normalFromRollPitch(d.orientation).normalized();
  const Eigen::Vector3d axis = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d u = (axis - axis.dot(n) * n).normalized();
  const Eigen::Vector3d v = n.cross(u);
  const Rgba colour = traversabilityColour(d.tau);
  appendVertex(out, d.center, n, colour);
  for (std::size_t i = 0; i < kSegments; ++i) {
    const double a = 2.0 * kPi * double(i) / double(kSegments);
    appendVertex(out, d.center + d.radius * (std::cos(a) * u + std::sin(a) * v), n, colour);
  }
}

void appendDiscFaces(std::string& out, std::size_t k) {
  const std::size_t centre = k * kVerticesPerDisc;
  for (std::size_t i = 0; i < kSegments; ++i) {
    out += "3 ";
    append(out, centre);
    append(out, centre + 1 + i);
    append(out, centre + 1 + (i + 1) % kSegments, '\n');
  }
}

}  // namespace

void writePathPly(const std::vector<PlyPlaneDisc>& discs, const std::string& path) {
  if (discs.empty()) throw InputError("path PLY '" + path + "': no waypoints to write");
  for (std::size_t k = 0; k < discs.size(); ++k) validateDisc(discs[k], k);
  std::string out;
  out.reserve(discs.size() * kVerticesPerDisc * 90 + 1024);
  appendHeader(out, discs.size());
  for (const PlyPlaneDisc& d : discs) appendDiscVertices(out, d);
  for (std::size_t k = 0; k < discs.size(); ++k) appendDiscFaces(out, k);
  for (std::size_t k = 0; k + 1 < discs.size(); ++k) {
    append(out, k * kVerticesPerDisc);
    append(out, (k + 1) * kVerticesPerDisc, '\n');
  }
  writeTextFileAtomically(path, out);
}

}  // namespace pe_rrtstar
