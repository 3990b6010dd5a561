// The object sets of thesis 5.3-5.5 in examples/data/objects: the 7 template objects (templates/),
// three example objects per template (5.4, examples/) and two training objects per template (5.5,
// training/). Each file is named <template id>-<name>.json and lists that one template in
// "intended_templates". The fast test reads every file with `wbgrasp object info` (and the example
// and training files with io::read_object: named as their files, in the canonical layout); the slow one
// settles every example and training object on the table with `wbgrasp world settle` (a real
// Simbody run each, about 2-5 s of wall time per object).
#include <doctest/doctest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tool_runner.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace tool_object_sets_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const fs::path objects_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects";

/// The .json files of objects_dir/sub, sorted by name.
std::vector<fs::path> object_files(const std::string& sub) {
  std::vector<fs::path> files;
  for (const std::string& name : entries(objects_dir / sub))
    if (fs::path(name).extension() == ".json") files.push_back(objects_dir / sub / name);
  return files;
}

/// The template id a file name starts with ("3-tea-tin.json" -> 3), or -1.
int name_prefix(const fs::path& file) {
  const std::string n = file.filename().string();
  if (n.size() < 3 || n[0] < '1' || n[0] > '7' || n[1] != '-') return -1;
  return n[0] - '0';
}

}  // namespace

TEST_CASE("object sets: 7 templates and 21 example and 14 training objects load and belong to one template each") {
  TempDir t;
  const std::map<std::string, int> per_template = {{"templates", 1}, {"examples", 3}, {"training", 2}};
  for (const auto& [sub, each] : per_template) {
    const std::vector<fs::path> files = object_files(sub);
    CAPTURE(sub);
    REQUIRE(files.size() == static_cast<std::size_t>(7 * each));
    std::map<int, int> count;  // template id -> files of this set for it
    for (const fs::path& file : files) {
      CAPTURE(file.string());
      const Run r = run(t.path, {"object", "info", "--json", file.string()});
      CAPTURE(r.err);
      REQUIRE(r.code == 0);
      CHECK(r.err.empty());
      if (sub != "templates") {  // named as its file, written as io::write_object would write it
        const wbgrasp::io::Result<wbgrasp::ObjectModel> m = wbgrasp::io::read_object(file);
        REQUIRE(m.ok());
        CHECK(m.value().name == file.stem().string().substr(2));
        CHECK(wbgrasp::io::format_object(m.value()).value() == slurp(file));
      }
      const nlohmann::json j = nlohmann::json::parse(r.out);
      REQUIRE(j.size() == 1);
      const nlohmann::json& o = j[0];
      // one intended template, the one the file name starts with
      const int id = name_prefix(file);
      REQUIRE(id >= 1);
      REQUIRE(o.at("intended_templates").size() == 1);
      CHECK(o.at("intended_templates")[0].get<int>() == id);
      ++count[id];
      // shaped like a real object: 1 to 3 primitives and a description saying what it is
      CHECK(o.at("primitive_count").get<int>() >= 1);
      CHECK(o.at("primitive_count").get<int>() <= 3);
      CHECK(!o.at("description").get<std::string>().empty());
      // within the robot's reach on the table, nothing over the front edge
      const double x = o.at("object_frame").at("origin_m")[0].get<double>();
      const double y = o.at("object_frame").at("origin_m")[1].get<double>();
      CHECK(x >= -0.25);
      CHECK(x <= 0.30);
      CHECK(y >= 0.15);
      CHECK(y <= 0.45);
      CHECK(o.at("bbox_min_m")[1].get<double>() >= 0.0);
      CHECK(o.at("bbox_min_m")[2].get<double>() == doctest::Approx(0.0));
    }
    for (int id = 1; id <= 7; ++id) {
      CAPTURE(id);
      CHECK(count[id] == each);
    }
  }
}

TEST_CASE("object sets: every example and training object settles on the table where its file puts it" *
          doctest::test_suite("physics-long")) {
  TempDir t;
  int settled = 0;
  for (const char* sub : {"examples", "training"}) {
    for (const fs::path& file : object_files(sub)) {
      const Run r = run(t.path, {"world", "settle", file.string(), "--json"});
      CAPTURE(file.string());
      CAPTURE(r.err);
      CHECK(r.code == 0);
      if (r.code != 0 && r.code != 1) continue;
      const nlohmann::json j = nlohmann::json::parse(r.out);
      CHECK(j.at("settled") == true);
      CHECK(j.at("touches_other_than_table") == false);
      // it stays where it was put: no sliding, rolling or tipping away from its resting pose
      CHECK(j.at("displacement_m").get<double>() < 2e-3);
      CHECK(j.at("rotation_deg").get<double>() < 1.0);
      CHECK(j.at("max_speed_last_second_m_s").get<double>() < 1e-3);  // nothing launched
      CHECK(j.at("build_seconds").get<double>() < 0.1);
      settled += r.code == 0;
    }
  }
  MESSAGE("settled " << settled << " of 35");
  CHECK(settled == 35);
}

}  // namespace tool_object_sets_test
