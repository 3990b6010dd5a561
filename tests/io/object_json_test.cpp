#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace io_object_json_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const char* const paddle_text = R"json({ "name": "paddle",
  "primitives": [ {"shape": "sphere",   "radius": 0.02},
                  {"shape": "cylinder", "radius": 0.015, "length": 0.12},
                  {"shape": "box",      "size": [0.2, 0.02, 0.25]} ],
  "pose": {"position": [0.05, 0.35], "rpy_deg": [90, 0, 30]},
  "density": 267,
  "intended_templates": [7],
  "description": "a paddle lying flat on the table (roll 90 turns its thin model y up)" })json";

/// Bit-for-bit equality of two models (== on every double).
bool same_model(const ObjectModel& a, const ObjectModel& b) {
  if (a.name != b.name || a.density != b.density || a.intended_templates != b.intended_templates ||
      a.description != b.description || a.placement.position_xy != b.placement.position_xy ||
      a.placement.rpy != b.placement.rpy || a.primitives.size() != b.primitives.size())
    return false;
  for (std::size_t i = 0; i < a.primitives.size(); ++i) {
    if (a.primitives[i].index() != b.primitives[i].index()) return false;
    if (const auto* s = std::get_if<Sphere>(&a.primitives[i]);
        s && s->radius != std::get<Sphere>(b.primitives[i]).radius)
      return false;
    if (const auto* c = std::get_if<Cylinder>(&a.primitives[i])) {
      const auto& d = std::get<Cylinder>(b.primitives[i]);
      if (c->radius != d.radius || c->half_length != d.half_length) return false;
    }
    if (const auto* x = std::get_if<Box>(&a.primitives[i]);
        x && x->half_extents != std::get<Box>(b.primitives[i]).half_extents)
      return false;
  }
  return true;
}

std::string message_of(const std::string& text) {
  const io::Result<ObjectModel> r = io::parse_object(text, "mug.json");
  return r ? std::string("(parsed)") : r.error().message;
}

/// A valid one-primitive document with `extra` spliced in after the primitives.
std::string with(const std::string& primitives, const std::string& extra = "") {
  return R"({"name": "mug", "primitives": [)" + primitives + "]" + (extra.empty() ? "" : ", " + extra) + "}";
}
const std::string sphere = R"({"shape": "sphere", "radius": 0.02})";

/// A fresh empty directory under the system temp directory, removed at the end of the scope.
struct TempDir {
  fs::path path;
  TempDir() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("wbgrasp_io_test_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  [[nodiscard]] std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
};

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

TEST_CASE("parse_object: the paddle example gives half extents, half lengths and radians") {
  const ObjectModel m = io::parse_object(paddle_text, "paddle.json").value();
  CHECK(m.name == "paddle");
  REQUIRE(m.primitives.size() == 3);
  CHECK(std::get<Sphere>(m.primitives[0]).radius == 0.02);
  CHECK(std::get<Cylinder>(m.primitives[1]).radius == 0.015);
  CHECK(std::get<Cylinder>(m.primitives[1]).half_length == 0.06);
  CHECK(std::get<Box>(m.primitives[2]).half_extents == Vec3<double>(0.1, 0.01, 0.125));
  CHECK(m.placement.position_xy == Eigen::Vector2d(0.05, 0.35));
  CHECK(m.placement.rpy.x() == deg_to_rad(90.0));
  CHECK(m.placement.rpy.x() == doctest::Approx(std::numbers::pi / 2));
  CHECK(m.placement.rpy.y() == 0.0);
  CHECK(m.placement.rpy.z() == doctest::Approx(std::numbers::pi / 6));
  CHECK(m.density == 267.0);
  CHECK(m.intended_templates == std::vector<int>{7});
  CHECK(m.description == "a paddle lying flat on the table (roll 90 turns its thin model y up)");
}

TEST_CASE("parse_object: optional keys take their defaults") {
  const ObjectModel m = io::parse_object(with(sphere), "mug.json").value();
  CHECK(m.placement.position_xy == Eigen::Vector2d(0, 0.30));
  CHECK(m.placement.rpy == Vec3<double>::Zero());
  CHECK(m.density == default_density);
  CHECK(m.intended_templates.empty());
  CHECK(m.description.empty());

  const ObjectModel p =
      io::parse_object(with(sphere, R"("pose": {"rpy_deg": [0, 0, 45]}, "intended_templates": [])"), "mug.json")
          .value();
  CHECK(p.placement.position_xy == Eigen::Vector2d(0, 0.30));
  CHECK(p.placement.rpy.z() == deg_to_rad(45.0));
  CHECK(p.intended_templates.empty());
  const ObjectModel q = io::parse_object(with(sphere, R"("pose": {"position": [0.1, 0.2]})"), "mug.json").value();
  CHECK(q.placement.rpy == Vec3<double>::Zero());
}

TEST_CASE("format_object: the paddle is written in the canonical layout") {
  const ObjectModel m = io::parse_object(paddle_text, "paddle.json").value();
  CHECK(io::format_object(m).value() == R"json({
  "name": "paddle",
  "primitives": [
    {"shape": "sphere", "radius": 0.02},
    {"shape": "cylinder", "radius": 0.015, "length": 0.12},
    {"shape": "box", "size": [0.2, 0.02, 0.25]}
  ],
  "pose": {"position": [0.05, 0.35], "rpy_deg": [90, 0, 30]},
  "density": 267,
  "intended_templates": [7],
  "description": "a paddle lying flat on the table (roll 90 turns its thin model y up)"
}
)json");
}

TEST_CASE("object_json: read, write, read gives the same model bit for bit") {
  SUBCASE("the paddle") {
    const ObjectModel a = io::parse_object(paddle_text, "paddle.json").value();
    const std::string text = io::format_object(a).value();
    const ObjectModel b = io::parse_object(text, "paddle.json").value();
    CHECK(same_model(a, b));
    CHECK(io::format_object(b).value() == text);
  }
  SUBCASE("random objects, with arbitrary doubles everywhere") {
    for (const ObjectModel& g : random_objects(RandomObjectSettings{}, 7, 60)) {
      CAPTURE(g.name);
      const ObjectModel a = io::parse_object(io::format_object(g).value(), "r.json").value();
      const std::string text = io::format_object(a).value();
      const ObjectModel b = io::parse_object(text, "r.json").value();
      CHECK(same_model(a, b));
      CHECK(io::format_object(b).value() == text);
      // the generator's own model survives writing up to the last bits of its angles
      CHECK(g.primitives.size() == a.primitives.size());
      for (int k = 0; k < 3; ++k) CHECK(a.placement.rpy[k] == doctest::Approx(g.placement.rpy[k]).epsilon(1e-14));
      CHECK(a.placement.position_xy == g.placement.position_xy);
    }
  }
  SUBCASE("text needing escapes") {
    ObjectModel a = io::parse_object(with(sphere), "mug.json").value();
    a.name = "quote \" backslash \\ tab \t newline \n caf\xC3\xA9";
    a.description = "line one\nline two";
    const std::string text = io::format_object(a).value();
    const ObjectModel b = io::parse_object(text, "mug.json").value();
    CHECK(same_model(a, b));
  }
}

TEST_CASE("format_number: the shortest decimal that reads back exactly") {
  CHECK(io::format_number(0.02) == "0.02");
  CHECK(io::format_number(267) == "267");
  CHECK(io::format_number(0.1 + 0.2) == "0.30000000000000004");
  CHECK(io::format_number(1e-5) == "1e-05");
  CHECK(io::format_number(-0.01) == "-0.01");
  CHECK(io::format_number(std::nan("")) == "nan");
  CHECK(io::format_number(-INFINITY) == "-inf");
}

TEST_CASE("format_degrees: short degrees whose radians read back exactly") {
  for (double d : {0.0, 90.0, -90.0, 30.0, 45.0, 180.0, -180.0, 12.5, 0.1, 1e-3, 359.99}) {
    CAPTURE(d);
    const double r = deg_to_rad(d);
    CHECK(io::format_degrees(r) == io::format_number(d));
    CHECK(deg_to_rad(std::stod(io::format_degrees(r))) == r);
  }
  CHECK(io::format_degrees(-0.0) == "0");
  // any angle in radians: the degrees written are the nearest that exist
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-4, 4);
  for (int i = 0; i < 1000; ++i) {
    const double r = u(rng);
    CHECK(deg_to_rad(std::stod(io::format_degrees(r))) == doctest::Approx(r).epsilon(1e-15));
  }
}

TEST_CASE("parse_object: every malformed file gives one line naming the file, the path and the value") {
  struct Case {
    std::string text, message;
  };
  const std::vector<Case> cases = {
      // syntax
      {"{\n  \"name\": \"mug\",\n  \"primitives\" []\n}",
       "mug.json: invalid JSON at line 3, column 16: syntax error while parsing object separator - unexpected '['; "
       "expected ':'"},
      {"",
       "mug.json: invalid JSON at line 1, column 1: syntax error while parsing value - unexpected end of input; "
       "expected '[', '{', or a literal"},
      {with(sphere) + " x",
       "mug.json: invalid JSON at line 1, column 70: syntax error while parsing value - invalid literal; last read: "
       "'0.02}]} x'; expected end of input"},
      {R"({"name": "mug", "name": "cup", "primitives": []})", "mug.json: name: duplicate key"},
      {with(R"({"shape": "sphere", "radius": 0.02, "radius": 0.03})"), "mug.json: primitives[0].radius: duplicate key"},
      // required keys and empty lists
      {R"({"name": "mug"})", "mug.json: primitives: missing required key"},
      {R"({"primitives": [{"shape": "sphere", "radius": 0.02}]})", "mug.json: name: missing required key"},
      {with(""), "mug.json: primitives: must not be empty, got []"},
      {R"({"name": "", "primitives": [{"shape": "sphere", "radius": 0.02}]})",
       "mug.json: name: must not be empty, got \"\""},
      {with(R"({"radius": 0.02})"), "mug.json: primitives[0].shape: missing required key"},
      {with(R"({"shape": "sphere"})"), "mug.json: primitives[0].radius: missing required key"},
      {with(R"({"shape": "cylinder", "radius": 0.02})"), "mug.json: primitives[0].length: missing required key"},
      // sizes: zero, negative, not a number, out of range
      {with(R"({"shape": "sphere", "radius": 0})"),
       "mug.json: primitives[0].radius: must be from 0.0005 to 0.6 m, got 0"},
      {with(sphere + R"(, {"shape": "cylinder", "radius": -0.01, "length": 0.1})"),
       "mug.json: primitives[1].radius: must be from 0.0005 to 0.6 m, got -0.01"},
      {with(R"({"shape": "cylinder", "radius": 0.01, "length": 0.0})"),
       "mug.json: primitives[0].length: must be from 0.001 to 1.2 m, got 0"},
      {with(R"({"shape": "box", "size": [0.2, -0.02, 0.25]})"),
       "mug.json: primitives[0].size[1]: must be from 0.001 to 1.2 m, got -0.02"},
      {with(R"({"shape": "box", "size": [0.2, 0.02, -0.0]})"),
       "mug.json: primitives[0].size[2]: must be from 0.001 to 1.2 m, got -0.0"},
      {with(sphere, R"("density": 0)"), "mug.json: density: must be from 1 to 25000 kg/m^3, got 0"},
      {with(sphere, R"("density": -267)"), "mug.json: density: must be from 1 to 25000 kg/m^3, got -267"},
      {with(R"({"shape": "sphere", "radius": "NaN"})"),
       "mug.json: primitives[0].radius: must be a number, got \"NaN\""},
      {with(R"({"shape": "sphere", "radius": 1e999})"),
       "mug.json: primitives[0].radius: must be a finite number, got 1e999"},
      {with(R"({"shape": "box", "size": [0.2, -1e999, 0.25]})"),
       "mug.json: primitives[0].size[1]: must be a finite number, got -1e999"},
      {with(sphere, R"("pose": {"rpy_deg": [0, 0, 1e400]})"),
       "mug.json: pose.rpy_deg[2]: must be a finite number, got 1e400"},
      // shapes and unknown keys
      {with(R"({"shape": "cone", "radius": 0.02})"),
       "mug.json: primitives[0].shape: must be \"sphere\", \"cylinder\" or \"box\", got \"cone\""},
      {with(sphere, R"("colour": "red")"),
       "mug.json: colour: unknown key (allowed: name, primitives, pose, density, intended_templates, description)"},
      {with(sphere, R"("my key": 1)"),
       "mug.json: [\"my key\"]: unknown key (allowed: name, primitives, pose, density, intended_templates, "
       "description)"},
      {with(R"({"shape": "sphere", "radius": 0.02, "height": 0.1})"),
       "mug.json: primitives[0].height: unknown key for a sphere (allowed: shape, radius)"},
      {with(R"({"shape": "box", "radius": 0.02})"),
       "mug.json: primitives[0].radius: unknown key for a box (allowed: shape, size)"},
      {with(R"({"shape": "cylinder", "radius": 0.02, "length": 0.1, "size": [1, 1, 1]})"),
       "mug.json: primitives[0].size: unknown key for a cylinder (allowed: shape, radius, length)"},
      {with(sphere, R"("pose": {"position": [0, 0.3], "yaw": 30})"),
       "mug.json: pose.yaw: unknown key (allowed: position, rpy_deg)"},
      // wrong types and lengths
      {"[1, 2]", "mug.json: must be an object, got [1,2]"},
      {R"({"name": 5, "primitives": []})", "mug.json: name: must be a string, got 5"},
      {R"({"name": "mug", "primitives": {}})", "mug.json: primitives: must be an array, got {}"},
      {with(R"("sphere")"), "mug.json: primitives[0]: must be an object, got \"sphere\""},
      {with(R"({"shape": 3, "radius": 0.02})"), "mug.json: primitives[0].shape: must be a string, got 3"},
      {with(R"({"shape": "sphere", "radius": true})"), "mug.json: primitives[0].radius: must be a number, got true"},
      {with(R"({"shape": "sphere", "radius": [0.02]})"),
       "mug.json: primitives[0].radius: must be a number, got [0.02]"},
      {with(R"({"shape": "sphere", "radius": null})"), "mug.json: primitives[0].radius: must be a number, got null"},
      {with(R"({"shape": "box", "size": [0.2, 0.02]})"),
       "mug.json: primitives[0].size: must be an array of 3 numbers (x, y, z), got [0.2,0.02]"},
      {with(R"({"shape": "box", "size": [0.2, 0.02, 0.25, 1]})"),
       "mug.json: primitives[0].size: must be an array of 3 numbers (x, y, z), got [0.2,0.02,0.25,1]"},
      {with(R"({"shape": "box", "size": 0.2})"),
       "mug.json: primitives[0].size: must be an array of 3 numbers (x, y, z), got 0.2"},
      {with(R"({"shape": "box", "size": [0.2, "0.02", 0.25]})"),
       "mug.json: primitives[0].size[1]: must be a number, got \"0.02\""},
      {with(sphere, R"("pose": [0, 0.3])"), "mug.json: pose: must be an object, got [0,0.3]"},
      {with(sphere, R"("pose": {"position": [0.3]})"),
       "mug.json: pose.position: must be an array of 2 numbers (x, y), got [0.3]"},
      {with(sphere, R"("pose": {"rpy_deg": [0, 90]})"),
       "mug.json: pose.rpy_deg: must be an array of 3 numbers (roll, pitch, yaw), got [0,90]"},
      {with(sphere, R"("density": "heavy")"), "mug.json: density: must be a number, got \"heavy\""},
      {with(sphere, R"("description": 3)"), "mug.json: description: must be a string, got 3"},
      {with(sphere, R"("intended_templates": 7)"),
       "mug.json: intended_templates: must be an array of template ids, got 7"},
      // template ids
      {with(sphere, R"("intended_templates": [0])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got 0"},
      {with(sphere, R"("intended_templates": [3, 8])"),
       "mug.json: intended_templates[1]: must be an integer from 1 to 7, got 8"},
      {with(sphere, R"("intended_templates": [-1])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got -1"},
      {with(sphere, R"("intended_templates": [2.5])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got 2.5"},
      {with(sphere, R"("intended_templates": [7.0])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got 7.0"},
      {with(sphere, R"("intended_templates": ["7"])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got \"7\""},
      {with(sphere, R"("intended_templates": [18446744073709551615])"),
       "mug.json: intended_templates[0]: must be an integer from 1 to 7, got 18446744073709551615"},
      {with(sphere, R"("intended_templates": [3, 3])"), "mug.json: intended_templates[1]: template given twice, got 3"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.text);
    const std::string m = message_of(c.text);
    CHECK(m == c.message);
    CHECK(m.find('\n') == std::string::npos);
  }
}

TEST_CASE("parse_object: the first problem in file order is the one reported") {
  CHECK(message_of(with(R"({"shape": "sphere", "radius": -1}, {"shape": "sphere", "radius": -2})")) ==
        "mug.json: primitives[0].radius: must be from 0.0005 to 0.6 m, got -1");
  // type and key checks of the whole document come before the value rules
  CHECK(message_of(with(R"({"shape": "sphere", "radius": -1})", R"("density": "x")")) ==
        "mug.json: density: must be a number, got \"x\"");
  CHECK(message_of(R"({"zz": 1, "aa": 2, "name": "mug", "primitives": []})") ==
        "mug.json: zz: unknown key (allowed: name, primitives, pose, density, intended_templates, description)");
}

TEST_CASE("parse_object: long values are cut in messages") {
  const std::string m = message_of(with(sphere, R"("pose": ")" + std::string(200, 'a') + "\""));
  CHECK(m.size() < 120);
  CHECK(m.substr(m.size() - 3) == "...");
}

TEST_CASE("validate_object: the rules hold for models built in code") {
  ObjectModel m = io::parse_object(paddle_text, "paddle.json").value();
  CHECK(io::validate_object(m, "paddle.json").ok());
  ObjectModel bad = m;
  std::get<Box>(bad.primitives[2]).half_extents.y() = -0.01;
  CHECK(io::validate_object(bad, "p.json").error().message ==
        "p.json: primitives[2].size[1]: must be from 0.001 to 1.2 m, got -0.02");
  bad = m;
  std::get<Sphere>(bad.primitives[0]).radius = std::nan("");
  CHECK(io::validate_object(bad, "p.json").error().message ==
        "p.json: primitives[0].radius: must be a finite number, got nan");
  bad = m;
  bad.placement.position_xy.x() = INFINITY;
  CHECK(io::validate_object(bad, "p.json").error().message ==
        "p.json: pose.position[0]: must be a finite number, got inf");
  bad = m;
  bad.intended_templates = {9};
  CHECK(io::format_object(bad, "p.json").error().message ==
        "p.json: intended_templates[0]: must be an integer from 1 to 7, got 9");
  bad = m;
  bad.name = "bad \xFF byte";
  CHECK(io::validate_object(bad, "p.json").error().message == "p.json: name: must be valid UTF-8");
}

TEST_CASE("read_object: missing files and directories are errors naming the file") {
  CHECK(io::read_object("no/such/mug.json").error().message ==
        "no/such/mug.json: cannot read: No such file or directory");
  TempDir t;
  CHECK(io::read_object(t.path).error().message == t.path.string() + ": cannot read: is a directory");
}

TEST_CASE("write_object: atomic, and nothing half-written is left on an error") {
  TempDir t;
  const ObjectModel m = io::parse_object(paddle_text, "paddle.json").value();
  const fs::path file = t.path / "paddle.json";

  REQUIRE(io::write_object(file, m).ok());
  CHECK(t.entries() == std::vector<std::string>{"paddle.json"});
  CHECK(same_model(io::read_object(file).value(), m));
  const std::string first = slurp(file);

  SUBCASE("an invalid model leaves the old file as it was") {
    ObjectModel bad = m;
    bad.density = -1;
    CHECK(io::write_object(file, bad).error().message ==
          file.string() + ": density: must be from 1 to 25000 kg/m^3, got -1");
    CHECK(slurp(file) == first);
    CHECK(t.entries() == std::vector<std::string>{"paddle.json"});
  }
  SUBCASE("a missing directory") {
    const fs::path nowhere = t.path / "missing" / "paddle.json";
    CHECK(io::write_object(nowhere, m).error().message ==
          nowhere.string() + ": cannot write: No such file or directory");
    CHECK(t.entries() == std::vector<std::string>{"paddle.json"});
  }
  SUBCASE("a directory in the way: the temporary file is removed") {
    fs::create_directory(t.path / "taken.json");
    const fs::path taken = t.path / "taken.json";
    const io::Result<void> r = io::write_object(taken, m);
    REQUIRE_FALSE(r.ok());
    CHECK(r.error().message.rfind(taken.string() + ": cannot write: ", 0) == 0);
    CHECK(t.entries() == std::vector<std::string>{"paddle.json", "taken.json"});
    CHECK(fs::is_empty(taken));
  }
  SUBCASE("replacing a file") {
    ObjectModel other = m;
    other.name = "other paddle";
    REQUIRE(io::write_object(file, other).ok());
    CHECK(io::read_object(file).value().name == "other paddle");
    CHECK(t.entries() == std::vector<std::string>{"paddle.json"});
  }
}

TEST_CASE("object_json: the sample objects read and are in the canonical layout") {
  const fs::path dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects";
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    CAPTURE(e.path().string());
    const io::Result<ObjectModel> m = io::read_object(e.path());
    REQUIRE_MESSAGE(m.ok(), (m ? std::string() : m.error().message));
    CHECK(m.value().name == e.path().stem().string());
    CHECK(io::format_object(m.value()).value() == slurp(e.path()));
    ++n;
  }
  CHECK(n >= 5);
}

TEST_CASE("Result: asking for what is not there throws BadResultAccess") {
  const io::Result<int> e = io::Error{"f.json: bad"};
  CHECK_FALSE(e.ok());
  CHECK_THROWS_AS((void)e.value(), io::BadResultAccess);
  const io::Result<int> v = 3;
  CHECK(v.value() == 3);
  CHECK_THROWS_AS((void)v.error(), io::BadResultAccess);
  const io::Result<void> s;
  CHECK(s.ok());
  CHECK_THROWS_AS((void)s.error(), io::BadResultAccess);
  CHECK_THROWS_AS(io::Result<void>(io::Error{"x"}).value(), io::BadResultAccess);
}

}  // namespace io_object_json_test
