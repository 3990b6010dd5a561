// wbgrasp: objects as primitives in a line (thesis 3.4.1).
//
// An object model is an ordered list of primitives (sphere, cylinder, box) stacked along the model
// z axis: primitive 0 is centred at the model origin, each next one sits on top of the previous
// one, centred on the axis and touching it. The model frame M is only a construction frame: the
// object frame O of 3.4.2 (geometry/object_frame.hpp) is computed from it and the placement.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <variant>
#include <vector>

#include "wbgrasp/geometry/shapes.hpp"

namespace wbgrasp {

/// One primitive of an object (3.4.1).
template <Scalar S>
using PrimitiveTpl = std::variant<SphereTpl<S>, CylinderTpl<S>, BoxTpl<S>>;
using Primitive = PrimitiveTpl<double>;

/// Thesis density of every object, kg/m^3 (3.2.1).
inline constexpr double default_density = 267.0;

/// Where an object stands on the table: the world x, y of its centre of mass, and the rotation of
/// its model frame by roll, pitch, yaw about the fixed world x, y, z axes, applied in that order
/// (R_WM = Rz(yaw) Ry(pitch) Rx(roll)). Its height follows from resting it on the table z = 0.
template <Scalar S>
struct TablePlacementTpl {
  /// Default position: 0.30 m in front of the table edge on the robot's mid-line, well inside the
  /// reach of both of the default robot's hands.
  Eigen::Matrix<S, 2, 1> position_xy{S(0), S(0.30)};
  Vec3<S> rpy = Vec3<S>::Zero();  ///< radians
};
using TablePlacement = TablePlacementTpl<double>;

/// An object: an immutable description, the input of every stage.
template <Scalar S>
struct ObjectModelTpl {
  std::string name;
  std::vector<PrimitiveTpl<S>> primitives;  ///< at least one, bottom (model -z) first
  S density = S(default_density);           ///< kg/m^3
  TablePlacementTpl<S> placement;
  std::vector<int> intended_templates;  ///< template ids 1..7 a person would use; empty: none
  std::string description;
};
using ObjectModel = ObjectModelTpl<double>;

/// Calls f on the concrete shape of a primitive.
template <Scalar S, class F>
decltype(auto) visit_shape(const PrimitiveTpl<S>& p, F&& f) {
  return std::visit(std::forward<F>(f), p);
}

template <Scalar S>
S primitive_axial_half_length(const PrimitiveTpl<S>& p) {
  return std::visit([](const auto& s) { return axial_half_length(s); }, p);
}

/// Model-frame z of the centre of every primitive: primitive 0 at 0, each next one touching the
/// one before it along +z.
template <Scalar S>
std::vector<S> primitive_centres_z(const ObjectModelTpl<S>& m) {
  std::vector<S> z(m.primitives.size());
  for (std::size_t i = 0; i < m.primitives.size(); ++i)
    z[i] = i == 0 ? S(0)
                  : z[i - 1] + primitive_axial_half_length(m.primitives[i - 1]) +
                        primitive_axial_half_length(m.primitives[i]);
  return z;
}

/// Pose X_MP of every primitive in the model frame (pure translations along z).
template <Scalar S>
std::vector<RigidTransform<S>> primitive_poses(const ObjectModelTpl<S>& m) {
  std::vector<RigidTransform<S>> X;
  for (S z : primitive_centres_z(m)) X.push_back(RigidTransform<S>::translation(Vec3<S>(S(0), S(0), z)));
  return X;
}

/// R = Rz(yaw) Ry(pitch) Rx(roll): roll, pitch, yaw about the fixed x, y, z axes, in that order.
template <Scalar S>
Mat3<S> rotation_from_rpy(const Vec3<S>& rpy) {
  using AA = Eigen::AngleAxis<S>;
  return (AA(rpy.z(), Vec3<S>::UnitZ()) * AA(rpy.y(), Vec3<S>::UnitY()) * AA(rpy.x(), Vec3<S>::UnitX()))
      .toRotationMatrix();
}

/// Inverse of rotation_from_rpy, with pitch in [-pi/2, pi/2] (at +-pi/2, roll absorbs the freedom).
template <Scalar S>
Vec3<S> rpy_from_rotation(const Mat3<S>& R) {
  const S pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));  // better conditioned than asin
  if (std::hypot(R(0, 0), R(1, 0)) > S(1e-9))
    return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
  // gimbal lock (pitch = +-90 deg): yaw is set to 0 and roll carries the rotation about the vertical
  const S roll = R(2, 0) < S(0) ? std::atan2(R(0, 1), R(1, 1)) : std::atan2(-R(0, 1), R(1, 1));
  return {roll, pitch, S(0)};
}

template <Scalar S>
constexpr S deg_to_rad(S d) {
  return d * std::numbers::pi_v<S> / S(180);
}
template <Scalar S>
constexpr S rad_to_deg(S r) {
  return r * S(180) / std::numbers::pi_v<S>;
}

}  // namespace wbgrasp
