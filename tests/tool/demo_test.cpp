// wbgrasp demo record / show: bad input, and a short real replay in the Simbody world.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

namespace tool_demo_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const std::string jar = R"({"name": "jar", "primitives": [{"shape": "cylinder", "radius": 0.03, "length": 0.08}],
                            "pose": {"position": [0.12, 0.30]}})";

/// The right palm comes down over the jar in the C preshape and stops just above it; it never grasps.
const std::string hover = R"({"format": "wbgrasp-demonstration-stream", "version": 1, "name": "hover",
  "end_time": 0.6,
  "samples": [
    {"t": 0.0, "right": {"palm": [0.14, 0.305, 0.20], "palm_rpy_deg": [90, -90, 0], "preshape": "c"}},
    {"t": 0.4, "right": {"palm": [0.14, 0.305, 0.17]}}
  ]})";

}  // namespace

TEST_CASE("demo record: bad input is refused with exit 2 before anything is simulated") {
  TempDir t;
  spit(t.path / "jar.json", jar);
  spit(t.path / "hover.json", hover);
  const std::string obj = (t.path / "jar.json").string(), stream = (t.path / "hover.json").string();
  const std::string out = (t.path / "out.json").string();
  SUBCASE("a missing stream file") {
    const Run r = run(t.path, {"demo", "record", (t.path / "nope.json").string(), "--object", obj, "--out", out});
    CHECK(r.code == 2);
    CHECK(r.err.find("nope.json") != std::string::npos);
  }
  SUBCASE("a stream with a bad field") {
    std::string bad = hover;
    bad.replace(bad.find("\"c\""), 3, "\"fist\"");
    spit(t.path / "bad.json", bad);
    const Run r = run(t.path, {"demo", "record", (t.path / "bad.json").string(), "--object", obj, "--out", out});
    CHECK(r.code == 2);
    CHECK(r.err.find("bad.json: samples[0].right.preshape: must be \"flat\", \"l\" or \"c\", got \"fist\"") !=
          std::string::npos);
  }
  SUBCASE("an object that cannot stand on the table") {
    spit(t.path / "edge.json", R"({"name": "e", "primitives": [{"shape": "box", "size": [0.1, 0.1, 0.1]}],
                                   "pose": {"position": [0.0, 0.02]}})");
    const Run r = run(t.path, {"demo", "record", stream, "--object", (t.path / "edge.json").string(), "--out", out});
    CHECK(r.code == 2);
    CHECK(r.err.find("edge.json: pose.position") != std::string::npos);
  }
  SUBCASE("an output directory that does not exist") {
    const Run r =
        run(t.path, {"demo", "record", stream, "--object", obj, "--out", (t.path / "no" / "s.json").string()});
    CHECK(r.code == 2);
    CHECK(r.err.find("does not exist") != std::string::npos);
  }
  SUBCASE("a negative reduction window") {
    const Run r = run(t.path, {"demo", "record", stream, "--object", obj, "--out", out, "--merge-window", "-1"});
    CHECK(r.code == 2);
    CHECK(r.err.find("--merge-window: must be from 0 to 60 s, got -1") != std::string::npos);
  }
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("demo show: a bad sequence file is refused with exit 2") {
  TempDir t;
  spit(t.path / "s.json", R"({"format": "wbgrasp-grasp-sequence", "version": 1, "name": "x"})");
  const Run r = run(t.path, {"demo", "show", (t.path / "s.json").string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("s.json: robot: missing required key") != std::string::npos);
  const Run missing = run(t.path, {"demo", "show", (t.path / "none.json").string()});
  CHECK(missing.code == 2);
}

TEST_CASE("demo record: a hand that never grasps leaves the jar on the table and exits 1") {
  TempDir t;
  spit(t.path / "jar.json", jar);
  spit(t.path / "hover.json", hover);
  const fs::path out = t.path / "hover.sequence.json";
  const Run r = run(t.path, {"demo", "record", (t.path / "hover.json").string(), "--object",
                             (t.path / "jar.json").string(), "--out", out.string(), "--json", "--mesh-edge", "0.003"});
  CHECK(r.code == 1);
  CHECK(r.err.find("not held off the table") != std::string::npos);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["held"] == false);
  CHECK(j["reason"] == "the object still touches the table at the end");
  CHECK(j["keyframe_count"] == 2);  // start and end: the palm stayed clear of the jar
  CHECK(j["simulated_seconds"].get<double>() == doctest::Approx(0.6));
  CHECK(std::abs(j["end_lift_m"].get<double>()) < 1e-3);
  // the palm reached its target: the replay drives the arm through inverse kinematics
  CHECK(j["worst_palm_ik_error_m"].get<double>() < 1e-3);
  // the sequence is written for inspection and reads back
  REQUIRE(fs::exists(out));
  const Run show = run(t.path, {"demo", "show", out.string(), "--json"});
  CHECK(show.code == 0);
  const nlohmann::json s = nlohmann::json::parse(show.out);
  CHECK(s["keyframes"][0]["kind"] == "start");
  CHECK(s["keyframes"][1]["kind"] == "end");
  CHECK(s["keyframes"][1]["touching"] == nlohmann::json::array({"table"}));
  // where it came from: the command, its inputs by file name, the settings that shaped it
  CHECK(s["provenance"]["tool"].get<std::string>().find("demo record") != std::string::npos);
  CHECK(s["provenance"]["source"] == "hover.json");
  CHECK(s["provenance"]["object"] == "jar.json");
  CHECK(s["provenance"]["robot"] == "humanoid.json");
  CHECK(s["provenance"]["settings"].get<std::string>().find("contact analytic, sample period 0.01 s") == 0);
  const Run text = run(t.path, {"demo", "show", out.string()});
  CHECK(text.code == 0);
  CHECK(text.out.find("2 keyframes (1 besides the start)") != std::string::npos);
}

}  // namespace tool_demo_test
