// wbgrasp: a robot as URDF plus a sidecar (thesis 3.2): the same RobotModel as io/robot_json.hpp,
// read from a URDF file (by the project's own XML reader, io/xml.hpp) and a small JSON file for
// what URDF cannot say.
//
// The URDF holds the kinematic tree and the masses:
//
//   <robot name="humanoid">
//     <link name="torso">
//       <inertial> <origin xyz="0 0 -0.22" rpy="0 0 0"/> <mass value="23"/>
//                  <inertia ixx="0.555833" ixy="0" ixz="0" iyy="0.629433" iyz="0" izz="0.226933"/> </inertial>
//       <collision> <origin xyz="-0.035 0 -0.06"/> <geometry> <sphere radius="0.095"/> </geometry> </collision>
//       <collision name="capsule"> <origin xyz="-0.035 0 -0.225" rpy="0 0 0"/>
//                  <geometry> <cylinder radius="0.095" length="0.35"/> </geometry> </collision>
//     </link>
//     <joint name="r_elbow" type="revolute"> <parent link="r_upper_arm"/> <child link="r_forearm"/>
//       <origin xyz="0 0 -0.3" rpy="0 0 0"/> <axis xyz="1 0 0"/>
//       <limit lower="0" upper="2.6179938779914944" effort="12.6" velocity="0"/> <dynamics damping="0.5"/> </joint>
//   </robot>
//
// URDF's meaning throughout: SI units, angles in radians, rpy as R = Rz(yaw) Ry(pitch) Rx(roll).
//  - <inertial>: mass (> 0) and the inertia about the inertial frame's origin (the centre of
//    mass) in the inertial frame's axes; a rotated inertial frame (rpy) is turned into link axes,
//    I = R I' R^T. Every link needs one: a wbgrasp link has a mass.
//  - <collision>: <sphere> is a collision sphere (its origin's rpy does not matter). A capsule,
//    which URDF cannot say, is written as a <cylinder>: every collision cylinder is read as the
//    capsule around the cylinder's axis segment (origin +- length/2 along the cylinder's z axis),
//    the cylinder with a hemisphere of its radius on each end. Boxes and meshes are refused.
//  - <joint>: type "revolute" or "fixed" (continuous, prismatic, planar and floating are refused);
//    origin, axis (default 1 0 0 as in URDF, normalised, not zero), for a revolute joint <limit>
//    with lower <= upper, effort >= 0 (the servo's torque limit) and velocity (required by URDF,
//    not used: written as 0), and <dynamics> damping >= 0 (friction must be 0: wbgrasp joints
//    have none). <calibration> and <safety_controller> are ignored, <mimic> is refused.
//  - <visual>, and <material>, <gazebo>, <transmission> under <robot>, are ignored; any other
//    element or attribute is an error.
// Links may come in any order and joints too; the model lists them root first, parents before
// children, keeping the file's order where it can (a file written by format_robot_urdf keeps the
// model's order exactly). The root is the one link that is no joint's child.
//
// The sidecar (default: the URDF's name with ".sidecar.json" for ".urdf", robot_sidecar_path) is
// the "wbgrasp" object of a robot file (robot_json.hpp) plus what URDF has no place for:
//
//   { "format": "wbgrasp-robot-sidecar", "version": 1, "robot": "humanoid", "description": "...",
//     "root": {"link": "torso", "origin": {"xyz": [0, -0.2, 0.34], "rpy_deg": [0, 0, 0]}},
//     "link_parts": {"torso": "torso", "head": "head", ...},   (every link once: its body part)
//     "floor_z": -0.65, "part_links": {...}, "arms": {...}, "hands": {...} }
//
// "robot" must be the URDF's robot name and "root.link" its root link (URDF places no robot in
// the world); "description" is optional. Joint names in arms and hands are the URDF's joint names.
//
// Reading returns the model or an Error with one line naming the file, the line, the element and
// the bad value: `humanoid.urdf:57: <joint name="r_elbow"> <limit> lower: must be a number (rad),
// got "abc"`, or for the sidecar its JSON path as robot_json.hpp does. Writing is deterministic
// and atomic; numbers the model holds are written as the shortest decimals that read back
// exactly, derived ones (rpy angles, a capsule's centre and length) rounded to 1e-12 (rad, m) so
// that the shipped humanoid's URDF and sidecar are a fixed point of write(read(files)), and its
// kinematics agree with the JSON robot's to far better than 1e-9 m.
#pragma once

#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "wbgrasp/geometry/object_model.hpp"  // rotation_from_rpy, rpy_from_rotation
#include "wbgrasp/io/atomic_write.hpp"
#include "wbgrasp/io/json_input.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/xml.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp::io {

/// The format tag and version of the sidecar the reader accepts and the writer writes.
inline constexpr std::string_view robot_sidecar_format_name = "wbgrasp-robot-sidecar";
inline constexpr int robot_sidecar_format_version = 1;

/// The default sidecar of a URDF file: the same path with ".sidecar.json" for its extension
/// ("robots/humanoid.urdf" -> "robots/humanoid.sidecar.json").
[[nodiscard]] inline std::filesystem::path robot_sidecar_path(const std::filesystem::path& urdf) {
  std::filesystem::path p = urdf;
  p.replace_extension(".sidecar.json");
  return p;
}

namespace detail {

/// A number of a URDF attribute: a decimal (std::from_chars, an optional leading '+'), finite.
inline std::optional<double> urdf_number(std::string_view t) {
  if (!t.empty() && t[0] == '+') t.remove_prefix(1);
  if (t.empty() || t[0] == '+') return std::nullopt;
  double v = 0;
  const auto r = std::from_chars(t.data(), t.data() + t.size(), v, std::chars_format::general);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// An element of a URDF file with the words that name it in messages ("<joint name="r_elbow">
/// <limit>"). Every failing check throws InputFailure with the finished one-line message
/// "<file>:<line>: <context>[ <attribute>]: <problem>[, got <value>]".
class UrdfNode {
 public:
  UrdfNode(const XmlElement& e, std::string_view source, std::string context)
      : e_(&e), source_(source), context_(std::move(context)) {}

  [[nodiscard]] const XmlElement& element() const { return *e_; }
  [[nodiscard]] int line() const { return e_->line; }
  [[nodiscard]] const std::string& context() const { return context_; }

  [[noreturn]] void fail(std::string_view what) const {
    throw InputFailure{xml_located(source_, e_->line, context_ + ": " + std::string(what))};
  }
  [[noreturn]] void fail(const XmlAttribute& a, std::string_view what) const {
    throw InputFailure{xml_located(
        source_, a.line, context_ + " " + a.name + ": " + std::string(what) + ", got " + json_string(a.value))};
  }

  /// Requires attributes from `attrs` only and child elements from `children` (or `ignored`,
  /// which are skipped), and no text but white space.
  void expect(std::initializer_list<std::string_view> attrs, std::initializer_list<std::string_view> children,
              std::initializer_list<std::string_view> ignored = {}) const {
    auto list = [](std::initializer_list<std::string_view> l, bool tags) {
      std::string s;
      for (std::string_view n : l) s += (s.empty() ? "" : ", ") + (tags ? "<" + std::string(n) + ">" : std::string(n));
      return s.empty() ? std::string("none") : s;
    };
    auto in = [](std::initializer_list<std::string_view> l, std::string_view n) {
      for (std::string_view a : l)
        if (a == n) return true;
      return false;
    };
    for (const XmlAttribute& a : e_->attributes)
      if (!in(attrs, a.name) && a.name.rfind("xmlns", 0) != 0)
        throw InputFailure{xml_located(
            source_, a.line,
            context_ + ": unknown attribute (allowed: " + list(attrs, false) + "), got " + json_string(a.name))};
    for (const XmlElement& c : e_->children)
      if (!in(children, c.name) && !in(ignored, c.name))
        throw InputFailure{xml_located(
            source_, c.line, context_ + ": unknown element <" + c.name + "> (allowed: " + list(children, true) + ")")};
    for (char c : e_->text)
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') {
        std::string t = e_->text.substr(e_->text.find_first_not_of(" \t\r\n"), 30);
        if (const auto nl = t.find('\n'); nl != std::string::npos) t.resize(nl);
        fail("text is not allowed here, got " + json_string(t));
      }
  }

  [[nodiscard]] const XmlAttribute* attribute(std::string_view n) const { return e_->attribute(n); }
  [[nodiscard]] const XmlAttribute& required(std::string_view n) const {
    if (const XmlAttribute* a = attribute(n)) return *a;
    fail("missing attribute " + std::string(n));
  }
  /// A required attribute holding a non-empty string.
  [[nodiscard]] std::string name_attribute(std::string_view n) const {
    const XmlAttribute& a = required(n);
    if (a.value.empty()) fail(a, "must not be empty");
    return a.value;
  }

  [[nodiscard]] double number(const XmlAttribute& a, std::string_view unit) const {
    const auto v = urdf_number(trimmed(a.value));
    if (!v) fail(a, "must be a number (" + std::string(unit) + ")");
    return *v;
  }
  [[nodiscard]] double number(std::string_view n, std::string_view unit, std::optional<double> fallback = {}) const {
    if (const XmlAttribute* a = attribute(n)) return number(*a, unit);
    if (fallback) return *fallback;
    (void)required(n);
    return 0;
  }
  [[nodiscard]] Vec3<double> vec3(std::string_view n, std::string_view what, const Vec3<double>& fallback) const {
    const XmlAttribute* a = attribute(n);
    if (a == nullptr) return fallback;
    std::vector<double> v;
    std::string_view t = a->value;
    while (!t.empty()) {
      const auto b = t.find_first_not_of(" \t\r\n");
      if (b == std::string_view::npos) break;
      t.remove_prefix(b);
      const auto e = std::min(t.find_first_of(" \t\r\n"), t.size());
      const auto x = urdf_number(t.substr(0, e));
      if (!x) fail(*a, "must be " + std::string(what));
      v.push_back(*x);
      t.remove_prefix(e);
    }
    if (v.size() != 3) fail(*a, "must be " + std::string(what));
    return {v[0], v[1], v[2]};
  }

  /// The child elements called n.
  [[nodiscard]] std::vector<UrdfNode> children(std::string_view n) const {
    std::vector<UrdfNode> out;
    for (const XmlElement& c : e_->children)
      if (c.name == n) out.emplace_back(c, source_, context_ + " <" + c.name + ">");
    return out;
  }
  /// The child element called n, if there is one; given twice fails at the second.
  [[nodiscard]] std::optional<UrdfNode> child(std::string_view n) const {
    std::vector<UrdfNode> c = children(n);
    if (c.size() > 1) c[1].fail("given twice (at most one <" + std::string(n) + "> here)");
    if (c.empty()) return std::nullopt;
    return c[0];
  }
  [[nodiscard]] UrdfNode required_child(std::string_view n) const {
    if (auto c = child(n)) return *c;
    fail("missing element <" + std::string(n) + ">");
  }

  [[nodiscard]] std::string_view source() const { return source_; }

 private:
  static std::string_view trimmed(std::string_view t) {
    const auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string_view::npos) return {};
    const auto e = t.find_last_not_of(" \t\r\n");
    return t.substr(b, e - b + 1);
  }
  const XmlElement* e_;
  std::string_view source_;
  std::string context_;
};

/// An <origin> (xyz m, rpy rad; both default to zero), if the element has one.
inline RigidTransform<double> urdf_origin(const UrdfNode& parent) {
  RigidTransform<double> X;
  if (auto o = parent.child("origin")) {
    o->expect({"xyz", "rpy"}, {});
    X.p = o->vec3("xyz", "3 numbers x y z (m)", Vec3<double>::Zero());
    X.R = rotation_from_rpy(o->vec3("rpy", "3 numbers roll pitch yaw (rad)", Vec3<double>::Zero()));
  }
  return X;
}

inline LinkTpl<double> read_urdf_link(const UrdfNode& f) {
  f.expect({"name"}, {"inertial", "collision"}, {"visual"});
  LinkTpl<double> L;
  L.name = f.name_attribute("name");
  const UrdfNode in = [&] {
    if (auto c = f.child("inertial")) return *c;
    f.fail("missing element <inertial> (a wbgrasp link has a mass)");
  }();
  in.expect({}, {"origin", "mass", "inertia"});
  const RigidTransform<double> X = urdf_origin(in);
  L.inertial.p_LCm = X.p;
  const UrdfNode mass = in.required_child("mass");
  mass.expect({"value"}, {});
  L.inertial.mass = mass.number("value", "kg");
  if (!(L.inertial.mass > 0)) mass.fail(mass.required("value"), "must be > 0 (kg)");
  const UrdfNode I = in.required_child("inertia");
  I.expect({"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}, {});
  const double ixx = I.number("ixx", "kg m^2"), iyy = I.number("iyy", "kg m^2"), izz = I.number("izz", "kg m^2");
  for (std::string_view n : {"ixx", "iyy", "izz"})
    if (!(I.number(n, "kg m^2") > 0)) I.fail(I.required(n), "must be > 0 (kg m^2)");
  if (ixx + iyy < izz || ixx + izz < iyy || iyy + izz < ixx)
    I.fail("moments must obey the triangle inequality, got ixx=" + format_number(ixx) + " iyy=" + format_number(iyy) +
           " izz=" + format_number(izz));
  Mat3<double> Ii;
  Ii << ixx, I.number("ixy", "kg m^2"), I.number("ixz", "kg m^2"), I.number("ixy", "kg m^2"), iyy,
      I.number("iyz", "kg m^2"), I.number("ixz", "kg m^2"), I.number("iyz", "kg m^2"), izz;
  L.inertial.I_Cm = X.R * Ii * X.R.transpose();
  L.inertial.I_Cm = (L.inertial.I_Cm + L.inertial.I_Cm.transpose()) / 2;  // exactly symmetric

  for (const UrdfNode& c : f.children("collision")) {
    c.expect({"name"}, {"origin", "geometry"});
    const RigidTransform<double> Xc = urdf_origin(c);
    const UrdfNode g = c.required_child("geometry");
    g.expect({}, {"sphere", "cylinder"});
    if (g.element().children.size() != 1) g.fail("must hold one shape, <sphere> or <cylinder>");
    if (auto s = g.child("sphere")) {
      s->expect({"radius"}, {});
      const double r = s->number("radius", "m");
      if (!(r > 0)) s->fail(s->required("radius"), "must be > 0 (m)");
      L.spheres.push_back({Xc.p, r});
    } else {
      const UrdfNode cy = *g.child("cylinder");
      cy.expect({"radius", "length"}, {});
      const double r = cy.number("radius", "m");
      if (!(r > 0)) cy.fail(cy.required("radius"), "must be > 0 (m)");
      const double len = cy.number("length", "m");
      if (len < 0) cy.fail(cy.required("length"), "must be >= 0 (m)");
      const Vec3<double> half = Xc.R.col(2) * (len / 2);
      L.capsules.push_back({Xc.p - half, Xc.p + half, r});
    }
  }
  return L;
}

/// What the URDF says about one joint, before the links are put in order.
struct UrdfJoint {
  JointTpl<double> joint;  // parent is the file's link index
  int child = -1;          // the file's link index
  int line = 0;
  std::string context;
};

inline UrdfJoint read_urdf_joint(const UrdfNode& f, const std::map<std::string, int, std::less<>>& links) {
  UrdfJoint u;
  u.line = f.line();
  u.context = f.context();
  JointTpl<double>& J = u.joint;
  J.name = f.name_attribute("name");
  const XmlAttribute& type = f.required("type");
  if (type.value == "fixed") {
    f.expect({"name", "type"}, {"parent", "child", "origin"},
             {"axis", "limit", "dynamics", "calibration", "safety_controller"});
    J.type = JointType::fixed;
  } else if (type.value == "revolute") {
    f.expect({"name", "type"}, {"parent", "child", "origin", "axis", "limit", "dynamics"},
             {"calibration", "safety_controller"});
    J.type = JointType::revolute;
  } else {
    f.fail(type, "must be \"revolute\" or \"fixed\" (wbgrasp robots have no other joints)");
  }
  auto link_of = [&](std::string_view which) {
    const UrdfNode n = f.required_child(which);
    n.expect({"link"}, {});
    const XmlAttribute& l = n.required("link");
    const auto it = links.find(l.value);
    if (it == links.end()) n.fail(l, "no link of that name");
    return it->second;
  };
  J.parent = link_of("parent");
  u.child = link_of("child");
  if (J.parent == u.child)
    f.required_child("child").fail(f.required_child("child").required("link"), "must not be the parent link");
  J.X_PJ = urdf_origin(f);
  if (J.type == JointType::revolute) {
    J.axis = Vec3<double>::UnitX();
    if (auto ax = f.child("axis")) {
      ax->expect({"xyz"}, {});
      const Vec3<double> a = ax->vec3("xyz", "3 numbers x y z, not all zero", Vec3<double>::UnitX());
      if (!(a.norm() > 1e-12)) ax->fail(ax->required("xyz"), "must be 3 numbers x y z, not all zero");
      J.axis = a / a.norm();
    }
    const UrdfNode lim = f.required_child("limit");
    lim.expect({"lower", "upper", "effort", "velocity"}, {});
    J.lower = lim.number("lower", "rad", 0.0);
    J.upper = lim.number("upper", "rad", 0.0);
    if (J.lower > J.upper) {
      if (const XmlAttribute* up = lim.attribute("upper"))
        lim.fail(*up, "must be >= lower (" + format_number(J.lower) + ")");
      lim.fail(lim.required("lower"), "must be <= upper (0)");
    }
    J.effort = lim.number("effort", "N m");
    if (J.effort < 0) lim.fail(lim.required("effort"), "must be >= 0 (N m)");
    if (const XmlAttribute* v = lim.attribute("velocity"); v != nullptr && lim.number(*v, "rad/s") < 0)
      lim.fail(*v, "must be >= 0 (rad/s)");
    if (auto dyn = f.child("dynamics")) {
      dyn->expect({"damping", "friction"}, {});
      J.damping = dyn->number("damping", "N m s/rad", 0.0);
      if (J.damping < 0) dyn->fail(dyn->required("damping"), "must be >= 0 (N m s/rad)");
      if (const XmlAttribute* fr = dyn->attribute("friction"); fr != nullptr && dyn->number(*fr, "N m") != 0)
        dyn->fail(*fr, "must be 0 (wbgrasp joints have no friction)");
    }
  }
  return u;
}

/// The URDF robot with its sidecar, read into a description.
struct UrdfRobotReader {
  RobotReader names;           // link_index, joint_index for the sidecar
  std::vector<int> link_line;  // model link -> line of its <link>
  std::vector<std::string> link_context;
  std::vector<int> joint_line;  // model joint -> line of its <joint> (0 for the root)
  std::vector<std::string> joint_context;
  std::string robot_name;

  RobotDescriptionTpl<double> read_urdf(const XmlElement& doc, std::string_view source) {
    const UrdfNode robot(doc, source, "<" + doc.name + ">");
    if (doc.name != "robot") robot.fail("the root element must be <robot>, got <" + doc.name + ">");
    robot.expect({"name", "version"}, {"link", "joint"}, {"material", "gazebo", "transmission"});
    robot_name = robot.name_attribute("name");
    if (const XmlAttribute* v = robot.attribute("version"); v != nullptr && v->value != "1.0")
      robot.fail(*v, "must be \"1.0\" (the URDF version this reader knows)");

    // links in file order
    std::vector<LinkTpl<double>> file_links;
    std::vector<int> file_line;
    std::vector<std::string> file_context;
    std::map<std::string, int, std::less<>> file_index;
    for (const XmlElement& e : doc.children) {
      if (e.name != "link") continue;
      const XmlAttribute* n = e.attribute("name");
      const UrdfNode f(e, source, n != nullptr ? "<link name=" + json_string(n->value) + ">" : std::string("<link>"));
      file_links.push_back(read_urdf_link(f));
      if (!file_index.emplace(file_links.back().name, static_cast<int>(file_links.size()) - 1).second)
        f.fail(f.required("name"), "link name given twice");
      file_line.push_back(e.line);
      file_context.push_back(f.context());
    }
    if (file_links.empty()) robot.fail("must hold at least one <link>");
    const int n = static_cast<int>(file_links.size());

    // joints, each the joint of its child
    std::vector<int> joint_of(static_cast<std::size_t>(n), -1);  // file link -> index into joints
    std::vector<UrdfJoint> joints;
    std::map<std::string, int, std::less<>> joint_names;
    for (const XmlElement& e : doc.children) {
      if (e.name != "joint") continue;
      const XmlAttribute* nm = e.attribute("name");
      const UrdfNode f(e, source,
                       nm != nullptr ? "<joint name=" + json_string(nm->value) + ">" : std::string("<joint>"));
      UrdfJoint u = read_urdf_joint(f, file_index);
      if (u.joint.name == "root")
        f.fail(f.required("name"), "the name \"root\" is kept for the root's placement (the sidecar's \"root\")");
      if (!joint_names.emplace(u.joint.name, 0).second) f.fail(f.required("name"), "joint name given twice");
      int& slot = joint_of[static_cast<std::size_t>(u.child)];
      if (slot >= 0) {
        const UrdfNode c = f.required_child("child");
        c.fail(c.required("link"),
               "link is already the child of joint " + json_string(joints[static_cast<std::size_t>(slot)].joint.name));
      }
      slot = static_cast<int>(joints.size());
      joints.push_back(std::move(u));
    }

    // the root, and the order: parents before children, the file's order where it can be kept
    int root = -1;
    for (int i = 0; i < n; ++i) {
      if (joint_of[static_cast<std::size_t>(i)] >= 0) continue;
      if (root >= 0)
        throw InputFailure{xml_located(source, file_line[static_cast<std::size_t>(i)],
                                       file_context[static_cast<std::size_t>(i)] +
                                           ": no joint has this link as its child, and " +
                                           json_string(file_links[static_cast<std::size_t>(root)].name) +
                                           " is the root already (a robot is one tree)")};
      root = i;
    }
    auto parent_of = [&](int i) {
      const int j = joint_of[static_cast<std::size_t>(i)];
      return j < 0 ? -1 : joints[static_cast<std::size_t>(j)].joint.parent;
    };
    std::vector<int> order, model_of(static_cast<std::size_t>(n), -1);
    if (root >= 0) {
      order.push_back(root);
      model_of[static_cast<std::size_t>(root)] = 0;
    }
    for (int i = 0; i < n; ++i) {
      std::vector<int> chain;  // i and its ancestors not placed yet, child first
      int k = i;
      while (k >= 0 && model_of[static_cast<std::size_t>(k)] < 0 && static_cast<int>(chain.size()) <= n) {
        chain.push_back(k);
        k = parent_of(k);
      }
      if (k < 0 || static_cast<int>(chain.size()) > n) {  // no root, or a loop
        const int j = joint_of[static_cast<std::size_t>(i)];
        const int line = j >= 0 ? joints[static_cast<std::size_t>(j)].line : file_line[static_cast<std::size_t>(i)];
        const std::string& ctx =
            j >= 0 ? joints[static_cast<std::size_t>(j)].context : file_context[static_cast<std::size_t>(i)];
        throw InputFailure{xml_located(source, line,
                                       ctx + ": the joints form a loop through link " +
                                           json_string(file_links[static_cast<std::size_t>(i)].name) +
                                           " (a robot is one tree, its root the one link that is no joint's child)")};
      }
      for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
        model_of[static_cast<std::size_t>(*it)] = static_cast<int>(order.size());
        order.push_back(*it);
      }
    }

    RobotDescriptionTpl<double> d;
    d.name = robot_name;
    d.joints.assign(static_cast<std::size_t>(n), JointTpl<double>{});
    link_line.assign(static_cast<std::size_t>(n), 0);
    link_context.assign(static_cast<std::size_t>(n), {});
    joint_line.assign(static_cast<std::size_t>(n), 0);
    joint_context.assign(static_cast<std::size_t>(n), {});
    for (int m = 0; m < n; ++m) {
      const int i = order[static_cast<std::size_t>(m)];
      d.links.push_back(file_links[static_cast<std::size_t>(i)]);
      names.link_index.emplace(d.links.back().name, m);
      link_line[static_cast<std::size_t>(m)] = file_line[static_cast<std::size_t>(i)];
      link_context[static_cast<std::size_t>(m)] = file_context[static_cast<std::size_t>(i)];
      if (m == 0) continue;
      const UrdfJoint& u = joints[static_cast<std::size_t>(joint_of[static_cast<std::size_t>(i)])];
      JointTpl<double>& J = d.joints[static_cast<std::size_t>(m)];
      J = u.joint;
      J.parent = model_of[static_cast<std::size_t>(u.joint.parent)];
      names.joint_index.emplace(J.name, m);
      joint_line[static_cast<std::size_t>(m)] = u.line;
      joint_context[static_cast<std::size_t>(m)] = u.context;
    }
    return d;
  }

  void read_sidecar(const JsonField& root, RobotDescriptionTpl<double>& d) {
    root.expect_object(
        {"format", "version", "robot", "description", "root", "link_parts", "floor_z", "part_links", "arms", "hands"});
    if (const JsonField fmt = root.required("format"); fmt.string() != robot_sidecar_format_name)
      fmt.fail_expected("\"" + std::string(robot_sidecar_format_name) + "\"");
    (void)root.required("version").integer(robot_sidecar_format_version, robot_sidecar_format_version);
    if (const JsonField r = root.required("robot"); r.string() != robot_name)
      r.fail_expected("the URDF's robot name " + json_string(robot_name));
    if (auto desc = root.optional("description")) d.description = desc->string();
    names.read_root(root.required("root"), d);
    const JsonField parts = root.required("link_parts");
    if (!parts.json().is_object()) parts.fail_expected("an object: link name -> body part");
    for (const auto& [k, v] : parts.json().items())
      if (names.link_index.find(k) == names.link_index.end())
        JsonField(v, parts.source(), key_path(parts.path(), k)).fail("no link of that name in the URDF");
    for (LinkTpl<double>& L : d.links) L.part = RobotReader::read_part(parts.required(L.name));
    names.read_wbgrasp_keys(root, d);
  }

  /// The message of a problem of check_robot_description, located in the URDF or the sidecar.
  std::string locate(const std::string& problem, std::string_view urdf, std::string_view sidecar) const {
    auto in_urdf = [&](std::string_view prefix, const std::vector<int>& lines,
                       const std::vector<std::string>& contexts) -> std::optional<std::string> {
      if (problem.rfind(prefix, 0) != 0) return std::nullopt;
      const auto close = problem.find(']');
      if (close == std::string::npos) return std::nullopt;
      const std::size_t i = std::stoul(problem.substr(prefix.size(), close - prefix.size()));
      if (i >= lines.size()) return std::nullopt;
      if (lines[i] == 0) return located(sidecar, "", "root" + problem.substr(close + 1));  // the root's placement
      std::string rest = problem.substr(close + 1);
      if (!rest.empty() && rest[0] == '.') rest.erase(0, 1);
      return xml_located(urdf, lines[i], contexts[i] + " " + rest);
    };
    if (auto m = in_urdf("links[", link_line, link_context)) return *m;
    if (auto m = in_urdf("joints[", joint_line, joint_context)) return *m;
    return located(sidecar, "", problem);
  }
};

}  // namespace detail

/// Parses a URDF robot from the texts of its URDF file and sidecar.
/// @param urdf_source, sidecar_source what to call them in messages (normally the file names)
/// @return the model, or an Error naming the file, the line or JSON path, the element and the bad value.
inline Result<RobotModel> parse_robot_urdf(std::string_view urdf_text, std::string_view urdf_source,
                                           std::string_view sidecar_text, std::string_view sidecar_source) {
  Result<XmlElement> doc = parse_xml(urdf_text, urdf_source);
  if (!doc) return doc.error();
  detail::UrdfRobotReader reader;
  RobotDescription d;
  try {
    d = reader.read_urdf(doc.value(), urdf_source);
  } catch (const detail::InputFailure& f) {
    return Error{f.message};
  }
  Result<Json> side = parse_json(sidecar_text, sidecar_source);
  if (!side) return side.error();
  try {
    reader.read_sidecar(JsonField(side.value(), sidecar_source), d);
  } catch (const detail::InputFailure& f) {
    return Error{f.message};
  }
  if (std::string p = check_robot_description(d); !p.empty())
    return Error{reader.locate(p, urdf_source, sidecar_source)};
  return RobotModel(std::move(d));
}

/// Reads a URDF robot and its sidecar (by default robot_sidecar_path(urdf)).
/// @return the model, or an Error naming the file (as given), the line, the element and the bad value.
inline Result<RobotModel> read_robot_urdf(const std::filesystem::path& urdf,
                                          const std::optional<std::filesystem::path>& sidecar = std::nullopt) {
  const std::filesystem::path side = sidecar.value_or(robot_sidecar_path(urdf));
  Result<std::string> u = read_text_file(urdf);
  if (!u) return u.error();
  Result<std::string> s = read_text_file(side);
  if (!s)
    return Error{s.error().message + " (the sidecar of " + urdf.string() +
                 ": the body parts, the root's place, the arms and the hands, which URDF cannot say)"};
  return parse_robot_urdf(u.value(), urdf.string(), s.value(), side.string());
}

/// Reads a robot file of either kind, by its extension: ".urdf" (with its sidecar: `sidecar`, or
/// robot_sidecar_path) or ".json" (a wbgrasp-robot file, robot_json.hpp; no sidecar).
inline Result<RobotModel> read_robot_any(const std::filesystem::path& file,
                                         const std::optional<std::filesystem::path>& sidecar = std::nullopt) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".urdf") return read_robot_urdf(file, sidecar);
  if (ext == ".json") {
    if (sidecar)
      return Error{
          located(sidecar->string(), "",
                  "a sidecar goes with a URDF robot only, and " + file.string() + " is a wbgrasp-robot JSON file")};
    return read_robot(file);
  }
  return Error{located(file.string(), "",
                       "a robot file must end in .json (wbgrasp-robot) or .urdf (URDF with a sidecar), got " +
                           json_string(file.extension().string()))};
}

namespace detail {

/// x rounded to 1e-12 (a derived length in m or angle in rad), as the shortest decimal; -0 as 0.
inline std::string urdf_rounded(double x) {
  double v = std::round(x * 1e12) / 1e12;
  if (v == 0) v = 0;
  return format_number(v);
}
inline std::string urdf_exact(double x) { return format_number(x == 0 ? 0.0 : x); }
inline std::string urdf_vec(const Vec3<double>& v, bool rounded) {
  auto f = rounded ? urdf_rounded : urdf_exact;
  return f(v.x()) + " " + f(v.y()) + " " + f(v.z());
}
inline std::string urdf_origin_text(const Vec3<double>& xyz, const Vec3<double>& rpy, bool rounded_xyz) {
  return "<origin xyz=\"" + urdf_vec(xyz, rounded_xyz) + "\" rpy=\"" + urdf_vec(rpy, true) + "\"/>";
}

/// The cylinder of a capsule: centre, rpy turning z onto a -> b (yaw 0), length.
struct CylinderOfCapsule {
  Vec3<double> centre, rpy;
  double length = 0;
};
inline CylinderOfCapsule cylinder_of(const LinkCapsuleTpl<double>& c) {
  CylinderOfCapsule out;
  out.centre = (c.p_LA + c.p_LB) / 2;
  const Vec3<double> v = c.p_LB - c.p_LA;
  out.length = v.norm();
  out.rpy.setZero();
  if (out.length > 1e-12) {
    Vec3<double> d = v / out.length;
    for (Eigen::Index k = 0; k < 3; ++k)
      if (std::abs(d[k]) < 1e-9) d[k] = 0.0;  // exact axes stay exact through rounding
    // Ry(pitch) Rx(roll) z = (sin p cos r, -sin r, cos p cos r)
    out.rpy = {std::atan2(-d.y(), std::hypot(d.x(), d.z())), std::atan2(d.x(), d.z()), 0.0};
  }
  return out;
}

}  // namespace detail

/// The URDF text of m: deterministic, links in model order then joints in model order, ending in
/// a newline. `sidecar` names the sidecar in the header comment.
inline std::string format_robot_urdf(const RobotModel& m, std::string_view sidecar) {
  using detail::urdf_exact;
  using detail::urdf_rounded;
  auto comment_safe = [](std::string t) {  // "--" may not appear in a comment
    for (std::size_t k; (k = t.find("--")) != std::string::npos;) t.replace(k, 2, "- -");
    return t;
  };
  const std::string side = comment_safe(std::string(sidecar));
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s += "<!-- The wbgrasp robot " + comment_safe(m.name()) + " as URDF (SI units, radians), written by wbgrasp.\n";
  s += "     What URDF cannot say is in its sidecar " + side + ": each link's body part, the root's\n";
  s += "     place at the table, the floor, the arms, the hands with their knuckles and preshapes.\n";
  s += "     A collision cylinder is a capsule: the cylinder with a hemisphere on each end.\n";
  s += "     Joint velocity limits are not used by wbgrasp (written as 0). -->\n";
  s += "<robot name=\"" + xml_escape(m.name()) + "\">\n";
  for (int i = 0; i < m.link_count(); ++i) {
    const auto& L = m.link(i);
    const Mat3<double>& I = L.inertial.I_Cm;
    s += "  <link name=\"" + xml_escape(L.name) + "\">\n";
    s += "    <inertial>\n";
    s += "      " + detail::urdf_origin_text(L.inertial.p_LCm, Vec3<double>::Zero(), false) + "\n";
    s += "      <mass value=\"" + urdf_exact(L.inertial.mass) + "\"/>\n";
    s += "      <inertia ixx=\"" + urdf_exact(I(0, 0)) + "\" ixy=\"" + urdf_exact(I(0, 1)) + "\" ixz=\"" +
         urdf_exact(I(0, 2)) + "\" iyy=\"" + urdf_exact(I(1, 1)) + "\" iyz=\"" + urdf_exact(I(1, 2)) + "\" izz=\"" +
         urdf_exact(I(2, 2)) + "\"/>\n";
    s += "    </inertial>\n";
    for (const auto& sp : L.spheres)
      s += "    <collision><origin xyz=\"" + detail::urdf_vec(sp.p_LC, false) + "\"/><geometry><sphere radius=\"" +
           urdf_exact(sp.radius) + "\"/></geometry></collision>\n";
    for (const auto& c : L.capsules) {
      const detail::CylinderOfCapsule cy = detail::cylinder_of(c);
      s += "    <collision name=\"capsule\">" + detail::urdf_origin_text(cy.centre, cy.rpy, true) +
           "<geometry><cylinder radius=\"" + urdf_exact(c.radius) + "\" length=\"" + urdf_rounded(cy.length) +
           "\"/></geometry></collision>\n";
    }
    s += "  </link>\n";
  }
  for (int i = 1; i < m.link_count(); ++i) {
    const auto& J = m.joint(i);
    const bool rev = J.type == JointType::revolute;
    s += "  <joint name=\"" + xml_escape(J.name) + "\" type=\"" + (rev ? "revolute" : "fixed") + "\">\n";
    s += "    <parent link=\"" + xml_escape(m.link(J.parent).name) + "\"/><child link=\"" + xml_escape(m.link(i).name) +
         "\"/>\n";
    s += "    " + detail::urdf_origin_text(J.X_PJ.p, rpy_from_rotation(J.X_PJ.R), false) + "\n";
    if (rev) {
      s += "    <axis xyz=\"" + detail::urdf_vec(J.axis, false) + "\"/>\n";
      s += "    <limit lower=\"" + urdf_exact(J.lower) + "\" upper=\"" + urdf_exact(J.upper) + "\" effort=\"" +
           urdf_exact(J.effort) + "\" velocity=\"0\"/>\n";
      s += "    <dynamics damping=\"" + urdf_exact(J.damping) + "\"/>\n";
    }
    s += "  </joint>\n";
  }
  s += "</robot>\n";
  return s;
}

/// The sidecar text of m: deterministic, ending in a newline.
inline std::string format_robot_sidecar(const RobotModel& m) {
  std::string s = "{\n";
  s += "  \"format\": " + json_string(robot_sidecar_format_name) + ",\n";
  s += "  \"version\": " + std::to_string(robot_sidecar_format_version) + ",\n";
  s += "  \"robot\": " + json_string(m.name()) + ",\n";
  s += "  \"description\": " + json_string(m.description().description) + ",\n";
  s += "  \"root\": {\"link\": " + json_string(m.link(0).name) +
       ", \"origin\": " + detail::origin_text(m.joint(0).X_PJ) + "},\n";
  s += "  \"link_parts\": {\n";
  for (int i = 0; i < m.link_count(); ++i)
    s += "    " + json_string(m.link(i).name) + ": " + json_string(name_of(m.link(i).part)) +
         (i + 1 < m.link_count() ? ",\n" : "\n");
  s += "  },\n";
  s += detail::robot_wbgrasp_text(m, "  ");
  s += "}\n";
  return s;
}

/// Writes m as a URDF file and its sidecar (by default robot_sidecar_path(urdf)), each atomically
/// (write_file_atomically), the sidecar first.
/// @return success, or an Error "<file>: cannot write: <reason>".
inline Result<void> write_robot_urdf(const std::filesystem::path& urdf, const RobotModel& m,
                                     const std::optional<std::filesystem::path>& sidecar = std::nullopt) {
  const std::filesystem::path side = sidecar.value_or(robot_sidecar_path(urdf));
  std::error_code ec;
  const bool beside =
      std::filesystem::absolute(side, ec).parent_path() == std::filesystem::absolute(urdf, ec).parent_path();
  if (Result<void> w = write_file_atomically(side, format_robot_sidecar(m)); !w) return w;
  return write_file_atomically(urdf, format_robot_urdf(m, beside ? side.filename().string() : side.string()));
}

}  // namespace wbgrasp::io
