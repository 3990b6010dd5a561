// A scenario in the Simbody robot world: the shipped humanoid's right hand, preshaped for a palm
// grasp from the top, comes down onto an upright cylinder standing on the table, closes around
// it, lifts it and holds it. The grasp is planned with the core's kinematics (solve_arm_ik for the
// palm point and the palm orientation); the world is stepped for real and the object is moved by
// contact forces only (it is placed once, at rest on the table, by the constructor's reset).
//
// Phases (each steps the world and returns what it took): approach() (the palm from above the
// cylinder down onto its top), close() (the grasp controller of 3.3.2 curls the fingers until they
// press), lift() (the arm raises the palm), hold(seconds). Used by the doctest in
// humanoid_palm_grasp_test.cpp and meant for a Google Benchmark timing the phases: no doctest here.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/inverse_kinematics.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace wbgrasp::test {

/// The numbers of the scenario. Lengths in m, times in simulated s, angles in rad.
struct PalmGraspOptions {
  double radius = 0.025;                    ///< the cylinder's radius (5 cm across)
  double height = 0.10;                     ///< the cylinder's height, standing upright
  Eigen::Vector2d position_xy{0.10, 0.30};  ///< world x, y of its axis on the table
  /// Direction the fingers point, as a world yaw (pi/2: +y, away from the robot). The palm faces
  /// down; the thumb, on the palm's +y side, then lies to the robot's left of the fingers.
  double finger_yaw = std::numbers::pi / 2;
  /// The cylinder's axis from the palm point toward the fingers (palm -z) and toward the thumb
  /// (palm +y). 1 cm toward the fingers keeps the thumb's metacarpal, which hangs below the palm's
  /// surface, clear of the cylinder's rim on the way down: nearer the wrist (-5 mm, the value the
  /// mesh contact's creeping friction allowed) the metacarpal catches the rim, and friction that
  /// sticks tips the cylinder over by 5 degrees before the fingers close.
  double axis_offset = 0.010;
  double lateral_offset = 0.02;
  double press = 0.0005;             ///< grasp pose: the palm surface this far below the cylinder's top
  double approach_clearance = 0.04;  ///< approach pose: the palm surface this far above the top
  double lift_height = 0.10;         ///< the palm raised this far by lift()
  double approach_seconds = 0.8;     ///< the arm targets' ramp from the approach to the grasp pose
  double lift_seconds = 1.0;         ///< the ramp of the lift
  double settle_seconds = 0.2;       ///< stepped after the approach ramp
  /// Stepped after the lift ramp, part of lift(): the object re-seats in the hand (up to about
  /// 1 cm in the palm's frame) while the fingers' forces, which fall when the table lets go, come
  /// back to the level; a second is enough, and hold() then sees a settled grasp.
  double lift_settle_seconds = 1.0;
  double close_timeout = 2.0;  ///< close() gives up after this long
  double close_settle = 0.3;   ///< close(): stepped on once no finger curls any more
  Preshape preshape = Preshape::c_shape;
  GraspForce force = GraspForce::high;
  simbody::WorldOptions world{};
  simbody::HandOptions hands{};
  /// > 0: the hand joints' servo k_v = effort / this (rad/s); 0 keeps the world's default gains.
  double finger_saturation_speed = 0;
};

/// One phase: simulated interval, wall time, integrator steps.
struct PhaseTiming {
  double t_begin = 0;  ///< s, simulated
  double t_end = 0;    ///< s, simulated
  double wall_seconds = 0;
  int steps = 0;
  [[nodiscard]] double simulated_seconds() const { return t_end - t_begin; }
  /// Simulated seconds per wall second.
  [[nodiscard]] double real_time_factor() const { return wall_seconds > 0 ? simulated_seconds() / wall_seconds : 0; }
};

/// A planned arm pose: the right arm's angles and how well inverse kinematics met the targets.
struct PlannedPose {
  ArmVectorTpl<double> angles = ArmVectorTpl<double>::Zero();
  double palm_error = 0;         ///< m
  double orientation_error = 0;  ///< rad
  bool reached = false;
};

/// The right hand's palm grasp from the top of an upright cylinder, in a stepped Simbody world.
class PalmGraspScenario {
 public:
  static constexpr Side side = Side::right;

  explicit PalmGraspScenario(const RobotModel& robot, const PalmGraspOptions& options = {})
      : options_(options),
        robot_(robot),
        object_(place_on_table(cylinder_model(options))),
        world_(robot, object_, options.world, options.hands) {
    plan();
    if (options_.finger_saturation_speed > 0)
      for (Side s : both_sides)
        for (Eigen::Index k : robot_.hand_q_indices(s)) {
          const int j = static_cast<int>(k);
          simbody::ServoGains g = world_.simulation().servo_gains(j);
          g.k_v = robot_.efforts()[k] / options_.finger_saturation_speed;
          world_.simulation().set_servo_gains(j, g);
        }
    // the robot at rest in the approach pose, its right hand in the preshape's open angles; the
    // object at rest on the table where place_on_table put it
    Eigen::VectorXd q0 = robot_.neutral_configuration();
    robot_.set_arm(side, approach_.angles, q0);
    robot_.set_hand(side, robot_.preshape(side, options_.preshape).open, q0);
    world_.reset(q0, object_.X_WO());
    world_.command_hand(side, {options_.preshape, false, options_.force});
    start_position_ = world_.object_pose().p;
  }

  [[nodiscard]] const PalmGraspOptions& options() const { return options_; }
  [[nodiscard]] simbody::RobotWorld& world() { return world_; }
  [[nodiscard]] const simbody::RobotWorld& world() const { return world_; }
  [[nodiscard]] const PlacedObject& object() const { return object_; }
  [[nodiscard]] double object_mass() const { return object_.mass_M.mass; }
  /// The planned poses: above the top, pressing onto the top, lifted.
  [[nodiscard]] const PlannedPose& approach_pose() const { return approach_; }
  [[nodiscard]] const PlannedPose& grasp_pose() const { return grasp_; }
  [[nodiscard]] const PlannedPose& lift_pose() const { return lift_; }
  [[nodiscard]] bool planned() const { return approach_.reached && grasp_.reached && lift_.reached; }
  /// The planned palm orientation R_WP (x: up, the palm facing down; z: against the fingers).
  [[nodiscard]] Mat3<double> palm_orientation() const { return palm_orientation(options_.finger_yaw); }
  /// The object's position at reset, world.
  [[nodiscard]] Vec3<double> start_position() const { return start_position_; }
  /// The object's origin in the right palm's frame, now.
  [[nodiscard]] Vec3<double> object_in_palm() const {
    const RigidTransform<double> X_WP = world_.part_pose(BodyPart::right_hand);
    return X_WP.inverse() * world_.object_pose().p;
  }
  [[nodiscard]] double object_height_gain() const { return world_.object_pose().p.z() - start_position_.z(); }

  /// The hand opens to the preshape (it already is) and the arm moves from the approach pose
  /// down to the grasp pose, the palm onto the cylinder's top.
  PhaseTiming approach() {
    return timed([&] {
      world_.command_hand(side, {options_.preshape, false, options_.force});
      world_.move_joints_to(with_arm(grasp_.angles), options_.approach_seconds);
      return world_.step_to(world_.time() + options_.approach_seconds + options_.settle_seconds);
    });
  }

  /// The grasp controller closes the hand at the force level; steps until no finger curls any
  /// more (every finger pressing or closed), then close_settle longer, or until close_timeout.
  PhaseTiming close() {
    return timed([&] {
      world_.command_hand(side, {options_.preshape, true, options_.force});
      const double t0 = world_.time();
      int steps = 0;
      constexpr double dt = 0.05;
      while (world_.time() < t0 + options_.close_timeout) {
        steps += world_.step_to(world_.time() + dt);
        const auto phases = world_.finger_phases(side);
        if (std::none_of(phases.begin(), phases.end(),
                         [](simbody::FingerPhase p) { return p == simbody::FingerPhase::curling; })) {
          close_done_ = world_.time() - t0;
          break;
        }
      }
      steps += world_.step_to(world_.time() + options_.close_settle);
      return steps;
    });
  }

  /// The arm raises the palm by lift_height (the hand keeps its grasp) within lift_seconds, then
  /// lift_settle_seconds pass; settle_shift() is how far the object moved in the palm's frame
  /// during that settling.
  PhaseTiming lift() {
    return timed([&] {
      world_.move_joints_to(with_arm(lift_.angles), options_.lift_seconds);
      int steps = world_.step_to(world_.time() + options_.lift_seconds);
      const Vec3<double> lifted = object_in_palm();
      steps += world_.step_to(world_.time() + options_.lift_settle_seconds);
      settle_shift_ = (object_in_palm() - lifted).norm();
      return steps;
    });
  }
  /// m, how far the object moved in the palm's frame while the last lift() settled.
  [[nodiscard]] double settle_shift() const { return settle_shift_; }

  /// Holds still for `seconds`; slip() and max_slip() then say how far the object's origin moved
  /// in the palm's frame from the start of the hold.
  PhaseTiming hold(double seconds) {
    return timed([&] {
      const Vec3<double> start = object_in_palm();
      max_slip_ = 0;
      slip_ = 0;
      int steps = 0;
      const double t_end = world_.time() + seconds;
      while (world_.time() < t_end - 1e-12) {
        steps += world_.step_to(std::min(t_end, world_.time() + 0.1));
        max_slip_ = std::max(max_slip_, (object_in_palm() - start).norm());
      }
      slip_ = (object_in_palm() - start).norm();
      return steps;
    });
  }

  /// s from the grasp command until no finger curled (negative: close() timed out or not run).
  [[nodiscard]] double close_time() const { return close_done_; }
  /// m, how far the object's origin moved in the palm's frame from the start to the end of the last hold().
  [[nodiscard]] double slip() const { return slip_; }
  /// m, the largest such distance seen during the last hold() (sampled every 0.1 s).
  [[nodiscard]] double max_slip() const { return max_slip_; }

  /// The cylinder of the options, standing on its end at position_xy.
  static ObjectModel cylinder_model(const PalmGraspOptions& o) {
    ObjectModel m;
    m.name = "cylinder";
    m.primitives = {Cylinder{o.radius, o.height / 2}};
    m.placement.position_xy = o.position_xy;
    return m;
  }

  /// Palm down (its x axis up: the right hand's fingers curl toward the palm's -x), fingers along
  /// the world yaw (the palm's z axis against them), y completing the frame.
  static Mat3<double> palm_orientation(double finger_yaw) {
    const Vec3<double> d(std::cos(finger_yaw), std::sin(finger_yaw), 0);
    Mat3<double> R;
    R.col(0) = Vec3<double>::UnitZ();
    R.col(2) = -d;
    R.col(1) = R.col(2).cross(R.col(0));
    return R;
  }

 private:
  /// How far the palm's contact surface lies below its link frame (along the palm's -x): the
  /// deepest collision sphere of the palm link.
  [[nodiscard]] double palm_face_depth() const {
    double depth = 0;
    for (const LinkSphereTpl<double>& s : robot_.link(robot_.hand(side).palm).spheres)
      depth = std::max(depth, -s.p_LC.x() + s.radius);
    return depth;
  }

  void plan() {
    const Mat3<double> R = palm_orientation(options_.finger_yaw);
    const Vec3<double> d = -R.col(2);
    const Vec3<double> palm_point_P = robot_.arm(side).palm.p_L;
    // the palm point sits axis_offset back from the axis (against the fingers), lateral_offset
    // from it away from the thumb, and above the palm's contact surface by its height over it
    const Vec3<double> axis_top(options_.position_xy.x(), options_.position_xy.y(), options_.height);
    const double above_face = palm_face_depth() + palm_point_P.x();
    const Vec3<double> grasp = axis_top - options_.axis_offset * d - options_.lateral_offset * R.col(1) +
                               (above_face - options_.press) * Vec3<double>::UnitZ();
    const Vec3<double> approach = grasp + (options_.approach_clearance + options_.press) * Vec3<double>::UnitZ();
    const Vec3<double> lifted = grasp + options_.lift_height * Vec3<double>::UnitZ();
    Eigen::VectorXd q = robot_.neutral_configuration();
    approach_ = solve(q, approach, R, 16);
    robot_.set_arm(side, approach_.angles, q);
    grasp_ = solve(q, grasp, R, 1);
    robot_.set_arm(side, grasp_.angles, q);
    lift_ = solve(q, lifted, R, 1);
  }

  PlannedPose solve(const Eigen::VectorXd& q, const Vec3<double>& palm, const Mat3<double>& R, int starts) {
    RobotData data(robot_);
    ArmIkRequest req;
    req.side = side;
    req.palm_position = palm;
    req.palm_orientation = R;
    req.orientation_weight = 0.1;
    req.starts = starts;
    ArmIkResult r = solve_arm_ik(robot_, data, q, req);
    if (!r.reached() && starts == 1) {  // continuity failed: restarts
      req.starts = 16;
      r = solve_arm_ik(robot_, data, q, req);
    }
    return {r.angles, r.palm_error, r.orientation_error, r.reached()};
  }

  /// Every non-hand target as now, the right arm's replaced by `arm`.
  [[nodiscard]] Eigen::VectorXd with_arm(const ArmVectorTpl<double>& arm) const {
    Eigen::VectorXd q_d = world_.simulation().joint_targets();
    robot_.set_arm(side, arm, q_d);
    return q_d;
  }

  template <class F>
  PhaseTiming timed(F&& run) {
    PhaseTiming t;
    t.t_begin = world_.time();
    const auto wall0 = std::chrono::steady_clock::now();
    t.steps = run();
    t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    t.t_end = world_.time();
    return t;
  }

  PalmGraspOptions options_;
  RobotModel robot_;
  PlacedObject object_;
  simbody::RobotWorld world_;
  PlannedPose approach_, grasp_, lift_;
  Vec3<double> start_position_ = Vec3<double>::Zero();
  double close_done_ = -1;
  double max_slip_ = 0;
  double slip_ = 0;
  double settle_shift_ = 0;
};

}  // namespace wbgrasp::test
