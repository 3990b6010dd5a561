// The pipeline's algorithms instantiated on the archetypes of their concepts (archetypes.hpp): a
// toy robot that is no RobotModel and a toy world that is no simulator. They compile, run, and
// give what the toys imply.
#include <doctest/doctest.h>

#include <filesystem>

#include "archetypes.hpp"
#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace concepts_algorithms_on_archetypes_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

std::filesystem::path data_dir() { return std::filesystem::path(WBGRASP_SOURCE_DIR) / "examples" / "data"; }

}  // namespace

TEST_CASE("record_demonstration runs on the toy robot in the toy world") {
  const archetype::ToyRobot robot(0);
  archetype::ToyWorld world(0);
  const PlacedObject box = place_on_table(io::read_object(data_dir() / "objects" / "box.json").value());
  DemonstrationStream stream;
  stream.name = "toy";
  StreamSample s0, s1;
  s0.time = 0;
  s0.arm[index_of(Side::right)].palm = Vec3<double>(0.3, 0.4, 0.1);
  s1.time = 0.1;
  s1.arm[index_of(Side::right)].palm = Vec3<double>(0.3, 0.45, 0.1);
  s1.arm[index_of(Side::right)].grasp = true;
  stream.samples = {s0, s1};
  stream.end_time = 0.1;

  const Recording rec = record_demonstration(robot, world, box, stream);
  CHECK(rec.sequence.robot == "toy");
  CHECK(rec.report.ticks == 10);
  // the toy world's only contact is the table's, from start to end: no events, two keyframes
  CHECK(rec.report.candidates.empty());
  REQUIRE(rec.sequence.keyframes.size() == 2);
  CHECK(rec.sequence.keyframes.front().kind == KeyframeKind::start);
  CHECK(rec.sequence.keyframes.back().hands[index_of(Side::right)].grasping);
  CHECK_FALSE(rec.report.held);
  CHECK(rec.report.why_not_held == "the object still touches the table at the end");
}

TEST_CASE("adapt_candidates and map_sequence run on the toy robot") {
  const archetype::ToyRobot robot(0);
  const GraspSequence templ = io::read_sequence(data_dir() / "templates" / "3-palm-top.sequence.json").value();
  const PlacedObject box = place_on_table(io::read_object(data_dir() / "objects" / "box.json").value());
  QualityCoefficients c;
  c.w.fill(1.0);
  const Adaptation a = adapt_candidates(robot, templ, box, c);
  REQUIRE_FALSE(a.candidates.empty());
  CHECK(a.arm_fits >= 1);  // the toy's inverse kinematics and collision sphere were asked
  for (const AdaptationCandidate& cand : a.candidates) CHECK(std::isfinite(cand.quality));
  const GraspSequence mapped = map_sequence(robot, templ, box, a.best()->match);
  CHECK(mapped.keyframes.size() == templ.keyframes.size());
}

}  // namespace concepts_algorithms_on_archetypes_test
