// wbgrasp: the demonstration stream file (thesis 4.1): a DemonstrationStream as JSON.
//
//   { "format": "wbgrasp-demonstration-stream", "version": 1,
//     "name": "palm-top", "template": 3, "description": "...", "end_time": 6.0,
//     "samples": [
//       {"t": 0.0, "right": {"palm": [0.12, 0.30, 0.20], "palm_rpy_deg": [0, -90, 90],
//                            "elbow": [0.30, 0.05, 0.10], "preshape": "c", "grasp": false}},
//       {"t": 2.0, "right": {"palm": [0.12, 0.30, 0.09]}},
//       {"t": 2.1, "right": {"grasp": true, "force": "high"}},
//       ... ] }
//
// SI units, angles in degrees. Each sample has a time "t" (s, from 0, non-decreasing) and, for
// "left" and "right", any of: "palm" (the palm point's target, world, m), "palm_rpy_deg" (the palm
// link frame's orientation target: roll, pitch, yaw about the fixed world x, y, z axes, R =
// Rz(yaw) Ry(pitch) Rx(roll), as in object files), "elbow" (the elbow point's target, world, m),
// "preshape" ("flat", "l" or "c"), "grasp" (true or false) and "force" ("low" or "high"). What a
// sample leaves out is interpolated or held (demonstration/stream.hpp).
//
// Required: "format", "version" (1), "name", "samples" (at least one). Optional: "template" (a
// template id 1..7), "description", "end_time" (s, at least the last sample's t; default the last
// t plus 0.5 s). Times are at most max_stream_seconds, positions within max_stream_reach of
// the world origin and palm angles within +-max_stream_angle_deg. Unknown keys and keys given twice
// are errors.
//
// Reading returns the stream or an Error naming the file, the JSON path and the bad value
// (`palm-top.json: samples[3].t: must not be before the previous sample (2.5 s), got 2.4`).
// Writing is deterministic and atomic. A palm orientation read from a file is written back as the
// file's angles while it is unchanged (StreamArm::palm_rpy_deg), so read -> write is a fixed point
// of the text after the first write.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include "wbgrasp/demonstration/stream.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/result.hpp"

namespace wbgrasp::io {

inline constexpr std::string_view stream_format_name = "wbgrasp-demonstration-stream";
inline constexpr double max_stream_seconds = 600;    ///< s: a replay never runs longer
inline constexpr double max_stream_reach = 5;        ///< m: targets farther from the origin are typos
inline constexpr double default_stream_tail = 0.5;   ///< s after the last sample when end_time is absent
inline constexpr double max_stream_angle_deg = 360;  ///< deg: a palm roll, pitch or yaw beyond is a typo

namespace detail {

inline void expect_format(const JsonField& root, std::string_view format) {
  const JsonField f = root.required("format");
  if (f.string() != format) f.fail_expected("\"" + std::string(format) + "\"");
  static_cast<void>(root.required("version").integer(1, 1));
}

/// R = Rz(yaw) Ry(pitch) Rx(roll) of roll, pitch and yaw in degrees (a sample's palm_rpy_deg).
inline Mat3<double> palm_rotation_from_degrees(const Vec3<double>& deg) {
  return rotation_from_rpy(Vec3<double>(deg_to_rad(deg.x()), deg_to_rad(deg.y()), deg_to_rad(deg.z())));
}

inline Vec3<double> read_point(const JsonField& f, double reach) {
  const auto a = f.elements("an array of 3 numbers (x, y, z)", 3);
  const Vec3<double> p(a[0].number(), a[1].number(), a[2].number());
  if (p.norm() > reach) f.fail_expected("within " + format_number(reach) + " m of the world origin");
  return p;
}

inline StreamArm read_stream_arm(const JsonField& f) {
  f.expect_object({"palm", "palm_rpy_deg", "elbow", "preshape", "grasp", "force"}, "an arm");
  StreamArm a;
  if (auto p = f.optional("palm")) a.palm = read_point(*p, max_stream_reach);
  if (auto r = f.optional("palm_rpy_deg")) {
    const auto v = r->elements("an array of 3 numbers (roll, pitch, yaw)", 3);
    const auto angle = [&](std::size_t k) { return v[k].number(-max_stream_angle_deg, max_stream_angle_deg, "deg"); };
    const Vec3<double> deg(angle(0), angle(1), angle(2));
    a.palm_orientation = palm_rotation_from_degrees(deg);
    a.palm_rpy_deg = deg;
  }
  if (auto e = f.optional("elbow")) a.elbow = read_point(*e, max_stream_reach);
  if (auto p = f.optional("preshape")) {
    const auto s = preshape_from_name(p->string());
    if (!s) p->fail_expected("\"flat\", \"l\" or \"c\"");
    a.preshape = *s;
  }
  if (auto g = f.optional("grasp")) {
    if (!g->json().is_boolean()) g->fail_expected("true or false");
    a.grasp = g->json().get<bool>();
  }
  if (auto p = f.optional("force")) {
    const std::string s = p->string();
    if (s != "low" && s != "high") p->fail_expected("\"low\" or \"high\"");
    a.force = s == "low" ? GraspForce::low : GraspForce::high;
  }
  return a;
}

inline DemonstrationStream read_stream_document(const JsonField& root) {
  root.expect_object({"format", "version", "name", "template", "description", "end_time", "samples"});
  expect_format(root, stream_format_name);
  DemonstrationStream s;
  s.name = root.required("name").string();
  if (s.name.empty()) root.required("name").fail_expected("a non-empty string");
  if (auto t = root.optional("template"))
    s.template_id = static_cast<int>(t->integer(min_template_id, max_template_id));
  if (auto d = root.optional("description")) s.description = d->string();
  const JsonField samples = root.required("samples");
  const auto list = samples.elements("a non-empty array of samples");
  if (list.empty()) samples.fail_expected("a non-empty array of samples");
  double previous = 0;
  for (const JsonField& f : list) {
    f.expect_object({"t", "left", "right"}, "a sample");
    StreamSample sample;
    const JsonField t = f.required("t");
    sample.time = t.number(0, max_stream_seconds, "s");
    if (sample.time < previous)
      t.fail("must not be before the previous sample (" + format_number(previous) + " s), got " + describe(t.json()));
    previous = sample.time;
    if (auto l = f.optional("left")) sample.arm[index_of(Side::left)] = read_stream_arm(*l);
    if (auto r = f.optional("right")) sample.arm[index_of(Side::right)] = read_stream_arm(*r);
    s.samples.push_back(std::move(sample));
  }
  s.end_time = previous + default_stream_tail;
  if (auto e = root.optional("end_time")) {
    s.end_time = e->number();
    if (s.end_time < previous || s.end_time > max_stream_seconds)
      e->fail_expected("from the last sample's t (" + format_number(previous) + " s) to " +
                       format_number(max_stream_seconds) + " s");
  }
  return s;
}

inline std::string format_vec(const Vec3<double>& v) {
  return "[" + format_number(v.x()) + ", " + format_number(v.y()) + ", " + format_number(v.z()) + "]";
}
inline std::string format_vec_degrees(const Vec3<double>& v) {
  return "[" + format_degrees(v.x()) + ", " + format_degrees(v.y()) + ", " + format_degrees(v.z()) + "]";
}

/// The degrees to write for an arm's palm orientation: the file's own (palm_rpy_deg) while the
/// orientation is still exactly their rotation, else roll, pitch and yaw of the rotation.
inline std::string format_palm_degrees(const StreamArm& a) {
  if (a.palm_rpy_deg && palm_rotation_from_degrees(*a.palm_rpy_deg) == *a.palm_orientation)
    return format_vec(*a.palm_rpy_deg);
  return format_vec_degrees(rpy_from_rotation(*a.palm_orientation));
}

inline std::string format_stream_arm(const StreamArm& a) {
  std::string s;
  auto add = [&](std::string_view key, const std::string& value) {
    s += (s.empty() ? "" : ", ") + json_string(key) + ": " + value;
  };
  if (a.palm) add("palm", format_vec(*a.palm));
  if (a.palm_orientation) add("palm_rpy_deg", format_palm_degrees(a));
  if (a.elbow) add("elbow", format_vec(*a.elbow));
  if (a.preshape) add("preshape", json_string(name_of(*a.preshape)));
  if (a.grasp) add("grasp", *a.grasp ? "true" : "false");
  if (a.force) add("force", json_string(name_of(*a.force)));
  return "{" + s + "}";
}

}  // namespace detail

/// Parses the text of a stream file; `source` names it in messages.
inline Result<DemonstrationStream> parse_stream(std::string_view text, std::string_view source) {
  return parse_document(text, source, detail::read_stream_document);
}

/// Reads a stream file.
inline Result<DemonstrationStream> read_stream(const std::filesystem::path& file) {
  return read_document(file, detail::read_stream_document);
}

/// The text of the stream file for s: one sample a line, deterministic.
[[nodiscard]] inline std::string format_stream(const DemonstrationStream& s) {
  std::string out = "{\n";
  out += "  \"format\": " + json_string(stream_format_name) + ",\n  \"version\": 1,\n";
  out += "  \"name\": " + json_string(s.name) + ",\n";
  if (s.template_id) out += "  \"template\": " + std::to_string(*s.template_id) + ",\n";
  if (!s.description.empty()) out += "  \"description\": " + json_string(s.description) + ",\n";
  out += "  \"end_time\": " + format_number(s.end_time) + ",\n";
  out += "  \"samples\": [\n";
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    const StreamSample& sample = s.samples[i];
    out += "    {\"t\": " + format_number(sample.time);
    for (Side side : both_sides)
      if (!sample.arm[index_of(side)].empty())
        out += ", " + json_string(name_of(side)) + ": " + detail::format_stream_arm(sample.arm[index_of(side)]);
    out += i + 1 < s.samples.size() ? "},\n" : "}\n";
  }
  out += "  ]\n}\n";
  return out;
}

/// Writes a stream file atomically (nothing half-written is left on an error).
inline Result<void> write_stream(const std::filesystem::path& file, const DemonstrationStream& s) {
  return write_file_atomically(file, format_stream(s));
}

}  // namespace wbgrasp::io
