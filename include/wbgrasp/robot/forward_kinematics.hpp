// wbgrasp: forward kinematics of the robot (thesis 3.2, 3.3.1): every link's pose in the world
// for a configuration, and what is read off those poses: body-part frames, the knuckle, elbow and
// palm points, the collision shapes in the world, joint axes and point Jacobians.
//
// Free functions on (const Model&, Data&, q) in Pinocchio's manner: forward_kinematics fills
// data.X_WL; the readers take the filled data. Template on the scalar (double and float tested).
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "wbgrasp/geometry/shapes.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

/// The rotation of a revolute joint: angle q (rad) about the unit axis, Rodrigues' formula.
template <Scalar S>
[[nodiscard]] Mat3<S> joint_rotation(const Vec3<S>& axis, S q) {
  return Eigen::AngleAxis<S>(q, axis).toRotationMatrix();
}

/// Computes X_WL of link i from its parent's pose in data (which must be up to date for q):
/// X_WL(i) = X_WL(parent) * X_PJ * Rot(axis, q_i). O(1).
template <Scalar S>
void update_link_pose(const RobotModelTpl<S>& model, RobotDataTpl<S>& data, const VectorX<S>& q, int i) {
  const JointTpl<S>& J = model.joint(i);
  const RigidTransform<S> X_WJ = J.parent < 0 ? J.X_PJ : data.X_WL[static_cast<std::size_t>(J.parent)] * J.X_PJ;
  const int k = model.q_index(i);
  if (k < 0) {
    data.X_WL[static_cast<std::size_t>(i)] = X_WJ;
  } else {
    data.X_WL[static_cast<std::size_t>(i)] = {X_WJ.R * joint_rotation(J.axis, q[k]), X_WJ.p};
  }
}

/// Forward kinematics: fills data.X_WL with every link's pose in the world for configuration q
/// (and keeps q in data.q).
/// @param q one angle per revolute joint (model.configuration_size()), rad; not required to be in limits
/// @throws std::invalid_argument if q has the wrong size (a programming error)
/// Complexity: O(links), one 3x3 product and one axis-angle rotation per link.
template <Scalar S>
void forward_kinematics(const RobotModelTpl<S>& model, RobotDataTpl<S>& data, const VectorX<S>& q) {
  if (q.size() != model.configuration_size())
    throw std::invalid_argument("forward_kinematics: q has " + std::to_string(q.size()) + " entries, the model " +
                                std::to_string(model.configuration_size()));
  data.X_WL.resize(static_cast<std::size_t>(model.link_count()));
  for (int i = 0; i < model.link_count(); ++i) update_link_pose(model, data, q, i);
  data.q = q;
}

/// Pose of link i in the world (after forward_kinematics).
template <Scalar S>
[[nodiscard]] const RigidTransform<S>& link_pose(const RobotDataTpl<S>& data, int i) {
  return data.X_WL[static_cast<std::size_t>(i)];
}

/// A point fixed on a link, in the world.
template <Scalar S>
[[nodiscard]] Vec3<S> point_in_world(const RobotDataTpl<S>& data, const PointOnLinkTpl<S>& p) {
  return link_pose(data, p.link) * p.p_L;
}

/// Pose X_WP of a body part's frame: its frame link's pose; the world frame for the table (its
/// top is z = 0), the world frame moved down to floor_z for the floor.
template <Scalar S>
[[nodiscard]] RigidTransform<S> body_part_pose(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data,
                                               BodyPart part) {
  if (part == BodyPart::table) return RigidTransform<S>::identity();
  if (part == BodyPart::floor) return RigidTransform<S>::translation(Vec3<S>(S(0), S(0), model.floor_z()));
  return link_pose(data, *model.part_link(part));
}

/// The middle finger's knuckle point of a hand in the world (on the palm; 3.2, 6.x).
template <Scalar S>
[[nodiscard]] Vec3<S> knuckle_point(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, Side side) {
  return point_in_world(data, model.hand(side).knuckle);
}
/// The elbow point of an arm in the world (on the elbow axis; what inverse kinematics places).
template <Scalar S>
[[nodiscard]] Vec3<S> elbow_point(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, Side side) {
  return point_in_world(data, model.arm(side).elbow);
}
/// The palm point of an arm in the world (what inverse kinematics places).
template <Scalar S>
[[nodiscard]] Vec3<S> palm_point(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, Side side) {
  return point_in_world(data, model.arm(side).palm);
}

/// Appends every collision sphere and capsule of the robot, placed in the world, to `out`
/// (spheres of a link before its capsules, links in order). O(shapes).
template <Scalar S>
void append_world_collision_shapes(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data,
                                   std::vector<PartShapeTpl<S>>& out) {
  using Kind = typename CollisionShapeTpl<S>::Kind;
  for (int i = 0; i < model.link_count(); ++i) {
    const LinkTpl<S>& L = model.link(i);
    const RigidTransform<S>& X = link_pose(data, i);
    for (const auto& s : L.spheres) {
      const Vec3<S> c = X * s.p_LC;
      out.push_back({L.part, i, {Kind::sphere, c, c, s.radius}});
    }
    for (const auto& c : L.capsules) out.push_back({L.part, i, {Kind::capsule, X * c.p_LA, X * c.p_LB, c.radius}});
  }
}

/// An upper bound on how far the point p_L of link `link` can be from the arm's first joint: the
/// lengths of the straight links between the arm's successive joint origins (rigid, read off
/// the configuration in data) plus the point's distance from the last one. O(chain).
template <Scalar S>
[[nodiscard]] S arm_reach(const RobotModelTpl<S>& robot, const RobotDataTpl<S>& data, Side side, int link,
                          const Vec3<S>& p_L) {
  const auto& joints = robot.arm(side).joints;
  S reach{};
  for (std::size_t k = 1; k < joints.size(); ++k)
    reach += (link_pose(data, joints[k]).p - link_pose(data, joints[k - 1]).p).norm();
  return reach + (link_pose(data, link) * p_L - link_pose(data, joints.back()).p).norm();
}

/// Every collision shape of the robot in the world (see append_world_collision_shapes).
template <Scalar S>
[[nodiscard]] std::vector<PartShapeTpl<S>> world_collision_shapes(const RobotModelTpl<S>& model,
                                                                  const RobotDataTpl<S>& data) {
  std::vector<PartShapeTpl<S>> out;
  append_world_collision_shapes(model, data, out);
  return out;
}

/// The capsule (or, for a sphere, zero-length capsule) and its pose for the core's convex
/// queries (geometry/convex_distance.hpp): the capsule axis is the local z axis.
template <Scalar S>
[[nodiscard]] std::pair<CapsuleTpl<S>, RigidTransform<S>> as_posed_capsule(const CollisionShapeTpl<S>& c) {
  const Vec3<S> d = c.p_b - c.p_a;
  const S len = d.norm();
  RigidTransform<S> X = RigidTransform<S>::translation((c.p_a + c.p_b) / S(2));
  if (len > S(0)) X.R = Eigen::Quaternion<S>::FromTwoVectors(Vec3<S>::UnitZ(), d / len).toRotationMatrix();
  return {CapsuleTpl<S>{c.radius, len / S(2)}, X};
}

/// The axis of link i's revolute joint in the world (the axis turns with the joint, so it is the
/// link frame's too).
template <Scalar S>
[[nodiscard]] Vec3<S> joint_axis_in_world(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, int i) {
  return link_pose(data, i).R * model.joint(i).axis;
}

/// The 3 x nq Jacobian of a point fixed on link `link` (p_L, link frame) with respect to q:
/// column q_index(j) is axis_W(j) x (p_W - o_W(j)) for every revolute ancestor j (inclusive),
/// zero elsewhere. O(depth + 3 nq).
template <Scalar S>
void point_jacobian(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, const PointOnLinkTpl<S>& point,
                    Eigen::Matrix<S, 3, Eigen::Dynamic>& J) {
  J.setZero(3, model.configuration_size());
  const Vec3<S> p_W = point_in_world(data, point);
  for (int j = point.link; j >= 0; j = model.parent(j)) {
    const int k = model.q_index(j);
    if (k < 0) continue;
    J.col(k) = joint_axis_in_world(model, data, j).cross(p_W - link_pose(data, j).p);
  }
}

/// The 3 x nq angular-velocity Jacobian of link `link`: column q_index(j) is axis_W(j) for every
/// revolute ancestor j (inclusive). O(depth + 3 nq).
template <Scalar S>
void angular_jacobian(const RobotModelTpl<S>& model, const RobotDataTpl<S>& data, int link,
                      Eigen::Matrix<S, 3, Eigen::Dynamic>& J) {
  J.setZero(3, model.configuration_size());
  for (int j = link; j >= 0; j = model.parent(j))
    if (const int k = model.q_index(j); k >= 0) J.col(k) = joint_axis_in_world(model, data, j);
}

}  // namespace wbgrasp
