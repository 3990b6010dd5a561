// simbody::RobotWorld's additions for keyframe adjustment and execution (7.3, 9.3): snapshots of
// the whole world mid-grasp and restores from them, and the servos' saturation.
#include <doctest/doctest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "../robot/humanoid_fixture.hpp"
#include "scenario_palm_grasp.hpp"
#include "test_links.hpp"
#include "wbgrasp/simbody/robot_world.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace simbody_robot_world_snapshot_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace bridge = wbgrasp::simbody::bridge;
using V = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

static_assert(World<simbody::RobotWorld>);
static_assert(std::copyable<simbody::RobotWorld::Snapshot>);

namespace {
constexpr Side kSide = Side::right;

/// The palm-grasp scenario's hand on its cylinder, mid-grasp: the humanoid reset at the grasp pose
/// (the palm on the cylinder's top, the hand open in the C preshape), gravity and table on, the
/// right hand told to grasp at the low force at time 0, stepped to 0.3 s (fingers curling, some
/// touching).
void start_grasp(test::PalmGraspScenario& s) {
  const RobotModel& robot = test::humanoid();
  Eigen::VectorXd q0 = robot.neutral_configuration();
  robot.set_arm(kSide, s.grasp_pose().angles, q0);
  robot.set_hand(kSide, robot.preshape(kSide, Preshape::c_shape).open, q0);
  simbody::RobotWorld& w = s.world();
  w.reset(q0, s.object().X_WO());
  w.command_hand(kSide, {Preshape::c_shape, true, GraspForce::low});
  w.step_to(0.3);
}

/// What a run left: the world's observable state at its end.
struct Outcome {
  double t = 0;
  Eigen::VectorXd q;
  RigidTransform<double> X_WO;
  Vec3<double> v_WO = Vec3<double>::Zero();
  std::vector<simbody::FingerPhase> phases;
  std::vector<double> forces;
  std::vector<simbody::PartContact> contacts;
  std::vector<simbody::PartEvent> events;
};

Outcome observe(const simbody::RobotWorld& w) {
  return {w.time(),
          w.q(),
          w.object_pose(),
          w.object_velocity(),
          w.finger_phases(kSide),
          w.finger_forces(kSide),
          w.contacts(),
          w.contact_events()};
}

Outcome run(simbody::RobotWorld& w, double seconds) {
  w.step_to(w.time() + seconds);
  return observe(w);
}

bool same(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
template <class M>
bool same(const M& a, const M& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols()) return false;
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < a.cols(); ++j)
      if (!same(a(i, j), b(i, j))) return false;
  return true;
}
bool same(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](double x, double y) { return same(x, y); });
}
bool same(const simbody::PartContact& a, const simbody::PartContact& b) {
  return a.part == b.part && a.link == b.link && a.primitive == b.primitive && same(a.p_O, b.p_O) &&
         same(a.p_P, b.p_P) && same(a.p_W, b.p_W) && same(a.n_W, b.n_W) && same(a.depth, b.depth) &&
         same(a.f_W, b.f_W) && same(a.force, b.force);
}

/// Bit for bit: time, angles, object pose and velocity, finger phases and forces, every contact, every event.
bool identical(const Outcome& a, const Outcome& b) {
  if (!same(a.t, b.t) || !same(a.q, b.q) || !same(a.X_WO.p, b.X_WO.p) || !same(a.X_WO.R, b.X_WO.R) ||
      !same(a.v_WO, b.v_WO) || a.phases != b.phases || !same(a.forces, b.forces) || a.events != b.events ||
      a.contacts.size() != b.contacts.size())
    return false;
  for (std::size_t k = 0; k < a.contacts.size(); ++k)
    if (!same(a.contacts[k], b.contacts[k])) return false;
  return true;
}

double angle_between(const Mat3<double>& A, const Mat3<double>& B) {
  return std::acos(std::clamp(((A.transpose() * B).trace() - 1) / 2, -1.0, 1.0));
}
}  // namespace

TEST_CASE(
    "RobotWorld snapshot: every run from one mid-grasp snapshot is bit-identical and the uninterrupted run agrees") {
  test::PalmGraspScenario s(test::humanoid());
  REQUIRE(s.planned());
  simbody::RobotWorld& w = s.world();
  start_grasp(s);
  const Outcome at_snapshot = observe(w);
  const simbody::RobotWorld::Snapshot snap = w.snapshot();
  CHECK(snap.time() == 0.3);
  bool touching = false, curling = false;
  for (simbody::FingerPhase p : at_snapshot.phases) curling |= p == simbody::FingerPhase::curling;
  for (const simbody::PartContact& c : at_snapshot.contacts) touching |= c.part == BodyPart::right_hand;
  CHECK(curling);   // mid-grasp: a finger still curls
  CHECK(touching);  // and the hand touches the cylinder

  const Outcome uninterrupted = run(w, 0.5);
  w.restore(snap);
  CHECK(identical(observe(w), at_snapshot));  // the restored instant is the snapshot's
  const Outcome a = run(w, 0.5);
  w.restore(snap);
  const Outcome b = run(w, 0.5);
  CHECK(identical(a, b));
  CHECK(a.t == uninterrupted.t);

  // the restored run restarted CPodes (first order, a new Jacobian): not the uninterrupted run's
  // steps, the same motion to about the integrator's accuracy
  const double dq = (a.q - uninterrupted.q).cwiseAbs().maxCoeff();
  const double dp = (a.X_WO.p - uninterrupted.X_WO.p).norm();
  const double dR = angle_between(a.X_WO.R, uninterrupted.X_WO.R);
  double dforce = 0;
  for (std::size_t f = 0; f < a.forces.size(); ++f)
    dforce = std::max(dforce, std::abs(a.forces[f] - uninterrupted.forces[f]));
  MESSAGE("restored against uninterrupted after 0.5 s: joints "
          << dq << " rad, object " << dp << " m and " << dR << " rad, finger forces " << dforce << " N; "
          << a.contacts.size() << " and " << uninterrupted.contacts.size() << " contacts");
  // measured: 2.1e-4 rad (a finger joint), 2.8e-8 m, 2.1e-6 rad; 60 contacts against 59
  CHECK(dq < 2e-3);
  CHECK(dp < 1e-5);
  CHECK(dR < 1e-4);
  CHECK(a.phases == uninterrupted.phases);
}

TEST_CASE(
    "RobotWorld snapshot: a restore after a reset elsewhere brings back time and switches and commands and phases and "
    "events") {
  test::PalmGraspScenario s(test::humanoid());
  REQUIRE(s.planned());
  simbody::RobotWorld& w = s.world();
  start_grasp(s);
  const Outcome at_snapshot = observe(w);
  const simbody::RobotWorld::Snapshot snap = w.snapshot();
  w.restore(snap);
  const Outcome a = run(w, 0.5);  // a run from the snapshot, which the run after the restore below must repeat

  // everything else changed: switches, a reset to another configuration and object pose, new
  // commands, targets on their way, a run
  const RobotModel& robot = test::humanoid();
  w.set_gravity(false);
  w.set_table(false);
  w.reset(robot.neutral_configuration(),
          RigidTransform<double>::translation(s.object().X_WO().p + Vec3<double>(0.1, 0, 0.2)));
  w.command_hand(Side::left, {Preshape::l_shape, true, GraspForce::high});
  w.command_hand(kSide, {Preshape::flat, false, GraspForce::high});
  Eigen::VectorXd q_d = robot.neutral_configuration();
  q_d.head(7).array() += 0.2;
  w.move_joints_to(q_d, 1.0);
  w.step_to(0.2);
  REQUIRE(w.time() == 0.2);

  w.restore(snap);
  CHECK(w.time() == 0.3);
  CHECK(w.gravity());
  CHECK(w.table());
  CHECK(w.hand_command(kSide) == HandCommand{Preshape::c_shape, true, GraspForce::low});
  CHECK(w.hand_command(Side::left) == HandCommand{});
  CHECK(w.finger_phases(kSide) == at_snapshot.phases);
  CHECK(w.finger_phases(Side::left) ==
        std::vector<simbody::FingerPhase>(w.finger_phases(Side::left).size(), simbody::FingerPhase::idle));
  CHECK(w.contact_events() == at_snapshot.events);
  CHECK(identical(observe(w), at_snapshot));
  // the servos' targets and paths, the controllers' states: the run from here repeats the others
  const Outcome again = run(w, 0.5);
  CHECK(identical(again, a));

  // a snapshot fits only the world it was taken of
  simbody::RobotWorld other(robot, s.object());
  CHECK_THROWS_AS(other.restore(snap), std::invalid_argument);
  CHECK_THROWS_AS(w.simulation().restore(simbody::Simulation::Snapshot{}), std::invalid_argument);
}

namespace {
/// One joint about world x at 0.5 m height, a 1 kg link with its centre of mass 0.15 m along y
/// (gravity's torque 1.47 N m when level, pulling q negative), limits +-0.3 rad.
simbody::Simulation one_joint(double effort, bool gravity) {
  bridge::RobotSpec robot;
  robot.X_W0.p = V(0, 0, 0.5);
  robot.links = {test::test_base_link(),
                 test::test_link(0, bridge::JointKind::revolute, M3::Identity(), V::Zero(), V::UnitX(),
                                 {.mass = 1.0, .com = V(0, 0.15, 0), .effort = effort, .q_min = -0.3, .q_max = 0.3})};
  bridge::WorldSettings settings;
  settings.table = false;
  settings.gravity = gravity;
  return simbody::Simulation(robot, {}, settings);
}
constexpr double kLoad = 1.0 * 9.81 * 0.15;  // N m, gravity's torque on the level link
}  // namespace

TEST_CASE(
    "Servo saturation: 1 for a joint too weak for its load and the load's share for one that holds and 0 at rest") {
  {  // too weak: commanded up to its upper limit, gravity holds it on its lower stop
    simbody::Simulation w = one_joint(1.0, true);
    w.reset(Eigen::VectorXd::Constant(1, -0.3), {});
    w.set_joint_target(0, 1.0);  // clamped to 0.3
    w.step_to(1.0);
    CHECK(w.q()[0] < -0.29);
    CHECK(w.servo_saturation()[0] == doctest::Approx(1.0));
  }
  {  // strong enough: holds the link level, its torque the load's
    simbody::Simulation w = one_joint(5.0, true);
    w.reset(Eigen::VectorXd::Zero(1), {});
    w.step_to(1.0);
    CHECK(std::abs(w.q()[0]) < 1e-3);
    CHECK(w.servo_saturation()[0] == doctest::Approx(kLoad / 5.0).epsilon(0.01));
  }
  {  // no load, at rest at its target
    simbody::Simulation w = one_joint(5.0, false);
    w.reset(Eigen::VectorXd::Constant(1, 0.1), {});
    w.step_to(0.5);
    CHECK(w.servo_saturation()[0] < 1e-6);
  }
}

TEST_CASE(
    "Servo saturation: a joint held by its limit stop alone reads 0 though its torque with the stop is past its "
    "effort") {
  // k_p = 0: the servo only damps, and gravity lays the link on its lower stop
  simbody::Simulation w = one_joint(0.5, true);
  w.set_servo_gains(0, {0.0, 0.5});
  w.reset(Eigen::VectorXd::Constant(1, -0.2), {});
  w.step_to(1.0);
  CHECK(w.q()[0] < -0.3);  // pressed into the stop
  const double with_stop = w.servo_torques()[0], stop = w.stop_torques()[0];
  CHECK(with_stop == doctest::Approx(kLoad * std::cos(0.3)).epsilon(0.01));
  CHECK(stop == doctest::Approx(with_stop).epsilon(1e-3));
  CHECK(with_stop / 0.5 > 2.5);           // "saturated" by the stops-included torque
  CHECK(w.servo_saturation()[0] < 1e-3);  // not by the servo's own
}

TEST_CASE(
    "RobotWorld servo saturation: one entry per joint of q and near 0 at rest without gravity and between 0 and 1 with "
    "it") {
  const RobotModel& robot = test::humanoid();
  ObjectModel m;
  m.name = "box";
  m.primitives = {Box{Vec3<double>(0.03, 0.02, 0.015)}};
  m.placement.position_xy = Eigen::Vector2d(0.0, 0.35);
  simbody::WorldOptions options;
  options.gravity = false;
  simbody::RobotWorld w(robot, place_on_table(m), options);
  w.step_to(0.2);
  const Eigen::VectorXd rest = w.servo_saturation();
  REQUIRE(rest.size() == robot.configuration_size());
  CHECK(rest.maxCoeff() < 1e-3);
  w.set_gravity(true);
  w.step_to(0.5);
  const Eigen::VectorXd loaded = w.servo_saturation();
  CHECK(loaded.minCoeff() >= 0);
  CHECK(loaded.maxCoeff() <= 1);
  CHECK(loaded.maxCoeff() > 1e-3);  // the arms carry their weight
  MESSAGE("humanoid at rest under gravity: largest servo saturation " << loaded.maxCoeff());
}

}  // namespace simbody_robot_world_snapshot_test

namespace simbody_robot_world_snapshot_test {

TEST_CASE("RobotWorld reset: a run after a reset repeats a fresh world's run bit for bit, whatever ran before") {
  const RobotModel& robot = test::humanoid();
  test::PalmGraspScenario s(robot);
  REQUIRE(s.planned());
  Eigen::VectorXd q0 = robot.neutral_configuration();
  robot.set_arm(kSide, s.grasp_pose().angles, q0);
  robot.set_hand(kSide, robot.preshape(kSide, Preshape::c_shape).open, q0);
  const auto grasp = [&](simbody::RobotWorld& w) {
    w.reset(q0, s.object().X_WO());
    w.command_hand(kSide, {Preshape::c_shape, true, GraspForce::low});
    return run(w, 0.8);
  };
  test::PalmGraspScenario other(robot);  // the same world, built the same way, nothing run in it
  simbody::RobotWorld& fresh = other.world();
  const Outcome first = grasp(fresh);
  // the same world after a grasp at high force that ran on for 1.5 s, the object held and lifted
  simbody::RobotWorld& w = s.world();
  w.reset(q0, s.object().X_WO());
  w.command_hand(kSide, {Preshape::c_shape, true, GraspForce::high});
  Eigen::VectorXd q_up = q0;
  q_up.head(7).array() += 0.1;
  w.move_joints_to(q_up, 1.0);
  w.step_to(1.5);
  const Outcome after_history = grasp(w);
  CHECK(identical(after_history, first));
  const Outcome again = grasp(fresh);
  CHECK(identical(again, first));
}

}  // namespace simbody_robot_world_snapshot_test
