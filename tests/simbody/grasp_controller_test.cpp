// The grasp controller of 7.4 on the real simulator: driven through the palm-top template's own
// keyframes on its own jar, it grasps the jar on the table and lifts it, the controlling parts
// found by the hierarchy and the scene settling by the 21 averages of 9.1.
#include "wbgrasp/control/grasp_controller.hpp"

#include <doctest/doctest.h>

#include <string>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace simbody_grasp_controller_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
const std::string templates = std::string(WBGRASP_SOURCE_DIR) + "/examples/data/templates/";

double lowest_z(const PlacedObject& object, const RigidTransform<double>& X_WO) {
  const RigidTransform<double> X_WM = X_WO * (object.X_WO().inverse() * object.X_WM);
  return detail::lowest_point_z<double>(posed_primitives(object.model, X_WM));
}
}  // namespace

TEST_CASE("GraspController: the palm-top template's keyframes, driven on its own jar, grasp and lift it" *
          doctest::test_suite("physics-long")) {
  const RobotModel& robot = test::humanoid();
  const GraspSequence s = io::read_sequence(templates + "3-palm-top.sequence.json").value();
  const PlacedObject jar = place_on_table(s.object);
  simbody::RobotWorld world(robot, jar);
  const Keyframe& grasp = s.keyframes[1];
  const Keyframe& end = s.keyframes.back();
  world.reset(with_open_hands(robot, grasp.q, grasp.hands), jar.X_WO());

  GraspController controller(robot, jar, LevenbergMarquardt());

  const DriveResult g = controller.drive(world, grasp, 3.0);
  MESSAGE("grasp: settled " << g.settled << " after " << g.time << " s, " << g.steps << " steps, " << g.evaluations
                            << " evaluations, controlling " << g.last.controlling.size() << ", saturation "
                            << g.max_saturation);
  CHECK(g.settled);
  REQUIRE(!g.last.controlling.empty());
  CHECK(g.last.controlling.front() == BodyPart::right_hand);

  const double z0 = lowest_z(jar, world.object_pose());
  const DriveResult l = controller.drive(world, end, 4.0);
  const double z1 = lowest_z(jar, world.object_pose());
  MESSAGE("lift: settled " << l.settled << " after " << l.time << " s, " << l.steps << " steps, " << l.evaluations
                           << " evaluations; lowest point " << z0 << " -> " << z1 << " m (end keyframe "
                           << lowest_z(jar, end.X_WO) << " m)");
  CHECK(l.settled);
  CHECK(z1 > 0.02);
  const auto touching = world.touching_parts();
  CHECK(std::ranges::find(touching, BodyPart::right_hand) != touching.end());
  CHECK(std::ranges::find(touching, BodyPart::table) == touching.end());
}

}  // namespace simbody_grasp_controller_test
