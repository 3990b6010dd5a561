// wbgrasp: the object file (thesis 3.4.1): an ObjectModel as JSON.
//
//   { "name": "paddle",
//     "primitives": [ {"shape": "sphere",   "radius": 0.02},
//                     {"shape": "cylinder", "radius": 0.015, "length": 0.12},
//                     {"shape": "box",      "size": [0.2, 0.02, 0.25]} ],
//     "pose": {"position": [0.05, 0.35], "rpy_deg": [90, 0, 30]},
//     "density": 267,
//     "intended_templates": [7],
//     "description": "a paddle lying flat on the table (roll 90 turns its thin model y up)" }
//
// SI units, but angles in degrees. Primitives are listed bottom (model -z) first and stack along
// the model z axis (geometry/object_model.hpp). A box's "size" is its full edges along model x, y,
// z (the model keeps half extents); a cylinder's "length" is its full length along its axis, the
// model z (the model keeps half_length). "pose" places the object on the table: "position" is the
// world x, y of its centre of mass, "rpy_deg" its roll, pitch, yaw about the fixed world x, y, z
// axes (R_WM = Rz(yaw) Ry(pitch) Rx(roll)); its height follows from resting on the table.
//
// Required: "name" (a non-empty string) and "primitives" (a non-empty array). Optional, with
// defaults: "pose" and each of its keys (position [0, 0.30], rpy_deg [0, 0, 0]), "density" (267
// kg/m^3), "intended_templates" (the template grasps 1..7 a person would use, no id twice; [] means
// none should pick it up), "description" (""). Unknown keys anywhere are errors, as are keys given
// twice. Every number is finite; radius, length, size and density are > 0.
//
// Reading returns the model or an Error with one line naming the file, the JSON path and the bad
// value: `mug.json: primitives[1].radius: must be > 0, got -0.01`, `mug.json: invalid JSON at
// line 3, column 5: ...`. Checks run in file order, the type and key checks of the whole document
// first, then the value rules (validate_object), so the first problem found is reported.
//
// Writing is deterministic (keys in the order above, all of them, one primitive a line), numbers
// are the shortest decimals that read back bit for bit (io/json_text.hpp), and the file is
// replaced atomically (io/atomic_write.hpp). Read, write and read again gives the same model,
// bit for bit.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/validate_object.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::io {

using wbgrasp::max_template_id;
using wbgrasp::min_template_id;

namespace detail {

using wbgrasp::detail::first_object_problem;

inline Primitive read_primitive(const JsonField& f) {
  if (!f.json().is_object()) f.fail_expected("an object");
  const std::string shape = f.required("shape").string();
  if (shape == "sphere") {
    f.expect_object({"shape", "radius"}, "a sphere");
    return Sphere{f.required("radius").number()};
  }
  if (shape == "cylinder") {
    f.expect_object({"shape", "radius", "length"}, "a cylinder");
    const double radius = f.required("radius").number();
    return Cylinder{radius, f.required("length").number() / 2};
  }
  if (shape == "box") {
    f.expect_object({"shape", "size"}, "a box");
    const auto size = f.required("size").elements("an array of 3 numbers (x, y, z)", 3);
    return Box{Vec3<double>(size[0].number(), size[1].number(), size[2].number()) / 2};
  }
  f.required("shape").fail_expected("\"sphere\", \"cylinder\" or \"box\"");
}

inline ObjectModel read_object_document(const JsonField& root) {
  root.expect_object({"name", "primitives", "pose", "density", "intended_templates", "description"});
  ObjectModel m;
  m.name = root.required("name").string();
  for (const JsonField& p : root.required("primitives").elements()) m.primitives.push_back(read_primitive(p));
  if (const auto pose = root.optional("pose")) {
    pose->expect_object({"position", "rpy_deg"});
    if (const auto pos = pose->optional("position")) {
      const auto xy = pos->elements("an array of 2 numbers (x, y)", 2);
      m.placement.position_xy = {xy[0].number(), xy[1].number()};
    }
    if (const auto rpy = pose->optional("rpy_deg")) {
      const auto a = rpy->elements("an array of 3 numbers (roll, pitch, yaw)", 3);
      m.placement.rpy = {deg_to_rad(a[0].number()), deg_to_rad(a[1].number()), deg_to_rad(a[2].number())};
    }
  }
  if (const auto d = root.optional("density")) m.density = d->number();
  if (const auto t = root.optional("intended_templates"))
    for (const JsonField& id : t->elements("an array of template ids"))
      m.intended_templates.push_back(static_cast<int>(id.integer(min_template_id, max_template_id)));
  if (const auto d = root.optional("description")) m.description = d->string();
  if (std::string p = first_object_problem(m); !p.empty()) throw InputFailure{std::string(root.source()) + ": " + p};
  return m;
}

}  // namespace detail

using wbgrasp::validate_object;

/// Parses the text of an object file.
/// @param text the JSON document
/// @param source what to call it in messages (normally the file name, e.g. "mug.json")
/// @return the model, or an Error naming source, JSON path and bad value.
inline Result<ObjectModel> parse_object(std::string_view text, std::string_view source) {
  return parse_document(text, source, detail::read_object_document);
}

/// Reads an object file.
/// @return the model, or an Error naming the file (as given), the JSON path and the bad value.
inline Result<ObjectModel> read_object(const std::filesystem::path& file) {
  return read_document(file, detail::read_object_document);
}

/// The text of the object file for m: deterministic, keys in the documented order, every key
/// written (defaults too), one primitive a line, numbers that read back bit for bit, ending in a
/// newline.
/// @param source names the model in the message if it breaks a rule
/// @return the text, or the Error of validate_object.
inline Result<std::string> format_object(const ObjectModel& m, std::string_view source = "object") {
  if (Result<void> v = validate_object(m, source); !v) return v.error();
  auto list = [](const auto& values, auto&& format) {
    std::string s = "[";
    for (std::size_t i = 0; i < values.size(); ++i) s += (i ? ", " : "") + format(values[i]);
    return s + "]";
  };
  auto number = [](double v) { return format_number(v); };
  std::string s = "{\n";
  s += "  \"name\": " + json_string(m.name) + ",\n";
  s += "  \"primitives\": [\n";
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const Primitive& p = m.primitives[i];
    s += "    {\"shape\": ";
    if (const auto* sp = std::get_if<Sphere>(&p)) {
      s += "\"sphere\", \"radius\": " + number(sp->radius);
    } else if (const auto* c = std::get_if<Cylinder>(&p)) {
      s += "\"cylinder\", \"radius\": " + number(c->radius) + ", \"length\": " + number(2 * c->half_length);
    } else {
      const Vec3<double> size = 2 * std::get<Box>(p).half_extents;
      s += "\"box\", \"size\": " + list(std::vector<double>{size.x(), size.y(), size.z()}, number);
    }
    s += i + 1 < m.primitives.size() ? "},\n" : "}\n";
  }
  s += "  ],\n";
  const auto& pl = m.placement;
  s += "  \"pose\": {\"position\": " + list(std::vector<double>{pl.position_xy.x(), pl.position_xy.y()}, number) +
       ", \"rpy_deg\": " + list(std::vector<double>{pl.rpy.x(), pl.rpy.y(), pl.rpy.z()}, format_degrees) + "},\n";
  s += "  \"density\": " + number(m.density) + ",\n";
  s += "  \"intended_templates\": " + list(m.intended_templates, [](int t) { return std::to_string(t); }) + ",\n";
  s += "  \"description\": " + json_string(m.description) + "\n";
  s += "}\n";
  return s;
}

/// Writes m to an object file atomically (write_file_atomically): on an error nothing of the
/// new file is left behind and an existing file is kept as it was. The directory must exist.
/// @return success, or an Error naming the file: a broken rule (validate_object) or "cannot write: <reason>".
inline Result<void> write_object(const std::filesystem::path& file, const ObjectModel& m) {
  Result<std::string> text = format_object(m, file.string());
  if (!text) return text.error();
  return write_file_atomically(file, text.value());
}

}  // namespace wbgrasp::io
