// wbgrasp: the robot customisation points: what the planner needs of a robot.
//
// The planner (demonstration, adaptation, adjustment, roadmaps; thesis 4-8) reaches a robot only
// through robot_traits<R>, the way Boost.Graph reaches a graph through graph_traits. Two concepts,
// the second refining the first:
//
// RobotKinematics: a configuration vector with joint limits, the arms' and hands' places in it,
// and, for a configuration, the poses of the named body parts, the knuckle point of each hand and
// the collision shapes in the world. Computing poses needs a workspace (Pinocchio's Data); the
// traits name it and make one:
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
//
// GraspingRobot, what recording a demonstration (4) and adapting a grasp (6) need besides: a name,
// a neutral configuration, the hands' preshapes (3.3.2), an arm inverse-kinematics solver (3.3.1,
// the request and result below), the shoulder, elbow and palm points the solver places, the frame
// its orientation target is for, a bound on an arm's reach, and one part's collision shapes:
//
//     static std::string name(const MyRobot&);
//     static VectorX<double> neutral_configuration(const MyRobot&);
//     static PreshapeTpl<double> preshape(const MyRobot&, Side, Preshape);
//     static ArmIkResultTpl<double> solve_arm_ik(const MyRobot&, data_type&, const VectorX<double>& q,
//                                                const ArmIkRequestTpl<double>&);   // data: FK of the solution
//     static Vec3<double> arm_point(const MyRobot&, const data_type&, Side, ArmPoint);
//     static RigidTransform<double> palm_frame(const MyRobot&, const data_type&, Side);
//     static double arm_reach(const MyRobot&, const data_type&, Side, BodyPart, const Vec3<double>& p_P);
//     static std::vector<PartShapeTpl<double>> part_collision_shapes(const MyRobot&, const data_type&, BodyPart);
//   };
//
// The readers after forward_kinematics (or solve_arm_ik) see that configuration. The core's
// RobotModelTpl models both (robot/robot_traits.hpp); tests/concepts and tests/robot hold
// archetypes, and tests/failtest robots that miss one requirement.
#pragma once

#include <Eigen/Core>
#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

template <Scalar S>
using VectorX = Eigen::Matrix<S, Eigen::Dynamic, 1>;

/// Joints per arm (3 shoulder, 1 elbow, 3 wrist) and per hand (3.2).
inline constexpr std::size_t arm_joint_count = 7;
inline constexpr std::size_t hand_joint_count = 17;

template <Scalar S>
using ArmVectorTpl = Eigen::Matrix<S, arm_joint_count, 1>;
template <Scalar S>
using HandVectorTpl = Eigen::Matrix<S, hand_joint_count, 1>;

/// An open and a closed joint vector for the 17 hand joints (Figure 3.3); the grasp controller
/// moves from open toward closed until the fingers touch.
template <Scalar S>
struct PreshapeTpl {
  HandVectorTpl<S> open = HandVectorTpl<S>::Zero();    ///< rad
  HandVectorTpl<S> closed = HandVectorTpl<S>::Zero();  ///< rad
};

/// The points of an arm its inverse kinematics knows: the first joint's origin, and the elbow and
/// palm points the solver places.
enum class ArmPoint : std::uint8_t { shoulder, elbow, palm };

/// What an arm inverse-kinematics query asks for: targets (any of the three; none given means
/// "stay at the initial guess"), weights of their squared errors, tolerances, effort.
template <Scalar S>
struct ArmIkRequestTpl {
  Side side = Side::right;
  std::optional<Vec3<S>> palm_position;     ///< p_W target for the arm's palm point, m
  std::optional<Mat3<S>> palm_orientation;  ///< R_W target for the palm link frame
  std::optional<Vec3<S>> elbow_position;    ///< p_W target for the arm's elbow point, m
  S palm_weight = S(1);                     ///< weight of |palm error|^2, 1/m^2 (relative)
  S elbow_weight = S(1);                    ///< weight of |elbow error|^2
  S orientation_weight = S(0.01);           ///< weight of (palm angle error)^2 (about; m^2/rad^2: 1 rad ~ 0.1 m)
  S position_tolerance = S(1e-4);           ///< a position target is met within this distance, m
  S orientation_tolerance = S(1e-3);        ///< the orientation target is met within this angle, rad
  int max_iterations = 100;                 ///< per start
  int starts = 16;  ///< 1: the initial guess only; more: seeded restarts (16 reach 1000 of 1000 random reachable poses)
  std::uint64_t seed = 1;  ///< seeds the restarts (same inputs and seed, same result)
  /// Stall test (0: off, the default): a start ends as a local minimum once `stall_steps`
  /// accepted steps in a row each lowered the cost by less than this fraction of it. For callers
  /// that only need the residual of targets that may be out of reach (adaptation's awkwardness,
  /// 6.4.3), where the last iterations creep toward a limit.
  S stall_relative_decrease = S(0);
  int stall_steps = 3;
};

enum class IkStatus : std::uint8_t {
  reached,          ///< every given target met within its tolerance
  local_minimum,    ///< no start met the targets; the best stationary point found (unreachable targets)
  iteration_limit,  ///< no start met the targets or became stationary within max_iterations
};

/// What an arm inverse-kinematics query found: the best angles over all starts and their errors.
template <Scalar S>
struct ArmIkResultTpl {
  ArmVectorTpl<S> angles = ArmVectorTpl<S>::Zero();  ///< rad, within the limits, shoulder first
  S palm_error{};                                    ///< distance of the palm point from its target, m (0 if none)
  S elbow_error{};                                   ///< distance of the elbow point from its target, m (0 if none)
  S orientation_error{};                             ///< angle between palm frame and target, rad (0 if none)
  S cost{};                                          ///< half the weighted sum of squared residuals
  int iterations = 0;                                ///< residual evaluations over all starts
  int starts_used = 0;                               ///< starts tried
  IkStatus status = IkStatus::iteration_limit;
  [[nodiscard]] bool reached() const { return status == IkStatus::reached; }
};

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

/// A robot the demonstration recorder and the adaptation can drive (see the file comment).
template <class R>
concept GraspingRobot = RobotKinematics<R> &&
    requires(const R& r, typename robot_traits<R>::data_type& data, const typename robot_traits<R>::data_type& cdata,
             const VectorX<typename robot_traits<R>::scalar_type>& q,
             const Vec3<typename robot_traits<R>::scalar_type>& p,
             const ArmIkRequestTpl<typename robot_traits<R>::scalar_type>& request, BodyPart part, Side side,
             Preshape preshape, ArmPoint point) {
  { robot_traits<R>::name(r) } -> std::convertible_to<std::string>;
  { robot_traits<R>::neutral_configuration(r) } -> std::convertible_to<VectorX<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::preshape(r, side, preshape)
    } -> std::convertible_to<PreshapeTpl<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::solve_arm_ik(r, data, q, request)
    } -> std::convertible_to<ArmIkResultTpl<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::arm_point(r, cdata, side, point)
    } -> std::convertible_to<Vec3<typename robot_traits<R>::scalar_type>>;
  {
    robot_traits<R>::palm_frame(r, cdata, side)
    } -> std::convertible_to<RigidTransform<typename robot_traits<R>::scalar_type>>;
  { robot_traits<R>::arm_reach(r, cdata, side, part, p) } -> std::convertible_to<typename robot_traits<R>::scalar_type>;
  {
    robot_traits<R>::part_collision_shapes(r, cdata, part)
    } -> std::convertible_to<std::vector<PartShapeTpl<typename robot_traits<R>::scalar_type>>>;
};

// ---- what every algorithm does with a configuration, through the traits

/// The seven angles of a side's arm in q, shoulder first.
template <RobotKinematics R>
[[nodiscard]] ArmVectorTpl<robot_scalar_t<R>> arm_angles_of(const R& r, Side side,
                                                            const VectorX<robot_scalar_t<R>>& q) {
  const auto qi = robot_traits<R>::arm_q_indices(r, side);
  ArmVectorTpl<robot_scalar_t<R>> a;
  for (std::size_t k = 0; k < arm_joint_count; ++k) a[static_cast<Eigen::Index>(k)] = q[qi[k]];
  return a;
}
/// The seventeen angles of a side's hand in q, in hand_joint_layout order.
template <RobotKinematics R>
[[nodiscard]] HandVectorTpl<robot_scalar_t<R>> hand_angles_of(const R& r, Side side,
                                                              const VectorX<robot_scalar_t<R>>& q) {
  const auto qi = robot_traits<R>::hand_q_indices(r, side);
  HandVectorTpl<robot_scalar_t<R>> a;
  for (std::size_t k = 0; k < hand_joint_count; ++k) a[static_cast<Eigen::Index>(k)] = q[qi[k]];
  return a;
}
/// Writes a side's arm angles into q.
template <RobotKinematics R>
void set_arm_angles(const R& r, Side side, const ArmVectorTpl<robot_scalar_t<R>>& a, VectorX<robot_scalar_t<R>>& q) {
  const auto qi = robot_traits<R>::arm_q_indices(r, side);
  for (std::size_t k = 0; k < arm_joint_count; ++k) q[qi[k]] = a[static_cast<Eigen::Index>(k)];
}
/// Writes a side's hand angles into q.
template <RobotKinematics R>
void set_hand_angles(const R& r, Side side, const HandVectorTpl<robot_scalar_t<R>>& a, VectorX<robot_scalar_t<R>>& q) {
  const auto qi = robot_traits<R>::hand_q_indices(r, side);
  for (std::size_t k = 0; k < hand_joint_count; ++k) q[qi[k]] = a[static_cast<Eigen::Index>(k)];
}

}  // namespace wbgrasp
