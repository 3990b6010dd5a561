// wbgrasp: the value rules every object model must meet, for every entry point that takes one
// (the object reader and writer, the template database, selection, the simulator's world): every
// number finite, sizes, density and mass within the documented bounds of ObjectBounds (what the
// robot could ever grasp or the table hold, with margin), the centre of mass over the table top,
// template ids in range. One function decides, so every command gives an object the same verdict.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>

#include "wbgrasp/base/messages.hpp"
#include "wbgrasp/base/result.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/table.hpp"

namespace wbgrasp {

/// Lowest and highest template grasp id (thesis 5.3: seven templates).
inline constexpr int min_template_id = 1;
inline constexpr int max_template_id = 7;

/// The bounds of an acceptable object (SI units). Chosen with margin around what the default robot
/// at its table could ever grasp: the thesis's random objects have primitives of 1 to 12 inches
/// (25.4 to 304.8 mm), the shipped objects 8 mm (a rim) to 0.7 m (a plank) and 2.8 g to 1.8 kg.
struct ObjectBounds {
  /// m, every primitive dimension (a sphere's or cylinder's diameter, a cylinder's length, a box's
  /// edge): from a card's thickness to the table top's width.
  static constexpr double min_dimension = 0.001, max_dimension = 1.2;
  /// m, the object's height (its primitives stacked along the model z axis) and its width (the
  /// widest primitive): at most the table top's width.
  static constexpr double max_extent = 1.2;
  /// kg/m^3: from the lightest foams to past the densest metals (osmium, 22,590).
  static constexpr double min_density = 1, max_density = 25000;
  /// kg, density times volume: from a paper clip to well past what both arms can lift (a shoulder
  /// holds about 6 kg at arm's length).
  static constexpr double min_mass = 0.0005, max_mass = 25;
};

namespace detail {

/// "<path>: <rule>, got <value>".
inline std::string got_value(const std::string& path, std::string_view rule, double v) {
  return path + ": " + std::string(rule) + ", got " + format_number(v);
}

/// A bound as people write it ("0.0005", "25000").
inline std::string bound_text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return std::string(b);
}

/// Empty if v is finite and within [lo, hi] (unit: for the message), else the problem.
inline std::string within_problem(const std::string& path, double v, double lo, double hi, std::string_view unit) {
  if (!std::isfinite(v)) return got_value(path, "must be a finite number", v);
  if (!(v >= lo && v <= hi))
    return got_value(path, "must be from " + bound_text(lo) + " to " + bound_text(hi) + " " + std::string(unit), v);
  return {};
}

/// The first dimension of primitive `i` outside ObjectBounds; a radius is checked as the diameter
/// it gives and reported as the file's radius.
inline std::string primitive_problem(const Primitive& primitive, std::size_t i) {
  const std::string at = index_path("primitives", i);
  auto dimension = [](const std::string& path, double v) {
    return within_problem(path, v, ObjectBounds::min_dimension, ObjectBounds::max_dimension, "m");
  };
  auto radius = [](const std::string& path, double r) {
    return within_problem(path, r, ObjectBounds::min_dimension / 2, ObjectBounds::max_dimension / 2, "m");
  };
  if (const auto* s = std::get_if<Sphere>(&primitive)) return radius(at + ".radius", s->radius);
  if (const auto* c = std::get_if<Cylinder>(&primitive)) {
    std::string p = radius(at + ".radius", c->radius);
    return p.empty() ? dimension(at + ".length", 2 * c->half_length) : p;
  }
  const auto& b = std::get<Box>(primitive);
  for (int k = 0; k < 3; ++k)
    if (std::string p = dimension(index_path(at + ".size", k), 2 * b.half_extents[k]); !p.empty()) return p;
  return {};
}

/// The stack's height against ObjectBounds::max_extent (every primitive's width is within
/// max_dimension == max_extent already).
inline std::string height_problem(const ObjectModel& m) {
  double height = 0;
  for (const Primitive& p : m.primitives) height += 2 * primitive_axial_half_length(p);
  if (height > ObjectBounds::max_extent)
    return got_value(
        "primitives",
        "stacked along the model z axis, must be at most " + bound_text(ObjectBounds::max_extent) + " m tall", height);
  return {};
}

/// The density, and the mass it gives, against ObjectBounds.
inline std::string density_problem(const ObjectModel& m) {
  if (std::string p =
          within_problem("density", m.density, ObjectBounds::min_density, ObjectBounds::max_density, "kg/m^3");
      !p.empty())
    return p;
  double volume_m3 = 0;
  for (const Primitive& p : m.primitives) volume_m3 += std::visit([](const auto& s) { return volume(s); }, p);
  const double mass = m.density * volume_m3;
  if (!(mass >= ObjectBounds::min_mass && mass <= ObjectBounds::max_mass))
    return got_value("density",
                     "times the volume " + format_number(volume_m3) + " m^3 must give a mass from " +
                         bound_text(ObjectBounds::min_mass) + " to " + bound_text(ObjectBounds::max_mass) + " kg",
                     mass);
  return {};
}

/// The pose: finite, the centre of mass over the default table top.
inline std::string pose_problem(const TablePlacement& placement) {
  const Table table;
  for (int k = 0; k < 2; ++k)
    if (!std::isfinite(placement.position_xy[k]))
      return got_value(index_path("pose.position", k), "must be a finite number", placement.position_xy[k]);
  const std::string_view over = "m (the centre of mass over the table top)";
  if (std::string p =
          within_problem("pose.position[0]", placement.position_xy[0], -table.half_width, table.half_width, over);
      !p.empty())
    return p;
  if (std::string p = within_problem("pose.position[1]", placement.position_xy[1], 0, table.depth, over); !p.empty())
    return p;
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(placement.rpy[k]))
      return got_value(index_path("pose.rpy_deg", k), "must be a finite number", rad_to_deg(placement.rpy[k]));
  return {};
}

/// The first broken value rule of the object format in m, as "<path>: <problem>, got <value>"
/// with the path of the file it would be written to; empty if m is valid.
inline std::string first_object_problem(const ObjectModel& m) {
  auto utf8 = [](const std::string& path, const std::string& s) -> std::string {
    return is_valid_utf8(s) ? std::string() : path + ": must be valid UTF-8";
  };
  if (m.name.empty()) return "name: must not be empty, got \"\"";
  if (auto p = utf8("name", m.name); !p.empty()) return p;
  if (m.primitives.empty()) return "primitives: must not be empty, got []";
  for (std::size_t i = 0; i < m.primitives.size(); ++i)
    if (std::string p = primitive_problem(m.primitives[i], i); !p.empty()) return p;
  if (std::string p = height_problem(m); !p.empty()) return p;
  if (std::string p = pose_problem(m.placement); !p.empty()) return p;
  if (std::string p = density_problem(m); !p.empty()) return p;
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
/// types: non-empty name and primitives, every number finite, sizes, height, density and mass
/// within ObjectBounds, the centre of mass over the default table top, template ids 1..7 and none
/// twice, UTF-8 text).
/// @param source names the model in the message (normally the file it is read from or written to)
/// @return success, or an Error "<source>: <path>: <problem>, got <value>", the path as in the file
///   (a box's size is reported as the full edge: twice the half extent).
inline Result<void> validate_object(const ObjectModel& m, std::string_view source) {
  if (std::string p = detail::first_object_problem(m); !p.empty()) return Error{std::string(source) + ": " + p};
  return {};
}

}  // namespace wbgrasp
