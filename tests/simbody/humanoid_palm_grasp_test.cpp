// The shipped humanoid in the Simbody world grasps for real: its right hand, preshaped (C) for a
// palm grasp from the top, comes down onto an upright 5 cm cylinder, closes around it under the
// grasp controller (3.3.2) at the high force level, lifts it 10 cm with the arm and holds it 3 s.
// The scenario (planning with the core's inverse kinematics, the phases) is in
// scenario_palm_grasp.hpp, shared with the benchmarks.
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>

#include "../robot/humanoid_fixture.hpp"
#include "scenario_palm_grasp.hpp"

namespace simbody_humanoid_palm_grasp_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
bool has(const std::vector<BodyPart>& parts, BodyPart p) {
  return std::find(parts.begin(), parts.end(), p) != parts.end();
}
}  // namespace

// 120-160 s of wall time in Release on the shared 2-core machine: closing (0.9 s simulated) and holding
// with the thumb and three fingers pressing on the cylinder's mesh run at 0.014-0.07 of real time.
// In the default run (label physics-long); the sanitizer run skips it (10x slower there; the
// shorter grasp and humanoid tests cover the same code).
TEST_CASE(
    "Humanoid palm grasp: the right hand closes on an upright 5 cm cylinder from the top and lifts it 10 cm and holds "
    "it 3 s with less than 0.5 mm of slip" *
    doctest::test_suite("physics-long")) {
  const auto wall0 = std::chrono::steady_clock::now();
  test::PalmGraspScenario s(test::humanoid());
  const test::PalmGraspOptions& o = s.options();
  REQUIRE(s.planned());  // inverse kinematics met the palm point and orientation of every pose
  MESSAGE("cylinder " << 2 * o.radius << " m across, " << o.height << " m tall, " << s.object_mass()
                      << " kg; IK palm errors " << s.approach_pose().palm_error << " " << s.grasp_pose().palm_error
                      << " " << s.lift_pose().palm_error << " m");
  simbody::RobotWorld& w = s.world();
  CHECK(w.touching_parts() == std::vector<BodyPart>{BodyPart::table});

  // down onto the top: the palm touches it, the cylinder still stands on the table
  const test::PhaseTiming approach = s.approach();
  CHECK(has(w.touching_parts(), BodyPart::right_hand));
  CHECK(has(w.touching_parts(), BodyPart::table));
  CHECK(std::abs(s.object_height_gain()) < 0.005);

  // close: every finger stops curling; those that touched press at the high level
  const test::PhaseTiming close = s.close();
  CHECK(s.close_time() >= 0);
  const std::vector<simbody::FingerPhase> phases = w.finger_phases(Side::right);
  const std::vector<double> forces = w.finger_forces(Side::right);
  int pressing = 0;
  for (std::size_t f = 0; f < phases.size(); ++f) {
    CHECK(phases[f] != simbody::FingerPhase::curling);
    if (phases[f] != simbody::FingerPhase::pressing) continue;
    ++pressing;
    CHECK(forces[f] == doctest::Approx(o.hands.high_force).epsilon(0.25));
  }
  CHECK(phases[0] == simbody::FingerPhase::pressing);  // the thumb
  CHECK(pressing >= 3);  // and two fingers at least (three with these numbers: the little finger misses)
  MESSAGE("closed in " << close.simulated_seconds() << " s (no finger curling after " << s.close_time()
                       << " s); finger phases " << static_cast<int>(phases[0]) << static_cast<int>(phases[1])
                       << static_cast<int>(phases[2]) << static_cast<int>(phases[3]) << static_cast<int>(phases[4])
                       << " (2 pressing, 3 closed); forces thumb..little " << forces[0] << " " << forces[1] << " "
                       << forces[2] << " " << forces[3] << " " << forces[4] << " N");

  // lift 10 cm: the table is let go of, the hand holds it
  const test::PhaseTiming lift = s.lift();
  const double lifted = s.object_height_gain();
  CHECK(lifted >= 0.09);
  CHECK(has(w.touching_parts(), BodyPart::right_hand));
  CHECK(!has(w.touching_parts(), BodyPart::table));

  // hold 3 s
  const test::PhaseTiming hold = s.hold(3.0);
  const double held = s.object_height_gain();
  CHECK(s.slip() < 5e-4);  // sticking friction: less than 0.5 mm over the 3 s hold (0.07 mm)
  CHECK(held >= 0.09);
  bool hand = false, table = false;
  for (const simbody::PartContact& c : w.contacts()) {
    hand |= c.part == BodyPart::right_hand;
    table |= c.part == BodyPart::table;
  }
  CHECK(hand);
  CHECK(!table);
  const std::vector<double> held_forces = w.finger_forces(Side::right);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  MESSAGE("lifted " << lifted << " m (the object re-seated by " << s.settle_shift() << " m in the palm's frame in the "
                    << o.lift_settle_seconds << " s after the arm stopped), " << held
                    << " m after the hold; slip in the palm over 3 s " << s.slip() << " m (largest " << s.max_slip()
                    << " m); forces at the end " << held_forces[0] << " " << held_forces[1] << " " << held_forces[2]
                    << " " << held_forces[3] << " " << held_forces[4] << " N");
  MESSAGE("real-time factors: approach " << approach.real_time_factor() << " (" << approach.wall_seconds
                                         << " s wall), closing " << close.real_time_factor() << " ("
                                         << close.wall_seconds << " s), lifting " << lift.real_time_factor() << " ("
                                         << lift.wall_seconds << " s), holding " << hold.real_time_factor() << " ("
                                         << hold.wall_seconds << " s); whole test " << wall << " s wall");
}

}  // namespace simbody_humanoid_palm_grasp_test
