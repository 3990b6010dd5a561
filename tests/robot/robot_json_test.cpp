#include "wbgrasp/io/robot_json.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "humanoid_fixture.hpp"

namespace robot_robot_json_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

std::string humanoid_text() {
  std::ifstream f(test::humanoid_path());
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

/// The humanoid's text with the first occurrence of `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string t = humanoid_text();
  const auto at = t.find(from);
  REQUIRE_MESSAGE(at != std::string::npos, from);
  return t.replace(at, from.size(), to);
}

std::string message_of(const std::string& text) {
  const io::Result<RobotModel> r = io::parse_robot(text, "humanoid.json");
  return r ? std::string("(parsed)") : r.error().message;
}

}  // namespace

TEST_CASE("read_robot: the shipped humanoid is a fixed point of write(read(file))") {
  const std::string text = humanoid_text();
  CHECK(io::format_robot(test::humanoid()) == text);
  const RobotModel again = io::parse_robot(io::format_robot(test::humanoid()), "again").value();
  CHECK(io::format_robot(again) == text);
  for (int i = 0; i < again.link_count(); ++i) {
    CHECK(again.joint(i).X_PJ.p == test::humanoid().joint(i).X_PJ.p);
    CHECK((again.joint(i).X_PJ.R - test::humanoid().joint(i).X_PJ.R).cwiseAbs().maxCoeff() <= 1e-15);
  }
}

TEST_CASE("write_robot: writes atomically and reads back") {
  const fs::path dir = fs::temp_directory_path() / "wbgrasp_robot_json_test";
  fs::create_directories(dir);
  const fs::path file = dir / "robot.json";
  REQUIRE(io::write_robot(file, test::humanoid()).ok());
  const io::Result<RobotModel> r = io::read_robot(file);
  REQUIRE(r.ok());
  CHECK(r.value().configuration_size() == 48);
  CHECK(io::write_robot(dir / "missing" / "robot.json", test::humanoid()).error().message.find("cannot write") !=
        std::string::npos);
  fs::remove_all(dir);
  CHECK(io::read_robot(dir / "none.json").error().message.find("cannot read") != std::string::npos);
}

TEST_CASE("read_robot: errors name the file, the JSON path and the bad value") {
  CHECK(message_of(edited("\"mass\": 23", "\"mass\": 0")) ==
        "humanoid.json: links[0].inertial.mass: must be > 0, got 0");
  CHECK(message_of(edited("\"part\": \"head\"", "\"part\": \"table\"")) ==
        "humanoid.json: links[1].part: must be a robot body part name (e.g. \"torso\"), got \"table\"");
  CHECK(message_of(edited("\"part\": \"head\"", "\"part\": \"head\", \"colour\": 1")) ==
        "humanoid.json: links[1].colour: unknown key for a link (allowed: name, part, inertial, collision)");
  CHECK(
      message_of(edited("\"parent\": \"torso\", \"child\": \"head\"", "\"parent\": \"torsoo\", \"child\": \"head\"")) ==
      "humanoid.json: joints[0].parent: no link of that name, got \"torsoo\"");
  CHECK(message_of(edited("\"parent\": \"torso\", \"child\": \"head\"", "\"parent\": \"feet\", \"child\": \"head\"")) ==
        "humanoid.json: joints[0].parent: must be listed in links before its child \"head\", got \"feet\"");
  CHECK(message_of(edited("\"lower_deg\": -60, \"upper_deg\": 180", "\"lower_deg\": 60, \"upper_deg\": -180")) ==
        "humanoid.json: joints[5].limit.upper_deg: must be >= lower_deg, got -180");
  CHECK(message_of(edited("\"axis\": [1, 0, 0]", "\"axis\": [1, 1, 0]")) ==
        "humanoid.json: joints[5].axis: must be a unit vector, got [1,1,0]");
  CHECK(message_of(edited("\"type\": \"fixed\"", "\"type\": \"prismatic\"")) ==
        "humanoid.json: joints[0].type: must be \"revolute\" or \"fixed\", got \"prismatic\"");
  CHECK(message_of(edited("\"radius\": 0.095", "\"radius\": -0.095")) ==
        "humanoid.json: links[0].collision.spheres[0].radius: must be > 0, got -0.095");
  CHECK(message_of(edited("\"l_shoulder_flexion\", \"l_shoulder_abduction\"",
                          "\"l_shoulder_abduction\", \"l_shoulder_flexion\"")) ==
        "humanoid.json: wbgrasp.arms.left.joints[1]: must be outboard of the joint before it, got l_shoulder_flexion");
  CHECK(message_of(edited("\"floor_z\": -0.65", "\"floor_z\": 0.65")) ==
        "humanoid.json: wbgrasp.floor_z: must be < 0 (below the table top), got 0.65");
  CHECK(message_of(edited("\"version\": 1", "\"version\": 2")) ==
        "humanoid.json: version: must be an integer from 1 to 1, got 2");
  CHECK(message_of(edited("\"open\": [-25, 0,", "\"open\": [-90, 0,")) ==
        "humanoid.json: wbgrasp.hands.left.preshapes.flat.open[0]: must be within the limits of l_thumb_abduction, got "
        "-1.5707963267948966 rad");
  CHECK(message_of(edited("{\n", "{\n  \"name\": \"x\",\n")) == "humanoid.json: name: duplicate key");
  CHECK(message_of(edited("    {\"name\": \"neck\", \"type\": \"fixed\", \"parent\": \"torso\", \"child\": \"head\", "
                          "\"origin\": {\"xyz\": [0, 0, 0.12], \"rpy_deg\": [0, 0, 0]}},\n",
                          "")) == "humanoid.json: links[1]: no joint has this link as its child, got \"head\"");
}

}  // namespace robot_robot_json_test
