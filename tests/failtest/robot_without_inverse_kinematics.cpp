// Compile-fail pair: adapt_candidates takes any GraspingRobot; a robot whose traits give forward
// kinematics but no arm inverse kinematics is none, and the call is refused naming the missing
// requirement.
// expect: required expression .*robot_traits<R>::solve_arm_ik\(r, data, q, request\).* is invalid
#include "wbgrasp/adaptation/adapt.hpp"

namespace user {
struct Robot {};
struct Data {};
}  // namespace user

template <>
struct wbgrasp::robot_traits<user::Robot> {
  using R = user::Robot;
  using scalar_type = double;
  using data_type = user::Data;
  static data_type make_data(const R&) { return {}; }
  static Eigen::Index configuration_size(const R&) { return 48; }
  static VectorX<double> lower_limits(const R&) { return VectorX<double>::Zero(48); }
  static VectorX<double> upper_limits(const R&) { return VectorX<double>::Ones(48); }
  static std::array<Eigen::Index, 7> arm_q_indices(const R&, Side) { return {}; }
  static std::array<Eigen::Index, 17> hand_q_indices(const R&, Side) { return {}; }
  static void forward_kinematics(const R&, data_type&, const VectorX<double>&) {}
  static RigidTransform<double> body_part_pose(const R&, const data_type&, BodyPart) { return {}; }
  static Vec3<double> knuckle_point(const R&, const data_type&, Side) { return Vec3<double>::Zero(); }
  static std::vector<PartShapeTpl<double>> collision_shapes(const R&, const data_type&) { return {}; }
  static std::string name(const R&) { return "user"; }
  static VectorX<double> neutral_configuration(const R&) { return VectorX<double>::Zero(48); }
  static PreshapeTpl<double> preshape(const R&, Side, Preshape) { return {}; }
#ifndef WBGRASP_FAILTEST_KO
  static ArmIkResultTpl<double> solve_arm_ik(const R&, data_type&, const VectorX<double>&,
                                             const ArmIkRequestTpl<double>&) {
    return {};
  }
#endif
  static Vec3<double> arm_point(const R&, const data_type&, Side, ArmPoint) { return Vec3<double>::Zero(); }
  static RigidTransform<double> palm_frame(const R&, const data_type&, Side) { return {}; }
  static double arm_reach(const R&, const data_type&, Side, BodyPart, const Vec3<double>&) { return 1; }
  static std::vector<PartShapeTpl<double>> part_collision_shapes(const R&, const data_type&, BodyPart) { return {}; }
};

wbgrasp::Adaptation use(const user::Robot& robot, const wbgrasp::GraspSequence& templ,
                        const wbgrasp::PlacedObject& object) {
  return wbgrasp::adapt_candidates(robot, templ, object, wbgrasp::QualityCoefficients{});
}
