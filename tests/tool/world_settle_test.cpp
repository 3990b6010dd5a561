// wbgrasp world settle: real Simbody runs of the shipped robot at its table with one object.
#include <doctest/doctest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

namespace tool_world_settle_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

TEST_CASE("world settle: a small box on the table settles, as text and as JSON") {
  TempDir t;
  const fs::path box = t.path / "box.json";
  spit(box, R"({"name": "box", "primitives": [{"shape": "box", "size": [0.05, 0.04, 0.03]}],
                "pose": {"position": [0.1, 0.35]}})");
  const Run r = run(t.path, {"world", "settle", box.string(), "--seconds", "1.5", "--json"});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["settled"] == true);
  CHECK(j["touches_other_than_table"] == false);
  CHECK(j["moved_last_second_m"].get<double>() < 1e-3);
  // resting on its bottom face: the centre of mass 15 mm above the table, where the file put it
  CHECK(j["final_pose"]["position_m"][2].get<double>() == doctest::Approx(0.015).epsilon(0.01));
  CHECK(j["final_pose"]["position_m"][0].get<double>() == doctest::Approx(0.1).epsilon(1e-3));
  CHECK(j["real_time_factor"].get<double>() > 0);
  CHECK(j["contact"] == "analytic");
  CHECK(j["mesh_faces"].get<int>() == 0);       // no meshes: closed-form contact
  CHECK(j["support_spheres"].get<int>() == 8);  // the box's corners meet the table
  CHECK(j["build_seconds"].get<double>() < 0.1);

  // the mesh reference: the same rest within 0.2 mm, on 2 mm meshes
  const Run m = run(t.path, {"world", "settle", box.string(), "--seconds", "1.5", "--contact", "mesh", "--json"});
  CHECK(m.code == 0);
  const nlohmann::json jm = nlohmann::json::parse(m.out);
  CHECK(jm["contact"] == "mesh");
  CHECK(jm["mesh_faces"].get<int>() > 1000);  // edges of at most 2 mm
  CHECK(std::abs(jm["final_pose"]["position_m"][2].get<double>() - j["final_pose"]["position_m"][2].get<double>()) <
        2e-4);
}

TEST_CASE("world settle: a snowman lying on its side tips over and the report says it did not settle") {
  TempDir t;
  // two balls in a line along world x rest on the big one's lowest point with the small one in the
  // air: the centre of mass is not over the contact, so it tips until the small ball lands
  const fs::path snowman = t.path / "snowman.json";
  spit(snowman, R"({"name": "snowman", "primitives": [{"shape": "sphere", "radius": 0.03},
                    {"shape": "sphere", "radius": 0.015}], "pose": {"position": [0.0, 0.4], "rpy_deg": [0, 90, 0]}})");
  const Run r = run(t.path, {"world", "settle", snowman.string(), "--seconds", "0.6", "--json"});
  CHECK(r.code == 1);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["settled"] == false);
  CHECK(j["moved_last_second_m"].get<double>() > 1e-3);
  CHECK(j["rotation_deg"].get<double>() > 5);  // it tipped toward the small ball
}

TEST_CASE("world settle: objects that cannot be placed exit 2 with one line naming file and field") {
  TempDir t;
  const fs::path edge = t.path / "edge.json";
  spit(edge, R"({"name": "e", "primitives": [{"shape": "box", "size": [0.04, 0.04, 0.04]}],
                 "pose": {"position": [0.1, 0.01]}})");
  Run r = run(t.path, {"world", "settle", edge.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find(edge.string() + ": pose.position: cannot be placed: overhangs the table's front edge") !=
        std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);

  const fs::path big = t.path / "big.json";
  // within the object bounds (edges up to 1.2 m), but deeper than the table top's 0.8 m
  spit(big,
       R"({"name": "big", "primitives": [{"shape": "box", "size": [0.2, 1.0, 0.2]}], "pose": {"position": [0, 0.4]}})");
  r = run(t.path, {"world", "settle", big.string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("primitives: cannot be placed: too large for the table top") != std::string::npos);

  r = run(t.path, {"world", "settle", big.string(), "--seconds", "-1"});
  CHECK(r.code == 2);
  CHECK(r.err.find("--seconds") != std::string::npos);

  r = run(t.path, {"world", "settle", (t.path / "missing.json").string()});
  CHECK(r.code == 2);

  // a contact model the world does not have
  r = run(t.path, {"world", "settle", edge.string(), "--contact", "soft"});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.find("--contact") != std::string::npos);
}

}  // namespace tool_world_settle_test
