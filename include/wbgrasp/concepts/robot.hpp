// wbgrasp: the robot-kinematics customisation point: what the planner needs of a robot.
//
// The planner (adaptation, adjustment, roadmaps; thesis 6-8) reaches a robot only through
// robot_traits<R>, the way Boost.Graph reaches a graph through graph_traits: a configuration
// vector with joint limits, the arms' and hands' places in it, and, for a configuration, the poses
// of the named body parts, the knuckle point of each hand and the collision shapes in the world.
// Computing poses needs a workspace (Pinocchio's Data); the traits name it and make one:
//
//   template <> struct wbgrasp::robot_traits<MyRobot> {
//     using scalar_type = double;
//     using data_type = MyWorkspace;
//     static data_type make_data(const MyRobot&);
//     static Eigen::Index configuration_size(const MyRobot&);
//     static VectorX<double> lower_limits(const MyRobot&), upper_limits(const MyRobot&);   // rad
//     static std::array<Eigen::Index, 7> arm_q_indices(const MyRobot&, Side);            // shoulder first
//     static std::array<Eigen::Index, 17> hand_q_indices(const MyRobot&, Side);          // hand_joint_layout
//     static void forward_kinematics(const MyRobot&, data_type&, const VectorX<double>& q);
//     static RigidTransform<double> body_part_pose(const MyRobot&, const data_type&, BodyPart);
//     static Vec3<double> knuckle_point(const MyRobot&, const data_type&, Side);
//     static std::vector<PartShapeTpl<double>> collision_shapes(const MyRobot&, const data_type&);
//   };
//
// The readers after forward_kinematics see that configuration. The core's RobotModelTpl is
// adapted in robot/robot_traits.hpp; tests/concepts holds an archetype.
#pragma once

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// Specialise for a robot type. Primary template is empty.
template <class R>
struct robot_traits {};

template <class R>
concept RobotKinematics = requires {
  typename robot_traits<R>::scalar_type;
  typename robot_traits<R>::data_type;
}
&&Scalar<typename robot_traits<R>::scalar_type>&& requires(
    const R& r, typename robot_traits<R>::data_type& data, const typename robot_traits<R>::data_type& cdata,
    const Eigen::Matrix<typename robot_traits<R>::scalar_type, Eigen::Dynamic, 1>& q, BodyPart part, Side side) {
  { robot_traits<R>::make_data(r) } -> std::same_as<typename robot_traits<R>::data_type>;
  { robot_traits<R>::configuration_size(r) } -> std::convertible_to<Eigen::Index>;
  {
    robot_traits<R>::lower_limits(r)
    } -> std::convertible_to<Eigen::Matrix<typename robot_traits<R>::scalar_type, Eigen::Dynamic, 1>>;
  {
    robot_traits<R>::upper_limits(r)
    } -> std::convertible_to<Eigen::Matrix<typename robot_traits<R>::scalar_type, Eigen::Dynamic, 1>>;
  { robot_traits<R>::arm_q_indices(r, side) } -> std::convertible_to<std::array<Eigen::Index, 7>>;
  { robot_traits<R>::hand_q_indices(r, side) } -> std::convertible_to<std::array<Eigen::Index, 17>>;
  robot_traits<R>::forward_kinematics(r, data, q);
  {
    robot_traits<R>::body_part_pose(r, cdata, part)
    } -> std::convertible_to<RigidTransform<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::knuckle_point(r, cdata, side)
    } -> std::convertible_to<Vec3<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::collision_shapes(r, cdata)
    } -> std::convertible_to<std::vector<PartShapeTpl<typename robot_traits<R>::scalar_type>>>;
};

template <RobotKinematics R>
using robot_scalar_t = typename robot_traits<R>::scalar_type;
template <RobotKinematics R>
using robot_data_t = typename robot_traits<R>::data_type;

}  // namespace wbgrasp
