// The world's check on random objects: every object of `object random --count 100 --seed 1` is
// placed (the generator keeps each footprint on the table top: none is refused, exit 2) and
// settles where its file puts it (the generator redraws objects that would roll: none keeps
// moving, exit 1), and none is launched: in its last second no object moves faster than 1 mm/s.
// Should one fail, it is reported with its reason. About 25 s with analytic contact.
#include <doctest/doctest.h>

#include <map>
#include <nlohmann/json.hpp>

#include "tool_runner.hpp"

namespace tool_world_settle_random_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

TEST_CASE("world settle: the 100 random objects of seed 1 are all placed and all settle" *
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
      // it rests where its file puts it: nothing rolls or tips (measured: 0.05 mm, 0.01 deg at most)
      CHECK(j["displacement_m"].get<double>() < 2e-3);
      CHECK(j["rotation_deg"].get<double>() < 1.0);
    } else {
      CHECK(j["settled"] == false);
      CHECK(!j["reason"].get<std::string>().empty());
    }
  }
  MESSAGE("settled " << codes[0] << ", kept moving " << codes[1] << ", cannot be placed " << codes[2]);
  CHECK(codes[0] + codes[1] + codes[2] == 100);
  // the generator's table and rolling rules (random_objects.hpp): every object is placed and settles
  CHECK(codes[0] == 100);
  CHECK(codes[1] == 0);
  CHECK(codes[2] == 0);
}

}  // namespace tool_world_settle_random_test
