// The keyframe cost of 7.1: each term on its own (zero at the recorded contact, positive off it,
// the 1.27 mm limit and the exemption down to a desired depth, the linear table term), and the
// whole cost on the shipped humanoid at the palm-top template's own keyframes.
#include "wbgrasp/control/keyframe_cost.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace control_keyframe_cost_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid;

namespace {

const std::string templates = std::string(WBGRASP_SOURCE_DIR) + "/examples/data/templates/";

const GraspSequence& palm_top() {
  static const GraspSequence s = io::read_sequence(templates + "3-palm-top.sequence.json").value();
  return s;
}

}  // namespace

TEST_CASE_TEMPLATE("keyframe cost terms: each is zero at its reference and grows off it", S, double, float) {
  using V = Vec3<S>;
  Eigen::Matrix<S, 7, 1> q = Eigen::Matrix<S, 7, 1>::LinSpaced(S(-1), S(1));
  CHECK(arm_angle_cost(q, q) == S(0));
  Eigen::Matrix<S, 7, 1> q2 = q;
  q2[3] += S(0.1);
  CHECK(arm_angle_cost(q2, q) == doctest::Approx(0.01).epsilon(1e-5));

  CHECK(object_position_cost(V(1, 2, 3), V(1, 2, 3)) == S(0));
  CHECK(object_position_cost(V(1, 2, 3), V(1, 2, 3.5)) == doctest::Approx(0.25));

  const Mat3<S> R = Eigen::AngleAxis<S>(S(0.7), V(1, 2, 3).normalized()).toRotationMatrix();
  CHECK(orientation_cost(R, R) == S(0));
  for (double a : {0.1, 0.5, 2.0, 3.1}) {
    const Mat3<S> R2 = Eigen::AngleAxis<S>(S(a), V(0, 1, 1).normalized()).toRotationMatrix() * R;
    CHECK(orientation_cost(R2, R) == doctest::Approx(4 * (1 - std::cos(a))).epsilon(1e-5));
  }

  // 4a: any point on the normal line scores zero; off it, the squared distance to the line
  const V p_O(S(0.1), S(0.3), S(0.05)), n = V(1, 1, 0).normalized();
  CHECK(contact_position_cost(p_O, n, V(p_O + S(0.02) * n)) == doctest::Approx(0).epsilon(1e-6));
  CHECK(contact_position_cost(p_O, n, V(p_O - S(0.005) * n)) == doctest::Approx(0).epsilon(1e-6));
  CHECK(contact_position_cost(p_O, n, V(p_O + S(0.02) * n + V(0, 0, S(0.01)))) == doctest::Approx(1e-4).epsilon(1e-4));
  // 4c: linear in the error along the normal
  CHECK(contact_normal_distance(p_O, n, V(p_O + S(0.02) * n)) == doctest::Approx(0.02).epsilon(1e-5));
  CHECK(contact_distance_cost(S(0.02), S(0.02)) == S(0));
  CHECK(contact_distance_cost(S(-0.002), S(0.003)) == doctest::Approx(0.005).epsilon(1e-5));
  CHECK(contact_distance_cost(S(0.003), S(-0.002)) == doctest::Approx(0.005).epsilon(1e-5));
}

TEST_CASE("keyframe cost terms: penetration is free to 1.27 mm, then the squared excess; desired depths are exempt") {
  const double limit = 0.05 * 0.0254;
  CHECK(limit == doctest::Approx(0.00127));
  CHECK(penetration_cost(0.0, limit) == 0);
  CHECK(penetration_cost(0.00126, limit) == 0);
  CHECK(penetration_cost(0.00227, limit) == doctest::Approx(1e-6));
  CHECK(penetration_cost(0.01127, limit) == doctest::Approx(1e-4));
  // a contact asked to be 5 mm deep is allowed 5 mm, and only the excess beyond counts
  CHECK(penetration_cost(0.005, limit, 0.005) == 0);
  CHECK(penetration_cost(0.006, limit, 0.005) == doctest::Approx(1e-6));
  // a desired depth shallower than the limit does not lower it
  CHECK(penetration_cost(0.001, limit, 0.0005) == 0);
}

TEST_CASE("keyframe cost terms: the table term is linear below the clearance and zero above it") {
  CHECK(table_cost(0.05, 0.03) == 0);
  CHECK(table_cost(0.03, 0.03) == 0);
  CHECK(table_cost(0.02, 0.03) == doctest::Approx(0.01));
  CHECK(table_cost(0.0, 0.03) == doctest::Approx(0.03));
  CHECK(table_cost(-0.01, 0.03) == doctest::Approx(0.04));
}

TEST_CASE("KeyframeCost: the palm-top template's grasp keyframe costs almost nothing at its own recording") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  REQUIRE(s.keyframes.size() >= 3);
  const Keyframe& k = s.keyframes[1];
  KeyframeCost cost(robot, object, k.q, k.X_WO, keyframe_targets(k), false);
  CHECK(cost.size() == 20);
  const Eigen::VectorXd x0 = cost.start();
  const KeyframeCostTerms t = cost.terms(x0);
  MESSAGE("palm-top keyframe 1 at its recording: 4a "
          << t.contact_position << " m^2, 4b " << t.contact_orientation << ", 4c " << t.contact_distance
          << " m, deepest " << t.deepest << " m (" << name_of(t.deepest_part) << " link " << t.deepest_link
          << " against " << (t.deepest_against ? name_of(*t.deepest_against) : "object") << "), total " << t.total);
  CHECK(t.arm == 0);
  CHECK(t.object_position == 0);
  CHECK(t.object_orientation == 0);
  // the recorded contacts: the knuckle lies on the normal through its nearest object point, and
  // the table contact's part point on the object's point (recorded from the simulation: not exact)
  CHECK(t.contact_position < 1e-6);
  CHECK(t.contact_orientation < 0.01);  // the knuckle contact is a window's average (4.3): about 2 degrees
  CHECK(t.contact_distance < 1e-3);
  CHECK(t.penetration == 0);  // the demonstration's own grasp collides by less than 1.27 mm
  CHECK(t.total < 0.1);

  // the variables stand for the configuration, and back
  const auto [q, X] = cost.configuration(x0);
  CHECK((q - k.q).norm() == 0);
  CHECK((X.p - k.X_WO.p).norm() == 0);
  Eigen::VectorXd x1 = x0;
  x1.tail<3>() = Vec3<double>(0.1, -0.2, 0.05);
  x1[16] += 0.03;
  const auto [q1, X1] = cost.configuration(x1);
  CHECK((cost.variables(q1, X1) - x1).norm() < 1e-12);

  // off the recording: moving the object 3 cm raises terms 2 and 4; turning an arm joint raises 1 and 4
  x1 = x0;
  x1[arm_joint_count * 2 + 0] += 0.03;
  const KeyframeCostTerms moved = cost.terms(x1);
  CHECK(moved.object_position == doctest::Approx(9e-4));
  // both contacts (knuckle and table) 3 cm off their normals: about 2 x 9e-4 m^2
  CHECK(moved.contact_position > t.contact_position + 1.5e-3);
  CHECK(moved.total > t.total);
  x1 = x0;
  x1[1] += 0.2;  // the right shoulder
  const KeyframeCostTerms turned = cost.terms(x1);
  CHECK(turned.arm == doctest::Approx(0.04));
  CHECK(turned.total > t.total + 0.04);
}

TEST_CASE("KeyframeCost: a fixed object leaves only the arm angles; bounds are the joint limits") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  const Keyframe& k = s.keyframes[1];
  KeyframeCost cost(robot, object, k.q, k.X_WO, keyframe_targets(k), true);
  CHECK(cost.size() == 14);
  const BoxBounds b = cost.bounds();
  const auto idx = robot.arm_q_indices(Side::right);
  for (std::size_t j = 0; j < 7; ++j) {
    CHECK(b.lower[static_cast<Eigen::Index>(j)] == robot.lower_limits()[idx[j]]);
    CHECK(b.upper[static_cast<Eigen::Index>(j)] == robot.upper_limits()[idx[j]]);
  }
  const auto [q, X] = cost.configuration(cost.start());
  CHECK((X.p - k.X_WO.p).norm() == 0);
  CHECK((q - k.q).norm() == 0);
}

TEST_CASE("KeyframeCost: an object pushed into the hand is penalised past 1.27 mm, and not in the quick pass") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  const Keyframe& k = s.keyframes[1];
  const KeyframeTargets targets = keyframe_targets(k);
  KeyframeCost cost(robot, object, k.q, k.X_WO, targets, false);
  // the palm-top hand is above the jar: raise the jar into the palm
  Eigen::VectorXd x = cost.start();
  double previous = 0;
  for (double up : {0.01, 0.02, 0.03, 0.04}) {
    x[arm_joint_count * 2 + 2] = k.X_WO.p.z() + up;
    const KeyframeCostTerms t = cost.terms(x);
    MESSAGE("jar raised " << up << " m: deepest " << t.deepest << " m, term 5 " << t.penetration);
    CHECK(t.penetration >= previous);
    previous = t.penetration;
  }
  CHECK(previous > 1e-5);
  KeyframeCostOptions quick;
  quick.collisions = false;
  KeyframeCost quick_cost(robot, object, k.q, k.X_WO, targets, false, quick);
  CHECK(quick_cost.terms(x).penetration == 0);
  CHECK(quick_cost.terms(x).total < cost.terms(x).total);
}

TEST_CASE("KeyframeCost: the end keyframe's table term holds the object 3 cm up") {
  const RobotModel& robot = humanoid();
  const GraspSequence& s = palm_top();
  const PlacedObject object = place_on_table(s.object);
  const Keyframe& end = s.keyframes.back();
  REQUIRE(end.kind == KeyframeKind::end);
  const KeyframeTargets targets = keyframe_targets(end);
  CHECK(targets.avoid_table);
  CHECK_FALSE(keyframe_targets(s.keyframes[1]).avoid_table);
  KeyframeCost cost(robot, object, end.q, end.X_WO, targets, false);
  const KeyframeCostTerms lifted = cost.terms(cost.start());
  MESSAGE("palm-top end keyframe: table term " << lifted.table << " m");
  // put the jar back on the table: 3 cm short of the clearance
  const RigidTransform<double> rest = object.X_WO();
  const KeyframeCostTerms down = cost.terms(end.q, RigidTransform<double>{end.X_WO.R, rest.p});
  CHECK(down.table > 0.02);
  CHECK(down.table > lifted.table);
}

TEST_CASE(
    "KeyframeCost: every template keyframe at its own recording, hands open, meets the object by little more than the "
    "limit") {
  // The world's robot never touches the table (its links and the table share contact cliques), so
  // the demonstrations pass through the table top in places: reported here, not asserted.
  const RobotModel& robot = humanoid();
  KeyframeCostOptions object_only;
  object_only.arm_table_collisions = false;
  for (const char* name : {"1-precision-top", "2-precision-side", "3-palm-top", "4-palm-side", "5-two-hand",
                           "6-over-shoulder", "7-under-arm"}) {
    const GraspSequence s = io::read_sequence(templates + name + ".sequence.json").value();
    const PlacedObject object = place_on_table(s.object);
    for (std::size_t i = 1; i < s.keyframes.size(); ++i) {
      const Keyframe& k = s.keyframes[i];
      const Eigen::VectorXd q = with_open_hands(robot, k.q, k.hands);
      KeyframeCost cost(robot, object, q, k.X_WO, keyframe_targets(k), false, object_only);
      const KeyframeCostTerms t = cost.terms(cost.start());
      KeyframeCost with_table(robot, object, q, k.X_WO, keyframe_targets(k), false);
      const KeyframeCostTerms tt = with_table.terms(with_table.start());
      MESSAGE(std::string(name) << " keyframe " << i << ": 4a " << t.contact_position << " m^2, 4b "
                                << t.contact_orientation << ", 4c " << t.contact_distance << " m, deepest " << t.deepest
                                << " m (" << name_of(t.deepest_part) << " link " << t.deepest_link << " against "
                                << (t.deepest_against ? name_of(*t.deepest_against) : "object")
                                << "); with the table: deepest " << tt.deepest << " m (" << name_of(tt.deepest_part)
                                << " link " << tt.deepest_link << ")");
      CHECK(t.deepest < 0.005);
      CHECK(t.contact_position < 1e-4);
      CHECK(t.contact_distance < 0.01);
    }
  }
}

}  // namespace control_keyframe_cost_test
