// wbgrasp with --robot humanoid.urdf: export-urdf writes the shipped files, the commands that read a
// robot take the URDF and its sidecar, a bad URDF is one line and exit 2.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

namespace tool_robot_urdf_tool_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

std::string robot_data(const std::string& name) {
  return std::string(WBGRASP_SOURCE_DIR) + "/examples/data/robot/" + name;
}

const std::string box = R"({"name": "box", "primitives": [{"shape": "box", "size": [0.05, 0.04, 0.03]}],
                            "pose": {"position": [0.1, 0.35]}})";
const std::string jar = R"({"name": "jar", "primitives": [{"shape": "cylinder", "radius": 0.03, "length": 0.08}],
                            "pose": {"position": [0.12, 0.30]}})";
/// The right palm comes down over the jar and stops above it (demo_test.cpp's hover, shorter).
const std::string hover = R"({"format": "wbgrasp-demonstration-stream", "version": 1, "name": "hover",
  "end_time": 0.3,
  "samples": [
    {"t": 0.0, "right": {"palm": [0.14, 0.305, 0.20], "palm_rpy_deg": [90, -90, 0], "preshape": "c"}},
    {"t": 0.2, "right": {"palm": [0.14, 0.305, 0.18]}}
  ]})";

bool one_line(const std::string& err) { return std::count(err.begin(), err.end(), '\n') == 1; }

}  // namespace

TEST_CASE("robot export-urdf: writes the shipped humanoid.urdf and humanoid.sidecar.json from humanoid.json") {
  TempDir t;
  const fs::path out = t.path / "humanoid.urdf";
  const Run r = run(t.path, {"robot", "export-urdf", robot_data("humanoid.json"), "--out", out.string()});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  CHECK(slurp(out) == slurp(robot_data("humanoid.urdf")));
  CHECK(slurp(t.path / "humanoid.sidecar.json") == slurp(robot_data("humanoid.sidecar.json")));
  // and from the URDF itself, with the sidecar named
  const Run again =
      run(t.path, {"robot", "export-urdf", out.string(), "--robot-sidecar", (t.path / "humanoid.sidecar.json").string(),
                   "--out", (t.path / "b.urdf").string(), "--sidecar", (t.path / "b.json").string()});
  CHECK(again.code == 0);
  CHECK(slurp(t.path / "b.json") == slurp(robot_data("humanoid.sidecar.json")));
  const Run bad =
      run(t.path, {"robot", "export-urdf", robot_data("humanoid.json"), "--out", (t.path / "x.xml").string()});
  CHECK(bad.code == 2);
  CHECK(bad.err == "wbgrasp: " + (t.path / "x.xml").string() + ": --out: must end in .urdf\n");
}

TEST_CASE("--robot humanoid.urdf: object info, world settle and demo record run with the URDF robot") {
  TempDir t;
  spit(t.path / "box.json", box);
  spit(t.path / "jar.json", jar);
  spit(t.path / "hover.json", hover);
  const std::string urdf = robot_data("humanoid.urdf");

  const Run info = run(t.path, {"object", "info", (t.path / "box.json").string(), "--robot", urdf, "--json"});
  CHECK(info.code == 0);
  CHECK(info.err.empty());
  CHECK(nlohmann::json::parse(info.out)[0]["placed_clear_of_robot"] == "humanoid");
  const Run text = run(t.path, {"object", "info", (t.path / "box.json").string(), "--robot", urdf});
  CHECK(text.code == 0);
  CHECK(text.out.find("placement     clear of the robot humanoid at rest") != std::string::npos);

  const Run su =
      run(t.path, {"world", "settle", (t.path / "box.json").string(), "--seconds", "0.3", "--robot", urdf, "--json"});
  const Run sj = run(t.path, {"world", "settle", (t.path / "box.json").string(), "--seconds", "0.3", "--robot",
                              robot_data("humanoid.json"), "--json"});
  CHECK(su.err == sj.err);
  CHECK(su.code == sj.code);
  CHECK(su.code != 2);
  const nlohmann::json ju = nlohmann::json::parse(su.out), jj = nlohmann::json::parse(sj.out);
  // the two descriptions simulate alike: the URDF's rounded numbers differ in the last digits, which
  // the integrator carries on (its absolute tolerance is 1e-4); measured 4e-9 m apart
  for (int k = 0; k < 3; ++k)
    CHECK(std::abs(ju["final_pose"]["position_m"][k].get<double>() - jj["final_pose"]["position_m"][k].get<double>()) <
          1e-7);

  const fs::path seq = t.path / "hover.sequence.json";
  const Run rec = run(t.path, {"demo", "record", (t.path / "hover.json").string(), "--object",
                               (t.path / "jar.json").string(), "--out", seq.string(), "--robot", urdf, "--json"});
  CHECK(rec.code == 1);  // ran: the hand never grasps, the jar stays on the table
  CHECK(rec.err.find("not held off the table") != std::string::npos);
  const nlohmann::json jr = nlohmann::json::parse(rec.out);
  CHECK(jr["held"] == false);
  CHECK(jr["worst_palm_ik_error_m"].get<double>() < 1e-3);
  CHECK(fs::exists(seq));
}

TEST_CASE("--robot: a bad URDF or sidecar is one line naming the file, the element and the value, exit 2") {
  TempDir t;
  spit(t.path / "box.json", box);
  spit(t.path / "jar.json", jar);
  spit(t.path / "hover.json", hover);
  std::string u = slurp(robot_data("humanoid.urdf"));
  const std::string from = "<mass value=\"23\"/>";
  const auto at = u.find(from);
  REQUIRE(at != std::string::npos);
  const int line = 1 + static_cast<int>(std::count(u.begin(), u.begin() + static_cast<long>(at), '\n'));
  u.replace(at, from.size(), "<mass value=\"-23\"/>");
  const fs::path bad = t.path / "bad.urdf";
  spit(bad, u);
  fs::copy_file(robot_data("humanoid.sidecar.json"), t.path / "bad.sidecar.json");
  const std::string expected = "wbgrasp: " + bad.string() + ":" + std::to_string(line) +
                               ": <link name=\"torso\"> <inertial> <mass> value: must be > 0 (kg), got \"-23\"\n";
  const std::vector<std::vector<std::string>> commands = {
      {"object", "info", (t.path / "box.json").string(), "--robot", bad.string()},
      {"world", "settle", (t.path / "box.json").string(), "--robot", bad.string()},
      {"demo", "record", (t.path / "hover.json").string(), "--object", (t.path / "jar.json").string(), "--out",
       (t.path / "s.json").string(), "--robot", bad.string()},
      {"adapt", (t.path / "box.json").string(), "--robot", bad.string()},
      {"robot", "export-urdf", bad.string(), "--out", (t.path / "x.urdf").string()},
  };
  for (const auto& c : commands) {
    CAPTURE(c[0]);
    const Run r = run(t.path, c);
    CHECK(r.code == 2);
    CHECK(r.err == expected);
    CHECK(r.out.empty());
  }
  CHECK(!fs::exists(t.path / "s.json"));

  // a missing sidecar, a sidecar with a JSON robot, a robot file of another kind
  fs::remove(t.path / "bad.sidecar.json");
  Run r = run(t.path, {"world", "settle", (t.path / "box.json").string(), "--robot", bad.string()});
  CHECK(r.code == 2);
  CHECK(one_line(r.err));
  CHECK(r.err.find((t.path / "bad.sidecar.json").string() + ": cannot read") != std::string::npos);
  r = run(t.path, {"world", "settle", (t.path / "box.json").string(), "--robot", robot_data("humanoid.json"),
                   "--robot-sidecar", robot_data("humanoid.sidecar.json")});
  CHECK(r.code == 2);
  CHECK(one_line(r.err));
  CHECK(r.err.find("a sidecar goes with a URDF robot only") != std::string::npos);
  spit(t.path / "r.xml", "<robot/>");
  r = run(t.path, {"object", "info", (t.path / "box.json").string(), "--robot", (t.path / "r.xml").string()});
  CHECK(r.code == 2);
  CHECK(one_line(r.err));
  CHECK(r.err.find("must end in .json (wbgrasp-robot) or .urdf") != std::string::npos);
  // a sidecar problem is located in the sidecar
  fs::copy_file(robot_data("humanoid.urdf"), t.path / "ok.urdf");
  std::string side = slurp(robot_data("humanoid.sidecar.json"));
  side.replace(side.find("\"floor_z\": -0.65"), 16, "\"floor_z\": 0.65");
  spit(t.path / "ok.sidecar.json", side);
  r = run(t.path, {"world", "settle", (t.path / "box.json").string(), "--robot", (t.path / "ok.urdf").string()});
  CHECK(r.code == 2);
  CHECK(r.err == "wbgrasp: " + (t.path / "ok.sidecar.json").string() +
                     ": floor_z: must be < 0 (below the table top), got 0.65\n");
}

}  // namespace tool_robot_urdf_tool_test
