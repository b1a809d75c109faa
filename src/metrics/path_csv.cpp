#include "pe_rrtstar/metrics/path_csv.h"

#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <fstream>
#include <string_view>

namespace pe_rrtstar {
namespace {

std::vector<std::string_view> splitCommas(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t b = 0;
  while (true) {
    const auto e = line.find(',', b);
    out.push_back(trim(line.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b)));
    if (e == std::string_view::npos) break;
    b = e + 1;
  }
  return out;
}

}  // namespace

int PathTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == name) return static_cast<int>(i);
  return -1;
}

std::vector<Eigen::Vector2d> PathTable::xy() const {
  const int ix = column("x"), iy = column("y");
  std::vector<Eigen::Vector2d> out;
  out.reserve(rows.size());
  for (const auto& r : rows) out.emplace_back(r[static_cast<std::size_t>(ix)], r[static_cast<std::size_t>(iy)]);
  return out;
}

std::vector<double> PathTable::values(const std::string& name) const {
  const int k = column(name);
  std::vector<double> out;
  if (k < 0) return out;
  for (const auto& r : rows) out.push_back(r[static_cast<std::size_t>(k)]);
  return out;
}

PathTable readPathCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open path file '" + path + "'");
  PathTable table;
  std::string line;
  bool have_header = false;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    const std::string_view body = trim(line);
    if (body.empty() || body.front() == '#') continue;
    const std::string where = "'" + path + "' line " + std::to_string(n);
    const auto fields = splitCommas(body);
    if (!have_header) {
      for (const auto f : fields) {
        if (f.empty()) throw InputError(where + ": empty column name in the header");
        if (table.column(std::string(f)) >= 0) throw InputError(where + ": column '" + std::string(f) + "' repeats");
        table.columns.emplace_back(f);
      }
      if (table.column("x") < 0 || table.column("y") < 0)
        throw InputError(where + ": the header must name columns 'x' and 'y' (got '" + std::string(body) + "')");
      have_header = true;
      continue;
    }
    if (fields.size() != table.columns.size())
      throw InputError(where + ": " + std::to_string(fields.size()) + " fields, the header has " +
                       std::to_string(table.columns.size()));
    std::vector<double> row(fields.size());
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (!parseDouble(fields[k], row[k]) || !std::isfinite(row[k]))
        throw InputError(where + ": column '" + table.columns[k] + "' is not a finite number: '" +
                         std::string(fields[k]) + "'");
    table.rows.push_back(std::move(row));
  }
  if (!have_header) throw InputError("'" + path + "' is empty: expected a header line 'x,y[,...]'");
  if (table.rows.empty()) throw InputError("'" + path + "' has a header but no data row");
  return table;
}

}  // namespace pe_rrtstar
