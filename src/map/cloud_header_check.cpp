#include "cloud_header_check.h"

#include "pe_rrtstar/common/error.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

namespace pe_rrtstar::detail {
namespace {

// A header longer than this is not one.
constexpr std::size_t kMaxHeaderLines = 1000;
// Bounds the memory PCL will allocate for one cloud (the points of a 100 km² scan at 2 cm).
constexpr std::uint64_t kMaxPoints = std::uint64_t{1} << 31;

// `what` may quote the file's bytes: anything but printable ASCII is shown as '?', so that a
// binary file's message stays readable on a terminal.
[[noreturn]] void fail(const std::string& path, const std::string& kind, std::string what) {
  for (char& c : what)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) c = '?';
  throw InputError("map '" + path + "': not a valid " + kind + " file: " + what);
}

std::vector<std::string> tokens(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string t; in >> t;) out.push_back(t);
  return out;
}

// Parses a non-negative integer of at most 2^63; false on anything else.
bool parseCount(const std::string& s, std::uint64_t& v) {
  if (s.empty() || s.size() > 18 || !std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; }))
    return false;
  v = std::stoull(s);
  return true;
}

std::uint64_t countOrFail(const std::string& s, const std::string& path, const std::string& kind,
                          const std::string& field) {
  std::uint64_t v = 0;
  if (!parseCount(s, v)) fail(path, kind, field + " '" + s + "' is not a non-negative integer");
  return v;
}

std::uint64_t remainingBytes(std::ifstream& in) {
  const auto here = in.tellg();
  in.seekg(0, std::ios::end);
  const auto end = in.tellg();
  in.seekg(here);
  return static_cast<std::uint64_t>(end - here);
}

// Counts the remaining lines that have exactly `fields` tokens, up to `wanted`.
std::uint64_t countDataLines(std::ifstream& in, std::size_t fields, std::uint64_t wanted) {
  std::uint64_t n = 0;
  for (std::string line; n < wanted && std::getline(in, line);) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    if (t.size() != fields) return n;
    ++n;
  }
  return n;
}

struct PcdHeader {
  std::vector<std::string> fields;
  std::vector<std::uint64_t> size, count;
  std::vector<std::string> type;
  std::uint64_t width = 0, height = 1, points = 0;
  bool has_width = false, has_points = false;
  std::string data;
};

void checkPcdFields(const PcdHeader& h, const std::string& path) {
  const std::string k = "PCD";
  if (h.fields.empty()) fail(path, k, "no FIELDS line");
  if (h.size.size() != h.fields.size()) fail(path, k, "SIZE has " + std::to_string(h.size.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  if (h.type.size() != h.fields.size()) fail(path, k, "TYPE has " + std::to_string(h.type.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  if (h.count.size() != h.fields.size()) fail(path, k, "COUNT has " + std::to_string(h.count.size()) + " entries for " + std::to_string(h.fields.size()) + " FIELDS");
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    const auto s = h.size[i];
    const std::string& t = h.type[i];
    if (s != 1 && s != 2 && s != 4 && s != 8) fail(path, k, "field '" + h.fields[i] + "' has SIZE " + std::to_string(s));
    if (t != "F" && t != "I" && t != "U") fail(path, k, "field '" + h.fields[i] + "' has TYPE '" + t + "'");
    if (t == "F" && s != 4 && s != 8) fail(path, k, "float field '" + h.fields[i] + "' has SIZE " + std::to_string(s));
    if (h.count[i] < 1 || h.count[i] > 1024) fail(path, k, "field '" + h.fields[i] + "' has COUNT " + std::to_string(h.count[i]));
  }
  if (!h.has_width) fail(path, k, "no WIDTH line");
  if (!h.has_points) fail(path, k, "no POINTS line");
  if (h.points > kMaxPoints) fail(path, k, "POINTS " + std::to_string(h.points) + " exceeds the limit of " + std::to_string(kMaxPoints));
  if (h.width > kMaxPoints || h.height > kMaxPoints || h.height == 0 || h.width * h.height != h.points)
    fail(path, k, "WIDTH " + std::to_string(h.width) + " x HEIGHT " + std::to_string(h.height) + " != POINTS " + std::to_string(h.points));
}

PcdHeader readPcdHeader(std::ifstream& in, const std::string& path) {
  const std::string k = "PCD";
  PcdHeader h;
  std::string line;
  for (std::size_t n = 0; n < kMaxHeaderLines && std::getline(in, line); ++n) {
    const auto t = tokens(line);
    if (t.empty() || t[0][0] == '#') continue;
    const std::string& key = t[0];
    const std::vector<std::string> rest(t.begin() + 1, t.end());
    if (key == "VERSION" || key == "VIEWPOINT") continue;
    if (key == "FIELDS") h.fields = rest;
    else if (key == "SIZE") for (const auto& v : rest) h.size.push_back(countOrFail(v, path, k, "SIZE"));
    else if (key == "TYPE") h.type = rest;
    else if (key == "COUNT") for (const auto& v : rest) h.count.push_back(countOrFail(v, path, k, "COUNT"));
    else if (key == "WIDTH" && rest.size() == 1) { h.width = countOrFail(rest[0], path, k, "WIDTH"); h.has_width = true; }
    else if (key == "HEIGHT" && rest.size() == 1) h.height = countOrFail(rest[0], path, k, "HEIGHT");
    else if (key == "POINTS" && rest.size() == 1) { h.points = countOrFail(rest[0], path, k, "POINTS"); h.has_points = true; }
    else if (key == "DATA" && rest.size() == 1) { h.data = rest[0]; return h; }
    else fail(path, k, "unexpected header line " + std::to_string(n + 1) + ": '" + line.substr(0, 60) + "'");
  }
  fail(path, k, "no DATA line in the header");
}

// PCL's header parser does not stop at the DATA line: it reads on, skips empty lines and
// '#' comments, and parses a line whose first word begins with a header keyword as a header
// line (so binary data that happens to start with "COLUMNS" or "SIZE" redefines the fields,
// and PCL then reads past its buffers). True if the data starts like that. Leaves `in` where
// it was; reads no more than the first word of a line into memory.
bool dataStartsLikeAHeaderLine(std::ifstream& in) {
  static const char* const kKeywords[] = {"VERSION", "FIELDS", "COLUMNS", "SIZE",   "TYPE", "COUNT",
                                          "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
  const auto start = in.tellg();
  bool header = false;
  for (;;) {
    int c = in.get();
    if (c == std::char_traits<char>::eof()) break;
    if (c == '\n') continue;  // an empty line: PCL reads the next one
    while (c != '\n' && c != std::char_traits<char>::eof() && std::isspace(c)) c = in.get();
    std::string word;
    while (c != '\n' && c != std::char_traits<char>::eof() && !std::isspace(c) && word.size() < 16) {
      word += static_cast<char>(c);
      c = in.get();
    }
    if (word.empty()) break;  // a blank line ends PCL's header
    if (word[0] == '#') {     // a comment: PCL skips it and reads the next line
      if (c != '\n') in.ignore(std::numeric_limits<std::streamsize>::max(), '\n');
      continue;
    }
    for (const char* k : kKeywords)
      if (word.compare(0, std::strlen(k), k) == 0) header = true;
    break;
  }
  in.clear();
  in.seekg(start);
  return header;
}

}  // namespace

void checkPcdFile(const std::string& path) {
  const std::string k = "PCD";
  std::ifstream in(path, std::ios::binary);
  PcdHeader h = readPcdHeader(in, path);
  if (h.count.empty()) h.count.assign(h.fields.size(), 1);
  checkPcdFields(h, path);
  if (dataStartsLikeAHeaderLine(in))
    fail(path, k, "the data after the DATA line begins like a header line (a keyword such as FIELDS or SIZE, "
                  "possibly after comments or empty lines), which PCL's reader would misparse");
  std::uint64_t point_size = 0, values = 0;
  for (std::size_t i = 0; i < h.fields.size(); ++i) {
    point_size += h.size[i] * h.count[i];
    values += h.count[i];
  }
  const std::uint64_t need = h.points * point_size;
  if (h.data == "ascii") {
    const std::uint64_t lines = countDataLines(in, values, h.points);
    if (lines < h.points)
      fail(path, k, "truncated or malformed ascii data: point " + std::to_string(lines + 1) + " of " +
                        std::to_string(h.points) + " is missing or has the wrong number of values");
  } else if (h.data == "binary") {
    const std::uint64_t have = remainingBytes(in);
    if (have < need) fail(path, k, "truncated: " + std::to_string(need) + " bytes of binary data announced, " + std::to_string(have) + " present");
  } else if (h.data == "binary_compressed") {
    std::uint32_t sizes[2] = {0, 0};
    in.read(reinterpret_cast<char*>(sizes), sizeof sizes);
    if (!in) fail(path, k, "truncated: the compressed block's size words are missing");
    const std::uint64_t have = remainingBytes(in);
    if (sizes[0] > have) fail(path, k, "truncated: compressed block of " + std::to_string(sizes[0]) + " bytes, " + std::to_string(have) + " present");
    if (sizes[1] != need) fail(path, k, "the compressed block decompresses to " + std::to_string(sizes[1]) + " bytes, the header announces " + std::to_string(need));
  } else {
    fail(path, k, "unknown DATA encoding '" + h.data + "' (ascii, binary or binary_compressed)");
  }
}

namespace {

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<std::string> properties;
  std::uint64_t record_size = 0;  // 0 when a property is a list
};

std::uint64_t plyTypeSize(const std::string& t) {
  static const std::map<std::string, std::uint64_t> sizes = {
      {"char", 1},  {"uchar", 1},  {"int8", 1},   {"uint8", 1},   {"short", 2},  {"ushort", 2},
      {"int16", 2}, {"uint16", 2}, {"int", 4},    {"uint", 4},    {"int32", 4},  {"uint32", 4},
      {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

}  // namespace

void checkPlyFile(const std::string& path) {
  const std::string k = "PLY";
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || tokens(line) != std::vector<std::string>{"ply"}) fail(path, k, "does not start with 'ply'");
  std::string format;
  std::vector<PlyElement> elements;
  bool ended = false;
  for (std::size_t n = 1; n < kMaxHeaderLines && std::getline(in, line); ++n) {
    const auto t = tokens(line);
    if (t.empty() || t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") { ended = true; break; }
    if (t[0] == "format" && t.size() == 3) {
      format = t[1];
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail(path, k, "unknown format '" + format + "'");
    } else if (t[0] == "element" && t.size() == 3) {
      PlyElement e;
      e.name = t[1];
      e.count = countOrFail(t[2], path, k, "element " + t[1] + " count");
      elements.push_back(e);
    } else if (t[0] == "property" && !elements.empty() && t.size() == 3) {
      const std::uint64_t s = plyTypeSize(t[1]);
      if (s == 0) fail(path, k, "property '" + t[2] + "' has unknown type '" + t[1] + "'");
      elements.back().properties.push_back(t[2]);
      // A list property makes the record size variable (the max marker): keep the marker.
      if (elements.back().record_size != std::numeric_limits<std::uint64_t>::max()) elements.back().record_size += s;
    } else if (t[0] == "property" && !elements.empty() && t.size() == 5 && t[1] == "list") {
      if (plyTypeSize(t[2]) == 0 || plyTypeSize(t[3]) == 0) fail(path, k, "list property '" + t[4] + "' has an unknown type");
      // PCL's reader aborts (an assertion) on the content of a list in the vertex element.
      if (elements.back().name == "vertex")
        fail(path, k, "the vertex element has a list property ('" + t[4] + "'), which point clouds do not have");
      elements.back().properties.push_back(t[4]);
      elements.back().record_size = std::numeric_limits<std::uint64_t>::max();
    } else {
      fail(path, k, "unexpected header line " + std::to_string(n + 1) + ": '" + line.substr(0, 60) + "'");
    }
  }
  if (!ended) fail(path, k, "no end_header line");
  if (format.empty()) fail(path, k, "no format line");
  const auto vertex = std::find_if(elements.begin(), elements.end(), [](const PlyElement& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) fail(path, k, "no 'vertex' element");
  for (const char* axis : {"x", "y", "z"})
    if (std::find(vertex->properties.begin(), vertex->properties.end(), axis) == vertex->properties.end())
      fail(path, k, std::string("the vertex element has no property '") + axis + "'");
  if (vertex->count > kMaxPoints) fail(path, k, "vertex count " + std::to_string(vertex->count) + " exceeds the limit");
  if (vertex != elements.begin()) return;  // later elements' sizes are not checked
  if (format == "ascii") {
    const std::uint64_t lines = countDataLines(in, vertex->properties.size(), vertex->count);
    if (lines < vertex->count)
      fail(path, k, "truncated or malformed: vertex " + std::to_string(lines + 1) + " of " + std::to_string(vertex->count) + " is missing or has the wrong number of values");
  } else if (vertex->record_size != std::numeric_limits<std::uint64_t>::max()) {
    const std::uint64_t need = vertex->count * vertex->record_size, have = remainingBytes(in);
    if (have < need) fail(path, k, "truncated: " + std::to_string(need) + " bytes of vertices announced, " + std::to_string(have) + " present");
  }
}

}  // namespace pe_rrtstar::detail
