// wbgrasp: the teleoperation controller (thesis 4.1): what a person's tracker moves and switch
// presses become, independent of how they are entered (the tool's keyboard window, a tracker
// device, a script).
//
// A Teleoperation holds each arm's palm, palm orientation and elbow targets and its hand command,
// and writes what changes as a DemonstrationStream (stream.hpp) that record_demonstration replays:
//  - a sample at t = 0 with both arms' start targets (forward kinematics of the start
//    configuration) and hands (flat, open, high force);
//  - for every change of an arm's targets at time t, a sample at t holding the previous targets
//    (unless that arm's last sample was at t), then one with the new: a replay, which
//    interpolates between samples, then steps the targets when the person did;
//  - for a hand change, a sample with that one field.
// Positions are rounded to the micrometre and orientations' roll, pitch and yaw to 1e-6 degrees,
// so that the file holds the targets the session used, without rounding noise. A move that would
// put a target farther than max_target_reach from the world origin is refused.
//
// track() turns the targets into the next arm command as record_demonstration does: inverse
// kinematics from the previous command, the step limited per joint (RecordOptions).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <cstddef>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/demonstration/stream.hpp"
#include "wbgrasp/geometry/object_model.hpp"  // rotation_from_rpy, rpy_from_rotation

namespace wbgrasp {

/// Step sizes and bounds of a teleoperation.
struct TeleopOptions {
  double position_step = 0.01;                            ///< m per move
  double angle_step = 10 * 3.14159265358979323846 / 180;  ///< rad per turn
  double max_target_reach = 2.0;                          ///< m from the world origin: farther moves are refused
};

/// What one arm's trackers and switch say now.
struct TeleopArm {
  Vec3<double> palm = Vec3<double>::Zero();
  Mat3<double> orientation = Mat3<double>::Identity();
  Vec3<double> elbow = Vec3<double>::Zero();
  HandCommand hand{Preshape::flat, false, GraspForce::high};
  double palm_error = 0;  ///< m, of the last inverse-kinematics solve
};

/// A target position rounded to the micrometre (+ 0.0: no -0).
[[nodiscard]] inline Vec3<double> snap_position(const Vec3<double>& p) {
  return p.unaryExpr([](double v) { return std::round(v * 1e6) / 1e6 + 0.0; });
}

/// An orientation whose roll, pitch and yaw are rounded to 1e-6 degrees: 10 degree turns stay
/// 10, 20, 30 instead of gathering rounding noise.
[[nodiscard]] inline Mat3<double> snap_orientation(const Mat3<double>& R) {
  const Vec3<double> deg = rpy_from_rotation(R).unaryExpr([](double r) { return rad_to_deg(r); });
  const Vec3<double> rpy = deg.unaryExpr([](double d) { return deg_to_rad(std::round(d * 1e6) / 1e6 + 0.0); });
  return rotation_from_rpy(rpy);
}

/// The preshape after p in the cycle flat -> l -> c -> flat.
[[nodiscard]] constexpr Preshape next_preshape(Preshape p) {
  switch (p) {
    case Preshape::flat:
      return Preshape::l_shape;
    case Preshape::l_shape:
      return Preshape::c_shape;
    case Preshape::c_shape:
      break;
  }
  return Preshape::flat;
}

/// The teleoperation of a GraspingRobot (see the file comment). Every change takes the simulated
/// time it happens at and applies to the selected arm.
template <GraspingRobot R>
requires std::same_as < robot_scalar_t<R>,
double > class Teleoperation {
 public:
  Teleoperation(const R& robot, const Eigen::VectorXd& q0, const TeleopOptions& options = {})
      : robot_(robot), data_(robot_traits<R>::make_data(robot)), options_(options) {
    using T = robot_traits<R>;
    T::forward_kinematics(robot_, data_, q0);
    StreamSample first;
    first.time = 0;
    for (Side s : both_sides) {
      TeleopArm& a = arms_[index_of(s)];
      a.palm = snap_position(T::arm_point(robot_, data_, s, ArmPoint::palm));
      a.orientation = snap_orientation(T::palm_frame(robot_, data_, s).R);
      a.elbow = snap_position(T::arm_point(robot_, data_, s, ArmPoint::elbow));
      StreamArm& f = first.arm[index_of(s)];
      f = targets_of(a);
      f.preshape = a.hand.preshape;
      f.grasp = a.hand.grasp;
      f.force = a.hand.force;
    }
    stream_.samples.push_back(first);
  }

  void select(Side s) { selected_ = s; }
  /// Moves the selected palm target by position_step along unit direction d; false if refused.
  bool move_palm(const Vec3<double>& d, double t) { return move(&TeleopArm::palm, d, t); }
  /// Moves the selected elbow target likewise.
  bool move_elbow(const Vec3<double>& d, double t) { return move(&TeleopArm::elbow, d, t); }
  /// Turns the selected palm orientation target by `angle` about the world axis `axis`.
  void turn(const Vec3<double>& axis, double angle, double t) {
    const TeleopArm before = arm();
    arm().orientation = snap_orientation(Eigen::AngleAxisd(angle, axis).toRotationMatrix() * before.orientation);
    change_arm(t, before);
  }
  /// The selected hand's next preshape (next_preshape).
  void cycle_preshape(double t) {
    StreamArm f;
    f.preshape = arm().hand.preshape = next_preshape(arm().hand.preshape);
    append(t, f);
  }
  /// The selected hand grasps, or lets go.
  void toggle_grasp(double t) {
    StreamArm f;
    f.grasp = arm().hand.grasp = !arm().hand.grasp;
    append(t, f);
  }
  /// The selected hand's grasp force: high <-> low.
  void toggle_force(double t) {
    StreamArm f;
    f.force = arm().hand.force = arm().hand.force == GraspForce::high ? GraspForce::low : GraspForce::high;
    append(t, f);
  }

  /// The next arm command from q_cmd (the previous one): each arm's targets by inverse
  /// kinematics, the step limited to RecordOptions::max_joint_step per joint.
  void track(Eigen::VectorXd& q_cmd) {
    const RecordOptions o;
    for (Side s : both_sides) {
      TeleopArm& a = arms_[index_of(s)];
      ArmTargets targets;
      targets.palm = a.palm;
      targets.palm_orientation = a.orientation;
      targets.elbow = a.elbow;
      const ArmIkResult r = robot_traits<R>::solve_arm_ik(robot_, data_, q_cmd, tracking_ik_request(s, targets, o));
      set_arm_angles(robot_, s, limit_joint_step(arm_angles_of(robot_, s, q_cmd), r.angles, o.max_joint_step), q_cmd);
      a.palm_error = r.palm_error;
    }
  }

  [[nodiscard]] const TeleopArm& arm(Side s) const { return arms_[index_of(s)]; }
  [[nodiscard]] Side selected() const { return selected_; }
  [[nodiscard]] const DemonstrationStream& stream() const { return stream_; }
  [[nodiscard]] DemonstrationStream& stream() { return stream_; }
  /// Changes written after the first sample.
  [[nodiscard]] std::size_t changes() const { return changes_; }
  [[nodiscard]] const TeleopOptions& options() const { return options_; }

 private:
  TeleopArm& arm() { return arms_[index_of(selected_)]; }

  static StreamArm targets_of(const TeleopArm& a) {
    StreamArm f;
    f.palm = a.palm;
    f.palm_orientation = a.orientation;
    f.elbow = a.elbow;
    return f;
  }

  void append(double t, const StreamArm& f) {
    StreamSample s;
    s.time = t;
    s.arm[index_of(selected_)] = f;
    stream_.samples.push_back(s);
    ++changes_;
  }

  void change_arm(double t, const TeleopArm& before) {
    double& last = last_arm_sample_[index_of(selected_)];
    if (last < t) {
      StreamSample hold;
      hold.time = t;
      hold.arm[index_of(selected_)] = targets_of(before);
      stream_.samples.push_back(hold);
    }
    last = t;
    append(t, targets_of(arm()));
  }

  bool move(Vec3<double> TeleopArm::*target, const Vec3<double>& d, double t) {
    const TeleopArm before = arm();
    const Vec3<double> p = snap_position(before.*target + options_.position_step * d);
    if (p.norm() > options_.max_target_reach) return false;
    arm().*target = p;
    change_arm(t, before);
    return true;
  }

  const R& robot_;
  robot_data_t<R> data_;
  TeleopOptions options_;
  std::array<TeleopArm, 2> arms_{};
  std::array<double, 2> last_arm_sample_{};
  Side selected_ = Side::right;
  std::size_t changes_ = 0;
  DemonstrationStream stream_;
};

}  // namespace wbgrasp
