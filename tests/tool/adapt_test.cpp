// wbgrasp adapt and wbgrasp learn (thesis ch. 6): the ranked candidates printed and as JSON, the
// mapped contacts on the object's surface, the labelled choice for the paddle, the candidate counts
// of the group-set readings, --out, bad input, random objects, and learning reproducing the
// shipped coefficients.
#include <doctest/doctest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tool_runner.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace tool_adapt_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const fs::path data_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";
const fs::path objects_dir = data_dir / "objects";
const std::string pawn = (objects_dir / "training" / "1-chess-pawn.json").string();
const std::string paddle7 = (objects_dir / "examples" / "7-paddle.json").string();
const std::string picket_sign = (objects_dir / "training" / "7-picket-sign.json").string();
const std::string serving_tray = (objects_dir / "training" / "7-serving-tray.json").string();
const std::string paddle3 = (objects_dir / "paddle.json").string();
const fs::path shipped_coefficients = data_dir / "adaptation" / "coefficients.json";

const std::vector<std::string> penalty_names{
    "unscaled_template",  "unscaled_object",  "scaled_template", "scaled_object", "part_scaled_template",
    "part_scaled_object", "contact_distance", "awkwardness",     "collision",     "left_out_contacts"};

/// `wbgrasp adapt OBJECT args... --json`, which must succeed; the parsed document.
nlohmann::json adapt_json(const TempDir& t, const std::string& object, std::vector<std::string> args = {}) {
  args.insert(args.begin(), {"adapt", object});
  args.push_back("--json");
  const Run r = run(t.path, args);
  CAPTURE(object);
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  return nlohmann::json::parse(r.out);
}

/// The document's structure: ranks 1.., qualities non-increasing in [0, 1], the ten penalties by
/// name and >= 0, rotations 0/90/-90, a non-empty list of the best candidate's contacts.
void check_document(const nlohmann::json& j) {
  const nlohmann::json& cands = j.at("candidates");
  REQUIRE(!cands.empty());
  CHECK(j.at("candidate_count").get<std::size_t>() == cands.size());
  CHECK(j.at("arm_fits").get<std::size_t>() >= 1);
  CHECK(j.at("arm_fits").get<std::size_t>() <= cands.size());
  double previous = 2;
  std::set<std::size_t> indices;
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const nlohmann::json& c = cands[i];
    CAPTURE(i);
    CHECK(c.at("rank").get<std::size_t>() == i + 1);
    indices.insert(c.at("index").get<std::size_t>());
    const double q = c.at("quality").get<double>();
    CHECK(q >= 0);
    CHECK(q <= 1);
    CHECK(q <= previous);
    previous = q;
    const nlohmann::json& p = c.at("penalties");
    CHECK(p.size() == penalty_names.size());
    for (const std::string& name : penalty_names) {
      CAPTURE(name);
      REQUIRE(p.contains(name));
      CHECK(p.at(name).get<double>() >= 0);
    }
    const int rot = c.at("rotation_deg").get<int>();
    CHECK((rot == 0 || rot == 90 || rot == -90));
    CHECK(c.at("flipped").is_boolean());
    CHECK(!c.at("template_groups").get<std::string>().empty());
    CHECK(!c.at("object_groups").get<std::string>().empty());
  }
  // every enumeration index once: the candidates are a permutation of the enumeration
  CHECK(indices.size() == cands.size());
  CHECK(*indices.rbegin() == cands.size() - 1);
  CHECK(!j.at("best_contacts").empty());
}

/// Every p_O of the best candidate's contacts lies on the object's surface: the object frame
/// taken to the model frame by the placed object's X_MO, then the object's nearest boundary point.
void check_contacts_on_surface(const std::string& object_file, const nlohmann::json& j) {
  const wbgrasp::ObjectModel m = wbgrasp::io::read_object(object_file).value();
  const wbgrasp::PlacedObject placed = wbgrasp::place_on_table(m);
  for (const nlohmann::json& c : j.at("best_contacts")) {
    const auto& v = c.at("p_O");
    const wbgrasp::Vec3<double> p_O(v[0].get<double>(), v[1].get<double>(), v[2].get<double>());
    const wbgrasp::Vec3<double> p_M = placed.X_MO * p_O;
    const wbgrasp::NearestPoint<double> np =
        wbgrasp::nearest_point(placed.model, wbgrasp::RigidTransform<double>::identity(), p_M);
    CAPTURE(object_file);
    CAPTURE(c.dump());
    CHECK(std::abs(np.signed_distance) < 1e-6);
  }
}

}  // namespace

TEST_CASE("adapt: names the chosen template and prints the ranked candidates and the mapped contacts") {
  TempDir t;
  const Run r = run(t.path, {"adapt", pawn});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  // the database's choice for the pawn is template 1; its spool (one primitive) against the pawn's
  // three: the six contiguous runs of the pawn as one group, 3 rotations, 2 flips = 36
  CHECK(r.out.find("chess-pawn") == 0);
  CHECK(r.out.find(": template 1 precision-top, 36 candidates (contiguous-runs group sets), ") != std::string::npos);
  const std::string header = "\nrank  quality   template -> object   rot  flip   penalties (1-10)\n";
  const std::size_t at = r.out.find(header);
  REQUIRE(at != std::string::npos);
  std::istringstream rows(r.out.substr(at + header.size()));
  std::string line;
  double previous = 2;
  int rank = 0;
  while (std::getline(rows, line) && line.rfind("  ... ", 0) != 0) {
    CAPTURE(line);
    std::istringstream in(line);
    std::size_t n = 0;
    double quality = -1;
    std::string groups_T, arrow, groups_N, flip;
    int rot = 1;
    REQUIRE(static_cast<bool>(in >> n >> quality >> groups_T >> arrow >> groups_N >> rot >> flip));
    CHECK(n == static_cast<std::size_t>(++rank));
    CHECK(quality >= 0);
    CHECK(quality <= 1);
    CHECK(quality <= previous);
    previous = quality;
    CHECK(groups_T == "[0]");  // the spool's only group set
    CHECK(groups_N.front() == '[');
    CHECK(groups_N.back() == ']');
    CHECK(arrow == "->");
    CHECK((rot == 0 || rot == 90 || rot == -90));
    CHECK((flip == "yes" || flip == "no"));
    int penalties = 0;
    double p = 0;
    while (in >> p) {
      CHECK(p >= 0);
      ++penalties;
    }
    CHECK(in.eof());  // only numbers after the flip
    CHECK(penalties == 10);
  }
  CHECK(rank == 10);  // --top 10 by default
  CHECK(line == "  ... 26 more (--top, --json)");
  const std::size_t contacts = r.out.find("\nmapped contacts of the best candidate (object frame");
  REQUIRE(contacts != std::string::npos);
  CHECK(r.out.find("\n  keyframe ", contacts) != std::string::npos);
  CHECK(r.out.find(" p_O (", contacts) != std::string::npos);

  // --top: every candidate printed, no "more" line
  const Run all = run(t.path, {"adapt", pawn, "--top", "100"});
  REQUIRE(all.code == 0);
  CHECK(all.out.find("\n  36  ") != std::string::npos);
  CHECK(all.out.find(" more (--top, --json)") == std::string::npos);
}

TEST_CASE("adapt --json: every candidate with its ten penalties and the best's contacts on the object's surface") {
  TempDir t;
  const nlohmann::json j = adapt_json(t, pawn);
  CHECK(j.at("name") == "chess-pawn");
  CHECK(j.at("template") == 1);
  CHECK(j.at("template_name") == "precision-top");
  CHECK(j.at("group_sets") == "contiguous-runs");
  CHECK(j.at("candidate_count") == 36);
  check_document(j);
  check_contacts_on_surface(pawn, j);
  for (const nlohmann::json& c : j.at("candidates")) CHECK(c.at("template_groups") == "[0]");
  for (const nlohmann::json& c : j.at("best_contacts")) {
    CHECK(c.at("part") == "right_hand");  // template 1 is the right hand's pinch
    CHECK(c.at("keyframe").get<int>() >= 1);
  }
  // the text's first row is the document's best candidate
  const Run text = run(t.path, {"adapt", pawn, "--top", "1"});
  REQUIRE(text.code == 0);
  const std::size_t at = text.out.find("\n   1  ");
  REQUIRE(at != std::string::npos);
  std::istringstream row(text.out.substr(at + 1, text.out.find('\n', at + 1) - at - 1));
  std::size_t rank = 0;
  double quality = 0;
  std::string groups_T, arrow, groups_N, flip;
  int rot = 1;
  REQUIRE(static_cast<bool>(row >> rank >> quality >> groups_T >> arrow >> groups_N >> rot >> flip));
  const nlohmann::json& best = j.at("candidates")[0];
  CHECK(quality == doctest::Approx(best.at("quality").get<double>()).epsilon(1e-6));
  CHECK(groups_T == best.at("template_groups"));
  CHECK(groups_N == best.at("object_groups"));
  CHECK(rot == best.at("rotation_deg"));
  CHECK(flip == (best.at("flipped").get<bool>() ? "yes" : "no"));
}

TEST_CASE("adapt: the paddle's labelled optimal choice (handle to handle and blade to board) ranks first") {
  TempDir t;
  const nlohmann::json j = adapt_json(t, paddle7, {"--template", "7"});
  check_document(j);
  check_contacts_on_surface(paddle7, j);
  CHECK(j.at("template") == 7);
  CHECK(j.at("template_name") == "under-arm");
  const nlohmann::json& best = j.at("candidates")[0];
  CHECK(best.at("template_groups") == "[0][1]");
  CHECK(best.at("object_groups") == "[0][1]");
  CHECK(best.at("rotation_deg") == 0);
  CHECK(best.at("flipped") == false);
  CHECK(best.at("penalties").at("left_out_contacts") == 0);
}

TEST_CASE("adapt --group-sets: the candidate counts of functional_groups.hpp's readings") {
  // Template 7's sign and every object here lie flat; the sign, the picket sign and the serving tray
  // along world x, paddle.json (yaw 30 degrees, snapped) along world y: across the sign.
  // Group sets (thesis reading): two primitives [0] [1] [0-1] [0][1] (4); three primitives
  // [0] [1] [2] [0-2], [0][1] [0][1-2] [0-1][2] [1][2] [0][1][2] (9). Contiguous runs add the
  // single groups [0-1] and [1-2] for three primitives (11). One-group sets pair under each of the
  // 3 rotations; two-group sets only where the rotated lines are parallel: 1 rotation along, 2
  // across. The flipped sign lies along the same line (mirrored in x = 0), so the flip doubles
  // every count.
  TempDir t;
  struct Case {
    std::string object;
    std::string rules;
    std::size_t count;
  };
  const std::vector<Case> cases{
      // 2 x 2 primitives: 3 x 3 x 3 one-group + 1 x 1 x 1 two-group = 28, flipped too: 56
      {picket_sign, "thesis", 2 * (3 * 3 * 3 + 1)},
      {picket_sign, "contiguous-runs", 2 * (3 * 3 * 3 + 1)},  // the readings agree for two primitives
      // 2 x 3 along: 3 x 4 x 3 + 1 x 4 x 1 = 40 (the thesis's sign-paddle count), 80 with the flip
      {serving_tray, "thesis", 2 * (3 * 4 * 3 + 1 * 4 * 1)},
      // contiguous runs: 3 x 6 x 3 + 1 x 4 x 1 = 58
      {serving_tray, "contiguous-runs", 2 * (3 * 6 * 3 + 1 * 4 * 1)},
      // 2 x 3 across: 3 x 4 x 3 + 1 x 4 x 2 = 44 (the comment's "lying across ... 44")
      {paddle3, "thesis", 2 * (3 * 4 * 3 + 1 * 4 * 2)},
  };
  for (const Case& c : cases) {
    CAPTURE(c.object);
    CAPTURE(c.rules);
    const nlohmann::json j = adapt_json(t, c.object, {"--template", "7", "--group-sets", c.rules});
    check_document(j);
    CHECK(j.at("group_sets") == c.rules);
    CHECK(j.at("candidate_count").get<std::size_t>() == c.count);
    std::size_t flipped = 0;
    for (const nlohmann::json& k : j.at("candidates")) flipped += k.at("flipped").get<bool>();
    CHECK(2 * flipped == c.count);
  }
  // the thesis reading on the picket sign: every two-group candidate is the 0 rotation (along)
  const nlohmann::json j = adapt_json(t, picket_sign, {"--template", "7", "--group-sets", "thesis"});
  check_contacts_on_surface(picket_sign, j);
  std::size_t two_group = 0;
  for (const nlohmann::json& k : j.at("candidates"))
    if (k.at("template_groups") == "[0][1]") {
      ++two_group;
      CHECK(k.at("object_groups") == "[0][1]");
      CHECK(k.at("rotation_deg") == 0);
    }
  CHECK(two_group == 2);  // unflipped and flipped
}

TEST_CASE("adapt --out: writes the mapped grasp sequence, which demo show reads") {
  TempDir t;
  const fs::path out = t.path / "pawn.sequence.json";
  const Run r = run(t.path, {"adapt", pawn, "--out", out.string()});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.out.find("wrote " + out.string()) != std::string::npos);
  REQUIRE(fs::exists(out));
  const nlohmann::json s = nlohmann::json::parse(slurp(out));
  CHECK(s.at("format") == "wbgrasp-grasp-sequence");
  CHECK(s.at("object").at("name") == "chess-pawn");
  CHECK(s.at("template") == 1);
  const nlohmann::json& p = s.at("provenance");
  CHECK(p.at("tool").get<std::string>().find("adapt") != std::string::npos);
  CHECK(p.at("source").get<std::string>().find("template 1 (") == 0);
  CHECK(p.at("object") == fs::path(pawn).filename().string());
  CHECK(p.at("robot") == "humanoid.json");
  CHECK(p.at("settings").get<std::string>().find("candidate 1 of ") == 0);
  const Run show = run(t.path, {"demo", "show", out.string()});
  CAPTURE(show.err);
  CHECK(show.code == 0);
  CHECK(show.out.find("chess-pawn") != std::string::npos);

  // the output directory missing: exit 2, one line, nothing written
  const fs::path missing = t.path / "no" / "s.json";
  const Run bad = run(t.path, {"adapt", pawn, "--out", missing.string()});
  CHECK(bad.code == 2);
  CHECK(bad.out.empty());
  CHECK(bad.err.find(missing.string() + ": cannot write: the directory") != std::string::npos);
  CHECK(bad.err.find("does not exist") != std::string::npos);
  CHECK(std::count(bad.err.begin(), bad.err.end(), '\n') == 1);
  CHECK(entries(t.path) == std::vector<std::string>{"pawn.sequence.json"});
}

TEST_CASE("adapt and learn: bad input exits 2 with one line naming the file or option and writes nothing") {
  TempDir t;
  spit(t.path / "neg.json", R"({"name": "b", "primitives": [{"shape": "sphere", "radius": -0.01}]})");
  std::string coefficients = slurp(shipped_coefficients);
  const std::string zero = "\"unscaled_object\": 0,";
  REQUIRE(coefficients.find(zero) != std::string::npos);
  coefficients.replace(coefficients.find(zero), zero.size(), "\"unscaled_object\": -0.5,");
  spit(t.path / "negc.json", coefficients);
  spit(t.path / "labels.json", R"({"format": "wbgrasp-adaptation-labels", "version": 1, "group_sets": "contiguous-runs",
    "objects": [{"object": "x.json", "template": 1, "reason": "r", "optimal": [{"template_groups": "[0]"}],
                 "weight": 2}]})");
  const std::string out = (t.path / "out.json").string();
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases{
      {{"adapt", (t.path / "missing.json").string()}, "missing.json: cannot read: No such file or directory"},
      {{"adapt", (t.path / "neg.json").string(), "--out", out},
       "neg.json: primitives[0].radius: must be from 0.0005 to 0.6 m, got -0.01"},
      {{"adapt", pawn, "--template", "9", "--out", out}, "--template: Value 9 not in range 1 to 7"},
      {{"adapt", pawn, "--coefficients", (t.path / "negc.json").string(), "--out", out},
       "negc.json: coefficients.unscaled_object: must be a coefficient >= 0, got -0.5"},
      {{"adapt", pawn, "--group-sets", "nonsense", "--out", out},
       "--group-sets: must be thesis, contiguous-runs or with-gaps, got \"nonsense\""},
      {{"learn", "--labels", (t.path / "labels.json").string(), "--out", out},
       "labels.json: objects[0].weight: unknown key"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.message);
    const Run r = run(t.path, c.args);
    CHECK(r.code == 2);
    CHECK(r.out.empty());
    CHECK(r.err.rfind("wbgrasp: ", 0) == 0);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  }
  CHECK(entries(t.path) == std::vector<std::string>{"labels.json", "neg.json", "negc.json"});
}

TEST_CASE("adapt: works on random objects (wbgrasp object random)") {
  TempDir t;
  const Run g = run(t.path, {"object", "random", "--count", "3", "--seed", "11", "--out", (t.path / "r").string()});
  REQUIRE(g.code == 0);
  const std::vector<std::string> names = entries(t.path / "r");
  REQUIRE(names.size() == 3);
  for (const std::string& name : names) {
    const std::string file = (t.path / "r" / name).string();
    const nlohmann::json j = adapt_json(t, file);  // exit 0: there is always a candidate
    check_document(j);
    check_contacts_on_surface(file, j);
    CHECK(j.at("template").get<int>() >= 1);
    CHECK(j.at("template").get<int>() <= 7);
  }
}

TEST_CASE("learn: the shipped labels reproduce the shipped coefficients file byte for byte") {
  TempDir t;
  const fs::path out = t.path / "c.json";
  const Run r = run(t.path, {"learn", "--out", out.string()});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  CHECK(r.out.find("learned from 35 objects: best candidate acceptable or optimal for 35, ") != std::string::npos);
  CHECK(r.out.find("wrote " + out.string()) != std::string::npos);
  REQUIRE(fs::exists(out));
  // the learning record's "labels" is the labels file's name, "labels.json", in both
  CHECK(slurp(out) == slurp(shipped_coefficients));
}

TEST_CASE("learn --leave-one-out: each object ranked by coefficients learned on the other 34" *
          doctest::test_suite("learning-long")) {
  TempDir t;
  const Run r = run(t.path, {"learn", "--leave-one-out", "--out", (t.path / "c.json").string()});
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  INFO(r.out);
  // the README's out-of-sample figure, the in-sample one: every object left out still ranks an
  // acceptable candidate first (the serving tray did not before the templates' first touches were
  // taken at rest)
  CHECK(r.out.find("leave-one-out (learned on 34, the left-out object ranked): best candidate acceptable or optimal "
                   "for 35 of 35, optimal for 33") != std::string::npos);
  CHECK(r.out.find("unacceptable best when left out") == std::string::npos);
}

}  // namespace tool_adapt_test
