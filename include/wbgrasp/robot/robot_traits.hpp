// wbgrasp: the core's robot model as a model of RobotKinematics (concepts/robot.hpp).
#pragma once

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

template <Scalar S>
struct robot_traits<RobotModelTpl<S>> {
  using R = RobotModelTpl<S>;
  using scalar_type = S;
  using data_type = RobotDataTpl<S>;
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
};

static_assert(RobotKinematics<RobotModelTpl<double>> && RobotKinematics<RobotModelTpl<float>>,
              "the core's robot model must model RobotKinematics");

}  // namespace wbgrasp
