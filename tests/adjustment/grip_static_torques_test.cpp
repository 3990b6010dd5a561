// The too_heavy check's static torques (grip_static_torques): the object's weight shared among the
// controlling parts at its centre of mass, and each part's squeeze, the normal force friction needs
// to carry its share, checked against the Jacobian transpose of the contact point taken by finite
// differences of forward kinematics.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/adjustment/adjust_keyframes.hpp"

namespace adjustment_grip_static_torques_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

/// A 2 kg box and a keyframe at the humanoid's neutral configuration with one left-hand contact at
/// the left palm's point, whose outward normal (world) is n_W.
struct Scene {
  PlacedObject object;
  Keyframe k;
  Vec3<double> at_W;
};

Scene scene(const Vec3<double>& n_W) {
  const RobotModel& robot = test::humanoid();
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.1, 0.1, 0.1)}};
  m.density = 2.0 / 0.008;  // 2 kg
  Scene s{place_on_table(m), {}, {}};
  s.k.q = robot.neutral_configuration();
  s.k.X_WO = s.object.X_WO();
  RobotData data(robot);
  forward_kinematics(robot, data, s.k.q);
  const int l = *robot.part_link(BodyPart::left_hand);
  s.at_W = link_pose(data, l) * Vec3<double>(0.01, 0.02, 0.03);
  KeyframeContact c;
  c.part = BodyPart::left_hand;
  c.p_O = s.k.X_WO.inverse() * s.at_W;
  c.n_O = s.k.X_WO.R.transpose() * n_W;
  s.k.contacts = {c};
  return s;
}

/// J^T f for a force f (world) at world point p_W fixed in link l at q: by central differences of
/// the point's position over each configuration entry.
Eigen::VectorXd jacobian_transpose_times(const RobotModel& robot, const Eigen::VectorXd& q, int l,
                                         const Vec3<double>& p_W, const Vec3<double>& f) {
  RobotData data(robot);
  forward_kinematics(robot, data, q);
  const Vec3<double> p_L = link_pose(data, l).inverse() * p_W;
  Eigen::VectorXd tau(q.size());
  const double h = 1e-6;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    Eigen::VectorXd qp = q, qm = q;
    qp[i] += h, qm[i] -= h;
    forward_kinematics(robot, data, qp);
    const Vec3<double> pp = link_pose(data, l) * p_L;
    forward_kinematics(robot, data, qm);
    const Vec3<double> pm = link_pose(data, l) * p_L;
    tau[i] = ((pp - pm) / (2 * h)).dot(f);
  }
  return tau;
}

}  // namespace

TEST_CASE("grip_static_torques: a palm on a vertical face adds the squeeze W / friction along its normal") {
  const RobotModel& robot = test::humanoid();
  const Vec3<double> n(-1, 0, 0);
  const Scene s = scene(n);
  const std::vector<BodyPart> hand{BodyPart::left_hand};
  REQUIRE(s.object.mass_M.mass == doctest::Approx(2.0));
  const Eigen::VectorXd frictionless_squeeze = grip_static_torques(robot, s.object, s.k, hand, 1e12);
  // with unbounded friction no squeeze: the weight at the centre of mass alone, as gravity_torques
  const int l = *robot.part_link(BodyPart::left_hand);
  const std::vector<GravityLoad> weight{{l, s.object.com_W(), 2.0, Vec3<double>::Zero()}};
  const Eigen::VectorXd tau_weight = gravity_torques(robot, s.k.q, weight);
  CHECK((frictionless_squeeze - tau_weight).cwiseAbs().maxCoeff() < 1e-6);
  // at friction 0.5 the palm must press with W / 0.5 = 39.24 N, and the box pushes it back along n
  const Eigen::VectorXd tau = grip_static_torques(robot, s.object, s.k, hand, 0.5);
  const Eigen::VectorXd squeeze = jacobian_transpose_times(robot, s.k.q, l, s.at_W, 2.0 * 9.81 / 0.5 * n);
  CHECK(squeeze.cwiseAbs().maxCoeff() > 1.0);  // the squeeze loads the left arm's joints
  CHECK((tau - tau_weight - squeeze).cwiseAbs().maxCoeff() < 1e-5);
}

TEST_CASE(
    "grip_static_torques: a palm under the object squeezes nothing; a palm on its top presses with the whole share") {
  const RobotModel& robot = test::humanoid();
  const std::vector<BodyPart> hand{BodyPart::left_hand};
  const Scene under = scene(Vec3<double>(0, 0, -1));
  const int l = *robot.part_link(BodyPart::left_hand);
  const std::vector<GravityLoad> weight{{l, under.object.com_W(), 2.0, Vec3<double>::Zero()}};
  CHECK((grip_static_torques(robot, under.object, under.k, hand, 0.75) - gravity_torques(robot, under.k.q, weight))
            .cwiseAbs()
            .maxCoeff() < 1e-9);
  // a palm pressing down on the top face: S = W (0 / friction + 1) = W, along +z
  const Scene top = scene(Vec3<double>(0, 0, 1));
  const Eigen::VectorXd squeeze = jacobian_transpose_times(robot, top.k.q, l, top.at_W, Vec3<double>(0, 0, 2.0 * 9.81));
  CHECK((grip_static_torques(robot, top.object, top.k, hand, 0.75) - gravity_torques(robot, top.k.q, weight) - squeeze)
            .cwiseAbs()
            .maxCoeff() < 1e-5);
}

TEST_CASE("grip_static_torques: two palms share the weight, each its half at its own contact") {
  const RobotModel& robot = test::humanoid();
  Scene s = scene(Vec3<double>(-1, 0, 0));
  RobotData data(robot);
  forward_kinematics(robot, data, s.k.q);
  const int l = *robot.part_link(BodyPart::left_hand), r = *robot.part_link(BodyPart::right_hand);
  const Vec3<double> at_right = link_pose(data, r) * Vec3<double>(0.01, -0.02, 0.03);
  KeyframeContact c = s.k.contacts.front();
  c.part = BodyPart::right_hand;
  c.p_O = s.k.X_WO.inverse() * at_right;
  c.n_O = s.k.X_WO.R.transpose() * Vec3<double>(1, 0, 0);
  s.k.contacts.push_back(c);
  const std::vector<BodyPart> hands{BodyPart::left_hand, BodyPart::right_hand};
  const std::vector<GravityLoad> halves{{l, s.at_W, 1.0, Vec3<double>::Zero()},
                                        {r, at_right, 1.0, Vec3<double>::Zero()}};
  const Eigen::VectorXd tau_halves = gravity_torques(robot, s.k.q, halves);
  CHECK((grip_static_torques(robot, s.object, s.k, hands, 1e12) - tau_halves).cwiseAbs().maxCoeff() < 1e-6);
  // each palm presses with (W / 2) / friction against its face's normal
  const double S = 1.0 * 9.81 / 0.75;
  const Eigen::VectorXd squeeze = jacobian_transpose_times(robot, s.k.q, l, s.at_W, S * Vec3<double>(-1, 0, 0)) +
                                  jacobian_transpose_times(robot, s.k.q, r, at_right, S * Vec3<double>(1, 0, 0));
  CHECK((grip_static_torques(robot, s.object, s.k, hands, 0.75) - tau_halves - squeeze).cwiseAbs().maxCoeff() < 1e-5);
}

}  // namespace adjustment_grip_static_torques_test
