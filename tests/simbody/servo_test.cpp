// The joint servo of thesis 3.3.1 in the Simbody world: reaching and holding targets under
// gravity, the desired-depth/force relation against a surface, and the strength limit.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "test_links.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace simbody_servo_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace bridge = wbgrasp::simbody::bridge;
using V = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

namespace {
constexpr double kPi = std::numbers::pi;

/// A link on a revolute joint about x of its parent's frame shifted by p_PJ, a point-like mass at com.
bridge::LinkSpec x_joint(int parent, const V& p_PJ, double mass, const V& com, double effort) {
  return test::test_link(parent, bridge::JointKind::revolute, M3::Identity(), p_PJ, V::UnitX(),
                         {.mass = mass, .com = com, .inertia = M3::Identity() * 1e-4, .effort = effort});
}

bridge::LinkSpec base_link() { return test::test_base_link(); }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

TEST_CASE("World servo: a two-joint arm under gravity reaches and holds its targets within 1e-3 rad") {
  bridge::RobotSpec robot;
  robot.X_W0.p = V(0, 0, 0.5);
  robot.links = {base_link(), x_joint(0, V::Zero(), 1.0, V(0, 0.15, 0), 11.3),
                 x_joint(1, V(0, 0.3, 0), 0.5, V(0, 0.12, 0), 6.0)};
  bridge::WorldSettings settings;
  settings.table = false;
  simbody::Simulation world(robot, {}, settings);
  world.reset(Eigen::VectorXd::Zero(2), {});
  const Eigen::Vector2d q_d(0.4, -0.9);
  world.set_joint_targets(q_d);
  CHECK((world.joint_targets() - q_d).norm() < 1e-12);
  const auto t0 = std::chrono::steady_clock::now();
  world.step_to(1.5);
  const double err_reach = (world.q() - q_d).cwiseAbs().maxCoeff();
  double err_hold = 0;
  for (int k = 1; k <= 10; ++k) {
    world.step_to(1.5 + 0.15 * k);
    err_hold = std::max(err_hold, (world.q() - q_d).cwiseAbs().maxCoeff());
  }
  std::printf(
      "servo reach: error %.2e rad at 1.5 s, at most %.2e rad over the next 1.5 s; torques %.3f %.3f N m; "
      "real-time factor %.1f\n",
      err_reach, err_hold, world.servo_torques()[0], world.servo_torques()[1], 3.0 / seconds_since(t0));
  CHECK(err_reach < 1e-3);
  CHECK(err_hold < 1e-3);
  // the gains: k_v = effort / saturation speed
  CHECK(world.servo_gains(0).k_p == doctest::Approx(settings.servo_k_p));
  CHECK(world.servo_gains(0).k_v == doctest::Approx(11.3 / settings.servo_saturation_speed));
}

TEST_CASE("World servo: a joint at its limit is stopped there even when its target lies beyond") {
  bridge::RobotSpec robot;
  robot.links = {base_link(), x_joint(0, V::Zero(), 1.0, V(0, 0.15, 0), 5.0)};
  robot.links[1].q_min = -0.5;
  robot.links[1].q_max = 0.3;
  bridge::WorldSettings settings;
  settings.gravity = false;
  settings.table = false;
  simbody::Simulation world(robot, {}, settings);
  world.reset(Eigen::VectorXd::Zero(1), {});
  world.set_joint_target(0, 1.0);
  CHECK(world.joint_targets()[0] == doctest::Approx(0.3));  // clamped
  world.step_to(1.0);
  CHECK(std::abs(world.q()[0] - 0.3) < 1e-3);
}

TEST_CASE("World servo: a sphere servoed into a fixed box presses harder the deeper its target, up to effort / lever") {
  // 3.3.1: at rest k_2 (d_d - d) = f_c(d): the force grows with the desired depth d_d until the
  // joint saturates at its effort; then it is effort / lever arm whatever the target.
  const double lever = 0.3, radius = 0.01, effort = 2.0;
  const double z_joint = 0.3;
  bridge::RobotSpec robot;
  robot.X_W0.p = V(0, 0, z_joint);
  robot.links = {base_link(), x_joint(0, V::Zero(), 0.2, V(0, lever, 0), effort)};
  robot.links[1].spheres = {{V(0, lever, 0), radius}};
  bridge::WorldSettings settings;
  settings.gravity = false;
  settings.table = false;
  // the box's top face just under the sphere at q = 0
  bridge::FixtureSpec box;
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::box;
  p.half_extents = V(0.015, 0.015, 0.01);
  box.shape.primitives = {p};
  box.X_WF.p = V(0, lever, z_joint - radius - p.half_extents.z());
  settings.fixtures = {box};
  simbody::Simulation world(robot, {}, settings);

  const std::vector<double> depths{0.1e-3, 0.3e-3, 0.6e-3, 1.0e-3, 1.5e-3, 3e-3, 5e-3, 8e-3, 12e-3};
  std::vector<double> forces;
  const auto t0 = std::chrono::steady_clock::now();
  for (double d_d : depths) {
    world.reset(Eigen::VectorXd::Zero(1), {});
    // rotating about +x by a negative angle lowers the sphere; small angles: depth = lever * angle
    world.set_joint_target(0, -std::asin(d_d / lever));
    world.step_to(0.3);
    double fz = 0, depth = 0;
    for (const simbody::ContactRecord& c : world.contacts())
      if (c.kind == simbody::ContactKind::link_fixture) {
        fz += std::abs(c.f_W.z());
        depth = std::max(depth, c.depth);
      }
    forces.push_back(fz);
    std::printf("servo press: desired depth %.2f mm -> depth %.3f mm, force %.3f N, torque %.3f N m\n", d_d * 1e3,
                depth * 1e3, fz, world.servo_torques()[0]);
  }
  std::printf("servo press: %zu depths in %.2f s wall\n", depths.size(), seconds_since(t0));
  const double f_max = effort / lever;
  for (std::size_t k = 0; k + 1 < depths.size(); ++k) {
    if (depths[k + 1] <= 1.5e-3) CHECK(forces[k + 1] > 1.2 * forces[k]);  // growing with the desired depth
    if (depths[k + 1] >= 5e-3) CHECK(forces[k + 1] == doctest::Approx(forces[k]).epsilon(0.02));  // saturated
  }
  CHECK(forces.front() > 0);
  CHECK(forces.front() < 0.5 * f_max);
  CHECK(forces.back() == doctest::Approx(f_max).epsilon(0.03));
  // the README's figures: 0.087, 0.44, 1.21, 2.51, 4.46 N at 0.1-1.5 mm, saturating at 6.56 N (5 %)
  const std::vector<double> readme{0.087, 0.44, 1.21, 2.51, 4.46};
  for (std::size_t k = 0; k < readme.size(); ++k) CHECK(forces[k] == doctest::Approx(readme[k]).epsilon(0.05));
  CHECK(forces.back() == doctest::Approx(6.56).epsilon(0.05));
}

TEST_CASE("World servo: 11.3 N m holds 2 kg at 0.5 m and lets 6 kg fall") {
  // 3.2.1: the robot's strength is a 5 lb (2.27 kg) load at full extension (about 0.5 m).
  const double length = 0.5, effort = 11.3;
  auto run = [&](double load, double seconds, double* sag_at_end, double* torque_at_end) {
    bridge::RobotSpec robot;
    robot.X_W0.p = V(0, 0, 1.0);
    robot.links = {base_link(), x_joint(0, V::Zero(), load, V(0, length, 0), effort)};
    bridge::WorldSettings settings;
    settings.table = false;
    simbody::Simulation world(robot, {}, settings);
    world.reset(Eigen::VectorXd::Zero(1), {});  // horizontal, target horizontal
    double t_past = -1;
    for (int k = 1; k <= 100; ++k) {
      world.step_to(seconds * k / 100);
      if (t_past < 0 && world.q()[0] < -0.5) t_past = world.time();
    }
    *sag_at_end = -world.q()[0];
    *torque_at_end = world.servo_torques()[0];
    return t_past;
  };
  double sag = 0, torque = 0;
  CHECK(run(2.0, 2.0, &sag, &torque) < 0);
  std::printf("servo strength: 2 kg sags %.2e rad, torque %.3f N m (m g l = %.3f)\n", sag, torque, 2 * 9.81 * length);
  CHECK(sag == doctest::Approx(0.9e-3).epsilon(0.1));  // the README's 0.9 mrad
  CHECK(torque == doctest::Approx(2 * 9.81 * length).epsilon(0.01));
  const double t_fall = run(6.0, 2.0, &sag, &torque);
  std::printf("servo strength: 6 kg passes 0.5 rad at %.3f s\n", t_fall);
  CHECK(t_fall > 0);
  CHECK(t_fall == doctest::Approx(0.30).epsilon(0.05));  // the README's 0.30 s
}

namespace {
/// Streams a sine (amplitude 0.5 rad, 0.5 Hz, for 1 s) to one joint as targets 10 ms apart, by
/// track_joints_to (tracked) or move_joints_to (ramps), then stops the stream; samples the target
/// and the angle every millisecond.
struct StreamRun {
  std::vector<double> target, q;
  double last_command = 0, last_slope = 0;
};
StreamRun stream_sine(bool tracked) {
  bridge::RobotSpec robot;
  robot.links = {base_link(), x_joint(0, V::Zero(), 1.0, V(0, 0.15, 0), 5.0)};
  bridge::WorldSettings settings;
  settings.gravity = false;
  settings.table = false;
  simbody::Simulation world(robot, {}, settings);
  world.reset(Eigen::VectorXd::Zero(1), {});
  StreamRun run;
  const auto command = [](int tick) { return 0.5 * std::sin(kPi * 0.01 * tick); };
  for (int tick = 1; tick <= 100; ++tick) {
    const double t1 = 0.01 * tick;
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, command(tick));
    if (tracked)
      world.track_joints_to({0}, v, t1 - world.time());
    else
      world.move_joints_to({0}, v, t1 - world.time());
    for (int k = 1; k <= 10; ++k) {
      world.step_to(t1 - 0.01 + 0.001 * k);
      run.target.push_back(world.joint_targets()[0]);
      run.q.push_back(world.q()[0]);
    }
  }
  run.last_command = command(100);  // 0, the sine at its steepest
  run.last_slope = (command(100) - command(99)) / 0.01;
  world.step_to(1.1);  // no more commands: braked to rest
  run.target.push_back(world.joint_targets()[0]);
  return run;
}
}  // namespace

TEST_CASE("World servo: a stream of tracked targets is followed as closely as ramps, and brakes to rest") {
  const StreamRun tracked = stream_sine(true), ramps = stream_sine(false);
  double lag_tracked = 0, lag_ramps = 0;
  for (std::size_t i = 0; i + 1 < tracked.q.size(); ++i) {
    lag_tracked = std::max(lag_tracked, std::abs(tracked.q[i] - tracked.target[i]));
    lag_ramps = std::max(lag_ramps, std::abs(ramps.q[i] - ramps.target[i]));
  }
  std::printf("stream targets: largest angle error %.2e rad tracked, %.2e rad ramps\n", lag_tracked, lag_ramps);
  CHECK(lag_tracked < 1.5 * lag_ramps + 1e-4);
  // after the last command the target brakes over one interval: half its motion further, at rest;
  // a ramp stops at the command. The brake starts from the integrator's own time, up to a step past
  // the command's (its tangent followed meanwhile): measured 3.2e-3 rad further; stopping at the
  // command would be 7.9e-3 off.
  CHECK(std::abs(tracked.target.back() - (tracked.last_command + tracked.last_slope * 0.01 / 2)) < 4e-3);
  CHECK(std::abs(ramps.target.back() - ramps.last_command) < 1e-12);
}

TEST_CASE("World: a simulation that cannot go on throws SimulationFailure with its time, not another exception") {
  bridge::RobotSpec robot;
  robot.links = {base_link(), x_joint(0, V::Zero(), 1.0, V(0, 0.15, 0), 5.0)};
  bridge::WorldSettings settings;
  settings.table = false;
  simbody::Simulation world(robot, {}, settings);
  world.reset(Eigen::VectorXd::Zero(1), {});
  world.set_joint_target(0, 0.5);
  world.step_to(0.1);
  // a servo gain that is not a number: the torque and so the state stop being numbers
  world.set_servo_gains(0, simbody::ServoGains{std::nan(""), 1.0});
  bool failed = false;
  try {
    world.step_to(0.2);
  } catch (const simbody::SimulationFailure& e) {
    failed = true;
    CHECK(e.time() >= 0.1);
    CHECK(e.time() <= 0.2);
    CHECK(!e.why().empty());
    CHECK(std::string(e.what()).find("the simulation failed at t = ") == 0);
  }
  CHECK(failed);
}

}  // namespace simbody_servo_test
