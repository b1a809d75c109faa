#pragma once
/// \file
/// INI configuration files in the style of OMPL.app: "[section]" headers, "key = value"
/// lines, ';' or '#' comments. Every entry remembers its file and line, so that errors
/// about it name both.

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace pe_rrtstar {

/// One "key = value" of a configuration, with where it came from.
struct IniEntry {
  std::string section;  ///< "" before the first section header.
  std::string key;
  std::string value;    ///< Trimmed.
  std::string origin;   ///< "file:line", or "--set" for a command-line override.
};

/// A parsed configuration (Boost.PropertyTree's INI parser checks the syntax), plus
/// command-line overrides. Keys are unique within a section.
class IniFile {
 public:
  IniFile() = default;

  /// \throws InputError naming file and line for unreadable files, syntax errors and
  ///         repeated keys.
  static IniFile read(const std::string& path);

  /// Parses text from `in`; `source` names it in messages.
  static IniFile parse(std::istream& in, const std::string& source);

  /// Applies "section.key=value" (the key itself may contain dots: the section is the part
  /// before the first dot). With a `default_section`, a bare "key=value" (no dot before
  /// the '=') is "default_section.key=value". \throws InputError if malformed.
  void override(const std::string& assignment, const std::string& default_section = "");

  const std::vector<IniEntry>& entries() const { return entries_; }
  /// The entry, or nullptr.
  const IniEntry* find(const std::string& section, const std::string& key) const;
  /// Entries of one section, in file order.
  std::vector<const IniEntry*> section(const std::string& name) const;
  const std::string& source() const { return source_; }

 private:
  IniEntry* findMutable(const std::string& section, const std::string& key);

  std::string source_;
  std::vector<IniEntry> entries_;
};

/// Throws InputError "<origin>: <section>.<key> = '<value>': <problem>".
[[noreturn]] void throwEntryError(const IniEntry& entry, const std::string& problem);

/// The entry's value as a boolean: true, false, 1 or 0, nothing else.
/// \throws InputError naming the entry (throwEntryError) for any other value, and `whose`
/// it is when given ("... for planner 'PERRTstar'").
bool entryBoolean(const IniEntry& entry, const std::string& whose = "");

}  // namespace pe_rrtstar
