// wbgrasp adjust: the palm-top template adjusted on its own jar is feasible, writes an adjusted
// sequence that demo show reads (desired distances, controlling parts, table flags), and bad input
// exits 2 with one line naming the file and writes nothing.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tool_runner.hpp"
#include "wbgrasp/io/sequence_json.hpp"

using namespace wbgrasp::test;

namespace {
const fs::path data = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";
const std::string palm_top = (data / "templates" / "3-palm-top.sequence.json").string();
const std::string jar = (data / "objects" / "templates" / "3-palm-top.json").string();
}  // namespace

TEST_CASE("adjust: the palm-top template on its jar is feasible and its file reads back" *
          doctest::test_suite("physics-long")) {
  TempDir t;
  const fs::path out = t.path / "adjusted.json";
  const Run r = run(t.path, {"adjust", palm_top, "--object", jar, "--out", out.string(), "--json"});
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
}

TEST_CASE("adjust: a missing object file exits 2 with its name and writes nothing") {
  TempDir t;
  const fs::path out = t.path / "adjusted.json";
  const std::string missing = (t.path / "no-such-object.json").string();
  const Run r = run(t.path, {"adjust", palm_top, "--object", missing, "--out", out.string()});
  CHECK(r.code == 2);
  CHECK(r.err.find("no-such-object.json") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}
