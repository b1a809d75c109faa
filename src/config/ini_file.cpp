#include "pe_rrtstar/config/ini_file.h"

#include "pe_rrtstar/common/error.h"
#include "pe_rrtstar/common/text_io.h"

#include <boost/property_tree/ini_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <fstream>
#include <sstream>

namespace pe_rrtstar {
namespace {

std::string trimmed(const std::string& s) { return std::string(trim(s)); }

// Where each entry stands: the same line grammar as Boost's INI parser (which has already
// accepted the text), read again only to record line numbers.
std::vector<IniEntry> locateEntries(const std::string& text, const std::string& source) {
  std::vector<IniEntry> entries;
  std::istringstream in(text);
  std::string line, section;
  for (std::size_t n = 1; std::getline(in, line); ++n) {
    const std::string body = trimmed(line);
    if (body.empty() || body[0] == ';' || body[0] == '#') continue;
    if (body[0] == '[') {
      section = trimmed(body.substr(1, body.size() - 2));
      continue;
    }
    const auto eq = body.find('=');
    entries.push_back({section, trimmed(body.substr(0, eq)), trimmed(body.substr(eq + 1)), source + ":" + std::to_string(n)});
  }
  return entries;
}

}  // namespace

IniFile IniFile::read(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError("configuration '" + path + "': cannot be opened (missing or unreadable)");
  return parse(in, path);
}

IniFile IniFile::parse(std::istream& in, const std::string& source) {
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  std::istringstream check(text);
  boost::property_tree::ptree tree;
  try {
    boost::property_tree::ini_parser::read_ini(check, tree);
  } catch (const boost::property_tree::ini_parser_error& e) {
    throw InputError(source + ":" + std::to_string(e.line()) + ": " + e.message());
  }
  IniFile file;
  file.source_ = source;
  file.entries_ = locateEntries(text, source);
  return file;
}

void IniFile::override(const std::string& assignment, const std::string& default_section) {
  const auto eq = assignment.find('=');
  const auto dot = assignment.find('.');
  const bool bare = eq != std::string::npos && eq > 0 && (dot == std::string::npos || dot > eq);
  if (bare && !default_section.empty()) return override(default_section + "." + assignment);
  if (eq == std::string::npos || dot == std::string::npos || dot > eq || dot == 0 || dot + 1 == eq)
    throw InputError("--set '" + assignment + "': expected section.key=value (e.g. estimator.base_height=0.2)");
  const std::string section = trimmed(assignment.substr(0, dot));
  const std::string key = trimmed(assignment.substr(dot + 1, eq - dot - 1));
  const std::string value = trimmed(assignment.substr(eq + 1));
  if (IniEntry* e = findMutable(section, key)) {
    e->value = value;
    e->origin = "--set";
  } else {
    entries_.push_back({section, key, value, "--set"});
  }
}

const IniEntry* IniFile::find(const std::string& section, const std::string& key) const {
  for (const IniEntry& e : entries_)
    if (e.section == section && e.key == key) return &e;
  return nullptr;
}

IniEntry* IniFile::findMutable(const std::string& section, const std::string& key) {
  return const_cast<IniEntry*>(static_cast<const IniFile*>(this)->find(section, key));
}

std::vector<const IniEntry*> IniFile::section(const std::string& name) const {
  std::vector<const IniEntry*> out;
  for (const IniEntry& e : entries_)
    if (e.section == name) out.push_back(&e);
  return out;
}

void throwEntryError(const IniEntry& entry, const std::string& problem) {
  throw InputError(entry.origin + ": " + (entry.section.empty() ? "" : entry.section + ".") + entry.key + " = '" +
                   entry.value + "': " + problem);
}

bool entryBoolean(const IniEntry& entry, const std::string& whose) {
  if (entry.value == "true" || entry.value == "1") return true;
  if (entry.value == "false" || entry.value == "0") return false;
  throwEntryError(entry, "not a boolean (true, false, 1 or 0)" + (whose.empty() ? "" : " for " + whose));
}

}  // namespace pe_rrtstar
