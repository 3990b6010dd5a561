// The value rules of the non-object formats at the commands (issue 13 item 1): a shipped stream,
// sequence, robot, database, labels or coefficients file with one field made bad, given to each
// command that reads it, gets exit 2 and one line on stderr naming the file and the field; a
// database whose templates' joint vectors are not the robot's length gets the same from adapt and
// learn (which put the two together) instead of an internal error.
#include <doctest/doctest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace tool_format_bounds_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const fs::path data_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";
const std::string pawn = (data_dir / "objects" / "training" / "1-chess-pawn.json").string();
const std::string jar_stream = (data_dir / "templates" / "3-palm-top.stream.json").string();

/// The JSON file `from` with the value at JSON pointer `pointer` replaced by the JSON text
/// `value` (removed when empty), written to `to` (the files a database or labels file lists made
/// absolute); returns `to` as a string.
std::string write_mutated(const fs::path& from, const std::string& pointer, const std::string& value,
                          const fs::path& to) {
  nlohmann::json d = nlohmann::json::parse(slurp(from));
  // the files a database or labels file lists, made absolute: the copy is elsewhere
  const fs::path dir = from.parent_path();
  if (d.contains("templates"))
    for (nlohmann::json& f : d["templates"]) f = (dir / f.get<std::string>()).lexically_normal().string();
  if (d.contains("objects"))
    for (nlohmann::json& o : d["objects"]) {
      if (o.contains("file")) o["file"] = (dir / o["file"].get<std::string>()).lexically_normal().string();
      if (o.contains("object")) o["object"] = (dir / o["object"].get<std::string>()).lexically_normal().string();
    }
  const nlohmann::json::json_pointer p(pointer);
  std::string text;
  if (value.empty()) {
    nlohmann::json& parent = d.at(p.parent_pointer());
    if (parent.is_array())
      parent.erase(static_cast<std::size_t>(std::stoul(p.back())));
    else
      parent.erase(p.back());
    text = d.dump(1);
  } else {
    d.at(p) = "@@mutated@@";
    text = d.dump(1);
    const std::string marker = "\"@@mutated@@\"";
    text.replace(text.find(marker), marker.size(), value);
  }
  spit(to, text);
  return to.string();
}

/// A database manifest at `to` listing the given sequence files (absolute paths) and no objects.
std::string write_database(const fs::path& to, const std::vector<std::string>& templates) {
  nlohmann::json m{{"format", "wbgrasp-template-database"}, {"version", 1}, {"name", "bounds"}};
  m["templates"] = templates;
  spit(to, m.dump(1));
  return to.string();
}

struct Case {
  std::string what;
  std::vector<std::string> args;  ///< the command; "@" is the mutated file
  fs::path file;                  ///< the shipped file mutated
  std::string pointer, value;
  std::string field;  ///< the JSON path the message names after the file
};

}  // namespace

TEST_CASE("format bounds: each command refuses a bad field of each format with exit 2 and one line") {
  const fs::path templates = data_dir / "templates";
  const fs::path adaptation = data_dir / "adaptation";
  const fs::path robot = data_dir / "robot" / "humanoid.json";
  const std::vector<Case> cases{
      {"a stream sample at 1e999 s",
       {"demo", "record", "@", "--object", pawn, "--out", "out.json"},
       templates / "3-palm-top.stream.json",
       "/samples/1/t",
       "1e999",
       "samples[1].t"},
      {"a stream palm angle out of range",
       {"demo", "record", "@", "--object", pawn, "--out", "out.json"},
       templates / "3-palm-top.stream.json",
       "/samples/0/right/palm_rpy_deg/2",
       "1000",
       "samples[0].right.palm_rpy_deg[2]"},
      {"a stream's template out of range",
       {"demo", "record", "@", "--object", pawn, "--out", "out.json"},
       templates / "3-palm-top.stream.json",
       "/template",
       "8",
       "template"},
      {"a sequence keyframe angle at 1e999",
       {"demo", "show", "@"},
       templates / "3-palm-top.sequence.json",
       "/keyframes/1/q/5",
       "1e999",
       "keyframes[1].q[5]"},
      {"a sequence keyframe one angle short",
       {"demo", "show", "@"},
       templates / "3-palm-top.sequence.json",
       "/keyframes/1/q/47",
       "",
       "keyframes[1].q"},
      {"a sequence keyframe before the one before",
       {"demo", "show", "@"},
       templates / "3-palm-top.sequence.json",
       "/keyframes/2/time",
       "1",
       "keyframes[2].time"},
      {"a sequence contact force below 0",
       {"demo", "show", "@"},
       templates / "3-palm-top.sequence.json",
       "/keyframes/1/contacts/0/force",
       "-1",
       "keyframes[1].contacts[0].force"},
      {"a robot link of mass 0",
       {"adapt", pawn, "--robot", "@"},
       robot,
       "/links/3/inertial/mass",
       "0",
       "links[3].inertial.mass"},
      {"a robot arm of six joints",
       {"adapt", pawn, "--robot", "@"},
       robot,
       "/wbgrasp/arms/left/joints/6",
       "",
       "wbgrasp.arms.left.joints"},
      {"a robot joint limit at 1e999",
       {"demo", "record", jar_stream, "--object", pawn, "--out", "o.json", "--robot", "@"},
       robot,
       "/joints/5/limit/lower_deg",
       "1e999",
       "joints[5].limit.lower_deg"},
      {"a database object of template 9",
       {"select", pawn, "--database", "@"},
       data_dir / "database.json",
       "/objects/0/template",
       "9",
       "objects[0].template"},
      {"a database object of template 9 (adapt)",
       {"adapt", pawn, "--database", "@"},
       data_dir / "database.json",
       "/objects/0/template",
       "9",
       "objects[0].template"},
      {"a coefficient below 0",
       {"adapt", pawn, "--coefficients", "@"},
       adaptation / "coefficients.json",
       "/coefficients/collision",
       "-1",
       "coefficients.collision"},
      {"a learning record with more optimal than acceptable",
       {"adapt", pawn, "--coefficients", "@"},
       adaptation / "coefficients.json",
       "/learned/best_optimal",
       "36",
       "learned.best_optimal"},
      {"a labelled object of template 8",
       {"learn", "--labels", "@"},
       adaptation / "labels.json",
       "/objects/0/template",
       "8",
       "objects[0].template"},
      {"a label rotation of 45 deg",
       {"learn", "--labels", "@"},
       adaptation / "labels.json",
       "/objects/0/optimal/0/rotation",
       "45",
       "objects[0].optimal[0].rotation"},
  };
  TempDir t;
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const fs::path to = t.path / c.file.filename();
    const std::string file = write_mutated(c.file, c.pointer, c.value, to);
    std::vector<std::string> args = c.args;
    for (std::string& a : args)
      if (a == "@") a = file;
    const Run r = run(t.path, args);
    CAPTURE(r.err);
    CHECK(r.code == 2);
    CHECK(r.err.starts_with("wbgrasp: " + file + ": " + c.field + ": "));
    CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
  }
}

TEST_CASE("format bounds: adapt and learn refuse a database whose keyframes are not the robot's length") {
  TempDir t;
  // the shipped palm-top template with one joint angle fewer in every keyframe: a sequence for another robot
  nlohmann::json s = nlohmann::json::parse(slurp(data_dir / "templates" / "3-palm-top.sequence.json"));
  for (nlohmann::json& k : s["keyframes"]) k["q"].erase(k["q"].size() - 1);
  const fs::path seq = t.path / "3-short.sequence.json";
  spit(seq, s.dump(1));
  // demo show has no robot: the sequence reads
  CHECK(run(t.path, {"demo", "show", seq.string()}).code == 0);
  const std::string db = write_database(t.path / "db.json", {seq.string()});
  const std::string expected = "wbgrasp: " + db + ": templates[0]: " + seq.string() +
                               ": keyframes[0].q: must have the robot's 48 joint angles, got 47\n";
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"adapt", pawn, "--database", db, "--template", "3"},
        std::vector<std::string>{"learn", "--database", db}}) {
    CAPTURE(args[0]);
    const Run r = run(t.path, args);
    CHECK(r.code == 2);
    CHECK(r.err == expected);
    CHECK(r.out.empty());
  }
}

}  // namespace tool_format_bounds_test
