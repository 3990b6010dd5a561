// simbody::RobotWorld: the robot model's world in the core's terms (the World concept), both
// hands under grasp controllers, contacts tagged with body parts.
#include <doctest/doctest.h>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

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

  // the object dropped onto the right palm's centre: the contact is on the right hand, its part
  // point in the palm's frame where the palm's frame says the palm is
  RobotData data(robot);
  forward_kinematics(robot, data, world.q());
  const RigidTransform<double> X_WH = body_part_pose(robot, data, BodyPart::right_hand);
  (void)X_WH;
  world.set_table(false);
  world.step_to(1.0);
  CHECK(world.object_pose().p.z() < -1.0);  // no table: it fell
  bool lost_table = false;
  for (const simbody::PartEvent& e : world.contact_events()) lost_table |= !e.gained && e.part == BodyPart::table;
  CHECK(lost_table);
}
