// RobotKinematics: the humanoid model and a minimal archetype model it; types that lack a part do not.
#include "wbgrasp/concepts/robot.hpp"

#include <doctest/doctest.h>

#include "wbgrasp/robot/robot_traits.hpp"

namespace archetype {
// The least a robot must offer, nothing else: no default constructor, no copies of the data.
struct Robot {
  Robot() = delete;
  explicit Robot(int) {}
};
struct Data {
  explicit Data(int) {}
};
struct NotARobot {};
}  // namespace archetype

template <>
struct wbgrasp::robot_traits<archetype::Robot> {
  using scalar_type = double;
  using data_type = archetype::Data;
  static data_type make_data(const archetype::Robot&) { return data_type(0); }
  static Eigen::Index configuration_size(const archetype::Robot&) { return 48; }
  static VectorX<double> lower_limits(const archetype::Robot&) { return VectorX<double>::Zero(48); }
  static VectorX<double> upper_limits(const archetype::Robot&) { return VectorX<double>::Ones(48); }
  static std::array<Eigen::Index, 7> arm_q_indices(const archetype::Robot&, Side) { return {}; }
  static std::array<Eigen::Index, 17> hand_q_indices(const archetype::Robot&, Side) { return {}; }
  static void forward_kinematics(const archetype::Robot&, data_type&, const VectorX<double>&) {}
  static RigidTransform<double> body_part_pose(const archetype::Robot&, const data_type&, BodyPart) { return {}; }
  static Vec3<double> knuckle_point(const archetype::Robot&, const data_type&, Side) { return Vec3<double>::Zero(); }
  static std::vector<PartShapeTpl<double>> collision_shapes(const archetype::Robot&, const data_type&) { return {}; }
};

// A robot whose traits forget the knuckle point.
namespace archetype {
struct NoKnuckle {};
}  // namespace archetype
template <>
struct wbgrasp::robot_traits<archetype::NoKnuckle> {
  using scalar_type = double;
  using data_type = int;
  static data_type make_data(const archetype::NoKnuckle&) { return 0; }
  static Eigen::Index configuration_size(const archetype::NoKnuckle&) { return 0; }
  static VectorX<double> lower_limits(const archetype::NoKnuckle&) { return {}; }
  static VectorX<double> upper_limits(const archetype::NoKnuckle&) { return {}; }
  static std::array<Eigen::Index, 7> arm_q_indices(const archetype::NoKnuckle&, Side) { return {}; }
  static std::array<Eigen::Index, 17> hand_q_indices(const archetype::NoKnuckle&, Side) { return {}; }
  static void forward_kinematics(const archetype::NoKnuckle&, data_type&, const VectorX<double>&) {}
  static RigidTransform<double> body_part_pose(const archetype::NoKnuckle&, const data_type&, BodyPart) { return {}; }
  static std::vector<PartShapeTpl<double>> collision_shapes(const archetype::NoKnuckle&, const data_type&) {
    return {};
  }
};

static_assert(wbgrasp::RobotKinematics<archetype::Robot>);
static_assert(wbgrasp::RobotKinematics<wbgrasp::RobotModel>);
static_assert(wbgrasp::RobotKinematics<wbgrasp::RobotModelTpl<float>>);
static_assert(!wbgrasp::RobotKinematics<archetype::NotARobot>);
static_assert(!wbgrasp::RobotKinematics<archetype::NoKnuckle>);

namespace {

/// What a planner stage looks like: generic over RobotKinematics, through the traits only.
template <wbgrasp::RobotKinematics R>
wbgrasp::Vec3<wbgrasp::robot_scalar_t<R>> knuckle_midpoint(const R& robot,
                                                           const wbgrasp::VectorX<wbgrasp::robot_scalar_t<R>>& q) {
  using T = wbgrasp::robot_traits<R>;
  auto data = T::make_data(robot);
  T::forward_kinematics(robot, data, q);
  return (T::knuckle_point(robot, data, wbgrasp::Side::left) + T::knuckle_point(robot, data, wbgrasp::Side::right)) / 2;
}

}  // namespace

TEST_CASE("RobotKinematics: a generic stage runs on the archetype") {
  const archetype::Robot r(0);
  CHECK(knuckle_midpoint(r, wbgrasp::VectorX<double>::Zero(48)).norm() == 0);
}
