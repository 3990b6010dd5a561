// wbgrasp::simbody, C++17 backend internals: the joint servo and the hand grasp controller of
// thesis 3.3 as plain data and logic (no Simbody here; world.cpp applies the torques and feeds the
// controllers the contacts it samples).
#pragma once

#include <cstdint>
#include <vector>

#include "../bridge.hpp"

namespace wbgrasp::simbody::bridge::detail {

/// A joint target, continuous in time so that a servo that follows it exerts a continuous torque
/// and the integrator need not restart when the target changes. Two kinds:
/// - a ramp (rest to rest): `base` at time `t0`, moving at `rate` (rad/s) until it reaches `goal`,
///   then staying there; its slope jumps where it starts and stops;
/// - a track (a stream of targets, one every `span` seconds): a cubic Hermite segment from `base`
///   with slope `slope0` at `t0` to `goal` at `t0 + span` with the secant slope `slope1`, so a stream
///   of tracks is C1 (no slope jumps, the integrator keeps its step size through them). When no new
///   target comes, the target brakes over one more span to rest at `goal + slope1 span / 2` (an
///   overshoot of half a span's motion, the price of a slope without a jump).
struct JointTarget {
  enum class Kind : std::uint8_t { ramp, track };
  Kind kind = Kind::ramp;
  double base = 0, t0 = 0, rate = 0, goal = 0;
  double span = 0, slope0 = 0, slope1 = 0;  ///< the track's

  [[nodiscard]] double at(double t) const;
  /// rad/s at time t.
  [[nodiscard]] double slope(double t) const;
  /// Holds `value` from time t on.
  void hold(double value, double t);
  /// From the present value at time t, toward `to` at speed `speed` (> 0).
  void ramp(double t, double to, double speed);
  /// From the present value and slope at time t, arriving at `to` at t + seconds (> 0) with the
  /// secant slope.
  void track(double t, double to, double seconds);
};

/// One revolute joint's servo (3.3.1): desired speed v_d = k_p (q_d - q), torque
/// tau = clamp(k_v (v_d - u), -effort, effort), plus a one-sided joint stop beyond a limit.
struct JointServo {
  int link = -1;
  double q_min = 0, q_max = 0;
  bool limited = false;  ///< false when the spec's q_min >= q_max (no limits given)
  double effort = 0;     ///< N m
  ServoGains gains;
  /// tau = effort tanh(k_v (v_d - u) / effort) instead of the clamp: the same slope at zero,
  /// smooth where it saturates (the hands' joints, WorldSettings::hand_saturation_speed).
  bool smooth = false;
  double limit_stiffness = 0;    ///< N m/rad
  double limit_dissipation = 0;  ///< s/rad
  JointTarget target;

  /// The target at time t, clamped into the limits.
  [[nodiscard]] double target_at(double t) const;
  /// N m at time t for angle q (rad) and speed u (rad/s): drive_torque + stop_torque.
  [[nodiscard]] double torque(double t, double q, double u) const { return drive_torque(t, q, u) + stop_torque(q, u); }
  /// N m, the servo's own torque (at most the effort): what its motor exerts.
  [[nodiscard]] double drive_torque(double t, double q, double u) const;
  /// N m, the joint stop's torque (zero inside the limits; not capped by the effort).
  [[nodiscard]] double stop_torque(double q, double u) const;
};

/// What the controller sees of the world at a sampling instant.
struct HandInputs {
  double t = 0;
  /// From when a continuous target change takes effect (>= t: the integrator's advanced time; a
  /// change from t would alter forces CPodes has already integrated over, making them jump).
  double t_targets = 0;
  const std::vector<double>* q = nullptr;            ///< every joint's angle, by q index
  const std::vector<char>* link_touches = nullptr;   ///< by link: does it touch the object
  const std::vector<double>* link_forces = nullptr;  ///< by link: N on the object (only when asked)
};

/// The hand grasp controller of 3.3.2 for one hand. It drives the hand's servo targets.
class HandController {
 public:
  /// `joint_of_entry`: the q index of each entry of spec.links; `distal_links`: per entry, its link
  /// and every link distal to it (a joint in no finger stops when any of them touches).
  HandController(const HandSpec& spec, std::vector<int> joint_of_entry, std::vector<std::vector<int>> distal_links);

  void preshape(double t, std::vector<JointServo>& servos);
  void grasp(double t, GraspForce level, std::vector<JointServo>& servos);
  void release(double t, std::vector<JointServo>& servos);
  /// Stops all control (reset): every finger idle, the targets left to the caller.
  void stop();
  /// A new preshape: its open and closed angles (one per hand link); takes effect at the next
  /// preshape, grasp or release.
  void set_shape(const Eigen::VectorXd& open, const Eigen::VectorXd& closed);
  /// The grip force level of the grasp in progress (and of later ones), without restarting it.
  void set_force_level(GraspForce level);
  [[nodiscard]] bool grasping() const { return grasping_; }

  /// Whether update() has work to do at each sample.
  [[nodiscard]] bool active() const { return grasping_; }
  /// Whether update() needs the links' contact forces (a finger is pressing).
  [[nodiscard]] bool needs_forces() const;

  /// One sampling instant. Returns true when a target jumped (the integrator must restart).
  bool update(const HandInputs& in, std::vector<JointServo>& servos);

  [[nodiscard]] const std::vector<FingerPhase>& phases() const { return phases_; }
  [[nodiscard]] const std::vector<double>& finger_forces() const { return finger_forces_; }

 private:
  enum class JointMode { idle, curling, held, force, done };
  /// The spec entry of a finger's k-th joint.
  [[nodiscard]] int entry(int finger, int k) const { return finger_entries_[finger][k]; }
  /// The parts of update(): each returns whether a target jumped.
  void hold_here(int e, const HandInputs& in, std::vector<JointServo>& servos);
  void mark_done(const HandInputs& in, const std::vector<JointServo>& servos);
  bool stop_joints_in_no_finger(const HandInputs& in, std::vector<JointServo>& servos);
  bool curl_finger(int f, const HandInputs& in, std::vector<JointServo>& servos);
  void regulate_grip(int f, const HandInputs& in, std::vector<JointServo>& servos) const;

  HandSpec spec_;
  std::vector<int> joint_of_entry_;
  std::vector<std::vector<int>> distal_links_;    ///< per entry
  std::vector<std::vector<int>> finger_entries_;  ///< per finger, the spec entries of its links, base first
  std::vector<int> finger_of_entry_;              ///< -1 for hand joints in no finger
  std::vector<JointMode> modes_;                  ///< per entry
  std::vector<double> goal_time_;                 ///< per entry: when its target reached the closed angle (-1: not yet)
  std::vector<FingerPhase> phases_;
  std::vector<double> finger_forces_;
  bool grasping_ = false;
  double force_target_ = 0;
};

}  // namespace wbgrasp::simbody::bridge::detail
