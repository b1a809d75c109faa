#include "pe_rrtstar/trajectory/trajectory.h"

#include "pe_rrtstar/common/text_io.h"
#include "pe_rrtstar/common/error.h"

#include <cmath>
#include <fstream>
#include <istream>
#include <string_view>

namespace pe_rrtstar {
namespace {

constexpr const char* kFieldNames[8] = {"timestamp", "tx", "ty", "tz", "qx", "qy", "qz", "qw"};

std::string where(const std::string& source, std::size_t line) {
  return "'" + source + "' line " + std::to_string(line);
}

/// Splits a line at blanks (spaces, tabs) into at most 9 fields; `count` gets the number
/// of fields found (9 meaning "more than 8").
std::size_t splitFields(std::string_view line, std::string_view (&fields)[9]) {
  std::size_t count = 0;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    if (i >= line.size()) break;
    std::size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (count < 9) fields[count] = line.substr(i, j - i);
    ++count;
    i = j;
  }
  return count;
}

Pose parsePoseLine(std::string_view line, const std::string& source, std::size_t line_no,
                   const TumReadOptions& options) {
  std::string_view fields[9];
  const std::size_t count = splitFields(line, fields);
  if (count != 8)
    throw InputError(where(source, line_no) + ": expected 8 fields 'timestamp tx ty tz qx qy qz qw', found " +
                     std::to_string(count));
  double v[8];
  for (int k = 0; k < 8; ++k) {
    if (!parseDouble(fields[k], v[k]))
      throw InputError(where(source, line_no) + ": field " + std::to_string(k + 1) + " (" + kFieldNames[k] +
                       ") is not a number: '" + std::string(fields[k]) + "'");
    if (!std::isfinite(v[k]))
      throw InputError(where(source, line_no) + ": field " + std::to_string(k + 1) + " (" + kFieldNames[k] +
                       ") is not finite: '" + std::string(fields[k]) + "'");
  }
  Pose pose;
  pose.t = v[0];
  pose.position = {v[1], v[2], v[3]};
  Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);  // Eigen's constructor order is (w, x, y, z)
  const double norm = q.norm();
  if (!(std::abs(norm - 1.0) <= options.unit_tolerance))
    throw InputError(where(source, line_no) + ": quaternion (qx qy qz qw) has norm " + formatShortest(norm) +
                     ", not within " + formatShortest(options.unit_tolerance) + " of 1");
  q.normalize();
  pose.orientation = q;
  return pose;
}

}  // namespace

std::vector<Pose> parseTum(std::istream& in, const std::string& source, const TumReadOptions& options) {
  std::vector<Pose> poses;
  std::string line;
  std::size_t line_no = 0;
  std::size_t previous_line = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string_view body = trim(line);
    if (body.empty() || body.front() == '#') continue;
    Pose pose = parsePoseLine(body, source, line_no, options);
    if (!poses.empty() && !(pose.t > poses.back().t)) {
      const bool duplicate = pose.t == poses.back().t;
      throw InputError(where(source, line_no) + ": timestamp " + formatShortest(pose.t) +
                       (duplicate ? " repeats" : " is before") + " the timestamp " +
                       formatShortest(poses.back().t) + " of line " + std::to_string(previous_line) +
                       " (timestamps must strictly increase)");
    }
    previous_line = line_no;
    poses.push_back(pose);
  }
  if (in.bad()) throw InputError("cannot read '" + source + "'");
  if (poses.size() < options.min_poses)
    throw InputError("'" + source + "': " + std::to_string(poses.size()) + " poses, at least " +
                     std::to_string(options.min_poses) + " needed");
  return poses;
}

std::vector<Pose> readTumFile(const std::string& path, const TumReadOptions& options) {
  std::ifstream in(path);
  if (!in) throw InputError("cannot open trajectory '" + path + "'");
  return parseTum(in, path, options);
}

void writeTumFile(const std::string& path, const std::vector<Pose>& poses) {
  std::string text = "# timestamp tx ty tz qx qy qz qw\n";
  text.reserve(text.size() + poses.size() * 160);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Pose& p = poses[i];
    const Eigen::Quaterniond& q = p.orientation;
    const double v[8] = {p.t, p.position.x(), p.position.y(), p.position.z(), q.x(), q.y(), q.z(), q.w()};
    for (int k = 0; k < 8; ++k) {
      if (!std::isfinite(v[k]))
        throw InputError("cannot write trajectory '" + path + "': pose " + std::to_string(i) + " field " +
                         kFieldNames[k] + " is not finite");
      if (k > 0) text += ' ';
      text += formatShortest(v[k]);
    }
    text += '\n';
  }
  writeTextFileAtomically(path, text);
}

}  // namespace pe_rrtstar
