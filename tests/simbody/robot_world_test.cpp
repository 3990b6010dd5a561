// The shipped humanoid in Simbody: one description drives the core's kinematics and the
// simulator's bodies, which must agree.
#include <doctest/doctest.h>

#include <random>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/simbody/make_world.hpp"

namespace simbody_robot_world_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
PlacedObject small_box() {
  ObjectModel m;
  m.name = "box";
  m.primitives = {Box{Vec3<double>(0.03, 0.02, 0.015)}};
  m.placement.position_xy = Eigen::Vector2d(0.0, 0.35);
  return place_on_table(m);
}
}  // namespace

TEST_CASE("make_world: Simbody's body frames equal the core's forward kinematics to 1e-9 m") {
  const RobotModel& robot = test::humanoid();
  simbody::Simulation world = simbody::make_simulation(robot, small_box());
  REQUIRE(world.num_links() == robot.link_count());
  REQUIRE(world.num_q() == robot.configuration_size());
  RobotData data(robot);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0, 1);
  double worst_p = 0, worst_R = 0;
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd q(robot.configuration_size());
    for (Eigen::Index j = 0; j < q.size(); ++j)
      q[j] = robot.lower_limits()[j] + u(rng) * (robot.upper_limits()[j] - robot.lower_limits()[j]);
    forward_kinematics(robot, data, q);
    world.reset(q, small_box().X_WO());
    for (int i = 0; i < robot.link_count(); ++i) {
      const RigidTransform<double> sim = world.link_pose(i);
      worst_p = std::max(worst_p, (sim.p - data.X_WL[static_cast<std::size_t>(i)].p).norm());
      worst_R = std::max(worst_R, (sim.R - data.X_WL[static_cast<std::size_t>(i)].R).norm());
    }
  }
  CHECK(worst_p < 1e-9);
  CHECK(worst_R < 1e-9);
}

TEST_CASE("make_world: the object body's frame is the object frame of 3.4.2") {
  const PlacedObject box = small_box();
  simbody::Simulation world = simbody::make_simulation(test::humanoid(), box);
  const RigidTransform<double> X_WO = world.object_pose();
  CHECK((X_WO.p - box.com_W()).norm() < 1e-12);
  CHECK((X_WO.R - box.X_WO().R).norm() < 1e-12);
}

}  // namespace simbody_robot_world_test
