#pragma once
// Command-line values of the study programs: each parse names the option and the text on
// failure (std::invalid_argument), so the program can print it beside its usage.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pe_rrtstar::study {

/// The comma-separated items of `s`.
inline std::vector<std::string> splitList(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');) out.push_back(item);
  return out;
}

/// A whole decimal integer >= minimum.
inline int parseInt(const char* option, const std::string& text, int minimum) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::logic_error&) {  // not a number, or out of int's range
    used = 0;
  }
  if (used == 0 || used != text.size() || v < minimum)
    throw std::invalid_argument(std::string(option) + " '" + text + "' is not an integer >= " + std::to_string(minimum));
  return v;
}

/// A finite number > 0.
inline double parsePositive(const char* option, const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::logic_error&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !(v > 0.0) || !std::isfinite(v))
    throw std::invalid_argument(std::string(option) + " '" + text + "' is not a finite number > 0");
  return v;
}

/// NAME=VALUE split at the first '=' (NAME not empty), as a --set option takes it.
inline std::pair<std::string, std::string> parseAssignment(const char* option, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw std::invalid_argument(std::string(option) + " '" + text + "' is not NAME=VALUE");
  return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace pe_rrtstar::study
