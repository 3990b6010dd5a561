// wbgrasp::simbody: the robot model's world, in the core's terms: the Simbody model of the
// wbgrasp::World concept (concepts/world.hpp) that adjustment (7), the controllers and execution
// (9) drive.
//
// It wraps simbody::Simulation (the raw system: links, fixtures, servo gains, per-hand controllers by
// index) and speaks body parts and sides instead of links and hand indices: both hands of the
// robot model are wired to grasp controllers (3.3.2) in the preshape each command names; contacts
// and contact events are the object's, tagged with the body part (or the table) they touch, the
// part's point given in the body part's own frame (RobotModel::part_link).
#pragma once

#include <array>
#include <vector>

#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/robot_model.hpp"
#include "wbgrasp/simbody/make_world.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace wbgrasp::simbody {

/// The grasp controller's numbers for both hands (3.3.2, 9.3).
struct HandOptions {
  double close_rate = 1.5;  ///< rad/s at which a curling joint's target moves
  /// N per finger, GraspForce::low: the first of execution's two trials (9.3)
  double low_force = 1.0;
  /// N per finger, GraspForce::high: the second trial, run from the start only if the object
  /// dropped in the first (9.3)
  double high_force = 3.0;
  double force_gain = 0.5;  ///< rad/s of base-joint target speed per newton of force error
};

/// One contact of the object, as the core's World concept reads it (WorldContact).
struct PartContact {
  BodyPart part = BodyPart::table;          ///< the body part touched, or the table
  int link = -1;                            ///< the robot link touched (-1: the table)
  int primitive = -1;                       ///< the object's primitive touched
  Vec3<double> p_O = Vec3<double>::Zero();  ///< point on the object, object frame (3.4.2)
  Vec3<double> p_P = Vec3<double>::Zero();  ///< point on the part, the body part's frame (table: world)
  Vec3<double> p_W = Vec3<double>::Zero();  ///< centre of pressure, world
  Vec3<double> n_W = Vec3<double>::Zero();  ///< unit normal out of the object toward the part, world
  double depth = 0;                         ///< m, overlap of the undeformed surfaces
  Vec3<double> f_W = Vec3<double>::Zero();  ///< force of the part on the object, world, N
  double force = 0;                         ///< |f_W|, N
};

/// The object gained or lost contact with a body part or the table.
struct PartEvent {
  double time = 0;  ///< s, the sampling instant it was first seen (ContactEvent)
  bool gained = true;
  BodyPart part = BodyPart::table;
  friend bool operator==(const PartEvent&, const PartEvent&) = default;
};

/// The robot model at its table with one object, both hands under grasp controllers.
class RobotWorld {
 public:
  /// Builds the world (make_world), reset to the robot's neutral configuration and the object at
  /// its table pose, both hands in the flat preshape, not grasping.
  RobotWorld(const RobotModel& robot, const PlacedObject& object, const WorldOptions& options = {},
             const HandOptions& hands = {});

  [[nodiscard]] const RobotModel& robot() const { return robot_; }
  /// The raw world: links by index, servo gains, fixtures' contacts, mesh statistics.
  [[nodiscard]] Simulation& simulation() { return world_; }
  [[nodiscard]] const Simulation& simulation() const { return world_; }

  // ---- the World concept
  /// Time 0, the robot at q (every joint's target q), the object at X_WO, all at rest; hands not
  /// grasping, their preshape flat until commanded; contact events start again.
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO);
  /// Switches for diagnostics and tests: the thesis keeps the table in every stage (7.5).
  void set_gravity(bool on) { world_.set_gravity(on); }
  void set_table(bool on) { world_.set_table(on); }
  [[nodiscard]] bool gravity() const { return world_.gravity(); }
  [[nodiscard]] bool table() const { return world_.table(); }
  /// The servo targets of every joint that is not a hand's (arms, and any others): a step. The
  /// hands' entries of q_d are ignored: the hands follow command_hand.
  void set_joint_targets(const Eigen::VectorXd& q_d);
  /// As set_joint_targets, the targets moving linearly there within `seconds`.
  void move_joints_to(const Eigen::VectorXd& q_d, double seconds);
  /// As set_joint_targets, q_d one of a stream of targets about `seconds` apart (a teleoperator's,
  /// a replayed stream's): the targets follow a smooth path through the stream (Simulation::
  /// track_joints_to), which the integrator follows with far fewer Jacobians than a ramp's kinks.
  void track_joints_to(const Eigen::VectorXd& q_d, double seconds);
  /// Not grasping: the hand opens (at the close rate) to the preshape's open angles. Grasping:
  /// its fingers curl toward the preshape's closed angles and press with the force level
  /// (3.3.2); a new force level alone changes the grip of the grasp in progress.
  void command_hand(Side side, const HandCommand& command);
  int step_to(double t) { return world_.step_to(t); }
  [[nodiscard]] double time() const { return world_.time(); }
  [[nodiscard]] Eigen::VectorXd q() const { return world_.q(); }
  [[nodiscard]] RigidTransform<double> object_pose() const { return world_.object_pose(); }
  /// The object's contacts with the robot's body parts and the table, now (fixtures: simulation()).
  [[nodiscard]] std::vector<PartContact> contacts() const;
  /// v_WO: m/s, the velocity of the object frame's origin, world.
  [[nodiscard]] Vec3<double> object_velocity() const { return world_.object_velocity(); }
  /// w_WO: rad/s, the object's angular velocity, world.
  [[nodiscard]] Vec3<double> object_angular_velocity() const { return world_.object_angular_velocity(); }
  /// Per entry of q (hands included), |servo torque| / effort now in [0, 1], the joint stops'
  /// torque excluded (Simulation::servo_saturation). An arm joint near 1 while the grasp holds
  /// still: the object is too heavy for the arm.
  [[nodiscard]] Eigen::VectorXd servo_saturation() const { return world_.servo_saturation(); }

  /// The whole world at one instant: the Simulation's snapshot (its State, servos, hand
  /// controllers, switches, contact events: Simulation::Snapshot) and the last command per hand.
  struct Snapshot {
    Simulation::Snapshot world;
    std::array<HandCommand, 2> commands{};
    [[nodiscard]] double time() const { return world.time(); }  ///< s
  };
  [[nodiscard]] Snapshot snapshot() const { return {world_.snapshot(), commands_}; }
  /// Back to a snapshot of this world, whatever happened since (reset, switches, targets,
  /// commands). The integrator restarts there: every run from one snapshot is bit-identical to
  /// every other, not to the run that went on from the snapshot's instant without a restore
  /// (Simulation::restore). Throws std::invalid_argument for a snapshot of another world.
  void restore(const Snapshot& s) {
    world_.restore(s.world);
    commands_ = s.commands;
  }

  // ---- more of the same world
  [[nodiscard]] const HandCommand& hand_command(Side side) const { return commands_[index_of(side)]; }
  [[nodiscard]] std::vector<FingerPhase> finger_phases(Side side) const;
  [[nodiscard]] std::vector<double> finger_forces(Side side) const;
  /// Pose of a body part's frame (its part link's); the world frame for the table and the floor.
  [[nodiscard]] RigidTransform<double> part_pose(BodyPart part) const;
  /// Every gain and loss of contact between the object and a body part or the table since reset.
  [[nodiscard]] std::vector<PartEvent> contact_events() const;
  /// The body parts (and the table) touching the object now, each once, in BodyPart order.
  [[nodiscard]] std::vector<BodyPart> touching_parts() const;

 private:
  /// q_d's entries of the joints that are not a hand's; throws unless q_d is a whole configuration.
  [[nodiscard]] Eigen::VectorXd non_hand_values(const Eigen::VectorXd& q_d, const char* what) const;

  RobotModel robot_;
  Simulation world_;
  std::array<int, 2> hands_{};             ///< simbody::Simulation hand index per side
  std::array<HandCommand, 2> commands_{};  ///< the last command per side
  std::vector<int> non_hand_joints_;       ///< q indices the arm targets set
};

static_assert(wbgrasp::World<RobotWorld>, "the Simbody robot world models the core's World concept");

}  // namespace wbgrasp::simbody
