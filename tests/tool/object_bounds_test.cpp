// One object validation for every command (validate_object.hpp's ObjectBounds): the objects a
// mutation run found accepted by some commands and refused by others, and every documented bound
// just inside and just outside, each run through every command that takes an object. A refused
// object gets exit 2 and one line naming the file, the field and the value from each; an accepted
// one is never refused (exit 0, or 1 where a settle did not come to rest) and never an internal
// error.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace tool_object_bounds_test {  // each test file's own: unity batches

using namespace wbgrasp::test;

namespace {

struct Case {
  std::string what;
  std::string primitives;  ///< the JSON list
  std::string pose;        ///< the JSON object; empty: at x 0, y 0.4
  std::string density = "267";
  std::string field;  ///< the refused field's path; empty: accepted
};

std::string object_text(const Case& c) {
  const std::string pose = c.pose.empty() ? R"({"position": [0, 0.4]})" : c.pose;
  return R"({"name": "bounds", "primitives": )" + c.primitives + R"(, "pose": )" + pose + R"(, "density": )" +
         c.density + "}";
}

const std::vector<Case> cases{
    // the three of the mutation run
    {"a box 1e-320 m thick", R"([{"shape": "box", "size": [0.1, 0.1, 1e-320]}])", {}, "267", "primitives[0].size[2]"},
    {"a box 1e9 m long", R"([{"shape": "box", "size": [1e9, 0.1, 0.1]}])", {}, "267", "primitives[0].size[0]"},
    {"a cylinder 1e308 m long",
     R"([{"shape": "cylinder", "radius": 0.02, "length": 1e308}])",
     {},
     "267",
     "primitives[0].length"},
    // a box edge at 1 mm
    {"a card 1.1 mm thick", R"([{"shape": "box", "size": [0.1, 0.1, 0.0011]}])", {}, "267", ""},
    {"a card 0.9 mm thick", R"([{"shape": "box", "size": [0.1, 0.1, 0.0009]}])", {}, "267", "primitives[0].size[2]"},
    // a radius at 0.5 mm (a needle, dense enough for the mass bound)
    {"a needle 0.6 mm in radius", R"([{"shape": "cylinder", "radius": 0.0006, "length": 0.5}])",
     R"({"position": [0, 0.4], "rpy_deg": [0, 90, 0]})", "5000", ""},
    {"a needle 0.49 mm in radius", R"([{"shape": "cylinder", "radius": 0.00049, "length": 0.5}])",
     R"({"position": [0, 0.4], "rpy_deg": [0, 90, 0]})", "5000", "primitives[0].radius"},
    // a dimension at 1.2 m (a rod lying across the table)
    {"a rod 1.19 m long", R"([{"shape": "cylinder", "radius": 0.02, "length": 1.19}])",
     R"({"position": [0, 0.4], "rpy_deg": [0, 90, 0]})", "267", ""},
    {"a rod 1.21 m long", R"([{"shape": "cylinder", "radius": 0.02, "length": 1.21}])",
     R"({"position": [0, 0.4], "rpy_deg": [0, 90, 0]})", "267", "primitives[0].length"},
    // the stack's height at 1.2 m
    {"two boxes 1.19 m tall",
     R"([{"shape": "box", "size": [0.2, 0.2, 0.59]}, {"shape": "box", "size": [0.2, 0.2, 0.6]}])",
     {},
     "267",
     ""},
    {"two boxes 1.21 m tall",
     R"([{"shape": "box", "size": [0.2, 0.2, 0.61]}, {"shape": "box", "size": [0.2, 0.2, 0.6]}])",
     {},
     "267",
     "primitives"},
    // density at 1 and 25,000 kg/m^3
    {"a box at 1 kg/m^3", R"([{"shape": "box", "size": [0.2, 0.2, 0.2]}])", {}, "1", ""},
    {"a box at 0.999 kg/m^3", R"([{"shape": "box", "size": [0.2, 0.2, 0.2]}])", {}, "0.999", "density"},
    {"a cube at 25,000 kg/m^3", R"([{"shape": "box", "size": [0.05, 0.05, 0.05]}])", {}, "25000", ""},
    {"a cube at 25,001 kg/m^3", R"([{"shape": "box", "size": [0.05, 0.05, 0.05]}])", {}, "25001", "density"},
    // mass at 25 kg and 0.5 g (a 0.3 m cube: 24.975 and 25.002 kg; a 1 cm cube: 0.501 and 0.499 g)
    {"a 24.98 kg cube", R"([{"shape": "box", "size": [0.3, 0.3, 0.3]}])", {}, "925", ""},
    {"a 25.002 kg cube", R"([{"shape": "box", "size": [0.3, 0.3, 0.3]}])", {}, "926", "density"},
    {"a 0.501 g cube", R"([{"shape": "box", "size": [0.01, 0.01, 0.01]}])", {}, "501", ""},
    {"a 0.499 g cube", R"([{"shape": "box", "size": [0.01, 0.01, 0.01]}])", {}, "499", "density"},
    // the centre of mass over the table top (x within 0.6 m of the mid-line, y from 0 to 0.8 m)
    {"a ball near the side edge", R"([{"shape": "sphere", "radius": 0.03}])", R"({"position": [0.56, 0.4]})", "267",
     ""},
    {"a ball past the side edge", R"([{"shape": "sphere", "radius": 0.03}])", R"({"position": [0.61, 0.4]})", "267",
     "pose.position[0]"},
    {"a ball near the far edge", R"([{"shape": "sphere", "radius": 0.03}])", R"({"position": [0, 0.76]})", "267", ""},
    {"a ball before the front edge", R"([{"shape": "sphere", "radius": 0.03}])", R"({"position": [0, -0.01]})", "267",
     "pose.position[1]"},
};

const std::vector<std::vector<std::string>> commands{
    {"object", "info"}, {"select"}, {"adapt"}, {"world", "settle", "--seconds", "0.3"}};

}  // namespace

TEST_CASE("object bounds: every command gives each object at and past a bound the same verdict") {
  TempDir t;
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const fs::path file = t.path / "bounds.json";
    spit(file, object_text(c));
    for (const std::vector<std::string>& command : commands) {
      std::vector<std::string> args = command;
      args.insert(args.begin() + (command[0] == "select" || command[0] == "adapt" ? 1 : 2), file.string());
      CAPTURE(command[0]);
      const Run r = run(t.path, args);
      CAPTURE(r.err);
      if (c.field.empty()) {
        CHECK((r.code == 0 || (command[0] == "world" && r.code == 1)));
      } else {
        CHECK(r.code == 2);
        CHECK(r.err.find(file.string() + ": " + c.field + ": ") != std::string::npos);
        CHECK(r.err.find('\n') == r.err.size() - 1);  // one line
        CHECK(r.out.empty());
      }
    }
  }
}

}  // namespace tool_object_bounds_test
