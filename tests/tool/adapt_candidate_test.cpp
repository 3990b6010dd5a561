// wbgrasp adapt --candidate K: --out writes the K-th ranked candidate's mapped sequence (1, the
// best, by default), --json says which candidate was written, and a K that is not a whole number
// from 1 to the number of candidates exits 2 with one line and writes nothing.
#include <doctest/doctest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tool_runner.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace tool_adapt_candidate_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const fs::path objects_dir = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data" / "objects";
// template 1's spool against the pawn's three primitives: 36 candidates (adapt_test.cpp)
const std::string pawn = (objects_dir / "training" / "1-chess-pawn.json").string();
constexpr std::size_t pawn_candidates = 36;

/// `wbgrasp adapt pawn args... --out OUT`, which must succeed; OUT's text.
std::string adapt_out(const TempDir& t, const fs::path& out, std::vector<std::string> args = {}) {
  args.insert(args.begin(), {"adapt", pawn});
  args.insert(args.end(), {"--out", out.string()});
  const Run r = run(t.path, args);
  CAPTURE(r.err);
  REQUIRE(r.code == 0);
  CHECK(r.err.empty());
  REQUIRE(fs::exists(out));
  return slurp(out);
}

}  // namespace

TEST_CASE("adapt --candidate 1: the default output byte for byte") {
  TempDir t;
  const std::string by_default = adapt_out(t, t.path / "default.json");
  const std::string first = adapt_out(t, t.path / "first.json", {"--candidate", "1"});
  CHECK(first == by_default);
  const nlohmann::json s = nlohmann::json::parse(first);
  CHECK(s.at("provenance").at("settings").get<std::string>().find("candidate 1 of 36 by quality") == 0);
  // the text says which candidate it wrote
  const fs::path again = t.path / "again.json";
  const Run r = run(t.path, {"adapt", pawn, "--candidate", "1", "--out", again.string()});
  REQUIRE(r.code == 0);
  CHECK(r.out.find("wrote " + again.string() + " (candidate 1 of 36)\n") != std::string::npos);
}

TEST_CASE("adapt --candidate 2: the second ranked candidate's sequence, which reads back") {
  TempDir t;
  const fs::path out1 = t.path / "1.json", out2 = t.path / "2.json";
  const std::string first = adapt_out(t, out1);
  const std::string second = adapt_out(t, out2, {"--candidate", "2"});
  CHECK(second != first);
  // not only the provenance: the mapped keyframes differ
  const nlohmann::json j1 = nlohmann::json::parse(first), j2 = nlohmann::json::parse(second);
  CHECK(j2.at("keyframes") != j1.at("keyframes"));
  CHECK(j2.at("provenance").at("settings").get<std::string>().find("candidate 2 of 36 by quality") == 0);

  const wbgrasp::io::Result<wbgrasp::GraspSequence> s1 = wbgrasp::io::read_sequence(out1);
  const wbgrasp::io::Result<wbgrasp::GraspSequence> s2 = wbgrasp::io::read_sequence(out2);
  REQUIRE(s1);
  REQUIRE(s2);
  CHECK(s2.value().object.name == "chess-pawn");
  CHECK(s2.value().template_id == 1);
  CHECK(s2.value().keyframes.size() == s1.value().keyframes.size());
  REQUIRE(s2.value().provenance.has_value());
  CHECK(s2.value().provenance->settings.find("candidate 2 of 36 ") == 0);

  // --json: the document's candidate 2 is the one written; its best_contacts stay the best's
  const Run j = run(t.path, {"adapt", pawn, "--candidate", "2", "--out", (t.path / "3.json").string(), "--json"});
  CAPTURE(j.err);
  REQUIRE(j.code == 0);
  const nlohmann::json doc = nlohmann::json::parse(j.out);
  CHECK(doc.at("out") == (t.path / "3.json").string());
  CHECK(doc.at("written_candidate") == 2);
  CHECK(slurp(t.path / "3.json") == second);
  const Run d = run(t.path, {"adapt", pawn, "--json"});
  REQUIRE(d.code == 0);
  const nlohmann::json by_default = nlohmann::json::parse(d.out);
  CHECK(by_default.at("best_contacts") == doc.at("best_contacts"));
  // without --out nothing is written
  CHECK(by_default.at("out").is_null());
  CHECK(by_default.at("written_candidate").is_null());

  // the last candidate is allowed
  const std::string last = adapt_out(t, t.path / "last.json", {"--candidate", std::to_string(pawn_candidates)});
  CHECK(nlohmann::json::parse(last).at("provenance").at("settings").get<std::string>().find("candidate 36 of 36 ") ==
        0);
}

TEST_CASE("adapt --candidate: not a whole number from 1 to the candidates' count exits 2, one line, no file") {
  TempDir t;
  const fs::path out = t.path / "out.json";
  struct Case {
    std::string value;
    std::string message;
  };
  const std::vector<Case> cases{
      {"0", "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got 0"},
      {"x", "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got \"x\""},
      {"37", "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got 37"},
      {"-1", "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got \"-1\""},
      {"2.5", "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got \"2.5\""},
      {"99999999999999999999999",
       "--candidate: must be a whole number from 1 to 36 (there are 36 candidates), got 99999999999999999999999"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.value);
    for (const bool json : {false, true}) {
      CAPTURE(json);
      // "--candidate=-1": CLI11 would take a separate "-1" for an option
      std::vector<std::string> args{"adapt", pawn, "--out", out.string()};
      if (c.value.front() == '-')
        args.push_back("--candidate=" + c.value);
      else
        args.insert(args.end(), {"--candidate", c.value});
      if (json) args.push_back("--json");
      const Run r = run(t.path, args);
      CHECK(r.code == 2);
      CHECK(r.out.empty());
      CHECK(r.err == "wbgrasp: " + c.message + "\n");
      CHECK(!fs::exists(out));
    }
  }
  CHECK(entries(t.path).empty());
}

}  // namespace tool_adapt_candidate_test
