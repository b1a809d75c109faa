#pragma once
/// \file
/// Text helpers of the library's readers and writers (TUM, ESRI grids, INI, CSV):
/// locale-independent number formatting and parsing, and atomic file writes.

#include <string>
#include <string_view>

namespace pe_rrtstar {

/// Shortest decimal text that reads back to exactly `v` (std::to_chars, locale-free).
std::string formatShortest(double v);

/// `v` with exactly `decimals` digits after the point (fixed notation, locale-free).
std::string formatFixed(double v, int decimals);

/// Appends formatFixed(v, decimals) to `out` without a temporary string.
void appendFixed(std::string& out, double v, int decimals);

/// Parses the whole of `text` as a double (locale-free); false if it is not a number.
bool parseDouble(std::string_view text, double& v);

/// Writes `content` to path + ".partial", then renames it to `path`, so that a reader never
/// sees half a file. \throws InputError naming the file if anything fails.
void writeTextFileAtomically(const std::string& path, const std::string& content);

/// Renames the finished `partial` file to `path` (removing `partial` if that fails).
/// \throws InputError naming both files.
void commitPartialFile(const std::string& partial, const std::string& path);

/// Removes leading and trailing blanks (space, tab, CR, LF).
std::string_view trim(std::string_view s);

}  // namespace pe_rrtstar
