// The grasp controller's cost of both phases (detail::ControlCost): its residuals square to its
// value; with the smoothing taken to zero, phase 2's form is the keyframe cost's terms 1 and 4
// (collisions and the table off, the object fixed); phase 1's table term; the smoothed distance
// term; and
// Levenberg-Marquardt on phase 2 against the L-BFGS budget the controller used before it.
#include <doctest/doctest.h>

#include <cmath>
#include <string>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/control/grasp_controller.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"

namespace control_control_cost_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid;

namespace {

const GraspSequence& palm_top() {
  static const GraspSequence s =
      io::read_sequence(std::string(WBGRASP_SOURCE_DIR) + "/examples/data/templates/3-palm-top.sequence.json").value();
  return s;
}

// arm angles of q, right arm first (the controller's order)
Eigen::VectorXd arm_vector(const RobotModel& robot, const Eigen::VectorXd& q) {
  Eigen::VectorXd x(2 * static_cast<Eigen::Index>(arm_joint_count));
  Eigen::Index k = 0;
  for (Side s : KeyframeCost<RobotModel>::arm_sides)
    for (Eigen::Index i : robot.arm_q_indices(s)) x[k++] = q[i];
  return x;
}

}  // namespace

TEST_CASE("smoothed_contact_distance_cost: |e| - delta far out, e^2 / (2 delta) near zero, zero at zero") {
  CHECK(smoothed_contact_distance_cost(0.01, 0.01, 0.001) == 0.0);
  CHECK(smoothed_contact_distance_cost(0.0, 0.05, 0.001) == doctest::Approx(0.05 - 0.001).epsilon(1e-3));
  CHECK(smoothed_contact_distance_cost(0.05, 0.0, 0.001) == doctest::Approx(0.05 - 0.001).epsilon(1e-3));
  CHECK(smoothed_contact_distance_cost(0.0, 1e-5, 0.001) == doctest::Approx(1e-10 / 0.002).epsilon(1e-3));
  CHECK(smoothed_contact_distance_cost(0.0, 0.02, 1e-12) == doctest::Approx(contact_distance_cost(0.0, 0.02)));
}

TEST_CASE("ControlCost: residuals square to the value; phase 2's form is terms 1 and 4 of the keyframe cost") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  const Keyframe& k = s.keyframes.back();
  const KeyframeTargets targets = keyframe_targets(k);
  REQUIRE(!targets.contacts.empty());
  KeyframeCostWeights w;
  w.object_position = w.object_orientation = 0;
  detail::ControlCost<RobotModel> p2(robot, k.q, k, targets, {}, {}, k.X_WO, w, 1e-12);
  CHECK(p2.residual_count() == 14 + 12 + 13 * static_cast<Eigen::Index>(targets.contacts.size()) + 1);

  KeyframeCostOptions o;
  o.weights = w;
  o.collisions = false;
  KeyframeTargets no_table = targets;
  no_table.avoid_table = false;
  KeyframeCost<RobotModel> oracle(robot, object, k.q, k.X_WO, no_table, true, o);

  Eigen::VectorXd x = arm_vector(robot, k.q);
  for (double d : {0.0, 0.05, -0.1}) {
    Eigen::VectorXd xd = x;
    xd[1] += d;      // right shoulder
    xd[3] -= d / 2;  // right elbow
    xd[9] += d / 3;  // a left-arm joint
    Eigen::VectorXd r(p2.residual_count());
    p2.residuals(xd, r);
    CHECK(r.squaredNorm() == doctest::Approx(p2(xd)).epsilon(1e-12));
    CHECK(p2(xd) == doctest::Approx(oracle(xd)).epsilon(1e-9));
  }
  // the object pose follows nothing in phase 2: it is the fixed pose given
  CHECK((p2.object_pose(x).p - k.X_WO.p).norm() == 0);
}

TEST_CASE(
    "ControlCost: phase 1's table term is the squared shortfall of the lowest point for a table-avoiding target") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  const Keyframe& k = s.keyframes.back();  // the end keyframe: it avoids the table
  const KeyframeTargets targets = keyframe_targets(k);
  REQUIRE(targets.avoid_table);
  KeyframeTargets on_table = targets;
  on_table.avoid_table = false;
  const KeyframeCostWeights w;
  const double weight = 5e4, clearance = 0.03;
  const detail::TableResidual table{&object.model, object.X_WO().inverse() * object.X_WM, clearance, weight};
  const Eigen::VectorXd x = arm_vector(robot, k.q);
  // no controlling part: the object stays at the pose given; at rest, 1 cm up, 5 cm up
  for (double up : {0.0, 0.01, 0.05}) {
    RigidTransform<double> X = object.X_WO();
    X.p.z() += up;
    detail::ControlCost<RobotModel> without(robot, k.q, k, targets, {}, {}, X, w, 0.001);
    detail::ControlCost<RobotModel> with(robot, k.q, k, targets, {}, {}, X, w, 0.001, table);
    detail::ControlCost<RobotModel> not_avoiding(robot, k.q, k, on_table, {}, {}, X, w, 0.001, table);
    // the keyframe cost's linear term 6 as the oracle of the shortfall
    KeyframeCostOptions o;
    o.collisions = false;
    KeyframeCost<RobotModel> oracle(robot, object, k.q, X, targets, false, o);
    const double shortfall = oracle.terms(k.q, X).table;
    CHECK(shortfall == doctest::Approx(std::max(0.0, clearance - up)).epsilon(1e-9));
    CHECK(with(x) - without(x) == doctest::Approx(weight * shortfall * shortfall).epsilon(1e-9));
    CHECK(not_avoiding(x) == doctest::Approx(without(x)).epsilon(1e-12));
  }
}

TEST_CASE("ControlCost: Levenberg-Marquardt on phase 2 ends lower than L-BFGS's 300 evaluations, in fewer") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const Keyframe& k = s.keyframes.back();
  const KeyframeTargets targets = keyframe_targets(k);
  KeyframeCostWeights w;
  w.object_position = w.object_orientation = 0;
  // phase 2 a 5 mm step up and 2 degrees on from the keyframe's object pose, from the recorded arms
  RigidTransform<double> X = k.X_WO;
  X.p.z() += 0.005;
  X.R = Eigen::AngleAxisd(0.035, Vec3<double>::UnitX()).toRotationMatrix() * X.R;
  detail::ControlCost<RobotModel> p2(robot, k.q, k, targets, {}, {}, X, w, 0.001);
  BoxBounds b{Eigen::VectorXd(14), Eigen::VectorXd(14)};
  Eigen::Index j = 0;
  for (Side sd : KeyframeCost<RobotModel>::arm_sides)
    for (Eigen::Index i : robot.arm_q_indices(sd)) {
      b.lower[j] = robot.lower_limits()[i];
      b.upper[j++] = robot.upper_limits()[i];
    }
  const Eigen::VectorXd x0 = arm_vector(robot, k.q);
  const MinimizationResult lm = LevenbergMarquardt().minimize_residuals(p2, b, x0);
  NloptSettings ns{NloptAlgorithm::lbfgs, 300, 1e-6, 1e-10, 0, 0.1, FiniteDifference::forward};
  const MinimizationResult lb = NloptMinimizer(ns).minimize(p2, b, x0);
  MESSAGE("phase 2 from cost " << p2(x0) << ": LM " << lm.cost << " in " << lm.evaluations << " evaluations ("
                               << std::string(lm.stop == MinimizationStop::converged ? "converged" : "budget")
                               << "), L-BFGS " << lb.cost << " in " << lb.evaluations);
  CHECK(lm.cost < p2(x0));
  CHECK(lm.cost <= lb.cost * (1 + 1e-9));
  CHECK(lm.evaluations < lb.evaluations);
}

}  // namespace control_control_cost_test
