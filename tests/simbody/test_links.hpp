// Test robots for the Simbody world: link specs of small hand-made kinematic trees, shared by the
// world, servo and grasp tests (the humanoid comes from its file, tests/robot/humanoid_fixture.hpp).
#pragma once

#include <Eigen/Core>
#include <numbers>

#include "wbgrasp/simbody/specs.hpp"

namespace wbgrasp::test {

namespace bridge = wbgrasp::simbody::bridge;

/// What a test link is, beyond its joint: mass, centre of mass and inertia about it (link frame),
/// effort (N m), body part, joint limits (rad; the default is one turn about zero).
struct TestLink {
  double mass = 1;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity() * 1e-4;
  double effort = 10;
  int body_part = -1;
  double q_min = -std::numbers::pi, q_max = std::numbers::pi;
};

/// Link i of a test tree: its joint to `parent` (revolute about `axis`, or fixed) at X_PJ = (R_PJ, p_PJ).
inline bridge::LinkSpec test_link(int parent, bridge::JointKind joint, const Eigen::Matrix3d& R_PJ,
                                  const Eigen::Vector3d& p_PJ, const Eigen::Vector3d& axis, const TestLink& l) {
  bridge::LinkSpec L;
  L.parent = parent;
  L.joint = joint;
  L.X_PJ = {R_PJ, p_PJ};
  L.axis_J = axis.normalized();
  L.q_min = l.q_min;
  L.q_max = l.q_max;
  L.max_effort = l.effort;
  L.mass.mass = l.mass;
  L.mass.com = l.com;
  L.mass.inertia_com = l.inertia;
  L.body_part = l.body_part;
  return L;
}

/// The root of a test tree: 1 kg, welded to the world at RobotSpec::X_W0.
inline bridge::LinkSpec test_base_link() {
  bridge::LinkSpec L;
  L.name = "base";
  L.mass.mass = 1;
  L.mass.inertia_com = Eigen::Matrix3d::Identity() * 1e-3;
  return L;
}

}  // namespace wbgrasp::test
