// wbgrasp::simbody, internal: core values to the plain structs of bridge.hpp (C++20 side).
#pragma once

#include "bridge.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp::simbody::detail {

inline bridge::Pose to_bridge(const RigidTransform<double>& X) { return {X.R, X.p}; }
inline RigidTransform<double> from_bridge(const bridge::Pose& X) { return {X.R, X.p}; }

/// The object as one Simbody body whose frame is the object frame O of thesis 3.4.2, so that
/// every contact the world reports is already in the frame the pipeline records (4.3).
inline bridge::ObjectSpec to_object_spec(const PlacedObject& o) {
  bridge::ObjectSpec spec;
  const RigidTransform<double> X_OM = o.X_MO.inverse();
  const auto X_MP = primitive_poses(o.model);
  for (std::size_t i = 0; i < o.model.primitives.size(); ++i) {
    bridge::PrimitiveSpec p;
    p.X_OP = to_bridge(X_OM * X_MP[i]);
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, Sphere>) {
            p.kind = bridge::PrimitiveKind::sphere;
            p.radius = s.radius;
          } else if constexpr (std::is_same_v<T, Cylinder>) {
            p.kind = bridge::PrimitiveKind::cylinder;
            p.radius = s.radius;
            p.half_length = s.half_length;
          } else {
            p.kind = bridge::PrimitiveKind::box;
            p.half_extents = s.half_extents;
          }
        },
        o.model.primitives[i]);
    spec.primitives.push_back(p);
  }
  const MassProperties mp_O = o.mass_M.transformed(X_OM);
  spec.mass = {mp_O.mass, mp_O.com, mp_O.inertia};
  return spec;
}

/// The robot as the adapter's kinematic tree: the same links, joints (X_PJ, axis, limits,
/// effort), inertials and contact spheres, so that Simbody's body frames are the core's link
/// frames. A hand's palm and finger links share one contact group (they never touch each other);
/// every other pair of non-adjacent links may collide (arm against torso, hand against hand).
inline bridge::RobotSpec to_robot_spec(const RobotModel& m) {
  bridge::RobotSpec spec;
  spec.X_W0 = to_bridge(m.joint(0).X_PJ);
  for (int i = 0; i < m.link_count(); ++i) {
    const auto& link = m.link(i);
    const auto& joint = m.joint(i);
    bridge::LinkSpec l;
    l.name = link.name;
    l.parent = joint.parent;
    l.joint = joint.type == JointType::revolute ? bridge::JointKind::revolute : bridge::JointKind::fixed;
    if (i > 0) l.X_PJ = to_bridge(joint.X_PJ);
    l.axis_J = joint.axis;
    l.q_min = joint.lower;
    l.q_max = joint.upper;
    l.max_effort = joint.effort;
    l.mass = {link.inertial.mass, link.inertial.p_LCm, link.inertial.I_Cm};
    for (const auto& s : link.spheres) l.spheres.push_back({s.p_LC, s.radius});
    l.body_part = static_cast<int>(link.part);
    if (link.part == BodyPart::left_hand) l.group = 0;
    if (link.part == BodyPart::right_hand) l.group = 1;
    spec.links.push_back(std::move(l));
  }
  return spec;
}

/// A hand of the robot model for the grasp controller (3.3.2) in one of its preshapes: its 17
/// joints, the preshape's open and closed angles, and its fingers as the controller curls them
/// (each finger's bend joints from the knuckle out, hand_joint_layout; the thumb's three base
/// joints belong to no finger: they move with the preshape and stop when their link touches).
inline bridge::HandSpec to_hand_spec(const RobotModel& m, Side side, Preshape preshape) {
  bridge::HandSpec spec;
  const auto& hand = m.hand(side);
  spec.links.assign(hand.joints.begin(), hand.joints.end());
  spec.open = m.preshape(side, preshape).open;
  spec.closed = m.preshape(side, preshape).closed;
  for (Finger f : all_fingers) {
    const FingerJoints fj = hand_joint_layout(f);
    bridge::FingerSpec finger;
    for (std::size_t k = fj.bend_first; k < fj.first + fj.count; ++k) finger.links.push_back(hand.joints[k]);
    spec.fingers.push_back(std::move(finger));
  }
  return spec;
}

}  // namespace wbgrasp::simbody::detail
