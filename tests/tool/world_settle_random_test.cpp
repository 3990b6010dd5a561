// The world's check on random objects: every object of `object random --count 100 --seed 1`
// either settles, or is refused with a reason (cannot be placed: exit 2; keeps moving or rests on
// the robot: exit 1 with the reason in the report), and none is launched: in its last second no
// object moves faster than 1 mm/s. About 25 s with analytic contact.
#include <doctest/doctest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

using namespace wbgrasp::test;

TEST_CASE("world settle: the 100 random objects of seed 1 each settle or are refused with a reason" *
          doctest::test_suite("physics-long")) {
  TempDir t;
  const Run made = run(t.path, {"object", "random", "--count", "100", "--seed", "1", "--out", t.path.string()});
  REQUIRE(made.code == 0);
  std::map<int, int> codes;
  for (int i = 1; i <= 100; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "random-%03d.json", i);
    const fs::path object = t.path / name;
    REQUIRE(fs::exists(object));
    const Run r = run(t.path, {"world", "settle", object.string(), "--json"});
    CAPTURE(object.string());
    CAPTURE(r.err);
    ++codes[r.code];
    if (r.code == 2) {  // refused before any simulation: one line naming the file and why
      CHECK(r.out.empty());
      CHECK(r.err.find(object.string() + ": ") != std::string::npos);
      CHECK(r.err.find("cannot be placed") != std::string::npos);
      continue;
    }
    REQUIRE((r.code == 0 || r.code == 1));
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["max_speed_last_second_m_s"].get<double>() < 1e-3);  // nothing launched
    CHECK(j["build_seconds"].get<double>() < 0.1);
    if (r.code == 0) {
      CHECK(j["settled"] == true);
      CHECK(j["moved_last_second_m"].get<double>() < 1e-3);
      CHECK(j["touches_other_than_table"] == false);
      CHECK(j["final_pose"]["position_m"][2].get<double>() > 0);  // still on the table top
    } else {
      CHECK(j["settled"] == false);
      CHECK(!j["reason"].get<std::string>().empty());
    }
  }
  MESSAGE("settled " << codes[0] << ", kept moving " << codes[1] << ", cannot be placed " << codes[2]);
  CHECK(codes[0] + codes[1] + codes[2] == 100);
  // the README's figures: 95 settle where the generator put them, 5 overhang the table and are refused
  CHECK(codes[0] == 95);
  CHECK(codes[2] == 5);
}
