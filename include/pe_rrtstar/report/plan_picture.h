#pragma once
/// \file
/// A planning result as plain data to be drawn (renderPlanPng), and the PNG renderer.
///
/// All coordinates are metres in the input frame (x east, y north), possibly UTM-scale:
/// the renderer subtracts PlanPicture::lower in double before converting to pixels.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pe_rrtstar {

/// A scalar field on square cells, for drawing. Cell (i, j), i < cols, j < rows, covers
/// [origin.x + i·cell, origin.x + (i+1)·cell] × [origin.y + j·cell, origin.y + (j+1)·cell]
/// (metres) and its value is values[j·cols + i]: row-major, row 0 the southern (lowest-y)
/// row, as Grid2D stores it. NaN marks an unknown cell. An empty field (cols = rows = 0)
/// is not drawn; at most 32767 cells a side. A node-based Grid2D maps to
/// origin = lower() − cell/2.
struct RasterField {
  Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< Lower-left corner of cell (0, 0), metres.
  double cell = 1.0;                                 ///< Cell edge length, metres (> 0).
  std::size_t cols = 0;                              ///< Cells along x.
  std::size_t rows = 0;                              ///< Cells along y.
  std::vector<double> values;                        ///< cols·rows values (metres for heights), NaN = unknown.

  bool empty() const { return cols == 0 || rows == 0; }
  double at(std::size_t i, std::size_t j) const { return values[j * cols + i]; }
};

/// A rigid obstacle's footprint: a disc, centre and radius in metres.
struct CircleObstacle {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  double radius = 0.0;  ///< Footprint radius, metres (≥ 0).
};

/// A waypoint of the planned path: position (metres) and its traversability τ in [0, 1].
struct PathPoint {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();
  double tau = 0.0;
};

/// Everything one picture of a planning result shows. Only `lower` < `upper` is
/// mandatory; empty rasters, obstacle, edge and path lists are simply not drawn.
struct PlanPicture {
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  ///< South-west corner of the drawn area, metres.
  Eigen::Vector2d upper = Eigen::Vector2d::Zero();  ///< North-east corner, metres; > lower in x and y.
  RasterField ground_height;      ///< Ground height z, metres; drawn hill-shaded.
  RasterField vegetation_height;  ///< Vegetation height above the ground, metres; colour overlay.
  std::vector<CircleObstacle> obstacles;
  double inflation_radius = 0.0;  ///< Clearance the planner keeps, metres: ring at radius + this.
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> tree_edges;  ///< The planner's tree.
  std::vector<PathPoint> path;    ///< The solution, start to goal (may be empty: no solution).
  Eigen::Vector2d start = Eigen::Vector2d::Zero();
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double goal_radius = 0.0;       ///< Radius of the goal region, metres (≥ 0).
  std::string title;              ///< Printed above the map (UTF-8); may be empty.
};

/// How a plan picture is sized and coloured.
struct PlanImageOptions {
  double pixels_per_metre = 20.0;  ///< Map scale; lowered if the image would exceed max_size.
  int max_size = 2000;             ///< Largest width and height of the whole image, pixels (≥ 600).
  double vegetation_full_scale = 0.6;  ///< Vegetation height shown brown (end of the ramp), metres.
  double hillshade_exaggeration = 2.0; ///< Vertical exaggeration of the hill shading (> 0).
  bool draw_tree = true;           ///< Draw tree_edges.

  /// \throws InputError naming the first invalid field and its value.
  void validate() const;
};

/// Where things go in a rendered image, in pixels (x right, y down, origin at the image's
/// top-left corner). The map occupies [map_left, map_left + map_width) ×
/// [map_top, map_top + map_height); a title band is above it and the legend to its right.
struct PlanImageLayout {
  int width = 0;                  ///< Image width, pixels.
  int height = 0;                 ///< Image height, pixels.
  int map_left = 0;
  int map_top = 0;
  int map_width = 0;              ///< round((upper − lower).x · pixels_per_metre).
  int map_height = 0;             ///< round((upper − lower).y · pixels_per_metre).
  double pixels_per_metre = 0.0;  ///< Scale actually used (after the max_size limit).
  Eigen::Vector2d lower = Eigen::Vector2d::Zero();  ///< PlanPicture::lower, maps to the map's bottom-left.

  /// Image position (pixels, fractional) of input-frame point p (metres).
  Eigen::Vector2d toPixel(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - lower;  // subtract first: UTM magnitudes stay exact
    return {map_left + d.x() * pixels_per_metre, map_top + map_height - d.y() * pixels_per_metre};
  }
};

/// Checks a picture: lower < upper and finite; rasters consistent (cell > 0, values sized
/// cols·rows, no infinities; NaN allowed); finite obstacle, edge, path, start and goal
/// coordinates; radii ≥ 0; τ in [0, 1].
/// \throws InputError naming the first offending field and its value.
void validatePlanPicture(const PlanPicture& picture);

/// The layout renderPlanPng() uses for this picture and these options.
/// \throws InputError if the picture or the options are invalid.
PlanImageLayout planImageLayout(const PlanPicture& picture, const PlanImageOptions& options);

/// Draws the picture top-down (north up) into a PNG at `path`: hill-shaded ground height
/// (light from the north-west; hatched where unknown), vegetation height as a colour overlay
/// (vegetationColour), obstacles as dark discs with dashed red inflation rings, the tree as
/// thin grey lines, the path as a thick line coloured by τ (traversabilityColour), the start
/// as a green dot, the goal as a red cross in its goal-radius circle. Outside the map, so
/// nothing hides the data: the title and coordinate range above it, and to its right a
/// legend with a north arrow, colour bars, symbols and a scale bar of a round length. The
/// file appears atomically (written to path + ".partial", then renamed).
/// \throws InputError on an invalid picture or options, or naming `path` if it cannot be written.
void renderPlanPng(const PlanPicture& picture, const std::string& path,
                   const PlanImageOptions& options = {});

}  // namespace pe_rrtstar
