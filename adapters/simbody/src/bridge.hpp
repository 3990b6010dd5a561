// wbgrasp::simbody, internal: the boundary between the C++20 side and the C++17 Simbody backend.
//
// Debian's Simbody 3.7 headers do not compile as C++20 (its index types' operator== becomes
// ambiguous with C++20's reversed candidates: simbody/simbody#710, fixed upstream in 3.8 by
// #748). So every translation unit that includes <Simbody.h> is built as C++17 (src/backend/),
// and the core's C++20 values reach it through the plain structs of the public specs.hpp, which
// both language levels can read. This header adds what only the adapter sees: the backend class
// behind simbody::Simulation (SimulationBackend), the viewer's backend and the geometry kernel's
// entry for the contact element. Keep it free of concepts and of Simbody.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "wbgrasp/simbody/specs.hpp"

namespace wbgrasp::simbody::bridge {

struct RigidBodySpec {
  double mass = 0;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();        ///< centre of mass in the body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  ///< about the centre of mass, body axes
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();     ///< initial pose of the body frame
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
};

struct FreeFlight {
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum_W = Eigen::Vector3d::Zero();
  double kinetic_energy = 0;
  int steps = 0;
};

/// "major.minor" of the linked SimTKcommon.
const char* simbody_version();

/// One free body, angular velocity w_W about its centre of mass, integrated with CPodes.
FreeFlight fly_free(const RigidBodySpec& body, const Eigen::Vector3d& w_W, double seconds, bool gravity);

/// Nearest boundary point of a primitive to a point p_P given in the primitive's frame P: the
/// point, the signed distance (negative inside) and the outward unit normal there, so that
/// p_P = point + signed_distance * normal. The core's geometry kernel (geometry/nearest_point.hpp)
/// answers it (contact_geometry.cpp, C++20) for the C++17 contact element.
struct SurfacePoint {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double signed_distance = 0;
};
SurfacePoint nearest_surface_point(const PrimitiveSpec& primitive, const Eigen::Vector3d& p_P);

class SimulationBackend;
/// The whole state of a SimulationBackend (backend/world.cpp), as SimulationBackend::snapshot takes it.
struct WorldState;
namespace detail {
struct SceneHandles;  // backend/world_backend.hpp: the Simbody handles a viewer draws from
SceneHandles scene_handles(const SimulationBackend& world);
}  // namespace detail

/// The simulated world, built once: robot, object, table, fixtures; CPodes integrator.
/// A pImpl handle: copying is not allowed, moving is.
class SimulationBackend {
 public:
  SimulationBackend(const RobotSpec& robot, const ObjectSpec& object, const WorldSettings& settings);
  ~SimulationBackend();
  SimulationBackend(SimulationBackend&&) noexcept;
  SimulationBackend& operator=(SimulationBackend&&) noexcept;
  SimulationBackend(const SimulationBackend&) = delete;
  SimulationBackend& operator=(const SimulationBackend&) = delete;

  int num_links() const;
  bool has_object() const;
  /// Index of the configuration entry of link i, -1 for fixed joints and the root.
  int q_index(int link) const;
  int num_q() const;  ///< one per revolute joint, in link order

  /// Time 0, joint angles q (num_q entries), object pose X_WO, everything at rest.
  void reset(const Eigen::VectorXd& q, const Pose& X_WO);
  void set_gravity(bool on);
  void set_table(bool on);
  bool gravity() const;
  bool table() const;

  /// Integrates to time t_end (no-op if already there). Returns the integrator steps taken.
  int step_to(double t_end);
  double time() const;

  Eigen::VectorXd q() const;
  Pose link_pose(int link) const;                   ///< X_WL
  Pose object_pose() const;                         ///< X_WO
  Eigen::Vector3d object_angular_velocity() const;  ///< world
  Eigen::Vector3d object_velocity() const;          ///< of the object frame origin, world
  std::vector<ContactRecord> contacts() const;      ///< active contacts with their forces now

  // ---- the joint servo (3.3.1); joints are numbered as q entries
  /// Every joint's target now (a step; the servo's effort limit shapes the motion). Targets are
  /// clamped into the joint limits. reset() sets the targets to the reset angles.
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
  /// Targets that move linearly from the present ones to q_d in `seconds`, then stay.
  void move_joints_to(const Eigen::VectorXd& q_d, double seconds);
  Eigen::VectorXd joint_targets() const;  ///< now, as the servo uses them (clamped)
  /// Every joint: k_p (1/s) and k_v = max_effort / saturation_speed (N m s/rad).
  void set_servo_gains(double k_p, double saturation_speed);
  void set_servo_gains(int joint, const ServoGains& gains);
  ServoGains servo_gains(int joint) const;
  Eigen::VectorXd servo_torques() const;  ///< N m, the servo's torque on every joint now (stops included)
  Eigen::VectorXd stop_torques() const;   ///< N m, the joint stops' part of servo_torques alone
  /// Per joint, |servo torque| / effort now (0..1), the stops excluded; 0 for a joint of no effort.
  Eigen::VectorXd servo_saturation() const;

  // ---- hands (3.3.2)
  /// Adds a hand; returns its index. Throws std::invalid_argument for links that are not revolute.
  int add_hand(const HandSpec& hand);
  /// Servo the hand to its open preshape (and stop any grasp).
  void preshape(int hand);
  /// Start a grasp: every finger curls from where its targets are toward the closed angles.
  void grasp(int hand, GraspForce level);
  /// Open back to the preshape.
  void release(int hand);
  /// A new open and closed preshape for the hand, used from its next preshape, grasp or release.
  void set_hand_shape(int hand, const Eigen::VectorXd& open, const Eigen::VectorXd& closed);
  /// The grip force level of the hand's grasp in progress, changed without restarting it.
  void set_grasp_force(int hand, GraspForce level);
  bool grasping(int hand) const;
  std::vector<FingerPhase> finger_phases(int hand) const;
  /// N, each finger's measured grip force (sum of |force| of its links' contacts with the object), last sample.
  std::vector<double> finger_forces(int hand) const;

  // ---- contact events
  /// Every gain and loss since reset(), oldest first (not drained ones).
  const std::vector<ContactEvent>& contact_events() const;
  /// Returns the events since the last drain (or reset) and forgets them.
  std::vector<ContactEvent> drain_contact_events();
  /// The parts touching the object now, with their forces.
  std::vector<PartTouch> touching_parts() const;

  // ---- snapshots
  /// The whole state now (Simulation::Snapshot says what that is), immutable, to restore later.
  std::shared_ptr<const WorldState> snapshot() const;
  /// Back to a snapshot of this world; the integrator restarts there. Throws std::invalid_argument
  /// for a snapshot of another world, or of this one before a hand was added.
  void restore(const WorldState& state);
  /// s, the time of a snapshot.
  static double time_of(const WorldState& state);

  /// Triangles of the object's contact meshes and their longest edge (m), for checks.
  int object_mesh_faces() const;
  double object_mesh_max_edge() const;
  int object_support_spheres() const;  ///< support spheres of TableContact::support_points
  SimulationStatistics statistics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  friend detail::SceneHandles detail::scene_handles(const SimulationBackend& world);
};

// ---- the visualizer (backend/visualizer.cpp): Simbody's Visualizer on a SimulationBackend ---------------

/// A marker drawn in world coordinates besides the world's bodies (a target, say).
struct MarkerSpec {
  enum class Kind { sphere, frame } kind = Kind::sphere;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_W = Eigen::Matrix3d::Identity();  ///< frame: its axes
  double size = 0.01;                                 ///< m: sphere radius, frame axis length
  Eigen::Vector3d rgb = Eigen::Vector3d(1, 0, 0);
  double opacity = 1;
};

struct ViewerSettings {
  std::string title;
  Eigen::Vector3d camera_position = Eigen::Vector3d(0.6, -0.95, 1.2);
  Eigen::Vector3d camera_target = Eigen::Vector3d(0, 0.15, -0.05);
  double frame_rate = 30;     ///< frames per second of wall time at most (more are dropped)
  double stall_timeout = 10;  ///< s: a frame the visualizer does not take within this ends it
  /// Colour of a robot link's spheres by its body part id (LinkSpec::body_part); missing: grey.
  std::vector<Eigen::Vector3d> part_colors;
  Eigen::Vector3d object_color = Eigen::Vector3d(0.85, 0.55, 0.15);
};

/// One key hit: Simbody's InputListener code (ASCII, or 0x100 + GLUT's special-key code) and modifiers.
struct KeyHit {
  unsigned key = 0;
  unsigned modifiers = 0;
};

/// Simbody's Visualizer (a simbody-visualizer process) showing a SimulationBackend, with an input silo.
/// Throws std::runtime_error if the visualizer cannot be started. Ignores SIGPIPE process-wide (a
/// dead visualizer would otherwise kill the process on the next frame) and ends the visualizer
/// process when destroyed.
class Viewer {
 public:
  Viewer(const SimulationBackend& world, const ViewerSettings& settings);
  ~Viewer();
  Viewer(const Viewer&) = delete;
  Viewer& operator=(const Viewer&) = delete;

  /// Sends the world's present state (and the markers, the text) as a frame, unless one was sent
  /// less than 1/frame_rate s of wall time ago. False once the visualizer has died.
  bool draw();
  /// The oldest unread key hit, if any.
  bool take_key(KeyHit& hit);
  void set_markers(const std::vector<MarkerSpec>& markers);
  void set_text(const std::vector<std::string>& lines);
  void set_camera(const Eigen::Vector3d& position, const Eigen::Vector3d& target);
  bool alive() const;
  std::string failure() const;  ///< why the visualizer is gone (empty while alive)

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wbgrasp::simbody::bridge
