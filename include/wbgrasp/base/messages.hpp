// wbgrasp (base, the lowest layer): how messages spell numbers and places.
//
// Numbers are the shortest decimal that reads back as exactly the same double (std::to_chars),
// so a message shows what a file would hold; places are paths like `primitives[1].radius`.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

namespace wbgrasp {

/// The shortest decimal text that reads back as exactly v ("0.02", "267", "1e-05"); "nan",
/// "inf" and "-inf" for non-finite values (which no io file may hold, but messages may show).
/// Negative zero is "-0.0": JSON readers take "-0" for the integer 0 and would lose its sign.
inline std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0 && std::signbit(v)) return "-0.0";
  std::array<char, 64> buf{};
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), r.ptr};
}

/// The path of element `index` of the list at `parent`: "primitives[1]".
inline std::string index_path(std::string_view parent, std::size_t index) {
  return std::string(parent) + "[" + std::to_string(index) + "]";
}

/// "<source>: <path>: <what>", or "<source>: <what>" for the document itself, on one line.
inline std::string located(std::string_view source, std::string_view path, std::string_view what) {
  std::string s(source);
  s += ": ";
  if (!path.empty()) {
    s += path;
    s += ": ";
  }
  s += what;
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

/// Whether s is valid UTF-8 (no overlong forms, no surrogates, at most U+10FFFF).
inline bool is_valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    std::size_t n = 0;
    unsigned cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      n = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      n = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      n = 3, cp = c & 0x07;
    } else {
      return false;
    }
    for (std::size_t k = 1; k <= n; ++k) {
      if (i + k >= s.size()) return false;
      const auto d = static_cast<unsigned char>(s[i + k]);
      if ((d & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (d & 0x3F);
    }
    constexpr std::array<unsigned, 4> smallest{0, 0x80, 0x800, 0x10000};
    if (cp < smallest[n] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += n + 1;
  }
  return true;
}

}  // namespace wbgrasp
