// The template database file (io/database_json.hpp): the shipped manifest, round trips, and the
// messages for bad input.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "wbgrasp/io/database_json.hpp"

namespace selection_database_json_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const fs::path data_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// A fresh directory, removed at the end of the scope.
struct Scratch {
  fs::path path;
  Scratch() {
    std::random_device rd;
    path = fs::temp_directory_path() / ("wbgrasp_db_test_" + std::to_string(rd()) + std::to_string(rd()));
    fs::create_directories(path);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
};

/// A manifest over two shipped templates (absolute paths), with `objects` as its object list.
std::string manifest(const std::string& objects, const std::string& extra = "") {
  const std::string t = (data_dir / "templates").generic_string();
  return R"({"format": "wbgrasp-template-database", "version": 1, "name": "t",)" + extra + R"( "templates": [")" + t +
         R"(/1-precision-top.sequence.json", ")" + t + R"(/3-palm-top.sequence.json"], "objects": )" + objects + "}";
}

std::string error_of(const std::string& text) {
  const io::Result<io::DatabaseManifest> m = io::parse_database_manifest(text, "db.json");
  if (!m) return m.error().message;
  const io::Result<TemplateDatabase> db = io::load_database(m.value(), "", "db.json");
  return db ? std::string("ok") : db.error().message;
}

}  // namespace

TEST_CASE("database file: the shipped manifest lists the 7 templates and 21 examples, written as it is formatted") {
  const fs::path file = data_dir / "database.json";
  const io::DatabaseManifest m = io::read_database_manifest(file).value();
  CHECK(m.name == "thesis");
  CHECK(m.scaling == FeatureScaling::log);
  CHECK(m.templates.size() == 7);
  REQUIRE(m.objects.size() == 21);
  for (const io::DatabaseObjectFile& o : m.objects) {
    CAPTURE(o.file);
    CHECK(o.source == EntrySource::example);
    CHECK(fs::path(o.file).filename().string()[0] - '0' == o.template_id);  // named after its template
    const ObjectModel obj = io::read_object(data_dir / o.file).value();
    REQUIRE(obj.intended_templates.size() == 1);
    CHECK(obj.intended_templates[0] == o.template_id);
  }
  CHECK(io::format_database_manifest(m).value() == slurp(file));
  CHECK(io::parse_database_manifest(io::format_database_manifest(m).value(), "x").value() == m);
}

TEST_CASE("database file: write_database and read_database give back the same database") {
  const TemplateDatabase db = io::read_database(data_dir / "database.json").value();
  Scratch s;
  REQUIRE(io::write_database(s.path / "db.json", db).ok());
  // the layout of examples/data: the files there, byte for byte
  CHECK(slurp(s.path / "db.json") == slurp(data_dir / "database.json"));
  CHECK(slurp(s.path / "objects" / "examples" / "4-spray-can.json") ==
        slurp(data_dir / "objects" / "examples" / "4-spray-can.json"));
  const TemplateDatabase back = io::read_database(s.path / "db.json").value();
  REQUIRE(back.entries().size() == db.entries().size());
  for (std::size_t i = 0; i < db.entries().size(); ++i) {
    CAPTURE(i);
    CHECK(io::format_object(back.entries()[i].object).value() == io::format_object(db.entries()[i].object).value());
    CHECK(back.entries()[i].template_id == db.entries()[i].template_id);
    CHECK(back.entries()[i].source == db.entries()[i].source);
  }
  REQUIRE(back.templates().size() == 7);
  for (std::size_t i = 0; i < 7; ++i)
    CHECK(io::format_sequence(back.templates()[i]).value() == io::format_sequence(db.templates()[i]).value());
  CHECK(back.raw_vectors() == db.raw_vectors());
  CHECK(back.scaled_vectors() == db.scaled_vectors());

  SUBCASE("a learned entry, a name that repeats and one that is no file name") {
    TemplateDatabase grown = db;
    ObjectModel o = db.entries()[5].object;  // an example of template 2
    REQUIRE(grown.add({o, 2, EntrySource::learned}).ok());
    REQUIRE(grown.add({o, 2, EntrySource::learned}).ok());
    o.name = "a/b c";
    REQUIRE(grown.add({o, 4, EntrySource::learned}).ok());
    grown.set_scaling(FeatureScaling::log);
    Scratch s2;
    REQUIRE(io::write_database(s2.path / "grown.json", grown).ok());
    const io::DatabaseManifest m = io::read_database_manifest(s2.path / "grown.json").value();
    CHECK(m.scaling == FeatureScaling::log);
    REQUIRE(m.objects.size() == 24);
    CHECK(m.objects[21].file == "objects/learned/2-" + db.entries()[5].object.name + ".json");
    CHECK(m.objects[22].file == "objects/learned/2-" + db.entries()[5].object.name + "-2.json");
    CHECK(m.objects[23].file == "objects/learned/4-a-b-c.json");
    CHECK(m.objects[23].source == EntrySource::learned);
    const TemplateDatabase g = io::read_database(s2.path / "grown.json").value();
    CHECK(g.entries().size() == 31);
    CHECK(g.scaled_vectors() == grown.scaled_vectors());
  }
}

TEST_CASE("database file: bad manifests are refused with the file, the JSON path and the value") {
  const std::string t1 = (data_dir / "templates" / "1-precision-top.sequence.json").generic_string();
  const std::string cork = (data_dir / "objects" / "examples" / "1-cork.json").generic_string();
  const std::string ok_objects = R"([{"file": ")" + cork + R"(", "template": 1}])";
  CHECK(error_of(manifest(ok_objects)) == "ok");

  CHECK(error_of(R"({"format": "wbgrasp-grasp-sequence", "version": 1})") ==
        "db.json: format: must be \"wbgrasp-template-database\", got \"wbgrasp-grasp-sequence\"");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 2})") ==
        "db.json: version: must be an integer from 1 to 1, got 2");
  CHECK(error_of(manifest(ok_objects, R"( "colour": 1,)")) ==
        "db.json: colour: unknown key (allowed: format, version, name, feature_scaling, templates, objects)");
  CHECK(error_of(manifest(ok_objects, R"( "feature_scaling": "zscore",)")) ==
        "db.json: feature_scaling: must be \"raw\", \"log\", \"standardised\" or \"log_standardised\", got \"zscore\"");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "", "templates": ["a"]})") ==
        "db.json: name: must not be empty, got \"\"");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": []})") ==
        "db.json: templates: must list at least one grasp sequence file, got []");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": [3]})") ==
        "db.json: templates[0]: must be a string, got 3");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": ["a", "./a"]})") ==
        "db.json: templates[1]: file listed twice (also at templates[0]), got \"./a\"");
  CHECK(error_of(manifest(R"([{"file": ")" + cork + R"(", "template": 9}])")) ==
        "db.json: objects[0].template: must be an integer from 1 to 7, got 9");
  CHECK(error_of(manifest(R"([{"file": ")" + cork + R"(", "template": 2}])")) ==
        "db.json: objects[0].template: no template in \"templates\" has this id, got 2");
  CHECK(error_of(manifest(R"([{"file": ")" + cork + R"(", "template": 1, "source": "template"}])")) ==
        "db.json: objects[0].source: must be \"example\" or \"learned\" (template objects come from their "
        "sequences), got \"template\"");
  CHECK(error_of(manifest(R"([{"file": ")" + cork + R"(", "template": 1, "weight": 2}])")) ==
        "db.json: objects[0].weight: unknown key for a database object (allowed: file, template, source)");
  CHECK(error_of(manifest(R"([{"template": 1}])")) == "db.json: objects[0].file: missing required key");
  CHECK(error_of(
            manifest(R"([{"file": ")" + cork + R"(", "template": 1}, {"file": ")" + cork + R"(", "template": 1}])")) ==
        "db.json: objects[1].file: file listed twice (also at objects[0].file), got \"" + cork + "\"");
  // a listed file that is missing or bad: its own message, after the manifest's place
  CHECK(error_of(manifest(R"([{"file": "/nowhere/x.json", "template": 1}])")) ==
        "db.json: objects[0].file: /nowhere/x.json: cannot read: No such file or directory");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": [")" + t1 +
                 R"(", ")" + t1 + R"(x"]})") ==
        "db.json: templates[1]: " + t1 + "x: cannot read: No such file or directory");
  CHECK(error_of(R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": [")" + cork +
                 R"("]})") ==
        "db.json: templates[0]: " + cork +
            ": primitives: unknown key (allowed: format, version, name, template, robot, provenance, "
            "object, keyframes)");
  CHECK(error_of("{\"format\": ") ==
        "db.json: invalid JSON at line 1, column 12: syntax error while parsing value - "
        "unexpected end of input; expected '[', '{', or a literal");
}

TEST_CASE("database file: a template given twice, a sequence without its id, paths relative to the manifest") {
  Scratch s;
  const GraspSequence seq = io::read_sequence(data_dir / "templates" / "2-precision-side.sequence.json").value();
  REQUIRE(io::write_sequence(s.path / "a.sequence.json", seq).ok());
  REQUIRE(io::write_sequence(s.path / "b.sequence.json", seq).ok());
  GraspSequence anonymous = seq;
  anonymous.template_id.reset();
  REQUIRE(io::write_sequence(s.path / "c.sequence.json", anonymous).ok());
  auto write =
      [&](const std::string& templates) {
        std::ofstream(s.path / "db.json")
            << R"({"format": "wbgrasp-template-database", "version": 1, "name": "t", "templates": )" + templates + "}";
        const io::Result<TemplateDatabase> db = io::read_database(s.path / "db.json");
        return db ? std::string("ok") : db.error().message;
      };
  const std::string db = (s.path / "db.json").string();
  CHECK(write(R"(["a.sequence.json"])") == "ok");
  CHECK(write(R"(["a.sequence.json", "b.sequence.json"])") ==
        db + ": templates[1]: " + (s.path / "b.sequence.json").string() +
            ": template: template 2 given twice (also at templates[0]), got 2");
  CHECK(write(R"(["c.sequence.json"])") == db + ": templates[0]: " + (s.path / "c.sequence.json").string() +
                                               ": template: missing (a template grasp needs its template id)");
  CHECK(io::read_database(s.path / "none.json").error().message ==
        (s.path / "none.json").string() + ": cannot read: No such file or directory");
}

TEST_CASE("database file: writing refuses a bad manifest and leaves nothing behind") {
  Scratch s;
  io::DatabaseManifest m;
  m.name = "t";
  const io::Result<void> w = io::write_database_manifest(s.path / "db.json", m);
  REQUIRE(!w.ok());
  CHECK(w.error().message ==
        (s.path / "db.json").string() + ": templates: must list at least one grasp sequence file, got []");
  CHECK(fs::is_empty(s.path));
  m.templates = {"a.json"};
  REQUIRE(io::write_database_manifest(s.path / "db.json", m).ok());
  CHECK(io::read_database_manifest(s.path / "db.json").value() == m);
  CHECK(!io::write_database_manifest(s.path / "no" / "db.json", m).ok());
}

}  // namespace selection_database_json_test
