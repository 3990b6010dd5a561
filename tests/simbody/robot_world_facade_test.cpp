// simbody::RobotWorld: the robot model's world in the core's terms (the World concept), both
// hands under grasp controllers, contacts tagged with body parts.
#include <doctest/doctest.h>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace simbody_robot_world_facade_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
PlacedObject box_at(double x, double y) {
  ObjectModel m;
  m.name = "box";
  m.primitives = {Box{Vec3<double>(0.03, 0.02, 0.015)}};
  m.placement.position_xy = Eigen::Vector2d(x, y);
  return place_on_table(m);
}
}  // namespace

static_assert(World<simbody::RobotWorld>);

TEST_CASE("RobotWorld: a hand commanded to grasp in the air curls every finger to its closed preshape") {
  const RobotModel& robot = test::humanoid();
  simbody::RobotWorld world(robot, box_at(0.0, 0.35));
  world.command_hand(Side::right, {Preshape::l_shape, false, GraspForce::low});
  world.step_to(1.5);
  const auto open = robot.preshape(Side::right, Preshape::l_shape).open;
  const auto err = (robot.hand_angles(Side::right, world.q()) - open).cwiseAbs().eval();
  CHECK(err.maxCoeff() < 0.02);
  world.command_hand(Side::right, {Preshape::l_shape, true, GraspForce::high});
  world.step_to(3.0);
  for (simbody::FingerPhase p : world.finger_phases(Side::right)) CHECK(p == simbody::FingerPhase::closed);
  const auto closed = robot.preshape(Side::right, Preshape::l_shape).closed;
  CHECK((robot.hand_angles(Side::right, world.q()) - closed).cwiseAbs().maxCoeff() < 0.02);
  // the left hand was never commanded: it holds the flat open preshape of the neutral configuration
  const auto flat = robot.preshape(Side::left, Preshape::flat).open;
  CHECK((robot.hand_angles(Side::left, world.q()) - flat).cwiseAbs().maxCoeff() < 0.02);
  // arm targets leave the hands alone
  Eigen::VectorXd q_d = world.q();
  q_d.setZero();
  world.set_joint_targets(q_d);
  world.step_to(3.5);
  CHECK((robot.hand_angles(Side::right, world.q()) - closed).cwiseAbs().maxCoeff() < 0.02);
}

TEST_CASE("RobotWorld: the humanoid at its neutral configuration touches nothing of itself") {
  const RobotModel& robot = test::humanoid();
  simbody::RobotWorld world(robot, box_at(0.0, 0.35));
  world.step_to(0.1);
  for (const simbody::ContactRecord& c : world.simulation().contacts()) {
    CAPTURE(robot.link(c.link).name);
    CHECK(c.kind != simbody::ContactKind::link_link);
  }
}

TEST_CASE("RobotWorld: contacts and events name body parts and the table") {
  const RobotModel& robot = test::humanoid();
  simbody::RobotWorld world(robot, box_at(0.0, 0.35));
  world.step_to(0.2);
  CHECK(world.touching_parts() == std::vector<BodyPart>{BodyPart::table});
  REQUIRE(!world.contact_events().empty());
  CHECK(world.contact_events().front() == simbody::PartEvent{0.0, true, BodyPart::table});
  double fz = 0;
  for (const simbody::PartContact& c : world.contacts()) {
    CHECK(c.part == BodyPart::table);
    fz += c.f_W.z();
  }
  const double mg = place_on_table(box_at(0.0, 0.35).model).mass_M.mass * 9.81;
  CHECK(fz == doctest::Approx(mg).epsilon(0.02));

  world.set_table(false);
  world.step_to(1.0);
  CHECK(world.object_pose().p.z() < -1.0);  // no table: it fell
  bool lost_table = false;
  for (const simbody::PartEvent& e : world.contact_events()) lost_table |= !e.gained && e.part == BodyPart::table;
  CHECK(lost_table);
}

TEST_CASE("RobotWorld: a hand contact's point on the part is in the body part's frame, not the finger link's") {
  const RobotModel& robot = test::humanoid();
  RobotData data(robot);
  forward_kinematics(robot, data, robot.neutral_configuration());
  const int finger = robot.find_link("r_index_distal").value();
  REQUIRE(finger != *robot.part_link(BodyPart::right_hand));  // the frames differ
  const auto& sphere = robot.link(finger).spheres.front();
  const Vec3<double> c_W = data.X_WL[static_cast<std::size_t>(finger)] * sphere.p_LC;
  // a 1 cm ball overlapping the fingertip's sphere by 0.3 mm from above; no gravity, no table
  ObjectModel m;
  m.name = "ball";
  m.primitives = {Sphere{0.01}};
  simbody::WorldOptions options;
  options.gravity = false;
  options.table = false;
  simbody::RobotWorld world(robot, place_on_table(m), options);
  const double overlap = 3e-4;
  world.reset(robot.neutral_configuration(),
              {Mat3<double>::Identity(), c_W + (sphere.radius + 0.01 - overlap) * Vec3<double>::UnitZ()});
  // read at the reset state: the ball is pushed off within milliseconds
  const RigidTransform<double> X_WH = world.part_pose(BodyPart::right_hand);
  const RigidTransform<double> X_WF = world.simulation().link_pose(finger);
  int seen = 0;
  for (const simbody::PartContact& c : world.contacts()) {
    if (c.link != finger) continue;
    ++seen;
    CHECK(c.part == BodyPart::right_hand);
    const Vec3<double> p_W = X_WH * c.p_P;  // the point on the fingertip's sphere
    CHECK(std::abs((p_W - X_WF * sphere.p_LC).norm() - sphere.radius) < 1e-5);
    CHECK((p_W - c.p_W).norm() <= 0.5 * c.depth + 1e-9);
    CHECK(c.depth == doctest::Approx(overlap).epsilon(0.2));
    // read in the finger link's frame instead, the point would be centimetres away
    CHECK((X_WF * c.p_P - p_W).norm() > 0.01);
  }
  CHECK(seen == 1);
}

}  // namespace simbody_robot_world_facade_test
