#pragma once
/// \file
/// A regular 2D grid of scalar samples with bilinear lookup, stored as ESRI ASCII grids.

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// Samples of a scalar field on the nodes (x0 + i·cell, y0 + j·cell), i < cols, j < rows,
/// in metres. Node (i, j) is stored at index j·cols + i (row 0 is the southern, lowest-y
/// row). Lookup is bilinear between the four surrounding nodes and defined on the closed
/// rectangle spanned by the nodes.
class Grid2D {
 public:
  Grid2D() = default;
  /// A grid of cols × rows nodes (each ≥ 2) with spacing cell > 0 m, all set to `fill`.
  /// \throws InputError on a bad size or spacing.
  Grid2D(std::size_t cols, std::size_t rows, double x0, double y0, double cell, double fill = 0.0);

  std::size_t cols() const { return cols_; }
  std::size_t rows() const { return rows_; }
  double x0() const { return x0_; }
  double y0() const { return y0_; }
  double cell() const { return cell_; }
  Eigen::Vector2d lower() const { return {x0_, y0_}; }
  Eigen::Vector2d upper() const { return {x0_ + cell_ * double(cols_ - 1), y0_ + cell_ * double(rows_ - 1)}; }

  double& at(std::size_t i, std::size_t j) { return values_[j * cols_ + i]; }
  double at(std::size_t i, std::size_t j) const { return values_[j * cols_ + i]; }
  Eigen::Vector2d nodePosition(std::size_t i, std::size_t j) const {
    return {x0_ + cell_ * double(i), y0_ + cell_ * double(j)};
  }

  /// True if (x, y) lies in the rectangle spanned by the nodes (with a 1e-9 m tolerance).
  bool contains(double x, double y) const;

  /// Bilinear interpolation at (x, y); points outside are clamped to the nearest edge.
  double bilinear(double x, double y) const;

  /// True if both grids have the same node layout.
  bool sameLayout(const Grid2D& other) const;

 private:
  std::size_t cols_ = 0, rows_ = 0;
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::vector<double> values_;
};

/// Writes an ESRI ASCII grid (header ncols, nrows, xllcenter, yllcenter, cellsize,
/// NODATA_value; then rows from north to south, `decimals` digits after the point),
/// atomically (path + ".partial", renamed).
/// \throws InputError if the file cannot be written.
void writeAsciiGrid(const std::string& path, const Grid2D& grid, int decimals);

/// Reads an ESRI ASCII grid written by writeAsciiGrid() or any GIS tool (xllcorner or
/// xllcenter; square cells). A NODATA value in the data is an error (ground truth has no gaps).
/// \throws InputError naming the file, line and header key or value that is wrong.
Grid2D readAsciiGrid(const std::string& path);

}  // namespace pe_rrtstar
