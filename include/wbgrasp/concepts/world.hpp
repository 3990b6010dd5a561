// wbgrasp: the world (dynamics) customisation point: what keyframe adjustment (7), the grasp
// controllers (7.4, 9) and execution (9) need of a simulator.
//
// A World holds one robot at its table and one object. It can be reset to arm angles and an
// object pose, have gravity and the table switched (7.5 lifts keyframes with the table removed),
// take joint targets for the arm servos (3.3.1) and commands for the hands (3.3.2), be stepped,
// and report the object's pose and its contacts with the body parts. The Simbody adapter
// (wbgrasp::simbody::RobotWorld) is one model; tests of the core may bring small kinematic ones. The
// pipeline's results always come from a real simulator.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <ranges>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// Finger force levels of the grasp controller (9.3: low while adjusting, high to lift).
enum class GraspForce : std::uint8_t { low, high };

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

/// A simulator the pipeline can drive. q is the robot's whole configuration vector, in the layout
/// of its robot model; X_WO is the pose of the object frame in the world.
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
}
&&WorldContact<std::ranges::range_value_t<decltype(std::declval<const W&>().contacts())>>;

}  // namespace wbgrasp
