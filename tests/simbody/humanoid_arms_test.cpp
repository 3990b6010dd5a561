// The shipped humanoid's arms in the Simbody world, real stepping: both palms squeeze a 1 kg box
// from its sides, lift it and hold it (tests/simbody/scenario_two_hand_lift.hpp); one arm held
// out at full length keeps 1 kg on its palm but lets 6 kg fall, its shoulder servo saturating at
// its effort (thesis 3.2.1, 3.3.1; the strength numbers are in the humanoid's description).
#include <doctest/doctest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "../robot/humanoid_fixture.hpp"
#include "scenario_two_hand_lift.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace simbody_humanoid_arms_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
constexpr double kG = 9.81;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The world's options for these tests: the object meshes' triangles at most 3 mm, not the
/// default 2 mm. Only palms (16 mm spheres) and the thumbs' 9-11 mm spheres touch the boxes here;
/// at 3 mm the squeeze force, lift height and slip of the two-hand lift agree with the 2 mm
/// meshes' to 0.02 N, 0.1 mm and 0.02 mm, and the tests run 2-2.5 times faster (2 mm: about 18 s
/// for the lift).
simbody::WorldOptions world_options() {
  simbody::WorldOptions o;
  o.max_mesh_edge = 0.003;
  return o;
}

double rotation_angle(const Mat3<double>& A, const Mat3<double>& B) {
  return std::acos(std::clamp(((A.transpose() * B).trace() - 1) / 2, -1.0, 1.0));
}

/// "link: contacts" for the robot links touching the object now.
std::string touching_links(const simbody::RobotWorld& world) {
  std::map<std::string, int> n;
  for (const simbody::PartContact& c : world.contacts())
    if (c.link >= 0) ++n[world.robot().link(c.link).name];
  std::ostringstream out;
  for (const auto& [name, count] : n) out << name << ":" << count << " ";
  return out.str();
}
}  // namespace

// About 8 s of wall time in Release on a loaded 2-core machine, almost all in the squeeze and the
// lift (real-time factors about 0.25 and 0.35); the approach and the hold run faster than real time.
TEST_CASE("humanoid arms: two palms squeeze a 1 kg box from its sides, lift it 12 cm and hold it 2.5 s") {
  const auto wall0 = std::chrono::steady_clock::now();
  test::TwoHandLiftOptions options;
  options.world = world_options();
  test::TwoHandLiftScenario sc(test::humanoid(), options);
  const double mass = sc.box.mass_M.mass;
  MESSAGE("box " << sc.options.box_size.transpose() << " m, " << mass << " kg, centre at z " << sc.start_height
                 << " m, palms " << sc.palm_thickness[0] << " m thick");
  REQUIRE(mass == doctest::Approx(1.0).epsilon(2e-3));  // 3.75e-3 m^3 at 267 kg/m^3: 1.00125 kg
  const Mat3<double> R0 = sc.world.object_pose().R;

  // approach: the palms 3 cm outside the faces, the box untouched on the table
  sc.approach();
  MESSAGE("approach: IK palm error at most " << sc.worst_ik_error << "; touching: " << touching_links(sc.world));
  CHECK(sc.worst_ik_error < 1e-3);
  CHECK(sc.world.touching_parts() == std::vector<BodyPart>{BodyPart::table});
  CHECK(std::abs(sc.height_gained()) < 1e-3);

  // squeeze: the targets 1 cm inside the faces; both palms press inward, the box still stands
  sc.squeeze();
  const Vec3<double> f_right = sc.hand_force(Side::right), f_left = sc.hand_force(Side::left);
  const double f_needed = mass * kG / (2 * sc.options.world.friction);  // per side, to hold it by friction
  MESSAGE("squeeze: hand forces on the box right " << f_right.transpose() << " N, left " << f_left.transpose()
                                                   << " N (holding needs " << f_needed << " N inward per side); "
                                                   << touching_links(sc.world));
  CHECK(sc.touches(BodyPart::right_hand));
  CHECK(sc.touches(BodyPart::left_hand));
  CHECK(sc.touches_table());
  CHECK(-f_right.x() > 2 * f_needed);  // the right palm pushes toward -x, the left toward +x
  CHECK(f_left.x() > 2 * f_needed);
  CHECK(std::abs(sc.height_gained()) < 2e-3);

  // lift: the targets rise 12 cm in 1.2 s; the box leaves the table
  sc.lift();
  const double gained_lift = sc.height_gained();
  MESSAGE("lift: box centre rose " << gained_lift << " m (targets " << sc.options.lift_height << " m)");
  CHECK(!sc.touches_table());
  CHECK(gained_lift >= 0.10);

  // hold 2.5 s: it stays up and hardly moves in the hands
  sc.hold(2.5);
  const double gained = sc.height_gained();
  const double tilt = rotation_angle(R0, sc.world.object_pose().R);
  const Eigen::VectorXd tau = sc.world.simulation().servo_torques();
  const auto r = sc.robot.arm_q_indices(Side::right), l = sc.robot.arm_q_indices(Side::left);
  MESSAGE("hold: box centre " << gained << " m above its start (lowest " << sc.hold_min_height - sc.start_height
                              << " m), slip in the palms " << sc.max_slip * 1e3 << " mm, tilt "
                              << tilt * 180 / std::numbers::pi << " deg; hand forces right "
                              << sc.hand_force(Side::right).transpose() << " N, left "
                              << sc.hand_force(Side::left).transpose() << " N; " << touching_links(sc.world));
  MESSAGE("hold: shoulder servo torques right " << tau[r[0]] << " " << tau[r[1]] << ", left " << tau[l[0]] << " "
                                                << tau[l[1]] << " N m; largest seen " << sc.max_shoulder_torque
                                                << " N m (effort " << sc.robot.efforts()[r[1]] << ")");
  CHECK(gained >= 0.10);
  CHECK(sc.hold_min_height - sc.start_height >= 0.10);
  CHECK(!sc.touches_table());
  CHECK(sc.touches(BodyPart::right_hand));
  CHECK(sc.touches(BodyPart::left_hand));
  CHECK(sc.max_slip < 5e-4);  // less than 0.5 mm over the hold (0.007 mm)
  CHECK(tilt < 5 * std::numbers::pi / 180);
  CHECK(sc.max_shoulder_torque <= sc.robot.efforts()[r[0]] + 1e-9);  // the servo never exceeds its effort

  for (const test::ScenarioPhase& p : sc.phases)
    MESSAGE("phase " << p.name << ": " << p.t_end - p.t_begin << " s simulated in " << p.wall_seconds
                     << " s wall, real-time factor " << p.real_time_factor() << ", " << p.steps << " steps");
  MESSAGE("two-hand lift: " << seconds_since(wall0) << " s wall in all");
}

namespace {
/// The right arm held straight out forward, palm up (shoulder flexion 90 degrees, the 90 degrees
/// of palm roll split between humeral rotation and pronation), a block of `mass` kg resting on the
/// palm; the targets are the start pose. What happened over `seconds`.
struct ArmLengthRun {
  double mass = 0;
  double lever = 0;                 ///< m, horizontal distance shoulder to block centre
  double static_torque = 0;         ///< N m, the model's gravity torque of arm and block about the flexion axis
  double z0 = 0, z_end = 0;         ///< m, the block's centre
  double max_sag = 0;               ///< rad, largest drop of the shoulder flexion angle below its target
  double tau_max = 0, tau_end = 0;  ///< N m, shoulder flexion servo torque (largest |.|, last sample)
  double effort = 0;                ///< N m, shoulder flexion effort
  double t_saturated = -1;          ///< s, first sample with the flexion servo at its effort
  double t_table = -1;              ///< s, first sample with the block on the table
  bool table_end = false, hand_end = false;
  double wall = 0, seconds = 0;
};

ArmLengthRun arm_length(double mass, double seconds) {
  const RobotModel& robot = test::humanoid();
  // an 8 x 8 x 6 cm block (0.10 kg at the library's density) given `mass`, its inertia scaled alike
  ObjectModel m;
  m.name = "block";
  const Vec3<double> half(0.04, 0.04, 0.03);
  m.primitives = {Box{half}};
  m.placement.position_xy = Eigen::Vector2d(0.3, 0.5);
  PlacedObject block = place_on_table(m);
  block.mass_M.inertia *= mass / block.mass_M.mass;
  block.mass_M.mass = mass;

  Eigen::VectorXd q = robot.neutral_configuration();
  ArmVectorTpl<double> arm;
  arm << std::numbers::pi / 2, 0, -std::numbers::pi / 4, 0, -std::numbers::pi / 4, 0, 0;
  robot.set_arm(Side::right, arm, q);
  RobotData data(robot);
  forward_kinematics(robot, data, q);
  const int palm = robot.hand(Side::right).palm;
  const Vec3<double> up = link_pose(data, palm).R * test::TwoHandLiftScenario::palm_normal_P(Side::right);
  REQUIRE(up.z() > 0.999);  // the palm faces up
  double palm_thickness = 0;
  for (const auto& s : robot.link(palm).spheres)
    palm_thickness =
        std::max(palm_thickness, s.p_LC.dot(test::TwoHandLiftScenario::palm_normal_P(Side::right)) + s.radius);
  // the block 0.5 mm above the palm's surface, over its palm point
  const Vec3<double> c = palm_point(robot, data, Side::right) + up * (palm_thickness + half.z() + 5e-4);

  ArmLengthRun r;
  r.mass = mass;
  r.seconds = seconds;
  const int flexion = robot.arm(Side::right).joints[0];
  const Eigen::Index k_flex = robot.q_index(flexion);
  r.effort = robot.efforts()[k_flex];
  const Vec3<double> o = link_pose(data, flexion).p, w = joint_axis_in_world(robot, data, flexion);
  r.lever = (c - o).head<2>().norm();
  r.static_torque = w.dot((c - o).cross(Vec3<double>(0, 0, -kG * mass)));
  for (int i = 0; i < robot.link_count(); ++i)
    if (robot.supports(flexion, i)) {
      const Vec3<double> ci = link_pose(data, i) * robot.link(i).inertial.p_LCm;
      r.static_torque += w.dot((ci - o).cross(Vec3<double>(0, 0, -kG * robot.link(i).inertial.mass)));
    }
  r.static_torque = std::abs(r.static_torque);

  simbody::RobotWorld world(robot, block, world_options());
  world.reset(q, {block.X_WO().R, c});
  r.z0 = c.z();
  const auto wall0 = std::chrono::steady_clock::now();
  const int samples = static_cast<int>(std::lround(seconds / 0.025));
  for (int k = 1; k <= samples; ++k) {
    world.step_to(seconds * k / samples);
    const double tau = world.simulation().servo_torques()[k_flex];
    r.tau_max = std::max(r.tau_max, std::abs(tau));
    r.tau_end = tau;
    if (r.t_saturated < 0 && std::abs(tau) >= r.effort * (1 - 1e-6)) r.t_saturated = world.time();
    r.max_sag = std::max(r.max_sag, arm[0] - world.q()[k_flex]);
    const std::vector<BodyPart> parts = world.touching_parts();
    r.table_end = std::find(parts.begin(), parts.end(), BodyPart::table) != parts.end();
    r.hand_end = std::find(parts.begin(), parts.end(), BodyPart::right_hand) != parts.end();
    if (r.t_table < 0 && r.table_end) r.t_table = world.time();
  }
  r.wall = seconds_since(wall0);
  r.z_end = world.object_pose().p.z();
  return r;
}

std::string describe(const ArmLengthRun& r) {
  std::ostringstream out;
  out << r.mass << " kg at " << r.lever << " m: block centre " << r.z0 << " -> " << r.z_end
      << " m; shoulder flexion torque largest " << r.tau_max << ", last " << r.tau_end << " N m (effort " << r.effort
      << ", static gravity torque of arm and block " << r.static_torque << " N m), saturated at " << r.t_saturated
      << " s; largest sag " << r.max_sag << " rad; on the table at " << r.t_table << " s; " << r.seconds
      << " s simulated in " << r.wall << " s wall (real-time factor " << r.seconds / r.wall << ")";
  return out.str();
}
}  // namespace

// About 5 s of wall time in Release on a loaded 2-core machine.
TEST_CASE(
    "humanoid arms: at arm's length the right arm holds 1 kg on its palm but not 6 kg, which falls to the table") {
  // 3.2.1: 21 N m at the shoulder is the arm's own weight held out (about 9.6 N m) plus 11.3 N m,
  // a 2.27 kg load at 0.51 m. At the palm, 0.58 m out, 1 kg needs about 15.4 N m, 6 kg about 44 N m.
  const ArmLengthRun light = arm_length(1.0, 1.5);
  MESSAGE("light: " << describe(light));
  CHECK(light.static_torque < light.effort);
  CHECK(std::abs(light.z_end - light.z0) < 3e-3);  // held where it was put
  CHECK(light.max_sag < 0.01);
  CHECK(light.t_saturated < 0);
  CHECK(light.tau_max < light.effort);
  CHECK(light.hand_end);
  CHECK(!light.table_end);
  // At rest the servo carries just the gravity torque of arm and block (no self contact loads the
  // shoulder: the shoulder link and the upper arm are joined through the shoulder's axes).
  CHECK(std::abs(light.tau_end) == doctest::Approx(light.static_torque).epsilon(0.03));

  const ArmLengthRun heavy = arm_length(6.0, 1.0);
  MESSAGE("heavy: " << describe(heavy));
  CHECK(heavy.static_torque > heavy.effort);
  CHECK(heavy.t_saturated >= 0);  // the shoulder servo at its effort...
  CHECK(heavy.t_saturated < 0.1);
  CHECK(heavy.tau_max == doctest::Approx(heavy.effort));  // ...and never beyond it
  CHECK(heavy.max_sag > 0.3);                             // the shoulder sags
  CHECK(heavy.z0 - heavy.z_end > 0.2);                    // the block drops to the table
  CHECK(heavy.t_table > 0);
  CHECK(heavy.table_end);
  CHECK(heavy.z_end < 0.03 + 1e-3);  // resting on the table (half height 3 cm)
}

}  // namespace simbody_humanoid_arms_test
