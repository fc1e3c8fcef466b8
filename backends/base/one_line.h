#pragma once
// Error messages are one line (the command line prints "cmerl: error: <message>" and exits 2).
// Text that comes from outside (a parser's message quoting the input, a cell of a file) may hold
// control characters: they are written as C escapes, so "\n" in the input stays on the line.
#include <cstdio>
#include <string>
#include <string_view>

namespace cmerl {

inline std::string OneLine(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace cmerl
