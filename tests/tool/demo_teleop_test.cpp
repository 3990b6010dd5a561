// wbgrasp demo teleop without a display: bad input exits 2 and no X display exits 1, both before
// any window and without writing a stream. (The window itself: demo_teleop_xvfb.sh, label gui.)
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace tool_demo_teleop_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

const std::string jar = R"({"name": "jar", "primitives": [{"shape": "cylinder", "radius": 0.03, "length": 0.08}],
                            "pose": {"position": [0.12, 0.30]}})";

/// DISPLAY unset for the scope (the tool runs with this process's environment).
struct NoDisplay {
  std::optional<std::string> saved;
  NoDisplay() {
    if (const char* d = std::getenv("DISPLAY")) saved = d;
    unsetenv("DISPLAY");
  }
  ~NoDisplay() {
    if (saved) setenv("DISPLAY", saved->c_str(), 1);
  }
  NoDisplay(const NoDisplay&) = delete;
  NoDisplay& operator=(const NoDisplay&) = delete;
};

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("demo teleop: bad input is refused with exit 2 and nothing written") {
  NoDisplay no_display;  // were a window opened, this would turn the exit into 1
  TempDir t;
  spit(t.path / "jar.json", jar);
  const std::string obj = (t.path / "jar.json").string(), out = (t.path / "s.json").string();
  struct Case {
    const char* what;
    std::vector<std::string> args;
    const char* message;
  };
  const std::vector<Case> cases{
      {"a missing object file", {"--object", (t.path / "nope.json").string(), "--out", out}, "nope.json"},
      {"an object that cannot stand on the table",
       {"--object", (t.path / "edge.json").string(), "--out", out},
       "edge.json: pose.position"},
      {"an output directory that does not exist",
       {"--object", obj, "--out", (t.path / "no" / "s.json").string()},
       "does not exist"},
      {"a zero time limit", {"--object", obj, "--out", out, "--max-seconds", "0"}, "--max-seconds: must be"},
      {"a time limit past what a stream may hold", {"--object", obj, "--out", out, "--max-seconds", "601"}, "601"},
      {"a template id out of range",
       {"--object", obj, "--out", out, "--template", "8"},
       "--template: must be from 1 to 7"},
      {"no --out", {"--object", obj}, "--out"},
  };
  spit(t.path / "edge.json", R"({"name": "e", "primitives": [{"shape": "box", "size": [0.1, 0.1, 0.1]}],
                                 "pose": {"position": [0.0, 0.02]}})");
  for (const Case& c : cases) {
    CAPTURE(c.what);
    std::vector<std::string> args{"demo", "teleop"};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const Run r = run(t.path, args);
    CHECK(r.code == 2);
    CHECK(r.err.rfind("wbgrasp: ", 0) == 0);
    CHECK(lines(r.err) == 1);
    CHECK(r.err.find(c.message) != std::string::npos);
    CHECK(!fs::exists(out));
  }
}

TEST_CASE("demo teleop: without an X display it exits 1 with one line and writes no stream") {
  NoDisplay no_display;
  TempDir t;
  spit(t.path / "jar.json", jar);
  const std::string out = (t.path / "s.json").string();
  const Run r = run(t.path, {"demo", "teleop", "--object", (t.path / "jar.json").string(), "--out", out});
  CHECK(r.code == 1);
  CHECK(lines(r.err) == 1);
  CHECK(r.err.find("cannot open the teleoperation window") != std::string::npos);
  CHECK(r.err.find("DISPLAY") != std::string::npos);
  CHECK(!fs::exists(out));
  CHECK(entries(t.path) == std::vector<std::string>{"jar.json"});
}

TEST_CASE("demo teleop: --help lists the keys") {
  TempDir t;
  const Run r = run(t.path, {"demo", "teleop", "--help"});
  CHECK(r.code == 0);
  for (const char* k : {"Tab, 1, 2", "PageUp/PageDown", "r/f, t/g, y/h", "space", "q, Esc"}) {
    CAPTURE(k);
    CHECK(r.out.find(k) != std::string::npos);
  }
}

}  // namespace tool_demo_teleop_test
