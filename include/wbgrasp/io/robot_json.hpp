// wbgrasp: the robot file (thesis 3.2): a RobotModel as JSON.
//
// The body of the file mirrors URDF (links with inertial and collision, joints with parent, child,
// origin, axis, limit and dynamics), and io/robot_urdf.hpp fills the same RobotDescription from a
// URDF file, reusing this reader's pieces; what URDF cannot say sits in the "wbgrasp" object (a
// URDF robot's sidecar holds the same keys):
//
//   { "format": "wbgrasp-robot", "version": 1, "name": "humanoid", "description": "...",
//     "root": {"link": "torso", "origin": {"xyz": [0, -0.2, 0.34], "rpy_deg": [0, 0, 0]}},
//     "links": [
//       {"name": "torso", "part": "torso",
//        "inertial": {"mass": 23, "com": [0, 0, -0.22],
//                     "inertia": {"ixx": 0.56, "iyy": 0.63, "izz": 0.23, "ixy": 0, "ixz": 0, "iyz": 0}},
//        "collision": {"spheres": [{"centre": [0, 0, -0.1], "radius": 0.095}],
//                      "capsules": [{"a": [0, 0, -0.4], "b": [0, 0, -0.05], "radius": 0.095}]}}, ...],
//     "joints": [
//       {"name": "r_elbow", "type": "revolute", "parent": "r_upper_arm", "child": "r_forearm",
//        "origin": {"xyz": [0, 0, -0.3], "rpy_deg": [0, 0, 0]}, "axis": [1, 0, 0],
//        "limit": {"lower_deg": 0, "upper_deg": 150, "effort": 12.6}, "damping": 0.5},
//       {"name": "neck", "type": "fixed", "parent": "torso", "child": "head", "origin": {...}}, ...],
//     "wbgrasp": {
//       "floor_z": -0.65,
//       "part_links": {"left_hand": "l_palm", ..., "feet": "feet"},          (all 13 robot parts)
//       "arms": {"left": {"joints": [7 joint names, shoulder first],
//                         "elbow": {"link": "l_forearm", "point": [0, 0, 0]},
//                         "palm": {"link": "l_palm", "point": [0, 0, -0.05]}}, "right": {...}},
//       "hands": {"left": {"palm": "l_palm", "joints": [17 joint names],
//                          "knuckle": {"link": "l_palm", "point": [...]},
//                          "preshapes_deg": {"flat": {"open": [17], "closed": [17]}, "l": {...}, "c": {...}}},
//                 "right": {...}} } }
//
// Units SI, angles in degrees (origins' rpy_deg as URDF's rpy: R = Rz(yaw) Ry(pitch) Rx(roll);
// limits and preshapes), converted to radians on reading. Links are listed root first and every
// joint's parent before its child; link i of the model is links[i] of the file, and the joint
// whose child it is becomes its joint (the file's joints may come in any order). Every non-root
// link is the child of exactly one joint. "part" is a body-part name (body_part.hpp) other than
// table and floor. "description", "origin" and its keys (zero), "collision" and its lists (empty)
// and "damping" (0) are optional; everything else is required, unknown keys and keys given twice
// are errors. Hand joints follow hand_joint_layout (robot_model.hpp).
//
// Reading returns the model or an Error with one line naming the file, the JSON path and the bad
// value: `humanoid.json: links[7].inertial.mass: must be > 0, got 0`. Writing is deterministic
// (every key, in the order above, one joint or shape a line, numbers as the shortest decimals
// that read back exactly; an origin's rpy is written to 1e-9 degrees) and atomic. The shipped
// humanoid is a fixed point: write(read(file)) is the file.
#pragma once

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "wbgrasp/geometry/object_model.hpp"  // rotation_from_rpy, deg_to_rad
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp::io {

/// The format tag and version the reader accepts and the writer writes.
inline constexpr std::string_view robot_format_name = "wbgrasp-robot";
inline constexpr int robot_format_version = 1;

namespace detail {

inline Vec3<double> read_vec3(const JsonField& f, std::string_view what = "an array of 3 numbers (x, y, z)") {
  const auto v = f.elements(what, 3);
  return {v[0].number(), v[1].number(), v[2].number()};
}
inline double read_positive(const JsonField& f) {
  const double v = f.number();
  if (!(v > 0)) f.fail_expected("> 0");
  return v;
}
inline double read_nonnegative(const JsonField& f) {
  const double v = f.number();
  if (v < 0) f.fail_expected(">= 0");
  return v;
}

inline RigidTransform<double> read_origin(const JsonField& f) {
  f.expect_object({"xyz", "rpy_deg"});
  RigidTransform<double> X;
  if (auto xyz = f.optional("xyz")) X.p = read_vec3(*xyz);
  if (auto rpy = f.optional("rpy_deg")) {
    const Vec3<double> d = read_vec3(*rpy, "an array of 3 numbers (roll, pitch, yaw)");
    X.R = rotation_from_rpy(Vec3<double>(deg_to_rad(d.x()), deg_to_rad(d.y()), deg_to_rad(d.z())));
  }
  return X;
}

struct RobotReader {
  std::map<std::string, int, std::less<>> link_index;
  std::map<std::string, int, std::less<>> joint_index;  // joint name -> model joint (= child link) index
  std::vector<std::string> joint_path;                  // model joint index -> JSON path in the file

  int link_named(const JsonField& f) const {
    const std::string n = f.string();
    const auto it = link_index.find(n);
    if (it == link_index.end()) f.fail("no link of that name, got " + describe(f.json()));
    return it->second;
  }
  int joint_named(const JsonField& f) const {
    const std::string n = f.string();
    const auto it = joint_index.find(n);
    if (it == joint_index.end()) f.fail("no joint of that name, got " + describe(f.json()));
    return it->second;
  }
  PointOnLinkTpl<double> point(const JsonField& f) const {
    f.expect_object({"link", "point"});
    return {link_named(f.required("link")), read_vec3(f.required("point"))};
  }

  /// A link's body part: a body-part name other than table and floor.
  static BodyPart read_part(const JsonField& part) {
    const auto p = body_part_from_name(part.string());
    if (!p || role_of(*p) == BodyPartRole::environment) part.fail_expected("a robot body part name (e.g. \"torso\")");
    return *p;
  }

  /// The root's placement {"link", "origin"} into d.joints[0] (and "root" into joint_index); the
  /// link must be d's first link. d.links and d.joints are filled, link_index too.
  void read_root(const JsonField& r, RobotDescriptionTpl<double>& d) {
    r.expect_object({"link", "origin"});
    if (link_named(r.required("link")) != 0)
      r.required("link").fail_expected("the first link, " + json_string(d.links[0].name));
    d.joints[0].name = "root";
    d.joints[0].parent = -1;
    d.joints[0].type = JointType::fixed;
    if (auto o = r.optional("origin")) d.joints[0].X_PJ = read_origin(*o);
    joint_index.emplace("root", 0);
  }

  /// What URDF cannot say, from the members floor_z, part_links, arms and hands of w (the
  /// "wbgrasp" object of a robot file, or a URDF robot's sidecar; the caller checks w's keys).
  void read_wbgrasp_keys(const JsonField& w, RobotDescriptionTpl<double>& d) const {
    const JsonField fz = w.required("floor_z");
    d.floor_z = fz.number();
    if (!(d.floor_z < 0)) fz.fail_expected("< 0 (below the table top)");
    const JsonField parts = w.required("part_links");
    {
      std::vector<std::string_view> names;
      for (std::size_t k = 0; k < robot_body_part_count; ++k) names.push_back(name_of(all_body_parts[k]));
      if (!parts.json().is_object()) parts.fail_expected("an object");
      for (const auto& [k, v] : parts.json().items()) {
        bool known = false;
        for (auto a : names) known = known || a == k;
        if (!known)
          JsonField(v, parts.source(), key_path(parts.path(), k))
              .fail("unknown key (allowed: the 13 robot body parts)");
      }
      for (std::size_t k = 0; k < robot_body_part_count; ++k) d.part_links[k] = link_named(parts.required(names[k]));
    }
    const JsonField arms = w.required("arms");
    arms.expect_object({"left", "right"});
    const JsonField hands = w.required("hands");
    hands.expect_object({"left", "right"});
    for (Side s : both_sides) {
      const JsonField a = arms.required(name_of(s));
      a.expect_object({"joints", "elbow", "palm"});
      ArmTpl<double>& A = d.arms[index_of(s)];
      const auto aj = a.required("joints").elements("an array of 7 joint names (shoulder first)", arm_joint_count);
      for (std::size_t k = 0; k < arm_joint_count; ++k) A.joints[k] = joint_named(aj[k]);
      A.elbow = point(a.required("elbow"));
      A.palm = point(a.required("palm"));

      const JsonField h = hands.required(name_of(s));
      h.expect_object({"palm", "joints", "knuckle", "preshapes_deg"});
      HandTpl<double>& H = d.hands[index_of(s)];
      H.palm = link_named(h.required("palm"));
      const auto hj = h.required("joints").elements("an array of 17 joint names", hand_joint_count);
      for (std::size_t k = 0; k < hand_joint_count; ++k) H.joints[k] = joint_named(hj[k]);
      H.knuckle = point(h.required("knuckle"));
      const JsonField ps = h.required("preshapes_deg");
      ps.expect_object({"flat", "l", "c"});
      for (Preshape p : all_preshapes) {
        const JsonField pf = ps.required(name_of(p));
        pf.expect_object({"open", "closed"});
        for (int c = 0; c < 2; ++c) {
          const auto v =
              pf.required(c == 0 ? "open" : "closed").elements("an array of 17 angles (deg)", hand_joint_count);
          HandVectorTpl<double>& out = c == 0 ? H.preshapes[index_of(p)].open : H.preshapes[index_of(p)].closed;
          for (std::size_t k = 0; k < hand_joint_count; ++k)
            out[static_cast<Eigen::Index>(k)] = deg_to_rad(v[k].number());
        }
      }
    }
  }

  static LinkTpl<double> read_link(const JsonField& f) {
    f.expect_object({"name", "part", "inertial", "collision"}, "a link");
    LinkTpl<double> L;
    L.name = f.required("name").string();
    if (L.name.empty()) f.required("name").fail_expected("a non-empty string");
    L.part = read_part(f.required("part"));
    const JsonField in = f.required("inertial");
    in.expect_object({"mass", "com", "inertia"});
    L.inertial.mass = read_positive(in.required("mass"));
    L.inertial.p_LCm = read_vec3(in.required("com"));
    const JsonField I = in.required("inertia");
    I.expect_object({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
    const double ixx = read_positive(I.required("ixx")), iyy = read_positive(I.required("iyy")),
                 izz = read_positive(I.required("izz"));
    const double ixy = I.required("ixy").number(), ixz = I.required("ixz").number(), iyz = I.required("iyz").number();
    L.inertial.I_Cm << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
    if (ixx + iyy < izz || ixx + izz < iyy || iyy + izz < ixx)
      I.fail("moments must obey the triangle inequality, got " + describe(I.json()));
    if (auto c = f.optional("collision")) {
      c->expect_object({"spheres", "capsules"});
      if (auto s = c->optional("spheres"))
        for (const JsonField& e : s->elements()) {
          e.expect_object({"centre", "radius"}, "a sphere");
          L.spheres.push_back({read_vec3(e.required("centre")), read_positive(e.required("radius"))});
        }
      if (auto s = c->optional("capsules"))
        for (const JsonField& e : s->elements()) {
          e.expect_object({"a", "b", "radius"}, "a capsule");
          L.capsules.push_back(
              {read_vec3(e.required("a")), read_vec3(e.required("b")), read_positive(e.required("radius"))});
        }
    }
    return L;
  }

  RobotDescriptionTpl<double> read(const JsonField& root) {
    root.expect_object({"format", "version", "name", "description", "root", "links", "joints", "wbgrasp"});
    if (const JsonField fmt = root.required("format"); fmt.string() != robot_format_name)
      fmt.fail_expected("\"" + std::string(robot_format_name) + "\"");
    (void)root.required("version").integer(robot_format_version, robot_format_version);
    RobotDescriptionTpl<double> d;
    d.name = root.required("name").string();
    if (d.name.empty()) root.required("name").fail_expected("a non-empty string");
    if (auto desc = root.optional("description")) d.description = desc->string();

    const JsonField links = root.required("links");
    for (const JsonField& f : links.elements("a non-empty array of links")) {
      d.links.push_back(read_link(f));
      const std::string& n = d.links.back().name;
      if (link_index.count(n) != 0) f.required("name").fail("link name given twice, got " + describe(f.json()["name"]));
      link_index.emplace(n, static_cast<int>(d.links.size()) - 1);
    }
    if (d.links.empty()) links.fail_expected("a non-empty array of links");
    const int n = static_cast<int>(d.links.size());
    d.joints.assign(static_cast<std::size_t>(n), JointTpl<double>{});
    joint_path.assign(static_cast<std::size_t>(n), "root");

    read_root(root.required("root"), d);

    std::vector<bool> has_joint(static_cast<std::size_t>(n), false);
    for (const JsonField& f : root.required("joints").elements("an array of joints")) {
      const JsonField type = f.required("type");
      const std::string t = type.string();
      if (t == "fixed")
        f.expect_object({"name", "type", "parent", "child", "origin"}, "a fixed joint");
      else if (t == "revolute")
        f.expect_object({"name", "type", "parent", "child", "origin", "axis", "limit", "damping"}, "a revolute joint");
      else
        type.fail_expected("\"revolute\" or \"fixed\"");
      const JsonField child = f.required("child");
      const int c = link_named(child);
      if (c == 0) child.fail("the root link cannot be a joint's child, got " + describe(child.json()));
      if (has_joint[static_cast<std::size_t>(c)])
        child.fail("link is the child of two joints, got " + describe(child.json()));
      has_joint[static_cast<std::size_t>(c)] = true;
      JointTpl<double>& J = d.joints[static_cast<std::size_t>(c)];
      joint_path[static_cast<std::size_t>(c)] = f.path();
      J.name = f.required("name").string();
      if (J.name.empty()) f.required("name").fail_expected("a non-empty string");
      if (!joint_index.emplace(J.name, c).second)
        f.required("name").fail("joint name given twice, got " + describe(f.json()["name"]));
      const JsonField parent = f.required("parent");
      J.parent = link_named(parent);
      if (J.parent >= c)
        parent.fail("must be listed in links before its child " +
                    json_string(d.links[static_cast<std::size_t>(c)].name) + ", got " + describe(parent.json()));
      if (auto o = f.optional("origin")) J.X_PJ = read_origin(*o);
      if (t == "revolute") {
        J.type = JointType::revolute;
        const JsonField ax = f.required("axis");
        J.axis = read_vec3(ax);
        if (std::abs(J.axis.norm() - 1) > 1e-6) ax.fail_expected("a unit vector");
        const JsonField lim = f.required("limit");
        lim.expect_object({"lower_deg", "upper_deg", "effort"});
        J.lower = deg_to_rad(lim.required("lower_deg").number());
        J.upper = deg_to_rad(lim.required("upper_deg").number());
        if (J.lower > J.upper) lim.required("upper_deg").fail_expected(">= lower_deg");
        J.effort = read_nonnegative(lim.required("effort"));
        if (auto dmp = f.optional("damping")) J.damping = read_nonnegative(*dmp);
      }
    }
    for (int i = 1; i < n; ++i)
      if (!has_joint[static_cast<std::size_t>(i)])
        JsonField(links.json()[static_cast<std::size_t>(i)], links.source(),
                  index_path(links.path(), static_cast<std::size_t>(i)))
            .fail("no joint has this link as its child, got " + json_string(d.links[static_cast<std::size_t>(i)].name));

    const JsonField w = root.required("wbgrasp");
    w.expect_object({"floor_z", "part_links", "arms", "hands"});
    read_wbgrasp_keys(w, d);
    return d;
  }

  /// The file path of a problem path of check_robot_description.
  std::string file_path(const std::string& problem) const {
    if (problem.rfind("joints[", 0) == 0) {
      const auto close = problem.find(']');
      const int i = std::stoi(problem.substr(7, close - 7));
      if (i >= 0 && static_cast<std::size_t>(i) < joint_path.size())
        return joint_path[static_cast<std::size_t>(i)] + problem.substr(close + 1);
    }
    for (std::string_view p : {"arms", "hands", "part_links", "floor_z"})
      if (problem.rfind(p, 0) == 0) return "wbgrasp." + problem;
    return problem;
  }
};

}  // namespace detail

/// Parses the text of a robot file into a model.
/// @param source what to call the text in messages (normally the file name)
/// @return the model, or an Error naming source, JSON path and bad value.
inline Result<RobotModel> parse_robot(std::string_view text, std::string_view source) {
  Result<Json> doc = parse_json(text, source);
  if (!doc) return doc.error();
  detail::RobotReader reader;
  RobotDescription d;
  try {
    d = reader.read(JsonField(doc.value(), source));
  } catch (const detail::InputFailure& f) {
    return Error{f.message};
  }
  if (std::string p = check_robot_description(d); !p.empty())
    return Error{std::string(source) + ": " + reader.file_path(p)};
  return RobotModel(std::move(d));
}

/// Reads a robot file.
/// @return the model, or an Error naming the file (as given), the JSON path and the bad value.
inline Result<RobotModel> read_robot(const std::filesystem::path& file) {
  Result<std::string> text = read_text_file(file);
  if (!text) return text.error();
  return parse_robot(text.value(), file.string());
}

namespace detail {

/// Degrees of an angle for a robot file: snapped to 1e-9 deg when that is within 1e-12 rad (so
/// that 40 deg read, turned into a matrix and back, writes "40" again).
inline std::string robot_degrees(double radians) {
  const double d = rad_to_deg(radians);
  const double snapped = std::round(d * 1e9) / 1e9;
  if (std::abs(deg_to_rad(snapped) - radians) <= 1e-12) return format_number(snapped == 0 ? 0.0 : snapped);
  return format_degrees(radians);
}

inline std::string vec_text(const Vec3<double>& v) {
  auto n = [](double x) { return format_number(x == 0 ? 0.0 : x); };
  return "[" + n(v.x()) + ", " + n(v.y()) + ", " + n(v.z()) + "]";
}
inline std::string origin_text(const RigidTransform<double>& X) {
  const Vec3<double> rpy = rpy_from_rotation(X.R);
  return "{\"xyz\": " + vec_text(X.p) + ", \"rpy_deg\": [" + robot_degrees(rpy.x()) + ", " + robot_degrees(rpy.y()) +
         ", " + robot_degrees(rpy.z()) + "]}";
}
inline std::string point_text(const RobotModel& m, const PointOnLinkTpl<double>& p) {
  return "{\"link\": " + json_string(m.link(p.link).name) + ", \"point\": " + vec_text(p.p_L) + "}";
}

/// The members floor_z, part_links, arms and hands of m as written in a robot file's "wbgrasp"
/// object and in a URDF robot's sidecar, each line starting with `in`, ending in "}\n" (the
/// hands object closed, no comma).
inline std::string robot_wbgrasp_text(const RobotModel& m, const std::string& in) {
  auto num = [](double v) { return format_number(v == 0 ? 0.0 : v); };
  auto names = [&](const auto& indices, auto&& name) {
    std::string s = "[";
    for (std::size_t k = 0; k < indices.size(); ++k) s += (k ? ", " : "") + json_string(name(indices[k]));
    return s + "]";
  };
  std::string s;
  s += in + "\"floor_z\": " + num(m.floor_z()) + ",\n";
  s += in + "\"part_links\": {";
  for (std::size_t k = 0; k < robot_body_part_count; ++k)
    s += std::string(k ? ", " : "") + "\"" + std::string(name_of(all_body_parts[k])) +
         "\": " + json_string(m.link(*m.part_link(all_body_parts[k])).name);
  s += "},\n";
  auto joint_name = [&](int j) { return m.joint(j).name; };
  s += in + "\"arms\": {\n";
  for (Side side : both_sides) {
    const auto& A = m.arm(side);
    s += in + "  \"" + std::string(name_of(side)) + "\": {\"joints\": " + names(A.joints, joint_name) + ",\n";
    s += in + "    \"elbow\": " + detail::point_text(m, A.elbow) + ", \"palm\": " + detail::point_text(m, A.palm) + "}";
    s += side == Side::left ? ",\n" : "\n";
  }
  s += in + "},\n" + in + "\"hands\": {\n";
  for (Side side : both_sides) {
    const auto& H = m.hand(side);
    s += in + "  \"" + std::string(name_of(side)) + "\": {\"palm\": " + json_string(m.link(H.palm).name) + ",\n";
    s += in + "    \"joints\": " + names(H.joints, joint_name) + ",\n";
    s += in + "    \"knuckle\": " + detail::point_text(m, H.knuckle) + ",\n";
    s += in + "    \"preshapes_deg\": {\n";
    for (Preshape p : all_preshapes) {
      const auto& P = H.preshapes[index_of(p)];
      auto vec = [](const HandVectorTpl<double>& v) {
        std::string t = "[";
        for (Eigen::Index k = 0; k < v.size(); ++k) t += (k ? ", " : "") + detail::robot_degrees(v[k]);
        return t + "]";
      };
      s += in + "      \"" + std::string(name_of(p)) + "\": {\"open\": " + vec(P.open) + ",\n";
      s += in + "      " + std::string(name_of(p).size() + 4, ' ') + "\"closed\": " + vec(P.closed) + "}";
      s += p == Preshape::c_shape ? "\n" : ",\n";
    }
    s += in + "    }}";
    s += side == Side::left ? ",\n" : "\n";
  }
  s += in + "}\n";
  return s;
}

}  // namespace detail

/// The text of the robot file for m: deterministic, every key in the documented order, one
/// joint, sphere or capsule a line, ending in a newline.
inline std::string format_robot(const RobotModel& m) {
  using detail::vec_text;
  auto num = [](double v) { return format_number(v == 0 ? 0.0 : v); };
  std::string s = "{\n";
  s += "  \"format\": " + json_string(robot_format_name) + ",\n";
  s += "  \"version\": " + std::to_string(robot_format_version) + ",\n";
  s += "  \"name\": " + json_string(m.name()) + ",\n";
  s += "  \"description\": " + json_string(m.description().description) + ",\n";
  s += "  \"root\": {\"link\": " + json_string(m.link(0).name) +
       ", \"origin\": " + detail::origin_text(m.joint(0).X_PJ) + "},\n";
  s += "  \"links\": [\n";
  for (int i = 0; i < m.link_count(); ++i) {
    const auto& L = m.link(i);
    const Mat3<double>& I = L.inertial.I_Cm;
    s += "    {\"name\": " + json_string(L.name) + ", \"part\": " + json_string(name_of(L.part)) + ",\n";
    s += "     \"inertial\": {\"mass\": " + num(L.inertial.mass) + ", \"com\": " + vec_text(L.inertial.p_LCm) +
         ", \"inertia\": {\"ixx\": " + num(I(0, 0)) + ", \"iyy\": " + num(I(1, 1)) + ", \"izz\": " + num(I(2, 2)) +
         ", \"ixy\": " + num(I(0, 1)) + ", \"ixz\": " + num(I(0, 2)) + ", \"iyz\": " + num(I(1, 2)) + "}},\n";
    s += "     \"collision\": {\"spheres\": [";
    for (std::size_t k = 0; k < L.spheres.size(); ++k)
      s += "\n       {\"centre\": " + vec_text(L.spheres[k].p_LC) + ", \"radius\": " + num(L.spheres[k].radius) + "}" +
           (k + 1 < L.spheres.size() ? "," : "");
    s += "],\n                   \"capsules\": [";
    for (std::size_t k = 0; k < L.capsules.size(); ++k)
      s += "\n       {\"a\": " + vec_text(L.capsules[k].p_LA) + ", \"b\": " + vec_text(L.capsules[k].p_LB) +
           ", \"radius\": " + num(L.capsules[k].radius) + "}" + (k + 1 < L.capsules.size() ? "," : "");
    s += "]}}";
    s += i + 1 < m.link_count() ? ",\n" : "\n";
  }
  s += "  ],\n  \"joints\": [\n";
  for (int i = 1; i < m.link_count(); ++i) {
    const auto& J = m.joint(i);
    s += "    {\"name\": " + json_string(J.name) +
         ", \"type\": " + (J.type == JointType::revolute ? "\"revolute\"" : "\"fixed\"") +
         ", \"parent\": " + json_string(m.link(J.parent).name) + ", \"child\": " + json_string(m.link(i).name) +
         ", \"origin\": " + detail::origin_text(J.X_PJ);
    if (J.type == JointType::revolute)
      s += ", \"axis\": " + vec_text(J.axis) + ", \"limit\": {\"lower_deg\": " + detail::robot_degrees(J.lower) +
           ", \"upper_deg\": " + detail::robot_degrees(J.upper) + ", \"effort\": " + num(J.effort) +
           "}, \"damping\": " + num(J.damping);
    s += i + 1 < m.link_count() ? "},\n" : "}\n";
  }
  s += "  ],\n  \"wbgrasp\": {\n";
  s += detail::robot_wbgrasp_text(m, "    ");
  s += "  }\n}\n";
  return s;
}

/// Writes m to a robot file atomically (write_file_atomically).
/// @return success, or an Error "<file>: cannot write: <reason>".
inline Result<void> write_robot(const std::filesystem::path& file, const RobotModel& m) {
  return write_file_atomically(file, format_robot(m));
}

}  // namespace wbgrasp::io
