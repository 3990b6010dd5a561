// The robustness run (label robustness-long, in the default run, not in the sanitizer run): 1,000
// random objects of a fixed seed through every command that takes an object and does not simulate
// (object info, select, adapt), each run with a time limit; outcomes counted by exit code. No
// command may end with an internal error (3), a signal or a time-out, and every refusal names its
// reason on one line. (world settle's run over random objects is world_settle_random_test.cpp.)
#include <doctest/doctest.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace tool_robustness_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

TEST_CASE("robustness: 1000 random objects through object info and select and adapt with no internal error or hang" *
          doctest::test_suite("robustness-long")) {
  TempDir t;
  const Run g =
      run(t.path, {"object", "random", "--count", "1000", "--seed", "2027", "--out", (t.path / "r").string()});
  REQUIRE_MESSAGE(g.code == 0, g.err);
  const std::vector<std::string> names = entries(t.path / "r");
  REQUIRE(names.size() == 1000);
  const std::vector<std::vector<std::string>> commands{{"object", "info"}, {"select"}, {"adapt"}};
  std::map<std::string, std::map<int, int>> outcomes;  // command -> exit code -> count
  for (const std::string& name : names) {
    const std::string file = (t.path / "r" / name).string();
    for (const std::vector<std::string>& command : commands) {
      std::vector<std::string> args = command;
      args.push_back(file);
      const Run r = run(t.path, args, 60);
      ++outcomes[command[0]][r.code];
      CAPTURE(name);
      CAPTURE(command[0]);
      CAPTURE(r.err);
      CHECK(r.code != 3);
      CHECK(r.code >= 0);
      CHECK(r.code < 124);  // neither timed out nor killed by a signal
      if (r.code != 0) {
        CHECK(!r.err.empty());
        CHECK(r.err.find('\n') == r.err.size() - 1);
      }
    }
  }
  for (const auto& [command, codes] : outcomes) {
    std::printf("robustness, %s over 1000 random objects (seed 2027):", command.c_str());
    for (const auto& [code, n] : codes) std::printf(" exit %d: %d", code, n);
    std::printf("\n");
  }
  // random objects are drawn inside the bounds: every one is taken by every command
  CHECK(outcomes["object"][0] == 1000);
  CHECK(outcomes["select"][0] == 1000);
  CHECK(outcomes["adapt"][0] == 1000);
}

}  // namespace tool_robustness_test
