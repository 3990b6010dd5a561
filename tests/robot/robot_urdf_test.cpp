#include "wbgrasp/io/robot_urdf.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "humanoid_fixture.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"

namespace robot_robot_urdf_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

std::string data_path(const std::string& name) {
  return std::string(WBGRASP_SOURCE_DIR) + "/examples/data/robot/" + name;
}
std::string text_of(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
const std::string& urdf_text() {
  static const std::string t = text_of(data_path("humanoid.urdf"));
  return t;
}
const std::string& sidecar_text() {
  static const std::string t = text_of(data_path("humanoid.sidecar.json"));
  return t;
}
const RobotModel& humanoid_urdf() {
  static const RobotModel m = [] {
    io::Result<RobotModel> r = io::read_robot_urdf(data_path("humanoid.urdf"));
    if (!r) FAIL(r.error().message);
    return std::move(r).value();
  }();
  return m;
}

std::string message_of(const std::string& urdf, const std::string& sidecar = sidecar_text()) {
  const io::Result<RobotModel> r = io::parse_robot_urdf(urdf, "humanoid.urdf", sidecar, "humanoid.sidecar.json");
  return r ? std::string("(parsed)") : r.error().message;
}

/// `text` with the first occurrence of `from` replaced by `to`; `line` is set to the line of the edit.
std::string edited(const std::string& text, const std::string& from, const std::string& to, int* line = nullptr) {
  const auto at = text.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  if (line != nullptr)
    *line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
  std::string t = text;
  return t.replace(at, from.size(), to);
}

/// The angle of the rotation between A and B: |A - B|_F = 2 sqrt(2) sin(angle / 2) (well conditioned near 0).
double rotation_distance(const Mat3<double>& A, const Mat3<double>& B) {
  return 2 * std::asin(std::min(1.0, (A - B).norm() / (2 * std::sqrt(2.0))));
}

}  // namespace

TEST_CASE("read_robot_urdf: the shipped humanoid URDF and sidecar describe the JSON humanoid") {
  const RobotModel& j = test::humanoid();
  const RobotModel& u = humanoid_urdf();
  CHECK(u.name() == j.name());
  CHECK(u.description().description == j.description().description);
  REQUIRE(u.link_count() == j.link_count());
  REQUIRE(u.configuration_size() == j.configuration_size());
  CHECK(u.floor_z() == j.floor_z());
  for (int i = 0; i < j.link_count(); ++i) {
    CAPTURE(j.link(i).name);
    const auto &a = j.link(i), &b = u.link(i);
    CHECK(a.name == b.name);
    CHECK(a.part == b.part);
    CHECK(a.inertial.mass == b.inertial.mass);
    CHECK(a.inertial.p_LCm == b.inertial.p_LCm);
    CHECK(a.inertial.I_Cm == b.inertial.I_Cm);
    REQUIRE(a.spheres.size() == b.spheres.size());
    for (std::size_t k = 0; k < a.spheres.size(); ++k) {
      CHECK(a.spheres[k].p_LC == b.spheres[k].p_LC);
      CHECK(a.spheres[k].radius == b.spheres[k].radius);
    }
    REQUIRE(a.capsules.size() == b.capsules.size());
    for (std::size_t k = 0; k < a.capsules.size(); ++k) {  // derived through the cylinder: to 1e-12 m
      CHECK((a.capsules[k].p_LA - b.capsules[k].p_LA).norm() < 1e-12);
      CHECK((a.capsules[k].p_LB - b.capsules[k].p_LB).norm() < 1e-12);
      CHECK(a.capsules[k].radius == b.capsules[k].radius);
    }
    const auto &ja = j.joint(i), &jb = u.joint(i);
    CHECK(ja.name == jb.name);
    CHECK(ja.type == jb.type);
    CHECK(ja.parent == jb.parent);
    CHECK(ja.X_PJ.p == jb.X_PJ.p);
    CHECK((ja.X_PJ.R - jb.X_PJ.R).cwiseAbs().maxCoeff() < 1e-12);
    CHECK(ja.axis == jb.axis);
    CHECK(ja.lower == jb.lower);
    CHECK(ja.upper == jb.upper);
    CHECK(ja.effort == jb.effort);
    CHECK(ja.damping == jb.damping);
  }
  for (BodyPart p : all_body_parts)
    if (role_of(p) != BodyPartRole::environment) CHECK(u.part_link(p) == j.part_link(p));
  for (Side s : both_sides) {
    CHECK(u.arm(s).joints == j.arm(s).joints);
    CHECK(u.arm(s).elbow.link == j.arm(s).elbow.link);
    CHECK(u.arm(s).elbow.p_L == j.arm(s).elbow.p_L);
    CHECK(u.arm(s).palm.p_L == j.arm(s).palm.p_L);
    CHECK(u.hand(s).joints == j.hand(s).joints);
    CHECK(u.hand(s).palm == j.hand(s).palm);
    CHECK(u.hand(s).knuckle.p_L == j.hand(s).knuckle.p_L);
    for (Preshape p : all_preshapes) {
      CHECK(u.preshape(s, p).open == j.preshape(s, p).open);
      CHECK(u.preshape(s, p).closed == j.preshape(s, p).closed);
    }
  }
}

TEST_CASE("read_robot_urdf: forward kinematics of every link agrees with the JSON humanoid to 1e-9 m and rad") {
  const RobotModel& j = test::humanoid();
  const RobotModel& u = humanoid_urdf();
  RobotData dj(j), du(u);
  std::mt19937_64 rng(12);
  double worst_m = 0, worst_rad = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::VectorXd q = trial == 0 ? j.neutral_configuration() : test::random_configuration(j, rng);
    forward_kinematics(j, dj, q);
    forward_kinematics(u, du, q);
    for (int i = 0; i < j.link_count(); ++i) {
      worst_m = std::max(worst_m, (link_pose(dj, i).p - link_pose(du, i).p).norm());
      worst_rad = std::max(worst_rad, rotation_distance(link_pose(dj, i).R, link_pose(du, i).R));
    }
  }
  MESSAGE("URDF vs JSON humanoid, 100 configurations, every link: " << worst_m << " m, " << worst_rad << " rad");
  CHECK(worst_m < 1e-9);
  CHECK(worst_rad < 1e-9);
}

TEST_CASE("format_robot_urdf: the shipped files are what the writer makes of humanoid.json, and a fixed point") {
  CHECK(io::format_robot_urdf(test::humanoid(), "humanoid.sidecar.json") == urdf_text());
  CHECK(io::format_robot_sidecar(test::humanoid()) == sidecar_text());
  CHECK(io::format_robot_urdf(humanoid_urdf(), "humanoid.sidecar.json") == urdf_text());
  CHECK(io::format_robot_sidecar(humanoid_urdf()) == sidecar_text());
  // and through the JSON format: the URDF robot written as JSON reads back to the same URDF
  const RobotModel via_json = io::parse_robot(io::format_robot(humanoid_urdf()), "via.json").value();
  CHECK(io::format_robot_urdf(via_json, "humanoid.sidecar.json") == urdf_text());
}

TEST_CASE("write_robot_urdf: writes both files atomically, reads back; read_robot_any dispatches on the extension") {
  const fs::path dir = fs::temp_directory_path() / "wbgrasp_robot_urdf_test";
  fs::remove_all(dir);
  fs::create_directories(dir / "side");
  REQUIRE(io::write_robot_urdf(dir / "r.urdf", test::humanoid()).ok());
  CHECK(fs::exists(dir / "r.sidecar.json"));
  CHECK(io::robot_sidecar_path("a/b/r.urdf") == fs::path("a/b/r.sidecar.json"));
  const io::Result<RobotModel> r = io::read_robot_any(dir / "r.urdf");
  REQUIRE_MESSAGE(r.ok(), r.error().message);
  CHECK(r.value().configuration_size() == 48);
  REQUIRE(io::write_robot_urdf(dir / "s.urdf", test::humanoid(), dir / "side" / "s.json").ok());
  CHECK(text_of((dir / "s.urdf").string()).find("sidecar " + (dir / "side" / "s.json").string()) != std::string::npos);
  CHECK(io::read_robot_any(dir / "s.urdf", dir / "side" / "s.json").ok());
  const std::string missing = io::read_robot_any(dir / "s.urdf").error().message;
  CHECK(missing.find((dir / "s.sidecar.json").string() + ": cannot read") == 0);
  CHECK(missing.find("the sidecar of") != std::string::npos);
  CHECK(io::read_robot_any(data_path("humanoid.json")).ok());
  CHECK(io::read_robot_any(data_path("humanoid.json"), dir / "r.sidecar.json")
            .error()
            .message.find("a sidecar goes with a URDF robot only") != std::string::npos);
  CHECK(io::read_robot_any(dir / "r.xml").error().message ==
        (dir / "r.xml").string() +
            ": a robot file must end in .json (wbgrasp-robot) or .urdf (URDF with a sidecar), got \".xml\"");
  CHECK(io::write_robot_urdf(dir / "missing" / "r.urdf", test::humanoid()).error().message.find("cannot write") !=
        std::string::npos);
  fs::remove_all(dir);
}

TEST_CASE("read_robot_urdf: links and joints in any order, inertial frames turned, axes normalised") {
  // the links of the shipped file in reverse order, the joints too: the same robot
  const std::string& t = urdf_text();
  const auto first_link = t.find("  <link "), first_joint = t.find("  <joint "), end = t.find("</robot>");
  std::vector<std::string> links, joints;
  for (auto [from, to, out] : {std::tuple{first_link, first_joint, &links}, std::tuple{first_joint, end, &joints}}) {
    const std::string tag = out == &links ? "  <link " : "  <joint ";
    for (auto at = from; at < to;) {
      auto next = t.find(tag, at + 1);
      if (next == std::string::npos || next > to) next = to;
      out->push_back(t.substr(at, next - at));
      at = next;
    }
  }
  std::string reversed = t.substr(0, first_link);
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) reversed += *it;
  for (auto it = links.rbegin(); it != links.rend(); ++it) reversed += *it;
  reversed += t.substr(end);
  const io::Result<RobotModel> r = io::parse_robot_urdf(reversed, "reversed.urdf", sidecar_text(), "s.json");
  REQUIRE_MESSAGE(r.ok(), r.error().message);
  const RobotModel& m = r.value();
  const RobotModel& j = test::humanoid();
  REQUIRE(m.link_count() == j.link_count());
  CHECK(m.link(0).name == "torso");
  std::map<std::string, int> link_of;
  for (int i = 0; i < m.link_count(); ++i) {
    link_of[m.link(i).name] = i;
    if (i > 0) CHECK(m.joint(i).parent < i);
  }
  std::mt19937_64 rng(3);
  const Eigen::VectorXd qj = test::random_configuration(j, rng);
  std::map<std::string, int> json_link_of;
  for (int i = 0; i < j.link_count(); ++i) json_link_of[j.link(i).name] = i;
  Eigen::VectorXd qm(m.configuration_size());
  for (Eigen::Index k = 0; k < qm.size(); ++k) qm[k] = qj[j.q_index(json_link_of.at(m.link(m.joint_of_q(k)).name))];
  RobotData dj(j), dm(m);
  forward_kinematics(j, dj, qj);
  forward_kinematics(m, dm, qm);
  for (int i = 0; i < j.link_count(); ++i)
    CHECK((link_pose(dj, i).p - link_pose(dm, link_of[j.link(i).name]).p).norm() < 1e-9);

  // a rotated inertial frame: ixx 1, iyy 2 about axes turned 90 deg about z are iyy 1, ixx 2 in link axes
  std::string turned = edited(t,
                              "<origin xyz=\"0 0 -0.22\" rpy=\"0 0 0\"/>\n      <mass value=\"23\"/>\n      <inertia "
                              "ixx=\"0.555833\" ixy=\"0\" ixz=\"0\" iyy=\"0.629433\"",
                              "<origin xyz=\"0 0 -0.22\" rpy=\"0 0 1.5707963267948966\"/>\n      <mass "
                              "value=\"23\"/>\n      <inertia ixx=\"0.629433\" ixy=\"0\" ixz=\"0\" iyy=\"0.555833\"");
  turned = edited(turned, "<axis xyz=\"1 0 0\"/>", "<axis xyz=\"2 0 0\"/>");
  const io::Result<RobotModel> tr = io::parse_robot_urdf(turned, "turned.urdf", sidecar_text(), "s.json");
  REQUIRE_MESSAGE(tr.ok(), tr.error().message);
  CHECK((tr.value().link(0).inertial.I_Cm - j.link(0).inertial.I_Cm).cwiseAbs().maxCoeff() < 1e-12);
  CHECK(tr.value().joint(j.arm(Side::left).joints[0]).axis == Vec3<double>::UnitX());
}

TEST_CASE("read_robot_urdf: bad URDF gets one line naming the file, the line, the element and the value") {
  struct Case {
    std::string from, to, expected;  // expected: the message after "humanoid.urdf:<line of the edit>: "
    int line_offset = 0;             // where the message points, from the line of the edit
  };
  const std::string flex = "<joint name=\"l_shoulder_flexion\">";
  const std::vector<Case> cases = {
      {"<mass value=\"23\"/>", "<mass value=\"0\"/>",
       "<link name=\"torso\"> <inertial> <mass> value: must be > 0 (kg), got \"0\""},
      {"<mass value=\"23\"/>", "<mass value=\"abc\"/>",
       "<link name=\"torso\"> <inertial> <mass> value: must be a number (kg), got \"abc\""},
      {"<mass value=\"23\"/>", "<mass value=\"nan\"/>",
       "<link name=\"torso\"> <inertial> <mass> value: must be a number (kg), got \"nan\""},
      {"<mass value=\"23\"/>", "<mass value=\"23\" unit=\"kg\"/>",
       "<link name=\"torso\"> <inertial> <mass>: unknown attribute (allowed: value), got \"unit\""},
      {"ixx=\"0.555833\"", "ixx=\"-1\"",
       "<link name=\"torso\"> <inertial> <inertia> ixx: must be > 0 (kg m^2), got \"-1\""},
      {"<sphere radius=\"0.095\"/>", "<sphere radius=\"-0.095\"/>",
       "<link name=\"torso\"> <collision> <geometry> <sphere> radius: must be > 0 (m), got \"-0.095\""},
      {"<sphere radius=\"0.095\"/>", "<box size=\"1 1 1\"/>",
       "<link name=\"torso\"> <collision> <geometry>: unknown element <box> (allowed: <sphere>, <cylinder>)"},
      {"<origin xyz=\"-0.035 0 -0.06\"/>", "<origin xyz=\"-0.035 0\"/>",
       "<link name=\"torso\"> <collision> <origin> xyz: must be 3 numbers x y z (m), got \"-0.035 0\""},
      {"<link name=\"head\">", "<link name=\"torso\">",
       "<link name=\"torso\"> name: link name given twice, got \"torso\""},
      {"<joint name=\"l_shoulder_flexion\" type=\"revolute\">",
       "<joint name=\"l_shoulder_flexion\" type=\"continuous\">",
       flex + " type: must be \"revolute\" or \"fixed\" (wbgrasp robots have no other joints), got \"continuous\""},
      {"<joint name=\"l_shoulder_flexion\" type=\"revolute\">",
       "<joint name=\"l_shoulder_flexion\" type=\"revolute\"><mimic joint=\"neck\"/>",
       flex + ": unknown element <mimic> (allowed: <parent>, <child>, <origin>, <axis>, <limit>, <dynamics>)"},
      {"<axis xyz=\"1 0 0\"/>", "<axis xyz=\"0 0 0\"/>",
       flex + " <axis> xyz: must be 3 numbers x y z, not all zero, got \"0 0 0\""},
      {"<limit lower=\"-1.0471975511965976\" upper=\"3.141592653589793\"", "<limit lower=\"1\" upper=\"-1\"",
       flex + " <limit> upper: must be >= lower (1), got \"-1\""},
      {"<limit lower=\"-1.0471975511965976\"", "<limit lower=\"-60deg\"",
       flex + " <limit> lower: must be a number (rad), got \"-60deg\""},
      {"effort=\"21\"", "effort=\"-21\"", flex + " <limit> effort: must be >= 0 (N m), got \"-21\""},
      {"<limit lower=\"-1.0471975511965976\" upper=\"3.141592653589793\" effort=\"21\" velocity=\"0\"/>", "",
       flex + ": missing element <limit>", -4},
      {"<dynamics damping=\"0.5\"/>", "<dynamics damping=\"-0.5\"/>",
       flex + " <dynamics> damping: must be >= 0 (N m s/rad), got \"-0.5\""},
      {"<dynamics damping=\"0.5\"/>", "<dynamics damping=\"0.5\" friction=\"0.1\"/>",
       flex + " <dynamics> friction: must be 0 (wbgrasp joints have no friction), got \"0.1\""},
      {"<parent link=\"torso\"/><child link=\"head\"/>", "<parent link=\"torsoo\"/><child link=\"head\"/>",
       "<joint name=\"neck\"> <parent> link: no link of that name, got \"torsoo\""},
      {"<parent link=\"torso\"/><child link=\"buttocks\"/>", "<parent link=\"torso\"/><child link=\"head\"/>",
       "<joint name=\"hips\"> <child> link: link is already the child of joint \"neck\", got \"head\""},
      {"<joint name=\"hips\" type=\"fixed\">", "<joint name=\"neck\" type=\"fixed\">",
       "<joint name=\"neck\"> name: joint name given twice, got \"neck\""},
      {"<parent link=\"torso\"/><child link=\"l_shoulder\"/>",
       "<parent link=\"l_shoulder_flexion_link\"/><child link=\"l_shoulder\"/>",
       "<joint name=\"l_shoulder_joint\">: the joints form a loop through link \"l_shoulder\" (a robot is one tree, "
       "its "
       "root the one link that is no joint's child)",
       -1},
      {"<robot name=\"humanoid\">", "<robot name=\"humanoid\" version=\"2.0\">",
       "<robot> version: must be \"1.0\" (the URDF version this reader knows), got \"2.0\""},
      {"</joint>\n</robot>", "</joint>\n</robt>", "end tag </robt> does not match <robot> (opened at line 7)", 1},
      {"<mass value=\"23\"/>", "<mass value=\"23\"/>&nbsp;",
       "unknown entity (only &lt; &gt; &amp; &quot; &apos; and &#N; are known), got \"&nbsp;\""},
  };
  for (const Case& c : cases) {
    int line = 0;
    const std::string bad = edited(urdf_text(), c.from, c.to, &line);
    const std::string m = message_of(bad);
    CAPTURE(c.to);
    CHECK(m == "humanoid.urdf:" + std::to_string(line + c.line_offset) + ": " + c.expected);
    CHECK(m.find('\n') == std::string::npos);
  }

  // the sidecar: its JSON path and value; problems only the whole model shows are located there too
  CHECK(message_of(urdf_text(), edited(sidecar_text(), "    \"head\": \"head\",\n", "")) ==
        "humanoid.sidecar.json: link_parts.head: missing required key");
  CHECK(message_of(urdf_text(), edited(sidecar_text(), "\"head\": \"head\",", "\"head\": \"table\",")) ==
        "humanoid.sidecar.json: link_parts.head: must be a robot body part name (e.g. \"torso\"), got \"table\"");
  CHECK(message_of(urdf_text(), edited(sidecar_text(), "\"robot\": \"humanoid\"", "\"robot\": \"android\"")) ==
        "humanoid.sidecar.json: robot: must be the URDF's robot name \"humanoid\", got \"android\"");
  CHECK(message_of(edited(urdf_text(), "<joint name=\"l_shoulder_flexion\" type=\"revolute\">",
                          "<joint name=\"l_shoulder_flexion\" type=\"fixed\">")) ==
        "humanoid.sidecar.json: arms.left.joints[0]: must be a revolute joint, got fixed joint l_shoulder_flexion");
  CHECK(message_of("<robot name=\"humanoid\"/>") == "humanoid.urdf:1: <robot>: must hold at least one <link>");
  CHECK(message_of("<robt/>") == "humanoid.urdf:1: <robt>: the root element must be <robot>, got <robt>");

  // random damage to the URDF: a message of one line or a robot, never a crash
  std::mt19937 rng(5);
  const std::string alphabet = "<>/=\"' -.0123456789eax";
  for (int trial = 0; trial < 300; ++trial) {
    std::string t = urdf_text();
    const std::size_t at = rng() % t.size();
    if (rng() % 2)
      t.erase(at, 1 + rng() % 3);
    else
      t.insert(at, 1, alphabet[rng() % alphabet.size()]);
    const std::string m = message_of(t);
    CHECK(m.find('\n') == std::string::npos);
    CHECK((m == "(parsed)" || m.rfind("humanoid.", 0) == 0));
  }
}

}  // namespace robot_robot_urdf_test
