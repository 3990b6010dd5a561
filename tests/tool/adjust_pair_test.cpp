// wbgrasp adjust on the data pair of examples/data/objects/pairs/: the two-hand template's carton
// at 1 kg and at 6 kg, placed close to the robot, adjusted through `adjust OBJECT.json --template 5`
// (selection and adaptation first): the 1 kg box is feasible, the 6 kg one fails as too_heavy.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "tool_runner.hpp"

namespace tool_adjust_pair_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {
const fs::path pairs = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects" / "pairs";
}  // namespace

TEST_CASE("adjust OBJECT.json: the two-hand box at 1 kg is feasible and at 6 kg too_heavy" *
          doctest::test_suite("slow")) {
  TempDir t;
  const Run light = run(t.path, {"adjust", (pairs / "box-1kg.json").string(), "--template", "5", "--json"});
  CAPTURE(light.err);
  CHECK(light.code == 0);
  CHECK(nlohmann::json::parse(light.out)["feasible"] == true);
  const Run heavy = run(t.path, {"adjust", (pairs / "box-6kg.json").string(), "--template", "5", "--json"});
  CAPTURE(heavy.err);
  CHECK(heavy.code == 1);
  const nlohmann::json j = nlohmann::json::parse(heavy.out);
  CHECK(j["feasible"] == false);
  CHECK(j["reason"] == "too_heavy");
  CHECK(heavy.err.find("too_heavy") != std::string::npos);
}

}  // namespace tool_adjust_pair_test
