// wbgrasp: the world (dynamics) customisation point: what keyframe adjustment (7), the grasp
// controllers (7.4, 9) and execution (9) need of a simulator.
//
// A World holds one robot at its table and one object. It can be reset to arm angles and an
// object pose, take joint targets for the arm servos (3.3.1) and commands for the hands (3.3.2), be
// stepped, and report the object's pose and velocity, its contacts with the body parts, and how
// hard each joint's servo works (servo_saturation: an arm joint at its effort while holding means
// the object is too heavy). Its whole state can be saved and gone back to (snapshot, restore), so
// that a retry of the hold test (7.3) or of an execution trial (9.3) starts again from a settled
// grasp instead of wrapping the hands anew. The table stays in every stage, as in the thesis (7.5
// considered lifting keyframes with the table removed and rejected that); the table and gravity
// switches are for diagnostics and tests. The Simbody adapter (wbgrasp::simbody::RobotWorld) is one model;
// tests of the core may bring small kinematic ones. The pipeline's results always come from a
// real simulator.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <ranges>
#include <string_view>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// Finger force levels of the grasp controller. Execution (9.3) runs whole trials: the first with
/// the low finger force, and only if the object dropped a second one, from the start, with the high.
enum class GraspForce : std::uint8_t { low, high };

[[nodiscard]] constexpr std::string_view name_of(GraspForce f) { return f == GraspForce::low ? "low" : "high"; }

/// What a hand is told: its preshape (3.3.2), whether it grasps, and how hard.
struct HandCommand {
  Preshape preshape = Preshape::flat;
  bool grasp = false;
  GraspForce force = GraspForce::low;
  friend bool operator==(const HandCommand&, const HandCommand&) = default;
};

/// One contact between the object and a part, as a world reports it: the part (a body part,
/// the table or the floor), the point on the object in the object frame (3.4.2), the point on
/// the part in the part's frame, the unit normal out of the object toward the part (world), the
/// depth of the overlap (m) and the force magnitude (N).
template <class C>
concept WorldContact = requires(const C& c) {
  { c.part } -> std::convertible_to<BodyPart>;
  { c.p_O } -> std::convertible_to<Vec3<double>>;
  { c.p_P } -> std::convertible_to<Vec3<double>>;
  { c.n_W } -> std::convertible_to<Vec3<double>>;
  { c.depth } -> std::convertible_to<double>;
  { c.force } -> std::convertible_to<double>;
};

/// A world's saved states: W::Snapshot is a copyable value that cw.snapshot() takes and
/// w.restore(s) goes back to (World says what it holds).
template <class W>
concept WorldSnapshots = std::copyable<typename W::Snapshot> &&
    requires(W& w, const W& cw, const typename W::Snapshot& s) {
  { cw.snapshot() } -> std::same_as<typename W::Snapshot>;
  w.restore(s);
};

/// A simulator the pipeline can drive. q is the robot's whole configuration vector, in the layout
/// of its robot model; X_WO is the pose of the object frame in the world.
///   reset(q, X_WO)            time 0, the robot at q (its targets q), the object at X_WO, all at rest
///   set_gravity, set_table    switches for diagnostics and tests (the thesis keeps the table in every stage)
///   set_joint_targets(q_d)    the arm servos' targets (3.3.1); command_hand the hands' (3.3.2)
///   step_to(t)                simulate until time t (s)
///   object_velocity()         m/s, of the object frame's origin, world: v_WO
///   object_angular_velocity() rad/s, of the object, world: w_WO
///   servo_saturation()        per entry of q, |servo torque| / effort in [0, 1], the servo's own
///                             torque only (a joint stop pressing back does not count)
///   snapshot(), restore(s)    the whole state (W::Snapshot, copyable) and back to it: time, the
///                             robot's and the object's positions and speeds, contact state, every
///                             servo target and hand controller, the switches; a run from a
///                             restored snapshot repeats every other run from it (not
///                             necessarily the one that went on without a restore)
template <class W>
concept World = requires(W& w, const W& cw, const Eigen::VectorXd& q, const RigidTransform<double>& X_WO, bool on,
                         double t, Side side, const HandCommand& command) {
  w.reset(q, X_WO);
  w.set_gravity(on);
  w.set_table(on);
  w.set_joint_targets(q);
  w.command_hand(side, command);
  w.step_to(t);
  { cw.time() } -> std::convertible_to<double>;
  { cw.q() } -> std::convertible_to<Eigen::VectorXd>;
  { cw.object_pose() } -> std::convertible_to<RigidTransform<double>>;
  { cw.contacts() } -> std::ranges::input_range;
  { cw.object_velocity() } -> std::convertible_to<Vec3<double>>;
  { cw.object_angular_velocity() } -> std::convertible_to<Vec3<double>>;
  { cw.servo_saturation() } -> std::convertible_to<Eigen::VectorXd>;
}
&&WorldContact<std::ranges::range_value_t<decltype(std::declval<const W&>().contacts())>>&& WorldSnapshots<W>;

}  // namespace wbgrasp
