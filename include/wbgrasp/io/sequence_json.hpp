// wbgrasp: the grasp sequence file (thesis 4.3): a GraspSequence as JSON.
//
//   { "format": "wbgrasp-grasp-sequence", "version": 1,
//     "name": "palm-top", "template": 3, "robot": "humanoid",
//     "provenance": {"tool": "wbgrasp 0.1.0 demo record", "source": "3-palm-top.stream.json",
//                    "object": "jar.json", "robot": "humanoid.json", "settings": "contact analytic, ..."},
//     "object": { ...an object document (io/object_json.hpp)... },
//     "keyframes": [
//       { "kind": "contact", "time": 2.43,
//         "events": [{"t": 2.02, "part": "right_hand", "gained": true},
//                    {"t": 2.43, "part": "table", "gained": false}],
//         "touching": ["right_hand", "table"],
//         "q": [ ...the robot's configuration, rad... ],
//         "object_pose": {"p": [x, y, z], "R": [[...], [...], [...]]},
//         "contacts": [ {"part": "table", "p_O": [...], "p_P": [...], "n_O": [...],
//                        "R_PO": [[...], [...], [...]], "distance": -1e-5, "force": 0.25}, ... ],
//         "hands": {"left":  {"grasping": false, "preshape": "flat", "force": "high"},
//                   "right": {"grasping": true, "preshape": "c", "force": "high",
//                             "contact": { ...a contact, the knuckle's... }}} },
//       ... ] }
//
// An adjusted sequence (keyframe adjustment, ch. 7) adds optional keys: a contact's
// "desired_distance" (m, the depth the grasp controller holds it at), a keyframe's "controlling"
// (the parts that move the object, 7.4.1) and "avoid_table" (true for keyframes that must hold
// the object off the table, 7.5). Absent keys read as a recorded or mapped sequence's.
//
// SI units; rotations as 3x3 row-major matrices (they read back bit for bit; a rotation that is
// not orthonormal to 1e-6 is an error; so is a contact normal n_O that is not a unit vector to 1e-6
// or a negative force). Times (keyframes' and events') are from 0 to max_stream_seconds, the
// keyframes' non-decreasing. Every keyframe's q has the first one's length; that it is the robot's
// configuration size is checked where a sequence meets a robot (check_sequence_robot). Kinds: start, contact, end,
// table_depart. Part names as in robot/body_part.hpp. "provenance" (optional, six strings, each optional: tool, source,
// object, robot, settings, report) says who wrote the file from what (SequenceProvenance); no stage reads it. The first
// keyframe must be the start and the last the end. Unknown keys and keys given twice are errors; messages name the
// file, the JSON path and the bad value. Writing is deterministic and atomic.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <string_view>

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/stream_json.hpp"

namespace wbgrasp::io {

inline constexpr std::string_view sequence_format_name = "wbgrasp-grasp-sequence";
/// m: the largest |desired_distance| a contact may ask for (a part half a metre into or away from
/// an object is no contact; the loops of ch. 7 deepen by millimetres).
inline constexpr double max_desired_depth = 0.5;

namespace detail {

inline Mat3<double> read_rotation(const JsonField& f) {
  const auto rows = f.elements("a 3x3 rotation matrix (3 rows of 3 numbers)", 3);
  Mat3<double> R;
  for (int i = 0; i < 3; ++i) {
    const auto r = rows[static_cast<std::size_t>(i)].elements("a row of 3 numbers", 3);
    for (int j = 0; j < 3; ++j) R(i, j) = r[static_cast<std::size_t>(j)].number();
  }
  if ((R.transpose() * R - Mat3<double>::Identity()).norm() > 1e-6 || R.determinant() < 0)
    f.fail_expected("a rotation matrix (orthonormal, determinant 1)");
  return R;
}

inline BodyPart read_part(const JsonField& f) {
  const auto p = body_part_from_name(f.string());
  if (!p) f.fail_expected("a body part name (left_hand, right_hand, ..., torso, table)");
  return *p;
}

inline KeyframeContact read_contact(const JsonField& f) {
  f.expect_object({"part", "p_O", "p_P", "n_O", "R_PO", "distance", "force", "desired_distance"}, "a contact");
  KeyframeContact c;
  c.part = read_part(f.required("part"));
  c.p_O = read_vec3(f.required("p_O"));
  c.p_P = read_vec3(f.required("p_P"));
  const JsonField n = f.required("n_O");
  c.n_O = read_vec3(n);
  if (std::abs(c.n_O.norm() - 1) > 1e-6) n.fail_expected("a unit normal");
  c.R_PO = read_rotation(f.required("R_PO"));
  c.distance = f.required("distance").number();
  c.force = read_nonnegative(f.required("force"));
  if (auto d = f.optional("desired_distance"))
    c.desired_distance = d->number(-max_desired_depth, max_desired_depth, "m");
  return c;
}

inline bool read_bool(const JsonField& f) {
  if (!f.json().is_boolean()) f.fail_expected("true or false");
  return f.json().get<bool>();
}

inline HandState read_hand(const JsonField& f) {
  f.expect_object({"grasping", "preshape", "force", "contact"}, "a hand");
  HandState h;
  h.grasping = read_bool(f.required("grasping"));
  const JsonField p = f.required("preshape");
  const auto pre = preshape_from_name(p.string());
  if (!pre) p.fail_expected("\"flat\", \"l\" or \"c\"");
  h.preshape = *pre;
  const JsonField force = f.required("force");
  const std::string fs = force.string();
  if (fs != "low" && fs != "high") force.fail_expected("\"low\" or \"high\"");
  h.force = fs == "low" ? GraspForce::low : GraspForce::high;
  if (auto c = f.optional("contact")) h.contact = read_contact(*c);
  return h;
}

/// A time of a keyframe or an event: from 0 to max_stream_seconds (a sequence is recorded from a stream).
inline double read_sequence_time(const JsonField& f) { return f.number(0, max_stream_seconds, "s"); }

inline Keyframe read_keyframe(const JsonField& f) {
  f.expect_object(
      {"kind", "time", "events", "touching", "controlling", "avoid_table", "q", "object_pose", "contacts", "hands"},
      "a keyframe");
  Keyframe k;
  const JsonField kind = f.required("kind");
  const auto kk = keyframe_kind_from_name(kind.string());
  if (!kk) kind.fail_expected("\"start\", \"contact\", \"end\" or \"table_depart\"");
  k.kind = *kk;
  k.time = read_sequence_time(f.required("time"));
  for (const JsonField& e : f.required("events").elements()) {
    e.expect_object({"t", "part", "gained"}, "an event");
    k.events.push_back(
        {read_sequence_time(e.required("t")), read_bool(e.required("gained")), read_part(e.required("part"))});
  }
  for (const JsonField& p : f.required("touching").elements()) k.touching.push_back(read_part(p));
  if (auto c = f.optional("controlling"))
    for (const JsonField& p : c->elements()) k.controlling.push_back(read_part(p));
  if (auto a = f.optional("avoid_table")) k.avoid_table = read_bool(*a);
  const auto q = f.required("q").elements("an array of joint angles");
  k.q.resize(static_cast<Eigen::Index>(q.size()));
  for (std::size_t i = 0; i < q.size(); ++i) k.q[static_cast<Eigen::Index>(i)] = q[i].number();
  const JsonField pose = f.required("object_pose");
  pose.expect_object({"p", "R"}, "a pose");
  k.X_WO.p = read_vec3(pose.required("p"));
  k.X_WO.R = read_rotation(pose.required("R"));
  for (const JsonField& c : f.required("contacts").elements()) k.contacts.push_back(read_contact(c));
  const JsonField hands = f.required("hands");
  hands.expect_object({"left", "right"}, "the hands");
  for (Side s : both_sides) k.hands[index_of(s)] = read_hand(hands.required(name_of(s)));
  return k;
}

inline SequenceProvenance read_provenance(const JsonField& f) {
  f.expect_object({"tool", "source", "object", "robot", "settings", "report"}, "the provenance");
  SequenceProvenance p;
  auto text = [&](const char* key, std::string& out) {
    if (auto v = f.optional(key)) out = v->string();
  };
  text("tool", p.tool);
  text("source", p.source);
  text("object", p.object);
  text("robot", p.robot);
  text("settings", p.settings);
  text("report", p.report);
  return p;
}

inline std::string format_provenance(const SequenceProvenance& p) {
  std::string out = "{";
  bool first = true;
  auto text = [&](const char* key, const std::string& v) {
    if (v.empty()) return;
    out += std::string(first ? "" : ",\n                 ") + "\"" + key + "\": " + json_string(v);
    first = false;
  };
  text("tool", p.tool);
  text("source", p.source);
  text("object", p.object);
  text("robot", p.robot);
  text("settings", p.settings);
  text("report", p.report);
  return out + "}";
}

inline GraspSequence read_sequence_document(const JsonField& root) {
  root.expect_object({"format", "version", "name", "template", "robot", "provenance", "object", "keyframes"});
  expect_format(root, sequence_format_name);
  GraspSequence s;
  s.name = root.required("name").string();
  if (auto t = root.optional("template"))
    s.template_id = static_cast<int>(t->integer(min_template_id, max_template_id));
  s.robot = root.required("robot").string();
  if (auto p = root.optional("provenance")) s.provenance = read_provenance(*p);
  s.object = read_object_document(root.required("object"));
  const JsonField list = root.required("keyframes");
  const auto keyframes = list.elements("an array of keyframes");
  if (keyframes.size() < 2) list.fail_expected("at least two keyframes (the start and the end)");
  for (const JsonField& k : keyframes) {
    s.keyframes.push_back(read_keyframe(k));
    if (s.keyframes.size() > 1 && s.keyframes.back().time < s.keyframes[s.keyframes.size() - 2].time) {
      const JsonField t = k.required("time");
      t.fail("must not be before the previous keyframe (" + format_number(s.keyframes[s.keyframes.size() - 2].time) +
             " s), got " + describe(t.json()));
    }
  }
  if (s.keyframes.front().kind != KeyframeKind::start)
    keyframes.front().required("kind").fail_expected("\"start\" (the first keyframe is the start state)");
  if (s.keyframes.back().kind != KeyframeKind::end)
    keyframes.back().required("kind").fail_expected("\"end\" (the last keyframe is the end state)");
  const Eigen::Index n = s.keyframes.front().q.size();
  for (std::size_t i = 0; i < keyframes.size(); ++i)
    if (s.keyframes[i].q.size() != n)
      keyframes[i].required("q").fail_expected("as many joint angles as the first keyframe's (" + std::to_string(n) +
                                               ")");
  return s;
}

inline std::string format_rotation(const Mat3<double>& R) {
  std::string s = "[";
  for (int i = 0; i < 3; ++i)
    s += std::string(i ? ", " : "") + "[" + format_number(R(i, 0)) + ", " + format_number(R(i, 1)) + ", " +
         format_number(R(i, 2)) + "]";
  return s + "]";
}

inline std::string format_contact(const KeyframeContact& c) {
  return "{\"part\": " + json_string(name_of(c.part)) + ", \"p_O\": " + format_vec(c.p_O) +
         ", \"p_P\": " + format_vec(c.p_P) + ", \"n_O\": " + format_vec(c.n_O) +
         ", \"R_PO\": " + format_rotation(c.R_PO) + ", \"distance\": " + format_number(c.distance) +
         ", \"force\": " + format_number(c.force) +
         (c.desired_distance ? ", \"desired_distance\": " + format_number(*c.desired_distance) : std::string()) + "}";
}

inline std::string format_hand(const HandState& h) {
  std::string s = "{\"grasping\": " + std::string(h.grasping ? "true" : "false") +
                  ", \"preshape\": " + json_string(name_of(h.preshape)) +
                  ", \"force\": " + json_string(name_of(h.force));
  if (h.contact) s += ", \"contact\": " + format_contact(*h.contact);
  return s + "}";
}

inline std::string indent(std::string_view text, std::string_view pad) {
  std::string out;
  bool line_start = true;
  for (char c : text) {
    if (line_start && c != '\n') out += pad;
    out += c;
    line_start = c == '\n';
  }
  return out;
}

}  // namespace detail

/// Parses the text of a grasp sequence file; `source` names it in messages.
inline Result<GraspSequence> parse_sequence(std::string_view text, std::string_view source) {
  return parse_document(text, source, detail::read_sequence_document);
}

/// Reads a grasp sequence file.
inline Result<GraspSequence> read_sequence(const std::filesystem::path& file) {
  return read_document(file, detail::read_sequence_document);
}

/// The text of the sequence file for s (deterministic); an Error if its object breaks a rule.
inline Result<std::string> format_sequence(const GraspSequence& s, std::string_view source = "sequence") {
  Result<std::string> object = format_object(s.object, source);
  if (!object) return object.error();
  std::string obj = object.value();
  while (!obj.empty() && obj.back() == '\n') obj.pop_back();
  std::string out = "{\n";
  out += "  \"format\": " + json_string(sequence_format_name) + ",\n  \"version\": 1,\n";
  out += "  \"name\": " + json_string(s.name) + ",\n";
  if (s.template_id) out += "  \"template\": " + std::to_string(*s.template_id) + ",\n";
  out += "  \"robot\": " + json_string(s.robot) + ",\n";
  if (s.provenance) out += "  \"provenance\": " + detail::format_provenance(*s.provenance) + ",\n";
  out += "  \"object\": " + detail::indent(obj, "  ").substr(2) + ",\n";
  out += "  \"keyframes\": [\n";
  for (std::size_t i = 0; i < s.keyframes.size(); ++i) {
    const Keyframe& k = s.keyframes[i];
    out += "    {\"kind\": " + json_string(name_of(k.kind)) + ", \"time\": " + format_number(k.time) + ",\n";
    out += "     \"events\": [";
    for (std::size_t e = 0; e < k.events.size(); ++e)
      out += std::string(e ? ", " : "") + "{\"t\": " + format_number(k.events[e].time) +
             ", \"part\": " + json_string(name_of(k.events[e].part)) +
             ", \"gained\": " + (k.events[e].gained ? "true" : "false") + "}";
    out += "],\n     \"touching\": [";
    for (std::size_t p = 0; p < k.touching.size(); ++p)
      out += std::string(p ? ", " : "") + json_string(name_of(k.touching[p]));
    out += "],\n";
    if (!k.controlling.empty()) {
      out += "     \"controlling\": [";
      for (std::size_t p = 0; p < k.controlling.size(); ++p)
        out += std::string(p ? ", " : "") + json_string(name_of(k.controlling[p]));
      out += "],\n";
    }
    if (k.avoid_table) out += std::string("     \"avoid_table\": ") + (*k.avoid_table ? "true" : "false") + ",\n";
    out += "     \"q\": [";
    for (Eigen::Index j = 0; j < k.q.size(); ++j) out += std::string(j ? ", " : "") + format_number(k.q[j]);
    out += "],\n     \"object_pose\": {\"p\": " + detail::format_vec(k.X_WO.p) +
           ", \"R\": " + detail::format_rotation(k.X_WO.R) + "},\n";
    out += "     \"contacts\": [";
    for (std::size_t c = 0; c < k.contacts.size(); ++c)
      out += std::string(c ? ",\n                   " : "") + detail::format_contact(k.contacts[c]);
    out += "],\n     \"hands\": {\"left\": " + detail::format_hand(k.hands[index_of(Side::left)]) +
           ",\n               \"right\": " + detail::format_hand(k.hands[index_of(Side::right)]) + "}}";
    out += i + 1 < s.keyframes.size() ? ",\n" : "\n";
  }
  out += "  ]\n}\n";
  return out;
}

/// Checks that a sequence fits a robot: every keyframe's q has one angle per revolute joint of
/// the robot (a sequence file does not know its robot; the commands and library functions that
/// put the two together check this first, instead of failing inside the kinematics).
/// @param configuration_size the robot's (RobotModel::configuration_size, robot_traits' for others)
/// @param source names the sequence in messages (its file, or "<database>: templates[i]: <file>")
/// @return success, or an Error "<source>: keyframes[i].q: must have the robot's N joint angles, got M".
inline Result<void> check_sequence_robot(const GraspSequence& s, Eigen::Index configuration_size,
                                         std::string_view source) {
  for (std::size_t i = 0; i < s.keyframes.size(); ++i)
    if (s.keyframes[i].q.size() != configuration_size)
      return Error{located(source, index_path("keyframes", i) + ".q",
                           "must have the robot's " + std::to_string(configuration_size) + " joint angles, got " +
                               std::to_string(s.keyframes[i].q.size()))};
  return {};
}

/// Writes a sequence file atomically (nothing half-written is left on an error).
inline Result<void> write_sequence(const std::filesystem::path& file, const GraspSequence& s) {
  Result<std::string> text = format_sequence(s, file.string());
  if (!text) return text.error();
  return write_file_atomically(file, text.value());
}

}  // namespace wbgrasp::io
