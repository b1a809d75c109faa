#include "pe_rrtstar/common/text_io.h"

#include "pe_rrtstar/common/error.h"

#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace pe_rrtstar {

std::string formatShortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void appendFixed(std::string& out, double v, int decimals) {
  char buf[64];
  if (v == 0.0) v = 0.0;  // no "-0.000"
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) r = std::to_chars(buf, buf + sizeof buf, v);
  std::string_view s(buf, static_cast<std::size_t>(r.ptr - buf));
  // A tiny negative number rounds to "-0.00..."; print it without the sign.
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string_view::npos) s.remove_prefix(1);
  out.append(s);
}

std::string formatFixed(double v, int decimals) {
  std::string s;
  appendFixed(s, v, decimals);
  return s;
}

bool parseDouble(std::string_view text, double& v) {
  if (text.empty()) return false;
  if (text.front() == '+') text.remove_prefix(1);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  return r.ec == std::errc() && r.ptr == text.data() + text.size();
}

void writeTextFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError("cannot open '" + tmp + "' for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw InputError("cannot write '" + tmp + "' (disk full?)");
    }
  }
  commitPartialFile(tmp, path);
}

void commitPartialFile(const std::string& partial, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(partial, path, ec);
  if (ec) {
    const std::string why = ec.message();
    std::filesystem::remove(partial, ec);
    throw InputError("cannot rename '" + partial + "' to '" + path + "': " + why);
  }
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

}  // namespace pe_rrtstar
