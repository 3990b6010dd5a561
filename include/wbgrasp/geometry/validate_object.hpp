// wbgrasp: the value rules every object model must meet, for every entry point that takes one
// (the object reader, the template database, selection). Not yet the bounds of what the robot can
// grasp or the table hold: every number finite, sizes and density > 0, template ids in range.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>

#include "wbgrasp/base/messages.hpp"
#include "wbgrasp/base/result.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp {

/// Lowest and highest template grasp id (thesis 5.3: seven templates).
inline constexpr int min_template_id = 1;
inline constexpr int max_template_id = 7;

namespace detail {

/// The first broken value rule of the object format in m, as "<path>: <problem>, got <value>"
/// with the path of the file it would be written to; empty if m is valid.
inline std::string first_object_problem(const ObjectModel& m) {
  auto got = [](const std::string& path, std::string_view rule, double v) {
    return path + ": " + std::string(rule) + ", got " + format_number(v);
  };
  // a length, a density: finite and > 0
  auto positive = [&](const std::string& path, double v) -> std::string {
    if (!std::isfinite(v)) return got(path, "must be a finite number", v);
    if (!(v > 0)) return got(path, "must be > 0", v);
    return {};
  };
  auto finite = [&](const std::string& path, double v) -> std::string {
    return std::isfinite(v) ? std::string() : got(path, "must be a finite number", v);
  };
  auto utf8 = [](const std::string& path, const std::string& s) -> std::string {
    return is_valid_utf8(s) ? std::string() : path + ": must be valid UTF-8";
  };

  if (m.name.empty()) return "name: must not be empty, got \"\"";
  if (auto p = utf8("name", m.name); !p.empty()) return p;
  if (m.primitives.empty()) return "primitives: must not be empty, got []";
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const std::string at = index_path("primitives", i);
    std::string p;
    if (const auto* s = std::get_if<Sphere>(&m.primitives[i])) {
      p = positive(at + ".radius", s->radius);
    } else if (const auto* c = std::get_if<Cylinder>(&m.primitives[i])) {
      p = positive(at + ".radius", c->radius);
      if (p.empty()) p = positive(at + ".length", 2 * c->half_length);
    } else {
      const auto& b = std::get<Box>(m.primitives[i]);
      for (int k = 0; k < 3 && p.empty(); ++k) p = positive(index_path(at + ".size", k), 2 * b.half_extents[k]);
    }
    if (!p.empty()) return p;
  }
  for (int k = 0; k < 2; ++k)
    if (auto p = finite(index_path("pose.position", k), m.placement.position_xy[k]); !p.empty()) return p;
  for (int k = 0; k < 3; ++k)
    if (auto p = finite(index_path("pose.rpy_deg", k), rad_to_deg(m.placement.rpy[k])); !p.empty()) return p;
  if (auto p = positive("density", m.density); !p.empty()) return p;
  for (std::size_t i = 0; i < m.intended_templates.size(); ++i) {
    const int t = m.intended_templates[i];
    const std::string at = index_path("intended_templates", i);
    if (t < min_template_id || t > max_template_id)
      return at + ": must be an integer from 1 to 7, got " + std::to_string(t);
    if (std::find(m.intended_templates.begin(), m.intended_templates.begin() + static_cast<std::ptrdiff_t>(i), t) !=
        m.intended_templates.begin() + static_cast<std::ptrdiff_t>(i))
      return at + ": template given twice, got " + std::to_string(t);
  }
  if (auto p = utf8("description", m.description); !p.empty()) return p;
  return {};
}

}  // namespace detail

/// Checks the value rules of the object format on a model (what the reader enforces after the
/// types: non-empty name and primitives, sizes and density finite and > 0, every number finite,
/// template ids 1..7 and none twice, UTF-8 text).
/// @param source names the model in the message (normally the file it is read from or written to)
/// @return success, or an Error "<source>: <path>: <problem>, got <value>", the path as in the file
///   (a box's size is reported as the full edge: twice the half extent).
inline Result<void> validate_object(const ObjectModel& m, std::string_view source) {
  if (std::string p = detail::first_object_problem(m); !p.empty()) return Error{std::string(source) + ": " + p};
  return {};
}

}  // namespace wbgrasp
