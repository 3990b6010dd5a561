// wbgrasp select (thesis ch. 5): the ranking printed and as JSON, bad input, random objects.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace tool_select_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const fs::path data_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";
const std::string pawn = (data_dir / "objects" / "training" / "1-chess-pawn.json").string();

const std::vector<std::string> template_names{"precision-top", "precision-side", "palm-top", "palm-side",
                                              "two-hand",      "over-shoulder",  "under-arm"};

}  // namespace

TEST_CASE("select: prints all seven templates in order, each with its nearest object, and the choice") {
  TempDir t;
  const Run r = run(t.path, {"select", pawn});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("chess-pawn") == 0);
  CHECK(r.out.find("7 templates, 28 objects (84 feature vectors), scaling log") != std::string::npos);
  // every template once, the first rank the chosen one
  std::size_t last = 0;
  std::set<std::string> seen;
  for (int rank = 1; rank <= 7; ++rank) {
    const std::string row = "\n     " + std::to_string(rank) + "  ";
    const std::size_t at = r.out.find(row);
    REQUIRE(at != std::string::npos);
    CHECK(at > last);
    last = at;
    const std::string line = r.out.substr(at + 1, r.out.find('\n', at + 1) - at - 1);
    for (std::size_t i = 0; i < template_names.size(); ++i)
      if (line.find(std::to_string(i + 1) + " " + template_names[i]) != std::string::npos)
        seen.insert(template_names[i]);
    CHECK(line.find(" deg)") != std::string::npos);
  }
  CHECK(seen.size() == 7);
  CHECK(r.out.find("\n     1  1 precision-top") != std::string::npos);
  CHECK(r.out.find("selected   template 1 (precision-top)") != std::string::npos);

  const Run help = run(t.path, {"select", "--help"});
  CHECK(help.code == 0);
  CHECK(help.out.find("Usage: wbgrasp select") != std::string::npos);
}

TEST_CASE("select --json: a document with the features, the complete ranking and the nearest objects") {
  TempDir t;
  const Run r = run(t.path, {"select", pawn, "--json", "--database", (data_dir / "database.json").string()});
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("name") == "chess-pawn");
  CHECK(j.at("selected_template") == 1);
  CHECK(j.at("selected_template_name") == "precision-top");
  CHECK(j.at("scaling") == "log");
  CHECK(j.at("features").size() == 8);
  CHECK(j.at("features").at("mass_kg").get<double>() > 0);
  CHECK(j.at("scaled_features").size() == 8);
  REQUIRE(j.at("templates").size() == 7);
  std::set<int> ids;
  double previous = -1;
  for (const auto& row : j.at("templates")) {
    ids.insert(row.at("template").get<int>());
    CHECK(row.at("squared_distance").get<double>() >= previous);
    previous = row.at("squared_distance").get<double>();
    CHECK(row.at("name") == template_names[static_cast<std::size_t>(row.at("template").get<int>() - 1)]);
    CHECK(!row.at("nearest_object").get<std::string>().empty());
    const int rot = row.at("rotation_deg").get<int>();
    CHECK((rot == 0 || rot == 90 || rot == -90));
  }
  CHECK(ids.size() == 7);
  CHECK(j.at("nearest_objects").size() == 28);
  CHECK(j.at("nearest_objects")[0].at("name") == j.at("templates")[0].at("nearest_object"));

  const Run raw = run(t.path, {"select", pawn, "--json", "--scaling", "raw"});
  REQUIRE(raw.code == 0);
  CHECK(nlohmann::json::parse(raw.out).at("scaling") == "raw");
}

TEST_CASE("select: bad input exits 2 with one line naming the file, the field and the value and writes nothing") {
  TempDir t;
  spit(t.path / "bad.json", R"({"name": "b", "primitives": [{"shape": "cylinder", "radius": 0.02, "length": -1}]})");
  spit(t.path / "db.json",
       R"({"format": "wbgrasp-template-database", "version": 1, "name": "x", "templates": ["nope.json"]})");
  const std::string bad = (t.path / "bad.json").string(), db = (t.path / "db.json").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"select", (t.path / "missing.json").string()}, "missing.json: cannot read: No such file or directory"},
      {{"select", bad}, "bad.json: primitives[0].length: must be from 0.001 to 1.2 m, got -1"},
      {{"select", pawn, "--database", db},
       "db.json: templates[0]: " + (t.path / "nope.json").string() + ": cannot read: No such file or directory"},
      {{"select", pawn, "--database", (t.path / "none.json").string()}, "none.json: cannot read"},
      {{"select", pawn, "--database", pawn}, "1-chess-pawn.json: primitives: unknown key"},
      {{"select", pawn, "--scaling", "zscore"},
       "--scaling: must be raw, log, standardised or log_standardised, got \"zscore\""},
      {{"select"}, "object is required"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args.back());
    const Run r = run(t.path, c.args);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(entries(t.path) == std::vector<std::string>{"bad.json", "db.json"});
}

TEST_CASE("select: works on random objects (wbgrasp object random)") {
  TempDir t;
  const Run g = run(t.path, {"object", "random", "--count", "5", "--seed", "3", "--out", (t.path / "r").string()});
  REQUIRE(g.code == 0);
  for (const std::string& name : entries(t.path / "r")) {
    CAPTURE(name);
    const Run r = run(t.path, {"select", (t.path / "r" / name).string(), "--json"});
    CAPTURE(r.err);
    REQUIRE(r.code == 0);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j.at("templates").size() == 7);
    CHECK(j.at("selected_template").get<int>() >= 1);
    CHECK(j.at("selected_template").get<int>() <= 7);
  }
}

}  // namespace tool_select_test
