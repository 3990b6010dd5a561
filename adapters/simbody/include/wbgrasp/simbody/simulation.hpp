// wbgrasp::simbody::Simulation: the raw Simbody system of a robot at its table with one object and
// any fixtures (thesis ch. 3), addressed by link, joint and hand index.
//
// The adapter's three names for a world, and the core's one:
//   wbgrasp::World (concepts/world.hpp)  the core's concept: what adjustment, control and execution
//                                        need of any simulator, in body parts and sides;
//   simbody::RobotWorld (robot_world.hpp) the Simbody model of that concept, built from a RobotModel
//                                        and a PlacedObject, both hands under grasp controllers;
//   simbody::Simulation (this header)    the raw system RobotWorld wraps: built from the plain specs
//                                        of specs.hpp (RobotSpec, ObjectSpec, WorldSettings; the
//                                        robot contract is written there), links and hands by index;
//   bridge::SimulationBackend (internal) the C++17 object behind Simulation that includes Simbody.
// Contact is analytic by default (closed-form sphere-primitive and support-point contact, anchored
// friction) or Simbody's mesh contact as the reference (bridge::ContactModel); the table top is the
// plane z = 0, infinite in x and y (its front edge at y = 0 is not modelled); the integrator is
// CPodes BDF/Newton, driven directly (src/backend/cpodes_stepper.hpp).
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/simbody/specs.hpp"

namespace wbgrasp::simbody {

namespace bridge {
class SimulationBackend;  // internal (src/bridge.hpp)
struct WorldState;        // internal: what a Simulation::Snapshot holds
}  // namespace bridge

/// What touches what in a contact (mirrors bridge::ContactKind).
enum class ContactKind { object_table, object_link, object_fixture, link_link, link_fixture, other };

/// One active contact and its force. Every field is SI, frames in the monogram style.
struct ContactRecord {
  ContactKind kind = ContactKind::other;
  int link = -1;       ///< robot link touching (object_link, link_fixture; the higher link of link_link)
  int link2 = -1;      ///< link_link: the lower link, which plays the object's role in p_O
  int body_part = -1;  ///< the body part of `link` (from the robot spec)
  int fixture = -1;    ///< fixture index (object_fixture, link_fixture)
  int primitive = -1;  ///< object primitive touched
  int sphere = -1;     ///< contact sphere of `link` touched
  /// Point on the object's surface, object frame (link_link: on link2, link_fixture: on the link, in its frame)
  Vec3<double> p_O = Vec3<double>::Zero();
  Vec3<double> p_P = Vec3<double>::Zero();  ///< point on the part's surface, part frame (table: world)
  Vec3<double> p_W = Vec3<double>::Zero();  ///< contact point (centre of pressure), world
  Vec3<double> n_W = Vec3<double>::Zero();  ///< unit normal out of the object toward the part, world
  double depth = 0;                         ///< overlap of the undeformed surfaces, m
  Vec3<double> f_W = Vec3<double>::Zero();  ///< force on the object, world, N
  double force = 0;                         ///< |f_W|, N
};

/// Servo gains of one joint (3.3.1): desired speed k_p (q_d - q), torque k_v (desired - actual speed).
struct ServoGains {
  double k_p = 0;  ///< 1/s
  double k_v = 0;  ///< N m s/rad
};

/// The two grip force levels of a grasp (9.3), HandSpec::low_force and high_force: the core's.
using wbgrasp::GraspForce;

/// Where one finger of a hand is in its grasp (3.3.2).
enum class FingerPhase {
  idle,      ///< not grasping (preshaped, released or never commanded)
  curling,   ///< joints moving toward the closed preshape; a touching link and those proximal to it hold
  pressing,  ///< the tip touched: the distal joints are fixed, the base joint keeps the grip force
  closed     ///< nothing moves any more and the tip never touched
};

/// A part the object can touch: the table (id -1), a robot body part (id = LinkSpec::body_part)
/// or a fixture (id = its index).
struct PartId {
  ContactKind kind = ContactKind::other;  ///< object_table, object_link or object_fixture
  int id = -1;
  friend bool operator==(const PartId&, const PartId&) = default;
};

/// A part touching the object now.
struct PartTouch {
  PartId part;
  int contacts = 0;  ///< contact patches
  double force = 0;  ///< N, magnitude of the summed force of the part on the object
};

/// The object gained or lost contact with a part.
struct ContactEvent {
  /// s: the sampling instant at which the change was first seen. Contacts are sampled every
  /// WorldSettings::event_interval of simulated time (1 ms by default) during step_to, and at
  /// reset; a touch shorter than that may be missed, and a time is late by up to one interval.
  double time = 0;
  bool gained = true;
  PartId part;
};

/// What the integrator did since the world was built (specs.hpp).
using SimulationStatistics = bridge::SimulationStatistics;

/// The robot, one object, the table and any fixtures as one Simbody system with its integrator.
/// A System/State pair behind one handle: const members read the current state; reset, the
/// switches and step_to change it.
/// A simulation that cannot go on: the integrator gave up or made no progress, Simbody refused a
/// state, or the state is no longer finite. A run's outcome with its reason (the tool exits 1),
/// not an internal error: physics that diverges on an object that passed validation is a result.
class SimulationFailure : public std::runtime_error {
 public:
  SimulationFailure(double t, const std::string& why);
  /// s, the simulated time the simulation stopped at
  [[nodiscard]] double time() const { return t_; }
  /// the reason, without the time
  [[nodiscard]] const std::string& why() const { return why_; }

 private:
  double t_;
  std::string why_;
};

class Simulation {
 public:
  /// Builds the system. Throws std::invalid_argument for a malformed robot or object.
  Simulation(const bridge::RobotSpec& robot, const bridge::ObjectSpec& object, const bridge::WorldSettings& settings);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  [[nodiscard]] int num_links() const;
  [[nodiscard]] int num_q() const;  ///< one angle per revolute joint, in link order
  [[nodiscard]] bool has_object() const;

  /// Time 0, joint angles q (rad, num_q of them), object pose X_WO, every speed zero.
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO);
  /// Gravity (-9.81 m/s^2 along world z) on or off, from now on.
  void set_gravity(bool on);
  /// The table top in place or removed, from now on: a diagnostic switch (the thesis keeps the
  /// table in every stage; 7.5 considered removing it and rejected that).
  void set_table(bool on);
  [[nodiscard]] bool gravity() const;
  [[nodiscard]] bool table() const;

  /// Integrates until time t_end (s); returns the integrator steps taken. Throws SimulationFailure
  /// when the simulation cannot go on (the world stays at its last accepted state).
  int step_to(double t_end);
  [[nodiscard]] double time() const;

  [[nodiscard]] Eigen::VectorXd q() const;
  [[nodiscard]] RigidTransform<double> link_pose(int link) const;  ///< X_WL
  [[nodiscard]] RigidTransform<double> object_pose() const;        ///< X_WO
  [[nodiscard]] Vec3<double> object_velocity() const;              ///< of the object frame origin, world
  [[nodiscard]] Vec3<double> object_angular_velocity() const;      ///< world
  [[nodiscard]] std::vector<ContactRecord> contacts() const;       ///< active contacts with force, now

  // ---- the joint servo (3.3.1). Joints are numbered as the entries of q.
  // Every revolute joint is servoed: v_d = k_p (q_d - q), tau = clamp(k_v (v_d - u), -effort,
  // effort), effort = LinkSpec::max_effort; k_v = effort / WorldSettings::servo_saturation_speed
  // unless set. At rest under a load torque tau_l the angle error is tau_l / (k_v k_p): the
  // "generalised spring" of 3.3.1, whose stiffness also sets how hard a target inside a surface
  // presses, up to the effort. Targets are clamped into [q_min, q_max]; beyond a limit a stiff
  // one-sided spring-damper, not capped by the effort, is the joint stop (LinkSpec limits with
  // q_min >= q_max mean none). reset() makes the reset angles the targets.

  /// Every joint's target, from now (a step: the effort limit shapes the motion).
  void set_joint_targets(const Eigen::VectorXd& q_d);
  void set_joint_target(int joint, double q_d);
  /// Targets of the listed joints only (values[k] for joints[k]); the others keep theirs.
  void set_joint_targets(const std::vector<int>& joints, const Eigen::VectorXd& values);
  /// The listed joints' targets move linearly to values within `seconds`; the others keep theirs.
  void move_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds);
  /// The listed joints' targets as one of a stream of targets about `seconds` apart: a smooth (C1)
  /// path from the present target and its slope to values at `seconds` from now, arriving at the
  /// secant speed; without a next one it brakes to rest over `seconds`, overshooting by half of the
  /// last interval's motion. For teleoperation and stream replay; move_joints_to for rest to rest.
  void track_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds);
  /// Targets moving linearly from the present ones to q_d within `seconds`, then staying.
  void move_joints_to(const Eigen::VectorXd& q_d, double seconds);
  [[nodiscard]] Eigen::VectorXd joint_targets() const;  ///< now, clamped as the servo uses them
  /// Every joint: k_p (1/s) and k_v = max_effort / saturation_speed (saturation speed in rad/s).
  void set_servo_gains(double k_p, double saturation_speed);
  void set_servo_gains(int joint, const ServoGains& gains);
  [[nodiscard]] ServoGains servo_gains(int joint) const;
  [[nodiscard]] Eigen::VectorXd servo_torques() const;  ///< N m on every joint now, joint stops included
  /// N m on every joint now, the joint stops' part of servo_torques() alone (zero inside the limits).
  [[nodiscard]] Eigen::VectorXd stop_torques() const;
  /// Per joint, |servo torque| / effort now, in [0, 1]: the servo's own torque only, without the
  /// joint stop's, so a joint pressed against its limit reads only what its motor adds (with the
  /// default gains the servo and the stop, equally stiff, share a load that presses a joint past its
  /// limit). 1 (clamp) or nearly 1 (a hand's tanh) when the motor gives all it has; 0 for a joint of
  /// no effort. A joint that stays near 1 while the world is at rest is too weak for its load
  /// (an object too heavy to lift).
  [[nodiscard]] Eigen::VectorXd servo_saturation() const;

  // ---- hands (3.3.2). A hand drives the servo targets of its links.
  /// Adds a hand described by `hand` (bridge::HandSpec); returns its index.
  int add_hand(const bridge::HandSpec& hand);
  /// Targets to the open preshape now; any grasp stops.
  void preshape(int hand);
  /// Every finger curls toward the closed preshape at HandSpec::close_rate. A link touching the
  /// object holds its joint, and the joints proximal to it; the rest curl on. When the tip link
  /// touches, every joint but the base one is fixed for this grasp and the base joint's target
  /// moves at force_gain * (F_level - F) rad/s (at most close_rate), F the finger's measured
  /// contact force: a proportional controller on the grip force. Updated at every contact sample.
  void grasp(int hand, GraspForce level);
  /// Opens back to the preshape at close_rate.
  void release(int hand);
  /// A new open and closed preshape (one angle per HandSpec link), used from the hand's next
  /// preshape, grasp or release.
  void set_hand_shape(int hand, const Eigen::VectorXd& open, const Eigen::VectorXd& closed);
  /// The grip force level of the grasp in progress, changed without restarting it (9.3).
  void set_grasp_force(int hand, GraspForce level);
  [[nodiscard]] bool grasping(int hand) const;
  [[nodiscard]] std::vector<FingerPhase> finger_phases(int hand) const;
  /// N per finger: the summed |force| of its links' contacts with the object at the last sample (while pressing).
  [[nodiscard]] std::vector<double> finger_forces(int hand) const;

  // ---- contact events (deliverable 6)
  /// Every gain and loss of a touching part since reset(), oldest first.
  [[nodiscard]] std::vector<ContactEvent> contact_events() const;
  /// The events since the last drain (or reset); later drains return only newer ones.
  std::vector<ContactEvent> drain_contact_events();
  /// The parts touching the object now, with their forces.
  [[nodiscard]] std::vector<PartTouch> touching_parts() const;

  // ---- snapshots
  /// The whole state of the world at one instant, to go back to (restore). Copies share one
  /// immutable value; a default-constructed Snapshot is empty (restore throws).
  ///
  /// It holds the Simbody State (time, every joint angle and speed, the object's pose and
  /// velocity, the analytic contact's friction anchors and every other discrete variable: gravity's
  /// switch and the table's lock), every servo (target, a move_joints_to ramp or track_joints_to
  /// path in progress, gains), every hand controller (preshape, finger phases, held joints, the
  /// base joints' force control and level, measured finger forces), the gravity and table
  /// switches, and the contact-event log (the parts touching at the last sample, every event since
  /// reset, the drain mark). Not kept: the integrator's history (CPodes' order, step size and
  /// Jacobian) and the statistics' counters. A snapshot at an instant the integrator had stepped
  /// past (step_to's end usually is: the state there is interpolated) holds the friction anchors of
  /// the step after it, as every restart of the integrator does (src/backend/cpodes_stepper.hpp).
  class Snapshot {
   public:
    Snapshot() = default;
    /// s, the simulated time it was taken at (-1: empty).
    [[nodiscard]] double time() const { return time_; }
    [[nodiscard]] bool empty() const { return state_ == nullptr; }

   private:
    friend class Simulation;
    std::shared_ptr<const bridge::WorldState> state_;
    double time_ = -1;
  };
  /// The whole state now.
  [[nodiscard]] Snapshot snapshot() const;
  /// Back to a snapshot of this world (after any reset, switches, targets and commands since).
  /// The integrator restarts from the restored state as after reset, a first-order step with a
  /// fresh Jacobian: a run from a restored snapshot is not bit-identical to the run that went on
  /// from the snapshot's instant without it (they agree to about the integrator's accuracy), but
  /// every run from one snapshot is bit-identical to every other. Throws std::invalid_argument for
  /// an empty snapshot, one of another Simulation, or one taken before a hand was added.
  void restore(const Snapshot& snapshot);

  [[nodiscard]] int object_mesh_faces() const;        ///< triangles of the object's meshes
  [[nodiscard]] double object_mesh_max_edge() const;  ///< their longest edge, m
  /// Spheres at the object's box corners and cylinder rims that meet the table (bridge::TableContact).
  [[nodiscard]] int object_support_spheres() const;
  [[nodiscard]] SimulationStatistics statistics() const;

 private:
  std::unique_ptr<bridge::SimulationBackend> world_;
  friend class Viewer;  // visualizer.hpp draws the raw system
};

}  // namespace wbgrasp::simbody
