// Runs the built wbgrasp binary (WBGRASP_TOOL) and checks its output files, stdout, stderr and exit codes.
#include <doctest/doctest.h>

#include <sys/wait.h>
#include "tool_runner.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace tool_tool_test {  // each test file's own: unity batches

namespace fs = std::filesystem;

using namespace wbgrasp::test;

namespace {

std::size_t line_count(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

const std::string good_object = R"({"name": "ball", "primitives": [{"shape": "sphere", "radius": 0.04}]})";

}  // namespace

TEST_CASE("wbgrasp: --help and --version exit 0 and every subcommand has --help") {
  TempDir t;
  Run r = run(t.path, {"--help"});
  CHECK(r.code == 0);
  CHECK(r.out.find("Usage: wbgrasp") != std::string::npos);
  CHECK(r.out.find("object") != std::string::npos);
  r = run(t.path, {"--version"});
  CHECK(r.code == 0);
  CHECK(r.out.rfind("wbgrasp ", 0) == 0);
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"object", "--help"}, {"object", "info", "--help"}, {"object", "random", "--help"}}) {
    CAPTURE(args.back());
    r = run(t.path, args);
    CHECK(r.code == 0);
    CHECK(r.out.find("Usage: wbgrasp object") != std::string::npos);
    CHECK(r.err.empty());
  }
  // object random's help documents our rules on top of the thesis's
  r = run(t.path, {"object", "random", "--help"});
  CHECK(r.out.find("Thesis 5.6.2") != std::string::npos);
  CHECK(r.out.find("rolling: an object whose resting pose is not statically stable") != std::string::npos);
  CHECK(r.out.find("is redrawn, not re-rested") != std::string::npos);
  CHECK(r.out.find("table: its whole footprint at rest") != std::string::npos);
  CHECK(r.out.find("at least 20 mm inside every edge") != std::string::npos);
  CHECK(r.out.find("reach: the centre of mass's x is drawn in [-0.10, 0.10] m and the footprint's near edge") !=
        std::string::npos);
  for (const std::string cmd : {"world", "demo", "select", "adapt", "learn"}) {
    CAPTURE(cmd);
    r = run(t.path, {cmd, "--help"});
    CHECK(r.code == 0);
    CHECK(r.out.find("Usage: wbgrasp " + cmd) != std::string::npos);
    CHECK(r.err.empty());
  }
}

TEST_CASE("wbgrasp: usage errors exit 2 with one line on stderr") {
  TempDir t;
  for (const auto& args : std::vector<std::vector<std::string>>{
           {},
           {"frob"},
           {"object"},
           {"object", "frob"},
           {"object", "info"},
           {"object", "info", "--bogus", "x.json"},
           {"object", "random", "--count", "3"},
           {"object", "random", "--out", (t.path / "o").string()},
           {"object", "random", "--count", "abc", "--out", (t.path / "o").string()},
           {"object", "random", "--count", "0", "--out", (t.path / "o").string()},
           {"object", "random", "--count", "-4", "--out", (t.path / "o").string()},
           {"object", "random", "--count", "3", "--seed", "x", "--out", (t.path / "o").string()},
       }) {
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    CAPTURE(joined);
    const Run r = run(t.path, args);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("wbgrasp: ", 0) == 0);
    CHECK(line_count(r.err) == 1);
  }
  CHECK(entries(t.path).empty());  // --count 0 created nothing
  CHECK(run(t.path, {"object", "random", "--count", "0", "--out", "x"}).err ==
        "wbgrasp: --count: must be from 1 to 1000000, got 0\n");
}

TEST_CASE("object random: 100 files that object info --json reads back") {
  TempDir t;
  const fs::path dir = t.path / "new" / "objects";  // created, parents too
  const Run r = run(t.path, {"object", "random", "--count", "100", "--seed", "1", "--out", dir.string()});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  const std::vector<std::string> names = entries(dir);
  REQUIRE(names.size() == 100);
  CHECK(names.front() == "random-001.json");
  CHECK(names.back() == "random-100.json");

  std::vector<std::string> args = {"object", "info", "--json"};
  for (const std::string& n : names) args.push_back((dir / n).string());
  const Run info = run(t.path, args);
  REQUIRE(info.code == 0);
  CHECK(info.err.empty());
  const nlohmann::json j = nlohmann::json::parse(info.out);
  REQUIRE(j.is_array());
  REQUIRE(j.size() == 100);
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& o = j[i];
    CHECK(o.at("file") == (dir / names[i]).string());
    CHECK(o.at("name") == fs::path(names[i]).stem().string());
    for (const char* key : {"primitive_count", "primitive_shapes", "volume_m3", "density_kg_m3", "mass_kg",
                            "bbox_min_m", "bbox_max_m", "bbox_size_m", "object_frame", "inertia_diag_world_kg_m2",
                            "resting_pose", "intended_templates", "description"})
      CHECK_MESSAGE(o.contains(key), key);
    CHECK(o.at("mass_kg").get<double>() > 0);
    CHECK(o.at("mass_kg").get<double>() ==
          doctest::Approx(o.at("volume_m3").get<double>() * o.at("density_kg_m3").get<double>()));
    CHECK(o.at("bbox_min_m")[2].get<double>() == doctest::Approx(0.0));  // resting on the table
    for (const char* key : {"origin_m", "x_axis", "y_axis", "z_axis"}) CHECK(o.at("object_frame").at(key).size() == 3);
    CHECK(o.at("resting_pose").at("position_m").size() == 3);
    CHECK(o.at("resting_pose").at("rpy_deg").size() == 3);
    // the generator's table rule: the footprint keeps 2 cm from every edge of the 1.2 x 0.8 m table top
    CHECK(o.at("bbox_min_m")[0].get<double>() >= -0.6 + 0.02 - 1e-9);
    CHECK(o.at("bbox_max_m")[0].get<double>() <= 0.6 - 0.02 + 1e-9);
    CHECK(o.at("bbox_min_m")[1].get<double>() >= 0.02 - 1e-9);
    CHECK(o.at("bbox_max_m")[1].get<double>() <= 0.8 - 0.02 + 1e-9);
    // and its reach rule: the near edge 5 to 10 cm from the table's front edge (no object of seed 1
    // is deep enough for the table rule to shift it)
    CHECK(o.at("bbox_min_m")[1].get<double>() >= 0.05 - 1e-6);
    CHECK(o.at("bbox_min_m")[1].get<double>() <= 0.10 + 1e-6);
  }
  // and world settle's placement check (table and robot at rest) accepts every one
  args.push_back("--robot");
  args.push_back((fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "robot" / "humanoid.json").string());
  const Run placed = run(t.path, args);
  CAPTURE(placed.err);
  CHECK(placed.code == 0);
  CHECK(placed.err.empty());
}

/// `wbgrasp object random --count 20 --seed <seed> --out <scratch>/<dir>`
Run random_into(const fs::path& scratch, const std::string& dir, const std::string& seed) {
  return run(scratch, {"object", "random", "--count", "20", "--seed", seed, "--out", (scratch / dir).string()});
}

TEST_CASE("object random: the same seed twice gives byte-identical files") {
  TempDir t;
  REQUIRE(random_into(t.path, "a", "42").code == 0);
  REQUIRE(random_into(t.path, "b", "42").code == 0);
  REQUIRE(random_into(t.path, "c", "43").code == 0);
  const auto names = entries(t.path / "a");
  REQUIRE(names.size() == 20);
  CHECK(entries(t.path / "b") == names);
  int differ = 0;
  for (const std::string& n : names) {
    CAPTURE(n);
    CHECK(slurp(t.path / "a" / n) == slurp(t.path / "b" / n));
    differ += slurp(t.path / "a" / n) != slurp(t.path / "c" / n);
  }
  CHECK(differ == 20);
  // again into the same directory: files replaced by the same bytes
  const std::string before = slurp(t.path / "a" / "random-007.json");
  REQUIRE(random_into(t.path, "a", "42").code == 0);
  CHECK(slurp(t.path / "a" / "random-007.json") == before);
  CHECK(entries(t.path / "a") == names);
}

TEST_CASE("object random: more than 999 objects get wider numbers and --json lists the files") {
  TempDir t;
  const Run r =
      run(t.path, {"object", "random", "--count", "1000", "--seed", "5", "--out", (t.path / "o").string(), "--json"});
  REQUIRE(r.code == 0);
  const auto names = entries(t.path / "o");
  REQUIRE(names.size() == 1000);
  CHECK(names.front() == "random-0001.json");
  CHECK(names.back() == "random-1000.json");
  const nlohmann::json j = nlohmann::json::parse(r.out);
  CHECK(j.at("count") == 1000);
  CHECK(j.at("seed") == 5);
  CHECK(j.at("files").size() == 1000);
  CHECK(j.at("files")[0] == (t.path / "o" / "random-0001.json").string());
}

TEST_CASE("object info: the sample objects, as text and as JSON") {
  TempDir t;
  const fs::path dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects";
  const std::string paddle = (dir / "paddle.json").string();
  Run r = run(t.path, {"object", "info", paddle, (dir / "mug.json").string()});
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind("paddle  (" + paddle + ")\n", 0) == 0);
  for (const char* s :
       {"volume", "mass", "bbox min", "bbox max", "bbox size", "object frame", "inertia", "resting pose", "mug  ("})
    CHECK_MESSAGE(r.out.find(s) != std::string::npos, s);

  r = run(t.path, {"object", "info", "--json", paddle});
  REQUIRE(r.code == 0);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  REQUIRE(j.size() == 1);
  const auto& o = j[0];
  CHECK(o.at("name") == "paddle");
  CHECK(o.at("primitive_count") == 3);
  // the centre of mass stands over pose.position, the object rests on the table
  CHECK(o.at("object_frame").at("origin_m")[0].get<double>() == doctest::Approx(0.05));
  CHECK(o.at("object_frame").at("origin_m")[1].get<double>() == doctest::Approx(0.35));
  CHECK(o.at("bbox_min_m")[2].get<double>() == doctest::Approx(0.0));
  CHECK(o.at("bbox_size_m")[2].get<double>() == doctest::Approx(0.04));  // the sphere's diameter: lying flat
  CHECK(o.at("resting_pose").at("rpy_deg")[0].get<double>() == doctest::Approx(90));
  CHECK(o.at("resting_pose").at("rpy_deg")[2].get<double>() == doctest::Approx(30));
  CHECK(o.at("intended_templates") == nlohmann::json::array({7}));
}

TEST_CASE("object info: a malformed file exits 2 with one line naming the file and the JSON path") {
  TempDir t;
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      {"{\"name\": \"mug\",\n \"primitives\" []}",
       "invalid JSON at line 2, column 15: syntax error while parsing object separator - unexpected '['; expected ':'"},
      {R"({"name": "mug"})", "primitives: missing required key"},
      {R"({"primitives": [{"shape": "sphere", "radius": 0.02}]})", "name: missing required key"},
      {R"({"name": "mug", "primitives": []})", "primitives: must not be empty, got []"},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02}, {"shape": "cylinder", "radius": -0.01, "length": 0.1}]})",
       "primitives[1].radius: must be from 0.0005 to 0.6 m, got -0.01"},
      {R"({"name": "mug", "primitives": [{"shape": "box", "size": [0.1, 0, 0.1]}]})",
       "primitives[0].size[1]: must be from 0.001 to 1.2 m, got 0"},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": "NaN"}]})",
       "primitives[0].radius: must be a number, got \"NaN\""},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 1e999}]})",
       "primitives[0].radius: must be a finite number, got 1e999"},
      {R"({"name": "mug", "primitives": [{"shape": "torus", "radius": 0.02}]})",
       "primitives[0].shape: must be \"sphere\", \"cylinder\" or \"box\", got \"torus\""},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02}], "color": 1})",
       "color: unknown key (allowed: name, primitives, pose, density, intended_templates, description)"},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02, "mass": 1}]})",
       "primitives[0].mass: unknown key for a sphere (allowed: shape, radius)"},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02}], "pose": {"rpy": [0, 0, 0]}})",
       "pose.rpy: unknown key (allowed: position, rpy_deg)"},
      {R"({"name": "mug", "primitives": [{"shape": "box", "size": [0.1, 0.1]}]})",
       "primitives[0].size: must be an array of 3 numbers (x, y, z), got [0.1,0.1]"},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02}], "density": "267"})",
       "density: must be a number, got \"267\""},
      {R"({"name": "mug", "primitives": [{"shape": "sphere", "radius": 0.02}], "intended_templates": [8]})",
       "intended_templates[0]: must be an integer from 1 to 7, got 8"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const fs::path file = t.path / ("bad-" + std::to_string(++i) + ".json");
    spit(file, c.text);
    CAPTURE(c.text);
    const Run r = run(t.path, {"object", "info", file.string()});
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "wbgrasp: " + file.string() + ": " + c.message + "\n");
    const Run rj = run(t.path, {"object", "info", "--json", file.string()});
    CHECK(rj.code == 2);
    CHECK(rj.out.empty());
    CHECK(rj.err == r.err);
  }
}

TEST_CASE("object info: missing files and bad files among good ones") {
  TempDir t;
  const fs::path good = t.path / "good.json", bad = t.path / "bad.json", missing = t.path / "missing.json";
  spit(good, good_object);
  spit(bad, R"({"name": "bad", "primitives": [{"shape": "sphere", "radius": 0}]})");

  Run r = run(t.path, {"object", "info", missing.string()});
  CHECK(r.code == 2);
  CHECK(r.err == "wbgrasp: " + missing.string() + ": cannot read: No such file or directory\n");

  // every bad file is reported, in command-line order, and nothing is printed for the good ones
  r = run(t.path, {"object", "info", good.string(), bad.string(), good.string(), missing.string()});
  CHECK(r.code == 2);
  CHECK(r.out.empty());
  CHECK(r.err == "wbgrasp: " + bad.string() + ": primitives[0].radius: must be from 0.0005 to 0.6 m, got 0\nwbgrasp: " +
                     missing.string() + ": cannot read: No such file or directory\n");

  r = run(t.path, {"object", "info", good.string(), good.string()});
  CHECK(r.code == 0);
  CHECK(r.err.empty());
}

TEST_CASE("object random: no partial files when writing fails") {
  TempDir t;
  SUBCASE("--out is an existing regular file: exit 2, the file untouched, nothing else written") {
    const fs::path file = t.path / "taken";
    spit(file, "keep me");
    const Run r = run(t.path, {"object", "random", "--count", "5", "--out", file.string()});
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err == "wbgrasp: " + file.string() + ": --out: exists and is not a directory\n");
    CHECK(slurp(file) == "keep me");
    CHECK(entries(t.path) == std::vector<std::string>{"taken"});
  }
  SUBCASE("a parent of --out is a regular file: exit 1, nothing written") {
    spit(t.path / "file", "x");
    const Run r = run(t.path, {"object", "random", "--count", "5", "--out", (t.path / "file" / "sub").string()});
    CHECK(r.code == 1);
    CHECK(line_count(r.err) == 1);
    CHECK(r.err.rfind("wbgrasp: " + (t.path / "file" / "sub").string() + ": cannot create directory: ", 0) == 0);
    CHECK(entries(t.path) == std::vector<std::string>{"file"});
  }
  SUBCASE("a write fails midway: exit 1, the files before it complete, no temporary files") {
    const fs::path dir = t.path / "out";
    fs::create_directories(dir / "random-002.json");  // a directory where the second file should go
    const Run r = run(t.path, {"object", "random", "--count", "3", "--out", dir.string()});
    CHECK(r.code == 1);
    CHECK(line_count(r.err) == 1);
    CHECK(r.err.rfind("wbgrasp: " + (dir / "random-002.json").string() + ": cannot write: ", 0) == 0);
    CHECK(entries(dir) == std::vector<std::string>{"random-001.json", "random-002.json"});
    CHECK(fs::is_empty(dir / "random-002.json"));
    const Run info = run(t.path, {"object", "info", (dir / "random-001.json").string()});
    CHECK(info.code == 0);
  }
}

}  // namespace tool_tool_test
