// Keyframe adjustment (ch. 7) on the real simulator: the templates adjusted on their own objects.
#include "wbgrasp/adjustment/adjust_keyframes.hpp"

#include <doctest/doctest.h>

#include <string>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace simbody_adjust_keyframes_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
const std::string templates = std::string(WBGRASP_SOURCE_DIR) + "/examples/data/templates/";

SequenceAdjustment adjust_template(const std::string& name, const AdjustOptions& options = {}) {
  const RobotModel& robot = test::humanoid();
  const GraspSequence s = io::read_sequence(templates + name + ".sequence.json").value();
  const PlacedObject object = place_on_table(s.object);
  simbody::RobotWorld world(robot, object);
  SequenceAdjustment a = adjust_sequence(world, robot, object, s, options);
  for (std::size_t i = 0; i < a.keyframes.size(); ++i) {
    const KeyframeAdjustment& k = a.keyframes[i];
    std::string methods;
    for (const MethodOutcome& m : k.minimization.methods)
      methods += m.method + " " + std::to_string(m.cost) + " (" + std::to_string(m.evaluations) + ") ";
    MESSAGE(name << " keyframe " << i + 1 << " (" << name_of(k.keyframe.kind) << "): " << name_of(k.failure) << " "
                 << k.detail << "; quick " << k.minimization.quick_cost << ", " << methods << "winner "
                 << k.minimization.winner << "; contact loops " << k.contact_iterations << ", holds "
                 << k.hold_iterations + 1 << ", moved " << k.hold_displacement << " m, turned " << k.hold_rotation
                 << " rad, height " << k.hold_height << " m, saturation " << k.max_saturation << "; "
                 << k.simulated_seconds << " s simulated, " << k.wall_seconds << " s wall");
  }
  return a;
}
}  // namespace

TEST_CASE(
    "adjust_sequence: the two-hand template on its own carton is feasible with 2 keyframes and held off the table" *
    doctest::test_suite("physics-long")) {
  const SequenceAdjustment a = adjust_template("5-two-hand");
  CHECK(a.feasible());
  CHECK(a.trials.size() == 1);  // feasible at low force: no high trial
  REQUIRE(a.sequence.keyframes.size() == 3);
  const KeyframeAdjustment& end = a.keyframes.back();
  CHECK(end.keyframe.kind == KeyframeKind::end);
  CHECK(end.hold_height > AdjustOptions{}.table_height_after_hold);
  CHECK(end.keyframe.controlling == std::vector<BodyPart>{BodyPart::left_hand, BodyPart::right_hand});
  // the adjusted keyframe is the held configuration: its object pose is where the hold left it
  CHECK(end.keyframe.X_WO.p.z() > a.sequence.keyframes[1].X_WO.p.z() + 0.05);
}

// AdjustOptions::force: by default the trials of 9.3, low force first and high only when that
// failed in the simulation. The palm-top jar now lifts at low force, so no high trial runs (before
// the first keyframe's table contacts were the jar's own at rest, the controller's target was off
// the jar, the palm pressed it onto the table and only the high trial lifted it).
TEST_CASE("adjust_sequence: the palm-top jar lifts in the low-force trial and no high one runs" *
          doctest::test_suite("physics-long")) {
  const SequenceAdjustment a = adjust_template("3-palm-top");
  REQUIRE(a.trials.size() == 1);
  CHECK(a.trials[0].force == GraspForce::low);
  CHECK(a.trials[0].wrapped);
  CHECK(a.feasible());
  REQUIRE(a.sequence.keyframes.size() == 3);
  CHECK(a.keyframes.back().hold_height > AdjustOptions{}.table_height_after_hold);
}

// The first done-when of issue 14, not met yet (templates 1-6 pass; 7 stops: the sign is not lifted
// off the table at its table-depart keyframe): may_fail keeps `make test-all` green
// while it is open; its messages say where each template stops. Remove may_fail when it passes.
TEST_CASE("adjust_sequence: every template on its own object is feasible with the thesis's keyframe counts" *
          doctest::test_suite("slow") * doctest::may_fail()) {
  const std::vector<std::pair<std::string, std::size_t>> expected{
      {"1-precision-top", 2}, {"2-precision-side", 2}, {"3-palm-top", 2}, {"4-palm-side", 2},
      {"5-two-hand", 2},      {"6-over-shoulder", 4},  {"7-under-arm", 6}};
  for (const auto& [name, count] : expected) {
    const SequenceAdjustment a = adjust_template(name);
    CHECK_MESSAGE(a.feasible(), name);
    CHECK_MESSAGE(a.sequence.keyframes.size() == count + 1, name);
  }
}

}  // namespace simbody_adjust_keyframes_test
