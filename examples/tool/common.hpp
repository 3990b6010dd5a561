// wbgrasp tool: what every command shares: exit codes, error lines, number formatting.
#pragma once

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::tool {

inline constexpr int exit_ok = 0;         ///< success
inline constexpr int exit_failed = 1;     ///< the job ran and did not succeed
inline constexpr int exit_bad_input = 2;  ///< bad input or usage
inline constexpr int exit_internal = 3;   ///< an error nobody expected

/// One line on stderr: "wbgrasp: <message>".
inline void report(const std::string& message) { std::cerr << "wbgrasp: " << message << "\n"; }

/// Flushes stdout; exit code 1 with a message if it could not be written (a closed pipe, a full disk).
inline int finish_output() {
  std::cout.flush();
  if (std::cout) return exit_ok;
  report("cannot write to standard output");
  return exit_failed;
}

/// The value of a file read, or nullopt after reporting the read's error (its message names the
/// file, the field and the value); the caller then exits with exit_bad_input.
template <class T>
std::optional<T> read_or_report(io::Result<T> read) {
  if (!read) {
    report(read.error().message);
    return std::nullopt;
  }
  return std::move(read).value();
}

inline io::Json json_vec(const Vec3<double>& v) { return io::Json::array({v.x(), v.y(), v.z()}); }

/// A number for people: 6 significant digits, rounding noise below 1e-12 shown as 0.
inline std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
inline std::string vec(const Vec3<double>& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

}  // namespace wbgrasp::tool
