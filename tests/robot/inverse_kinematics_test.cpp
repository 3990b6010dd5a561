#include "wbgrasp/robot/inverse_kinematics.hpp"

#include <doctest/doctest.h>

#include <random>

#include "humanoid_fixture.hpp"

namespace robot_inverse_kinematics_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid;
using wbgrasp::test::random_configuration;

namespace {

struct Targets {
  Vec3<double> palm, elbow;
  Mat3<double> R;
};

Targets targets_of(const RobotModel& m, const VectorX<double>& q, Side s) {
  RobotData d(m);
  forward_kinematics(m, d, q);
  return {palm_point(m, d, s), elbow_point(m, d, s), link_pose(d, m.hand(s).palm).R};
}

}  // namespace

TEST_CASE("solve_arm_ik: recovers reachable palm and elbow targets") {
  const RobotModel& m = humanoid();
  RobotData d(m);
  std::mt19937_64 rng(2005);
  for (bool orientation : {false, true}) {
    CAPTURE(orientation);
    int reached = 0, total = 0, worst_iterations = 0;
    for (int trial = 0; trial < 100; ++trial) {
      for (Side s : both_sides) {
        const VectorX<double> truth = random_configuration(m, rng);
        const Targets t = targets_of(m, truth, s);
        ArmIkRequest req;
        req.side = s;
        req.palm_position = t.palm;
        req.elbow_position = t.elbow;
        if (orientation) req.palm_orientation = t.R;
        const ArmIkResult res = solve_arm_ik(m, d, m.neutral_configuration(), req);
        ++total;
        worst_iterations = std::max(worst_iterations, res.iterations);
        if (!res.reached()) continue;
        ++reached;
        // the README's figure: within 0.1 mm and 1 mrad
        CHECK(res.palm_error < 1e-4);
        CHECK(res.elbow_error < 1e-4);
        if (orientation) CHECK(res.orientation_error < 1e-3);
        // the data holds the answer
        CHECK((palm_point(m, d, s) - t.palm).norm() == doctest::Approx(res.palm_error).epsilon(1e-6));
      }
    }
    MESSAGE("IK reached ", reached, " of ", total, " (orientation ", orientation, "), worst ", worst_iterations,
            " evaluations");
    CHECK(reached == total);  // the README's 200 of 200
  }
}

TEST_CASE("solve_arm_ik: stays within the joint limits and leaves the other joints alone") {
  const RobotModel& m = humanoid();
  RobotData d(m);
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 50; ++trial) {
    ArmIkRequest req;
    req.side = trial % 2 ? Side::left : Side::right;
    // targets anywhere near the table, reachable or not
    req.palm_position = Vec3<double>(std::uniform_real_distribution<double>(-0.6, 0.6)(rng),
                                     std::uniform_real_distribution<double>(-0.4, 0.6)(rng),
                                     std::uniform_real_distribution<double>(-0.1, 0.7)(rng));
    req.starts = 3;
    const VectorX<double> q0 = random_configuration(m, rng);
    const ArmIkResult res = solve_arm_ik(m, d, q0, req);
    VectorX<double> q = q0;
    m.set_arm(req.side, res.angles, q);
    CHECK(m.within_limits(q));
    CHECK(d.q == q);
    CHECK(m.hand_angles(req.side, d.q) == m.hand_angles(req.side, q0));
    CHECK(m.arm_angles(other(req.side), d.q) == m.arm_angles(other(req.side), q0));
  }
}

TEST_CASE("solve_arm_ik: reports failure for unreachable targets") {
  const RobotModel& m = humanoid();
  RobotData d(m);
  ArmIkRequest req;
  req.side = Side::right;
  req.palm_position = Vec3<double>(0.2, 1.5, 0.1);  // 1.7 m in front of the shoulder; the arm is 0.6 m
  const ArmIkResult res = solve_arm_ik(m, d, m.neutral_configuration(), req);
  CHECK_FALSE(res.reached());
  CHECK(res.status != IkStatus::reached);
  CHECK(res.starts_used == req.starts);
  // the best it can do is to point the straight arm at the target
  const Vec3<double> shoulder = link_pose(d, *m.part_link(BodyPart::right_shoulder)).p;
  CHECK(res.palm_error == doctest::Approx((*req.palm_position - shoulder).norm() - 0.58).epsilon(0.01));
  // elbow and palm targets too far apart for the forearm
  ArmIkRequest bad;
  bad.palm_position = Vec3<double>(0.2, 0.3, 0.1);
  bad.elbow_position = Vec3<double>(0.2, -0.3, 0.1);
  CHECK_FALSE(solve_arm_ik(m, d, m.neutral_configuration(), bad).reached());
}

TEST_CASE("solve_arm_ik: the same request gives the same answer") {
  const RobotModel& m = humanoid();
  RobotData d1(m), d2(m);
  ArmIkRequest req;
  req.side = Side::left;
  req.palm_position = Vec3<double>(-0.1, 0.25, 0.08);
  req.elbow_position = Vec3<double>(-0.3, 0.0, 0.1);
  req.seed = 42;
  const ArmIkResult a = solve_arm_ik(m, d1, m.neutral_configuration(), req);
  const ArmIkResult b = solve_arm_ik(m, d2, m.neutral_configuration(), req);
  CHECK(a.angles == b.angles);
  CHECK(a.iterations == b.iterations);
  CHECK(a.status == b.status);
}

TEST_CASE("solve_arm_ik: a palm target alone, from the table's rest pose, is met in a few iterations") {
  const RobotModel& m = humanoid();
  RobotData d(m);
  VectorX<double> q = m.neutral_configuration();
  q[m.arm_q_indices(Side::right)[3]] = 1.5;  // forearm on the table
  ArmIkRequest req;
  req.palm_position = Vec3<double>(0.15, 0.30, 0.10);  // over an object on the table
  ArmIkResult res;
  CHECK(solve_arm_ik(m, d, q, req, res));
  CHECK(res.starts_used == 1);
  CHECK(res.iterations < 30);
  CHECK(res.palm_error <= req.position_tolerance);
}

TEST_CASE("solve_arm_ik: works in float") {
  const RobotModelTpl<float>& m = test::humanoid_as<float>();
  RobotDataTpl<float> d(m);
  ArmIkRequestTpl<float> req;
  req.palm_position = Vec3<float>(0.15f, 0.30f, 0.10f);
  req.position_tolerance = 1e-3f;
  const auto res = solve_arm_ik(m, d, m.neutral_configuration(), req);
  CHECK(res.reached());
}

}  // namespace robot_inverse_kinematics_test
