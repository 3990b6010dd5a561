// wbgrasp adjust: the palm-side template adjusted on its own bottle is feasible, writes an adjusted
// sequence that demo show reads (desired distances, controlling parts, table flags), and bad input
// exits 2 with one line naming the file and writes nothing.
#include <doctest/doctest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>

#include "tool_runner.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace tool_adjust_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {
const fs::path data = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";
const std::string palm_side = (data / "templates" / "4-palm-side.sequence.json").string();
const std::string bottle = (data / "objects" / "templates" / "4-palm-side.json").string();
}  // namespace

TEST_CASE("adjust: the palm-side template on its bottle is feasible and its file reads back" *
          doctest::test_suite("physics-long")) {
  TempDir t;
  const fs::path out = t.path / "adjusted.json";
  const fs::path trace = t.path / "trace.jsonl";
  const Run r = run(
      t.path, {"adjust", palm_side, "--object", bottle, "--out", out.string(), "--json", "--trace", trace.string()});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j["feasible"] == true);
  CHECK(j["adjusted_keyframes"] == 2);
  CHECK(j["keyframes"][1]["kind"] == "end");
  CHECK(j["keyframes"][1]["avoid_table"] == true);
  CHECK(j["keyframes"][1]["hold"]["height_above_table"].get<double>() > 0.01);
  const auto s = wbgrasp::io::read_sequence(out);
  REQUIRE(s);
  REQUIRE(s.value().keyframes.size() == 3);
  const wbgrasp::Keyframe& end = s.value().keyframes.back();
  CHECK(end.avoid_table == true);
  CHECK(end.controlling == std::vector<wbgrasp::BodyPart>{wbgrasp::BodyPart::right_hand});
  REQUIRE(end.hands[1].contact);
  CHECK(end.hands[1].contact->desired_distance.has_value());
  CHECK_FALSE(s.value().provenance->report.empty());
  const Run show = run(t.path, {"demo", "show", out.string()});
  CHECK(show.code == 0);

  // the trace: a line per control step, both keyframes, the first drive and the hold of each, the
  // end keyframe's last hold step with the bottle off the table in the right hand
  std::ifstream in(trace);
  std::string line;
  std::set<std::pair<int, std::string>> stages;
  nlohmann::json last;
  int lines = 0;
  while (std::getline(in, line)) {
    last = nlohmann::json::parse(line);
    stages.insert({last["keyframe"].get<int>(), last["stage"].get<std::string>()});
    ++lines;
  }
  CHECK(lines > 100);
  CHECK(stages.count({1, "drive"}) == 1);
  CHECK(stages.count({1, "hold"}) == 1);
  CHECK(stages.count({2, "drive"}) == 1);
  CHECK(stages.count({2, "hold"}) == 1);
  CHECK(last["keyframe"] == 2);
  CHECK(last["touching"] == nlohmann::json::array({"right_hand"}));
  CHECK(last["object_position"][2].get<double>() > 0.05);
  CHECK(last["max_saturation"]["value"].get<double>() < 1.0);
}

TEST_CASE("adjust: a missing object file exits 2 with its name and writes nothing") {
  TempDir t;
  const fs::path out = t.path / "adjusted.json";
  const std::string missing = (t.path / "no-such-object.json").string();
  const Run r = run(t.path, {"adjust", palm_side, "--object", missing, "--out", out.string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("no-such-object.json") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("adjust OBJECT.json: --candidate out of range and stage options beside --object exit 2, naming them") {
  TempDir t;
  const fs::path out = t.path / "adjusted.json";
  const Run zero = run(t.path, {"adjust", bottle, "--template", "4", "--candidate", "0", "--out", out.string()});
  CHECK(zero.code == 2);
  CHECK(zero.err.find("--candidate") != std::string::npos);
  CHECK(zero.err.find("got 0") != std::string::npos);
  const Run both = run(t.path, {"adjust", palm_side, "--object", bottle, "--template", "4", "--out", out.string()});
  CHECK(both.code == 2);
  CHECK(both.err.find("--template") != std::string::npos);
  const Run missing = run(t.path, {"adjust", (t.path / "none.json").string(), "--out", out.string()});
  CHECK(missing.code == 2);
  CHECK(missing.err.find("none.json") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

}  // namespace tool_adjust_test
