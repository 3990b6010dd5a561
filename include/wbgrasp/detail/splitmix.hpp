// wbgrasp: SplitMix64 (Steele, Lea, Flood 2014), the library's portable deterministic random
// stream: std distributions differ between standard libraries, these draws do not.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace wbgrasp::detail {

/// The SplitMix64 hash of x + golden gamma: a well-mixed 64-bit value, used to derive seeds.
inline std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// A SplitMix64 stream from `state`.
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    const std::uint64_t r = splitmix64(state);
    state += 0x9E3779B97F4A7C15ULL;
    return r;
  }
  /// Uniform in [0, 1) from the top 53 bits of one draw.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal by Box-Muller (one of the pair; two draws).
  double normal() {
    const double u1 = std::max(uniform(), 1e-300), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
};

}  // namespace wbgrasp::detail
