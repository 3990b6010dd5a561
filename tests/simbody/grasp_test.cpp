// The hand grasp controller of thesis 3.3.2 and the contact events in the Simbody world: a
// three-fingered gripper on a servoed three-joint arm closes around an upright cylinder, lifts it
// 10 cm with the arm and holds it.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "test_links.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace simbody_grasp_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace bridge = wbgrasp::simbody::bridge;
using V = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDensity = 267;                       // kg/m^3, DESIGN.md
constexpr int kUpperArm = 1, kForearm = 2, kHand = 3;  // body parts of the test robot

// the arm: a shoulder at kShoulder, upper arm and forearm along their link y axes, joints about x
const V kShoulder(0, 0, 0.35);
constexpr double kUpper = 0.3, kFore = 0.25;
constexpr double kFingerLink = 0.03, kFingerBase = 0.045;  // m: phalanx length, finger base off the palm axis

bridge::LinkSpec revolute(int parent, const M3& R_PJ, const V& p_PJ, const V& axis, double mass, const V& com,
                          double effort, int body_part) {
  return test::test_link(
      parent, bridge::JointKind::revolute, R_PJ, p_PJ, axis,
      {.mass = mass, .com = com, .inertia = M3::Identity() * mass * 1e-4, .effort = effort, .body_part = body_part});
}

struct Gripper {
  bridge::RobotSpec robot;
  bridge::HandSpec hand;
};

/// Arm links 1-3 (shoulder, elbow, wrist about x), the palm on link 3, three fingers of three
/// bend joints at 120 degrees around the palm's downward axis, each phalanx two spheres.
Gripper gripper() {
  Gripper g;
  bridge::RobotSpec& r = g.robot;
  r.X_W0.p = kShoulder;
  r.links.push_back(test::test_base_link());
  r.links.push_back(revolute(0, M3::Identity(), V::Zero(), V::UnitX(), 1.0, V(0, 0.15, 0), 11.3, kUpperArm));
  r.links.push_back(revolute(1, M3::Identity(), V(0, kUpper, 0), V::UnitX(), 0.7, V(0, 0.12, 0), 8.0, kForearm));
  r.links.push_back(revolute(2, M3::Identity(), V(0, kFore, 0), V::UnitX(), 0.3, V(0, 0, -0.01), 4.0, kHand));
  r.links[3].spheres = {{V(0, 0, -0.01), 0.015}};  // the palm
  r.links[3].group = 7;
  const int palm = 3;
  const double efforts[3] = {0.6, 0.4, 0.3};
  for (int f = 0; f < 3; ++f) {
    const double phi = 2 * kPi * f / 3;
    bridge::FingerSpec finger;
    for (int k = 0; k < 3; ++k) {
      // joint frame: x out from the palm axis, y tangent; turning about +y curls the finger inward
      const M3 R = k == 0 ? M3(Eigen::AngleAxisd(phi, V::UnitZ())) : M3::Identity();
      const V p = k == 0 ? V(kFingerBase * std::cos(phi), kFingerBase * std::sin(phi), -0.01) : V(0, 0, -kFingerLink);
      const int parent = k == 0 ? palm : static_cast<int>(r.links.size()) - 1;
      bridge::LinkSpec L = revolute(parent, R, p, V::UnitY(), 0.02, V(0, 0, -0.015), efforts[k], kHand);
      L.mass.inertia_com = M3(V(2e-6, 2e-6, 5e-7).asDiagonal());
      L.q_min = -0.2;
      L.q_max = 1.6;
      L.group = 7;
      const double rs = k == 2 ? 0.008 : 0.007;
      L.spheres = {{V(0, 0, -0.012), rs}, {V(0, 0, -0.026), rs}};
      L.name = "finger" + std::to_string(f) + "_" + std::to_string(k);
      finger.links.push_back(static_cast<int>(r.links.size()));
      g.hand.links.push_back(static_cast<int>(r.links.size()));
      r.links.push_back(L);
    }
    g.hand.fingers.push_back(finger);
  }
  const int n = static_cast<int>(g.hand.links.size());
  g.hand.open = Eigen::VectorXd::Zero(n);
  g.hand.closed = Eigen::VectorXd::Constant(n, 1.2);
  g.hand.close_rate = 0.5;
  return g;
}

/// Arm angles that put the wrist at height z above the table, y_wrist in front of the shoulder,
/// with the palm level (elbow up).
Eigen::Vector3d arm_ik(double y_wrist, double z) {
  const double Y = y_wrist - kShoulder.y(), Z = z - kShoulder.z();
  const double D = (Y * Y + Z * Z - kUpper * kUpper - kFore * kFore) / (2 * kUpper * kFore);
  const double q2 = -std::acos(D);
  const double q1 = std::atan2(Z, Y) - std::atan2(kFore * std::sin(q2), kUpper + kFore * std::cos(q2));
  return {q1, q2, -(q1 + q2)};
}

bridge::ObjectSpec cylinder(double r, double half_length) {
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::cylinder;
  p.radius = r;
  p.half_length = half_length;
  bridge::ObjectSpec o;
  o.primitives = {p};
  const double vol = kPi * r * r * 2 * half_length;
  o.mass.mass = kDensity * vol;
  const double ixx = vol * (3 * r * r + 4 * half_length * half_length) / 12;
  o.mass.inertia_com = kDensity * M3(V(ixx, ixx, vol * r * r / 2).asDiagonal());
  return o;
}

Eigen::VectorXd configuration(const Eigen::Vector3d& arm, const Eigen::VectorXd& hand) {
  Eigen::VectorXd q(3 + hand.size());
  q << arm, hand;
  return q;
}

/// The object's origin in the palm frame.
V in_palm(const simbody::Simulation& w) {
  const RigidTransform<double> X_WP = w.link_pose(3);
  return X_WP.R.transpose() * (w.object_pose().p - X_WP.p);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool touches(const std::vector<simbody::PartTouch>& parts, simbody::ContactKind kind, int id) {
  for (const simbody::PartTouch& p : parts)
    if (p.part.kind == kind && p.part.id == id) return true;
  return false;
}
}  // namespace

/// What the gripper scenario measured.
struct GripResult {
  double rest_height = 0;      ///< m, the cylinder's centre on the table before the grasp
  std::vector<double> forces;  ///< N, each finger's grip at the end of the close
  double lifted = 0;           ///< m
  double slip = 0;             ///< m, largest displacement in the palm over the 3 s hold
  double creep = 0;            ///< m/s, mean speed in the palm over the hold's last 2 s
  bool held = false;           ///< touching the hand, not the table, at the end of the hold
};

/// Three fingers close around an upright cylinder (r 25 mm, 10 cm tall, 52 g), the arm lifts it
/// 10 cm in 1 s and holds it 3 s, then lets it fall over a removed table; checks as it goes.
GripResult grip_scenario(const bridge::WorldSettings& settings) {
  GripResult result;
  const Gripper g = gripper();
  const double radius = 0.025, half_length = 0.05;
  const V p_WO(0, 0.35, half_length);
  const double z_wrist = 0.13, lift = 0.10;
  simbody::Simulation world(g.robot, cylinder(radius, half_length), settings);
  const int hand = world.add_hand(g.hand);
  // finger servos softer than the arm's (full effort at 0.2 rad/s of speed error, not 0.01): a
  // 20 g phalanx under k_v = effort / 0.01 has a time constant of 1e-7 s, and CPodes failed with it
  for (int j = 3; j < world.num_q(); ++j) world.set_servo_gains(j, {10, g.robot.links[j + 1].max_effort / 0.2});
  const Eigen::Vector3d arm0 = arm_ik(p_WO.y(), z_wrist);
  world.reset(configuration(arm0, g.hand.open), {M3::Identity(), p_WO});
  world.preshape(hand);

  const auto wall0 = std::chrono::steady_clock::now();
  world.step_to(0.2);
  CHECK(world.touching_parts().size() == 1);  // the table only
  result.rest_height = world.object_pose().p.z();
  world.grasp(hand, simbody::GraspForce::low);
  world.step_to(1.0);
  const auto phases = world.finger_phases(hand);
  const auto forces = world.finger_forces(hand);
  std::printf("grasp: at 1.0 s phases %d %d %d, grip forces %.2f %.2f %.2f N (low level %.1f N)\n",
              static_cast<int>(phases[0]), static_cast<int>(phases[1]), static_cast<int>(phases[2]), forces[0],
              forces[1], forces[2], g.hand.low_force);
  for (int f = 0; f < 3; ++f) {
    CHECK(phases[f] == simbody::FingerPhase::pressing);
    CHECK(forces[f] == doctest::Approx(g.hand.low_force).epsilon(0.25));
  }
  const double wall_close = seconds_since(wall0);
  result.forces = forces;
  const double z_closed = world.object_pose().p.z();
  std::printf("grasp: closed, the cylinder %.3g mm above its rest height\n", (z_closed - p_WO.z()) * 1e3);

  // lift with the arm, 10 cm in 1 s, then hold 3 s
  const auto wall1 = std::chrono::steady_clock::now();
  Eigen::VectorXd q_lift = world.joint_targets();
  q_lift.head(3) = arm_ik(p_WO.y(), z_wrist + lift);
  world.move_joints_to(q_lift, 1.0);
  world.step_to(2.5);
  const V rel0 = in_palm(world);
  const double z_lifted = world.object_pose().p.z();
  CHECK(!touches(world.touching_parts(), simbody::ContactKind::object_table, -1));
  CHECK(touches(world.touching_parts(), simbody::ContactKind::object_link, kHand));
  double slip = 0;
  V rel_late = rel0;
  for (int k = 1; k <= 30; ++k) {
    world.step_to(2.5 + 0.1 * k);
    slip = std::max(slip, (in_palm(world) - rel0).norm());
    if (k == 10) rel_late = in_palm(world);
  }
  result.lifted = z_lifted - p_WO.z();
  result.slip = slip;
  result.creep = (in_palm(world) - rel_late).norm() / 2.0;
  result.held = touches(world.touching_parts(), simbody::ContactKind::object_link, kHand) &&
                !touches(world.touching_parts(), simbody::ContactKind::object_table, -1);
  const double wall_lift = seconds_since(wall1);
  std::printf(
      "grasp: lifted %.4f m, slip in the palm over 3 s %.3g m; real-time factor %.2f closing (1 s), %.2f "
      "lifting and holding (4.5 s)\n",
      z_lifted - p_WO.z(), slip, 1.0 / wall_close, 4.5 / wall_lift);
  CHECK(z_lifted - p_WO.z() == doctest::Approx(lift).epsilon(0.1));
  CHECK(slip < 2e-3);
  CHECK(world.object_pose().p.z() - p_WO.z() > 0.09);

  // the events: the table lost when lifted, the hand gained while closing
  double t_hand = -1, t_table_lost = -1;
  for (const simbody::ContactEvent& e : world.contact_events()) {
    if (e.gained && e.part.kind == simbody::ContactKind::object_link && e.part.id == kHand && t_hand < 0)
      t_hand = e.time;
    if (!e.gained && e.part.kind == simbody::ContactKind::object_table) t_table_lost = e.time;
  }
  std::printf("grasp: hand touched at %.3f s, table lost at %.3f s\n", t_hand, t_table_lost);
  CHECK(t_hand > 0.2);
  CHECK(t_hand < 1.0);
  // with friction that sticks, the closing fingers' tips lift the 52 g cylinder off the table by
  // tens of micrometres before the arm does (the table is lost then); it stays put otherwise
  CHECK(t_table_lost > t_hand);
  CHECK(std::abs(z_closed - p_WO.z()) < 1e-4);
  CHECK(t_table_lost < 2.5);

  // release over a removed table: the fingers open, the object falls free and the hand loses it
  world.set_table(false);
  world.release(hand);
  world.step_to(5.7);
  CHECK(world.finger_phases(hand)[0] == simbody::FingerPhase::idle);
  CHECK(world.object_pose().p.z() < z_lifted - 0.05);
  CHECK(world.touching_parts().empty());
  CHECK(!world.drain_contact_events().empty());
  CHECK(world.drain_contact_events().empty());  // drained
  return result;
}

// About 1 s of wall time in Release with analytic contact (7 s with the mesh reference).
TEST_CASE(
    "World grasp: three fingers close around an upright 5 cm cylinder and the arm lifts it 10 cm and holds it 3 s") {
  const GripResult r = grip_scenario({});
  CHECK(r.held);
  CHECK(r.slip < 5e-4);   // sticking friction: less than 0.5 mm over the hold
  CHECK(r.creep < 5e-5);  // and no creep under the steady load (less than 0.05 mm/s)
}

TEST_CASE("World grasp: the mesh reference and the analytic contact agree on the gripper's grasp") {
  bridge::WorldSettings mesh;
  mesh.contact_model = bridge::ContactModel::mesh;
  const GripResult m = grip_scenario(mesh);
  const GripResult a = grip_scenario({});
  std::printf("contact models: rest height mesh %.5f analytic %.5f m; lifted %.4f %.4f m; slip %.3g %.3g m\n",
              m.rest_height, a.rest_height, m.lifted, a.lifted, m.slip, a.slip);
  CHECK(m.held == a.held);
  CHECK(std::abs(m.rest_height - a.rest_height) < 2e-4);
  CHECK(std::abs(m.lifted - a.lifted) < 2e-3);
  REQUIRE(m.forces.size() == a.forces.size());
  for (std::size_t f = 0; f < m.forces.size(); ++f) CHECK(a.forces[f] == doctest::Approx(m.forces[f]).epsilon(0.2));
}

TEST_CASE("World contact events: a falling ball gains the table when it lands and loses it when the table goes") {
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::sphere;
  p.radius = 0.02;
  bridge::ObjectSpec ball;
  ball.primitives = {p};
  ball.mass.mass = 0.05;
  ball.mass.inertia_com = M3::Identity() * (0.4 * 0.05 * 0.02 * 0.02);
  simbody::Simulation world({}, ball, {});
  const double h = 0.05;  // m of free fall before the ball touches
  world.reset({}, {M3::Identity(), V(0, 0.3, p.radius + h)});
  CHECK(world.contact_events().empty());
  world.step_to(0.5);
  const std::vector<simbody::ContactEvent> events = world.contact_events();
  REQUIRE(!events.empty());
  CHECK(events.front().gained);
  CHECK(events.front().part.kind == simbody::ContactKind::object_table);
  std::printf("events: table gained at %.4f s (free fall %.4f s), %zu events in 0.5 s\n", events.front().time,
              std::sqrt(2 * h / 9.81), events.size());
  CHECK(events.front().time == doctest::Approx(std::sqrt(2 * h / 9.81)).epsilon(0.02));
  CHECK(world.touching_parts().size() == 1);
  CHECK(world.touching_parts()[0].force == doctest::Approx(0.05 * 9.81).epsilon(0.05));
  world.drain_contact_events();
  world.set_table(false);
  world.step_to(0.6);
  const std::vector<simbody::ContactEvent> lost = world.drain_contact_events();
  REQUIRE(lost.size() == 1);
  CHECK(!lost[0].gained);
  CHECK(lost[0].time >= 0.5);  // seen at the first sample after the switch
  CHECK(lost[0].time < 0.51);
}

}  // namespace simbody_grasp_test
