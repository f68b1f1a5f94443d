// Echoing user input in messages: control characters, DEL and NUL are shown as escapes
// (\n, \t, \0, \x1b), so that a message stays one line and writes no raw bytes to a terminal.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>

namespace gaitcont {

inline std::string Printable(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\0')
      out += "\\0";
    else if (u < 0x20 || u == 0x7f)
      out += fmt::format("\\x{:02x}", u);
    else
      out += c;
  }
  return out;
}

}  // namespace gaitcont
