#pragma once
/// \file
/// Reading paths and estimates from CSV files with a header line.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace pe_rrtstar {

/// A numeric CSV table: named columns (from the header) and rows of finite numbers.
/// The header must name columns "x" and "y"; others (z, roll, pitch, tau, ...) are kept.
struct PathTable {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  /// Index of the named column, or −1.
  int column(const std::string& name) const;
  /// The (x, y) of every row.
  std::vector<Eigen::Vector2d> xy() const;
  /// The values of a column that exists.
  std::vector<double> values(const std::string& name) const;
};

/// Reads a comma-separated file: a header line, then one row of numbers a line. Blank
/// lines and lines starting with '#' are skipped; fields may be padded with blanks.
/// \throws InputError naming the file, line and column of any problem: no header, no x or
///         y column, a repeated column name, a wrong number of fields, a field that is not
///         a finite number, no data row.
PathTable readPathCsv(const std::string& path);

}  // namespace pe_rrtstar
