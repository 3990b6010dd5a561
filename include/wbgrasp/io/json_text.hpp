// wbgrasp: how the io formats spell numbers, strings, values and JSON paths.
//
// Numbers are written as the shortest decimal that reads back as exactly the same double
// (std::to_chars), so 0.02 stays "0.02" and every written file round-trips bit for bit. Angles a
// file keeps in degrees are written as the shortest decimal whose conversion to radians gives
// exactly the radians held (format_degrees). JSON paths in messages look like
// `primitives[1].radius`; a key that is not a plain word is quoted: `pose["my key"]`.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>

#include "wbgrasp/base/messages.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp::io {

/// JSON value type of the io module. Objects keep their keys in file order, so that a message
/// reports the first offending key as it appears in the file.
using Json = nlohmann::ordered_json;

using wbgrasp::format_number;

/// The degrees to write for an angle held in radians: the shortest decimal d with
/// deg_to_rad(d) == radians exactly, so that reading the file gives back the same bits. Not every
/// double in radians is the image of a double in degrees; then the degrees whose image is
/// nearest is written (at most a few units in the last place away). -0 is written as "0".
inline std::string format_degrees(double radians) {
  if (!std::isfinite(radians)) return format_number(radians);
  const double d0 = rad_to_deg(radians);
  std::array<double, 5> candidates{d0, std::nextafter(d0, -INFINITY), std::nextafter(d0, INFINITY), 0, 0};
  candidates[3] = std::nextafter(candidates[1], -INFINITY);
  candidates[4] = std::nextafter(candidates[2], INFINITY);
  std::array<char, 64> buf{};
  for (int precision = 1; precision <= 17; ++precision) {
    for (double c : candidates) {
      const auto w = std::to_chars(buf.data(), buf.data() + buf.size(), c, std::chars_format::general, precision);
      double d = 0;
      std::from_chars(buf.data(), w.ptr, d);
      if (deg_to_rad(d) == radians) return format_number(d == 0 ? 0.0 : d);
    }
  }
  double best = d0;
  for (double c : candidates)
    if (std::abs(deg_to_rad(c) - radians) < std::abs(deg_to_rad(best) - radians)) best = c;
  return format_number(best == 0 ? 0.0 : best);
}

/// A string as a JSON string literal (quoted and escaped; UTF-8 kept as is, invalid bytes replaced).
inline std::string json_string(std::string_view s) {
  return Json(std::string(s)).dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// A JSON value as a message shows it: compact JSON text (a float keeps its point: 7.0), cut to 60 characters.
inline std::string describe(const Json& j) {
  constexpr std::size_t max_chars = 60;
  std::string s = j.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (s.size() > max_chars) {
    std::size_t cut = max_chars - 3;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // not inside a UTF-8 character
    s = s.substr(0, cut) + "...";
  }
  return s;
}

namespace detail {

inline bool is_plain_key(std::string_view key) {
  if (key.empty()) return false;
  for (char c : key) {
    const bool word =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!word) return false;
  }
  return true;
}

}  // namespace detail

/// The JSON path of member `key` of the value at `parent` ("" is the document itself).
inline std::string key_path(std::string_view parent, std::string_view key) {
  if (!detail::is_plain_key(key)) return std::string(parent) + "[" + json_string(key) + "]";
  return parent.empty() ? std::string(key) : std::string(parent) + "." + std::string(key);
}

using wbgrasp::index_path;
using wbgrasp::located;

}  // namespace wbgrasp::io
