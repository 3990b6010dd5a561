// wbgrasp: the core's robot model as a model of RobotKinematics and GraspingRobot
// (concepts/robot.hpp).
#pragma once

#include <string>
#include <vector>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/inverse_kinematics.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

template <Scalar S>
struct robot_traits<RobotModelTpl<S>> {
  using R = RobotModelTpl<S>;
  using scalar_type = S;
  using data_type = RobotDataTpl<S>;
  // RobotKinematics
  static data_type make_data(const R& r) { return data_type(r); }
  static Eigen::Index configuration_size(const R& r) { return r.configuration_size(); }
  static const VectorX<S>& lower_limits(const R& r) { return r.lower_limits(); }
  static const VectorX<S>& upper_limits(const R& r) { return r.upper_limits(); }
  static std::array<Eigen::Index, 7> arm_q_indices(const R& r, Side s) { return r.arm_q_indices(s); }
  static std::array<Eigen::Index, 17> hand_q_indices(const R& r, Side s) { return r.hand_q_indices(s); }
  static void forward_kinematics(const R& r, data_type& d, const VectorX<S>& q) {
    wbgrasp::forward_kinematics(r, d, q);
  }
  static RigidTransform<S> body_part_pose(const R& r, const data_type& d, BodyPart p) {
    return wbgrasp::body_part_pose(r, d, p);
  }
  static Vec3<S> knuckle_point(const R& r, const data_type& d, Side s) { return wbgrasp::knuckle_point(r, d, s); }
  static std::vector<PartShapeTpl<S>> collision_shapes(const R& r, const data_type& d) {
    return world_collision_shapes(r, d);
  }
  // GraspingRobot
  static const std::string& name(const R& r) { return r.name(); }
  static VectorX<S> neutral_configuration(const R& r) { return r.neutral_configuration(); }
  static const PreshapeTpl<S>& preshape(const R& r, Side s, Preshape p) { return r.preshape(s, p); }
  static ArmIkResultTpl<S> solve_arm_ik(const R& r, data_type& d, const VectorX<S>& q,
                                        const ArmIkRequestTpl<S>& request) {
    return wbgrasp::solve_arm_ik(r, d, q, request);
  }
  static Vec3<S> arm_point(const R& r, const data_type& d, Side s, ArmPoint p) {
    switch (p) {
      case ArmPoint::shoulder:
        return link_pose(d, r.arm(s).joints[0]).p;
      case ArmPoint::elbow:
        return elbow_point(r, d, s);
      case ArmPoint::palm:
        return palm_point(r, d, s);
    }
    return Vec3<S>::Zero();
  }
  static const RigidTransform<S>& palm_frame(const R& r, const data_type& d, Side s) {
    return link_pose(d, r.hand(s).palm);
  }
  static S arm_reach(const R& r, const data_type& d, Side s, BodyPart part, const Vec3<S>& p_P) {
    return wbgrasp::arm_reach(r, d, s, *r.part_link(part), p_P);
  }
  /// The shapes of the links tagged `part`, in link order, each link's spheres before its capsules.
  static std::vector<PartShapeTpl<S>> part_collision_shapes(const R& r, const data_type& d, BodyPart part) {
    using Kind = typename CollisionShapeTpl<S>::Kind;
    std::vector<PartShapeTpl<S>> out;
    for (int i = 0; i < r.link_count(); ++i) {
      const LinkTpl<S>& L = r.link(i);
      if (L.part != part) continue;
      const RigidTransform<S>& X = link_pose(d, i);
      for (const auto& sp : L.spheres) {
        const Vec3<S> c = X * sp.p_LC;
        out.push_back({L.part, i, {Kind::sphere, c, c, sp.radius}});
      }
      for (const auto& c : L.capsules) out.push_back({L.part, i, {Kind::capsule, X * c.p_LA, X * c.p_LB, c.radius}});
    }
    return out;
  }
};

static_assert(GraspingRobot<RobotModelTpl<double>> && GraspingRobot<RobotModelTpl<float>>,
              "the core's robot model must model GraspingRobot");

}  // namespace wbgrasp
