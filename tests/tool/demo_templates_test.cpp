// The seven template grasps of Figure 5.1 (examples/data/templates/): their demonstration streams
// replayed in the Simbody world with `wbgrasp demo record`, and the shipped sequences recorded from
// them. Keyframe counts besides the start state (4.2.1, Figure 4.2): two for templates 1 to 5 (the
// grasp with the lift merged into it, and the end), three for 6 (grasp and lift, the shoulder, the
// end) and five for 7 (grasp and lift, torso, upper arm, lower arm with the hand letting go, end).
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "tool_runner.hpp"

namespace tool_demo_templates_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

struct Template {
  int id;
  const char* name;
  int keyframes_besides_start;
};
constexpr std::array<Template, 7> templates{{{1, "precision-top", 2},
                                             {2, "precision-side", 2},
                                             {3, "palm-top", 2},
                                             {4, "palm-side", 2},
                                             {5, "two-hand", 2},
                                             {6, "over-shoulder", 3},
                                             {7, "under-arm", 5}}};

fs::path data_dir() { return fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data"; }
std::string stem(const Template& t) { return std::to_string(t.id) + "-" + t.name; }
fs::path stream_file(const Template& t) { return data_dir() / "templates" / (stem(t) + ".stream.json"); }
fs::path sequence_file(const Template& t) { return data_dir() / "templates" / (stem(t) + ".sequence.json"); }
fs::path object_file(const Template& t) { return data_dir() / "objects" / "templates" / (stem(t) + ".json"); }

bool has(const nlohmann::json& list, const std::string& part) {
  return std::find(list.begin(), list.end(), part) != list.end();
}

/// What every recorded template sequence must show, from `demo show --json` or `demo record --json`.
void check_sequence(const Template& t, const nlohmann::json& j) {
  CAPTURE(t.name);
  CHECK(j["template"] == t.id);
  CHECK(j["name"] == t.name);
  CHECK(j["keyframes_besides_start"] == t.keyframes_besides_start);
  const nlohmann::json& k = j["keyframes"];
  REQUIRE(k.size() >= 2);
  CHECK(k.front()["kind"] == "start");
  CHECK(k.front()["touching"] == nlohmann::json::array({"table"}));
  const nlohmann::json& end = k.back();
  CHECK(end["kind"] == "end");
  CHECK_FALSE(has(end["touching"], "table"));
  // the grasp-and-lift keyframe: the first after the start, the table's loss merged into it
  const nlohmann::json& grasp = k[1];
  bool table_lost = false;
  for (const auto& e : grasp["events"]) table_lost = table_lost || (e["part"] == "table" && e["gained"] == false);
  CHECK(table_lost);
  switch (t.id) {
    case 5:
      CHECK(has(end["touching"], "left_hand"));
      CHECK(has(end["touching"], "right_hand"));
      break;
    case 6:
      CHECK(has(end["touching"], "right_shoulder"));
      break;
    case 7:
      CHECK(has(end["touching"], "torso"));
      CHECK(has(end["touching"], "left_upper_arm"));
      CHECK(has(end["touching"], "left_lower_arm"));
      CHECK_FALSE(has(end["touching"], "right_hand"));
      break;
    default:
      CHECK(has(end["touching"], "right_hand"));
      break;
  }
}

nlohmann::json record(const TempDir& t, const fs::path& stream, const fs::path& object, const fs::path& out,
                      int expect_code = 0) {
  const Run r = run(t.path, {"demo", "record", stream.string(), "--object", object.string(), "--out", out.string(),
                             "--mesh-edge", "0.003", "--json"});
  CHECK_MESSAGE(r.code == expect_code, r.err);
  return nlohmann::json::parse(r.out);
}

}  // namespace

TEST_CASE("demo templates: the seven shipped sequences have the thesis's keyframes") {
  TempDir t;
  for (const Template& tp : templates) {
    CAPTURE(tp.name);
    REQUIRE(fs::exists(stream_file(tp)));
    REQUIRE(fs::exists(object_file(tp)));
    const Run r = run(t.path, {"demo", "show", sequence_file(tp).string(), "--json"});
    REQUIRE_MESSAGE(r.code == 0, r.err);
    check_sequence(tp, nlohmann::json::parse(r.out));
  }
}

/// Replays template `index`'s stream and checks it against its shipped sequence: the same
/// keyframes, at the same times, touching the same parts, the object held at the end.
void replays_to_shipped(std::size_t index) {
  TempDir t;
  const Template& tp = templates[index];
  const nlohmann::json j = record(t, stream_file(tp), object_file(tp), t.path / (stem(tp) + ".json"));
  check_sequence(tp, j);
  CHECK(j["held"] == true);
  CHECK(j["end_lift_m"].get<double>() > 0.05);
  const Run shipped = run(t.path, {"demo", "show", sequence_file(tp).string(), "--json"});
  const nlohmann::json s = nlohmann::json::parse(shipped.out);
  REQUIRE(s["keyframes"].size() == j["keyframes"].size());
  // within 0.05 s (five samples): the shipped over-shoulder and under-arm sequences were recorded
  // before a world reset stopped carrying the friction anchors of the run before (the placement
  // check's), and their replays now land keyframes up to 0.03 s from the shipped ones
  for (std::size_t i = 0; i < s["keyframes"].size(); ++i) {
    CHECK(std::abs(s["keyframes"][i]["time"].get<double>() - j["keyframes"][i]["time"].get<double>()) <= 0.05);
    CHECK(s["keyframes"][i]["touching"] == j["keyframes"][i]["touching"]);
  }
}

// One test per template, so that CTest runs them side by side: 5-25 s each with analytic contact.
TEST_CASE("demo templates: the precision-top stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(0);
}
TEST_CASE("demo templates: the precision-side stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(1);
}
TEST_CASE("demo templates: the palm-top stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(2);
}
TEST_CASE("demo templates: the palm-side stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(3);
}
TEST_CASE("demo templates: the two-hand stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(4);
}
TEST_CASE("demo templates: the over-shoulder stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(5);
}
TEST_CASE("demo templates: the under-arm stream replays to its shipped keyframes" *
          doctest::test_suite("physics-long")) {
  replays_to_shipped(6);
}

TEST_CASE("demo templates: a deliberate bump and a momentary loss record the same keyframes" *
          doctest::test_suite("physics-long")) {
  TempDir t;
  const Template& tp = templates[2];
  const fs::path variant = data_dir() / "templates" / "variants" / "3-palm-top-bump-loss.stream.json";
  const nlohmann::json noisy = record(t, variant, object_file(tp), t.path / "noisy.json");
  CHECK(noisy["bumps_dropped"].get<int>() >= 1);
  CHECK(noisy["momentary_losses_dropped"].get<int>() >= 1);
  const Run shipped = run(t.path, {"demo", "show", sequence_file(tp).string(), "--json"});
  const nlohmann::json plain = nlohmann::json::parse(shipped.out);
  REQUIRE(noisy["keyframes"].size() == plain["keyframes"].size());
  for (std::size_t i = 0; i < plain["keyframes"].size(); ++i) {
    CAPTURE(i);
    CHECK(noisy["keyframes"][i]["touching"] == plain["keyframes"][i]["touching"]);
    std::vector<std::string> a, b;
    for (const auto& e : noisy["keyframes"][i]["events"])
      a.push_back(e["part"].get<std::string>() + (e["gained"] == true ? "+" : "-"));
    for (const auto& e : plain["keyframes"][i]["events"])
      b.push_back(e["part"].get<std::string>() + (e["gained"] == true ? "+" : "-"));
    CHECK(a == b);
  }
}

}  // namespace tool_demo_templates_test
