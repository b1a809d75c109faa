#include "pe_rrtstar/scene/grid.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace pe_rrtstar {

Grid2D::Grid2D(std::size_t cols, std::size_t rows, double x0, double y0, double cell, double fill)
    : cols_(cols), rows_(rows), x0_(x0), y0_(y0), cell_(cell) {
  if (cols < 2 || rows < 2)
    throw InputError("grid needs at least 2 x 2 nodes, got " + std::to_string(cols) + " x " + std::to_string(rows));
  if (!(cell > 0.0) || !std::isfinite(cell)) throw InputError("grid cell size must be > 0, got " + formatShortest(cell));
  values_.assign(cols * rows, fill);
}

bool Grid2D::contains(double x, double y) const {
  const Eigen::Vector2d lo = lower(), hi = upper();
  constexpr double kTol = 1e-9;
  return x >= lo.x() - kTol && x <= hi.x() + kTol && y >= lo.y() - kTol && y <= hi.y() + kTol;
}

double Grid2D::bilinear(double x, double y) const {
  const double u = std::clamp((x - x0_) / cell_, 0.0, double(cols_ - 1));
  const double v = std::clamp((y - y0_) / cell_, 0.0, double(rows_ - 1));
  const auto i = std::min(static_cast<std::size_t>(u), cols_ - 2);
  const auto j = std::min(static_cast<std::size_t>(v), rows_ - 2);
  const double fu = u - double(i), fv = v - double(j);
  const double a = at(i, j), b = at(i + 1, j), c = at(i, j + 1), d = at(i + 1, j + 1);
  return (a + (b - a) * fu) * (1.0 - fv) + (c + (d - c) * fu) * fv;
}

bool Grid2D::sameLayout(const Grid2D& o) const {
  return cols_ == o.cols_ && rows_ == o.rows_ && x0_ == o.x0_ && y0_ == o.y0_ && cell_ == o.cell_;
}

void writeAsciiGrid(const std::string& path, const Grid2D& grid, int decimals) {
  std::string text;
  text.reserve(grid.cols() * grid.rows() * std::size_t(decimals + 5) + 256);
  text += "ncols " + std::to_string(grid.cols()) + "\n";
  text += "nrows " + std::to_string(grid.rows()) + "\n";
  text += "xllcenter " + formatShortest(grid.x0()) + "\n";
  text += "yllcenter " + formatShortest(grid.y0()) + "\n";
  text += "cellsize " + formatShortest(grid.cell()) + "\n";
  text += "NODATA_value -9999\n";
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    const std::size_t j = grid.rows() - 1 - r;  // north (highest y) first
    for (std::size_t i = 0; i < grid.cols(); ++i) {
      if (i > 0) text += ' ';
      appendFixed(text, grid.at(i, j), decimals);
    }
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}

namespace {

/// A whitespace tokenizer over a whole file that knows the line of each token.
class Tokenizer {
 public:
  Tokenizer(std::string text, std::string path) : text_(std::move(text)), path_(std::move(path)) {}

  bool next(std::string_view& token) {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= text_.size()) return false;
    const std::size_t b = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    token = std::string_view(text_).substr(b, pos_ - b);
    return true;
  }
  std::string where() const { return "'" + path_ + "' line " + std::to_string(line_); }
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where() + ": " + what); }

 private:
  std::string text_;
  std::string path_;
  std::size_t pos_ = 0;
  std::size_t line_ = 1;
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

double headerNumber(Tokenizer& tok, const std::string& key) {
  std::string_view value;
  if (!tok.next(value)) tok.fail("header key '" + key + "' has no value");
  double v = 0.0;
  if (!parseDouble(value, v) || !std::isfinite(v))
    tok.fail("header key '" + key + "' has a bad value '" + std::string(value) + "'");
  return v;
}

}  // namespace

Grid2D readAsciiGrid(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open grid '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  Tokenizer tok(buffer.str(), path);

  double ncols = -1, nrows = -1, x = NAN, y = NAN, cell = NAN, nodata = -9999.0;
  bool corner_x = false, corner_y = false, have_x = false, have_y = false;
  std::string_view token;
  // The header is the leading run of "key value" pairs whose key is not a number.
  for (int k = 0; k < 6; ++k) {
    if (!tok.next(token)) tok.fail("file ends inside the header");
    const std::string key = lower(token);
    if (key == "ncols") ncols = headerNumber(tok, key);
    else if (key == "nrows") nrows = headerNumber(tok, key);
    else if (key == "xllcorner" || key == "xllcenter") { x = headerNumber(tok, key); corner_x = key == "xllcorner"; have_x = true; }
    else if (key == "yllcorner" || key == "yllcenter") { y = headerNumber(tok, key); corner_y = key == "yllcorner"; have_y = true; }
    else if (key == "cellsize") cell = headerNumber(tok, key);
    else if (key == "nodata_value") nodata = headerNumber(tok, key);
    else tok.fail("unknown header key '" + std::string(token) + "'");
  }
  if (ncols < 2 || nrows < 2 || ncols != std::floor(ncols) || nrows != std::floor(nrows))
    throw InputError("'" + path + "': ncols and nrows must be integers >= 2");
  if (!have_x || !have_y) throw InputError("'" + path + "': header lacks xll/yll");
  if (!(cell > 0.0)) throw InputError("'" + path + "': cellsize must be > 0");
  if (corner_x) x += 0.5 * cell;
  if (corner_y) y += 0.5 * cell;

  Grid2D grid(static_cast<std::size_t>(ncols), static_cast<std::size_t>(nrows), x, y, cell);
  for (std::size_t r = 0; r < grid.rows(); ++r) {
    const std::size_t j = grid.rows() - 1 - r;
    for (std::size_t i = 0; i < grid.cols(); ++i) {
      if (!tok.next(token))
        tok.fail("file ends after " + std::to_string(r * grid.cols() + i) + " of " +
                 std::to_string(grid.cols() * grid.rows()) + " values");
      double v = 0.0;
      if (!parseDouble(token, v) || !std::isfinite(v))
        tok.fail("row " + std::to_string(r + 1) + " column " + std::to_string(i + 1) + ": bad value '" +
                 std::string(token) + "'");
      if (v == nodata) tok.fail("row " + std::to_string(r + 1) + " column " + std::to_string(i + 1) + " is NODATA");
      grid.at(i, j) = v;
    }
  }
  if (tok.next(token)) tok.fail("unexpected extra value '" + std::string(token) + "' after the grid");
  return grid;
}

}  // namespace pe_rrtstar
