// A physics scenario with the shipped humanoid in the Simbody world: both palms press on the two
// opposite side faces of a box standing on the table (the arms squeeze: their servo targets lie a
// little inside the box, thesis 3.3.1), lift it and hold it. The tests
// (tests/simbody/humanoid_arms_test.cpp) check what happens; a benchmark can time the phases.
//
// Only library and standard headers: no test framework.
//
// The box stands on the table in front of the robot, its long side across (world x) so that it
// fits between the hands. Each palm faces the box (the right palm's inner side is its link's -x,
// the left's +x: the fingers curl that way), its fingers pointing forward (+y) and its thumb up.
// Arm poses come from the core's inverse kinematics (solve_arm_ik, palm position and
// orientation); the arm targets move linearly in joint space between poses solved a few
// centimetres apart, so the palms stay close to straight paths.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "wbgrasp/geometry.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/inverse_kinematics.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace wbgrasp::test {

/// The numbers of the two-hand lift.
struct TwoHandLiftOptions {
  /// Full box size, m: x across (between the palms), y depth, z height. 0.25 x 0.10 x 0.15 m is
  /// 3.75e-3 m^3, 1.00125 kg at the library's density of 267 kg/m^3.
  Vec3<double> box_size{0.25, 0.10, 0.15};
  Eigen::Vector2d box_xy{0.0, 0.22};    ///< m, where the box stands (its centre) on the table
  double palm_height = 0.075;           ///< m above the table of the palm points while grasping
  double approach_gap = 0.03;           ///< m between each palm's surface and the box face on approach
  double squeeze_depth = 0.01;          ///< m: each palm's target this far inside its box face
  double lift_height = 0.12;            ///< m the palm targets rise
  double approach_seconds = 1.5;        ///< the targets move to the approach pose within this
  double settle_seconds = 0.3;          ///< then stay there this long
  double squeeze_seconds = 0.4;         ///< the targets move inside the faces within this
  double squeeze_settle_seconds = 0.2;  ///< then stay this long before lifting
  double lift_seconds = 1.2;            ///< the targets rise within this
  double lift_settle_seconds = 0.2;     ///< then stay this long (the hold starts after it)
  int lift_waypoints = 4;               ///< IK poses along the lift (straight palm paths)
  /// Joint servo (3.3.1) of every joint: k_p (1/s) and the speed error of full effort (rad/s);
  /// <= 0 keeps the world's defaults (10 1/s, 0.01 rad/s).
  double servo_k_p = 0;
  double servo_saturation_speed = 0;
  simbody::WorldOptions world{};
  simbody::HandOptions hands{};
};

/// One phase of the scenario: simulated and wall time, integrator steps.
struct ScenarioPhase {
  std::string name;
  double t_begin = 0, t_end = 0;  ///< s, simulated
  double wall_seconds = 0;        ///< s of wall-clock time the phase took
  int steps = 0;                  ///< integrator steps
  [[nodiscard]] double real_time_factor() const { return wall_seconds > 0 ? (t_end - t_begin) / wall_seconds : 0; }
};

/// The box between the two palms of the humanoid: approach(), squeeze(), lift(), hold(seconds),
/// each stepping the world and recording what happened.
struct TwoHandLiftScenario {
  /// The inner (palm-side) direction of each palm in its own link frame: right -x, left +x.
  static Vec3<double> palm_normal_P(Side s) { return Vec3<double>(s == Side::right ? -1.0 : 1.0, 0, 0); }
  /// Palm orientation while grasping: inner side toward the box (world -x for the right hand, +x
  /// for the left), fingers forward (+y), thumb up: R_WP = Rx(90 deg) for both.
  static Mat3<double> grasp_orientation() {
    return Eigen::AngleAxisd(std::numbers::pi / 2, Vec3<double>::UnitX()).toRotationMatrix();
  }

  static PlacedObject make_box(const TwoHandLiftOptions& o) {
    ObjectModel m;
    m.name = "two-hand box";
    m.primitives = {Box{o.box_size / 2}};
    m.placement.position_xy = o.box_xy;
    return place_on_table(m);
  }

  explicit TwoHandLiftScenario(const RobotModel& robot_model, TwoHandLiftOptions opts = {})
      : robot(robot_model),
        options(std::move(opts)),
        box(make_box(options)),
        world(robot, box, options.world, options.hands) {
    if (options.servo_k_p > 0 && options.servo_saturation_speed > 0)
      world.simulation().set_servo_gains(options.servo_k_p, options.servo_saturation_speed);
    start_height = world.object_pose().p.z();
    // palm radius: the palm's contact spheres' extent along its inner normal
    for (Side s : both_sides) {
      const auto& palm = robot.link(robot.hand(s).palm);
      double r = 0;
      for (const auto& sp : palm.spheres) r = std::max(r, sp.p_LC.dot(palm_normal_P(s)) + sp.radius);
      palm_thickness[index_of(s)] = r;
    }
    q_start = robot.neutral_configuration();
  }

  // ---- the world and its inputs
  RobotModel robot;
  TwoHandLiftOptions options;
  PlacedObject box;
  simbody::RobotWorld world;
  double start_height = 0;                 ///< m, the box's centre at the start
  std::array<double, 2> palm_thickness{};  ///< m, palm point to the palm's inner surface, per side
  Eigen::VectorXd q_start;                 ///< the start configuration (neutral)
  Eigen::VectorXd q_approach, q_squeeze;   ///< arm targets of the phases (hands: neutral)
  std::vector<Eigen::VectorXd> q_lift;     ///< the lift's waypoints, last = top
  double worst_ik_error = 0;               ///< m or rad, the largest palm error of the IK poses

  // ---- what happened
  std::vector<ScenarioPhase> phases;
  /// The box's origin in each palm's frame at the start of the hold (the first hold() call).
  std::array<Vec3<double>, 2> hold_reference{};
  bool holding = false;
  double max_slip = 0;             ///< m, the largest displacement of the box in either palm's frame during hold()
  double hold_min_height = 0;      ///< m, the lowest box centre seen during hold()
  double max_shoulder_torque = 0;  ///< N m, the largest |servo torque| of the four shoulder joints seen

  // ---- geometry
  [[nodiscard]] double box_half_width() const { return options.box_size.x() / 2; }
  /// The palm point's target for side s: `outside` m beyond the box face (negative: inside), at
  /// height z, at the box's y.
  [[nodiscard]] Vec3<double> palm_target(Side s, double outside, double z) const {
    const double sign = s == Side::right ? 1.0 : -1.0;
    const double x = options.box_xy.x() + sign * (box_half_width() + palm_thickness[index_of(s)] + outside);
    return {x, options.box_xy.y(), z};
  }

  /// Both arms' IK for palm targets at `outside` and `z`, starting from q_guess (the other
  /// joints are copied from it).
  Eigen::VectorXd solve_pose(const Eigen::VectorXd& q_guess, double outside, double z) {
    Eigen::VectorXd q = q_guess;
    RobotData data(robot);
    for (Side s : both_sides) {
      ArmIkRequest req;
      req.side = s;
      req.palm_position = palm_target(s, outside, z);
      req.palm_orientation = grasp_orientation();
      req.orientation_weight = 0.1;
      const ArmIkResult r = solve_arm_ik(robot, data, q, req);
      if (!r.reached())
        throw std::runtime_error("TwoHandLiftScenario: no arm pose for the " + std::string(name_of(s)) +
                                 " palm (error " + std::to_string(r.palm_error) + " m, " +
                                 std::to_string(r.orientation_error) + " rad)");
      worst_ik_error = std::max({worst_ik_error, r.palm_error, r.orientation_error});
      robot.set_arm(s, r.angles, q);
    }
    return q;
  }

  /// A first guess for the grasp poses: upper arms down and forward, elbows bent, forearms forward.
  [[nodiscard]] Eigen::VectorXd initial_guess() const {
    Eigen::VectorXd q = q_start;
    for (Side s : both_sides) {
      ArmVectorTpl<double> a;
      a << 0.5, 0.1, 0.0, 1.1, 0.0, 0.0, 0.0;
      robot.set_arm(s, a, q);
    }
    return q;
  }

  // ---- the box and the palms, now
  [[nodiscard]] double box_height() const { return world.object_pose().p.z(); }
  [[nodiscard]] double height_gained() const { return box_height() - start_height; }
  [[nodiscard]] Vec3<double> box_in_palm(Side s) const {
    const RigidTransform<double> X_WP = world.part_pose(s == Side::right ? BodyPart::right_hand : BodyPart::left_hand);
    return X_WP.inverse() * world.object_pose().p;
  }
  [[nodiscard]] bool touches(BodyPart part) const {
    const std::vector<BodyPart> parts = world.touching_parts();
    return std::find(parts.begin(), parts.end(), part) != parts.end();
  }
  [[nodiscard]] bool touches_table() const { return touches(BodyPart::table); }
  /// The summed force of a hand (palm and fingers) on the box, world, N.
  [[nodiscard]] Vec3<double> hand_force(Side s) const {
    const BodyPart part = s == Side::right ? BodyPart::right_hand : BodyPart::left_hand;
    Vec3<double> f = Vec3<double>::Zero();
    for (const simbody::PartContact& c : world.contacts())
      if (c.part == part) f += c.f_W;
    return f;
  }
  /// The shoulder joints' q indices (flexion, abduction of both arms).
  [[nodiscard]] std::array<Eigen::Index, 4> shoulder_joints() const {
    const auto r = robot.arm_q_indices(Side::right), l = robot.arm_q_indices(Side::left);
    return {r[0], r[1], l[0], l[1]};
  }

  // ---- the phases
  /// From the neutral configuration the palms move to `approach_gap` outside the box faces at
  /// the grasp height, and settle.
  void approach() {
    q_approach = solve_pose(initial_guess(), options.approach_gap, options.palm_height);
    run("approach", [&] {
      world.move_joints_to(q_approach, options.approach_seconds);
      step(world.time() + options.approach_seconds + options.settle_seconds);
    });
  }
  /// The palm targets move `squeeze_depth` inside the faces: the arms press on the box.
  void squeeze() {
    q_squeeze = solve_pose(q_approach, -options.squeeze_depth, options.palm_height);
    run("squeeze", [&] {
      world.move_joints_to(q_squeeze, options.squeeze_seconds);
      step(world.time() + options.squeeze_seconds + options.squeeze_settle_seconds);
    });
  }
  /// The palm targets rise `lift_height` (still inside the faces) through lift_waypoints IK poses.
  void lift() {
    q_lift.clear();
    Eigen::VectorXd q = q_squeeze;
    const int n = std::max(1, options.lift_waypoints);
    for (int k = 1; k <= n; ++k) {
      q = solve_pose(q, -options.squeeze_depth, options.palm_height + options.lift_height * k / n);
      q_lift.push_back(q);
    }
    run("lift", [&] {
      for (int k = 0; k < n; ++k) {
        const double dt = options.lift_seconds / n;
        world.move_joints_to(q_lift[static_cast<std::size_t>(k)], dt);
        step(world.time() + dt);
      }
      step(world.time() + options.lift_settle_seconds);
    });
  }
  /// The targets stay at the top; `seconds` of simulated time, the box's displacement in each
  /// palm's frame sampled every `sample` s against where it was when the hold began.
  void hold(double seconds, double sample = 0.05) {
    if (!holding) {
      for (Side s : both_sides) hold_reference[index_of(s)] = box_in_palm(s);
      hold_min_height = box_height();
      holding = true;
    }
    run("hold", [&] {
      const double t_end = world.time() + seconds;
      while (world.time() < t_end - 1e-12) {
        step(std::min(t_end, world.time() + sample));
        for (Side s : both_sides) max_slip = std::max(max_slip, (box_in_palm(s) - hold_reference[index_of(s)]).norm());
        hold_min_height = std::min(hold_min_height, box_height());
      }
    });
  }

  /// The phase record of the last phase called `name` (nullptr if none).
  [[nodiscard]] const ScenarioPhase* phase(const std::string& name) const {
    for (auto it = phases.rbegin(); it != phases.rend(); ++it)
      if (it->name == name) return &*it;
    return nullptr;
  }

 private:
  int steps_ = 0;
  /// Steps to t, also watching the shoulder torques at the end.
  void step(double t) {
    steps_ += world.step_to(t);
    const Eigen::VectorXd tau = world.simulation().servo_torques();
    for (Eigen::Index k : shoulder_joints()) max_shoulder_torque = std::max(max_shoulder_torque, std::abs(tau[k]));
  }
  template <class F>
  void run(const std::string& name, F&& body) {
    ScenarioPhase p;
    p.name = name;
    p.t_begin = world.time();
    steps_ = 0;
    const auto t0 = std::chrono::steady_clock::now();
    body();
    p.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    p.t_end = world.time();
    p.steps = steps_;
    phases.push_back(p);
  }
};

}  // namespace wbgrasp::test
