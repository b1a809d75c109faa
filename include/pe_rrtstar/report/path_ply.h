#pragma once
/// \file
/// The planned path and its support planes as a PLY mesh for 3D viewers (MeshLab, CloudCompare).

#include "pe_rrtstar/plane/orientation.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pe_rrtstar {

/// One waypoint of a path with its support plane (S-Plane), drawn as a disc.
struct PlyPlaneDisc {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< (x, y, plane height z), metres, input frame.
  RollPitch orientation;  ///< Plane roll/pitch, rad (REP-103; normal = normalFromRollPitch).
  double radius = 0.25;   ///< Disc radius, metres (> 0).
  double tau = 0.0;       ///< Traversability in [0, 1]; colours the disc (traversabilityColour).
};

/// Number of rim vertices (and triangles) of each disc in writePathPly().
inline constexpr int kPlyDiscSegments = 16;

/// Writes an ASCII PLY (format ascii 1.0) at `path`:
///  - element vertex: `double x, y, z` (absolute input-frame metres, so UTM coordinates
///    keep millimetres; CloudCompare offers a global shift on loading), `float nx, ny, nz`
///    (the plane's upward unit normal) and `uchar red, green, blue` (traversabilityColour of τ).
///    Waypoint k owns vertices k·17 … k·17+16: its centre, then 16 rim points counter-
///    clockwise seen from above the plane.
///  - element face: `list uchar int vertex_indices`, 16 triangles a disc (centre, rim i,
///    rim i+1), wound so their normals agree with the vertex normals.
///  - element edge: `int vertex1, vertex2`, the path polyline through consecutive centres.
/// Counts: 17·n vertices, 16·n faces, n − 1 edges for n discs. The file appears atomically
/// (path + ".partial", renamed).
/// \throws InputError if `discs` is empty, a value is non-finite, a radius ≤ 0 or τ outside
///   [0, 1] (naming the disc), or naming `path` if it cannot be written.
void writePathPly(const std::vector<PlyPlaneDisc>& discs, const std::string& path);

}  // namespace pe_rrtstar
