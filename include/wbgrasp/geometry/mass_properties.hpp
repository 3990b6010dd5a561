// wbgrasp: mass properties of an object of primitives (thesis 3.4, 5.2).
#pragma once

#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp {

/// Volume, mass, centre of mass and inertia of a rigid body. Inertia is about the centre of
/// mass, in the axes of the frame the centre is given in.
template <Scalar S>
struct MassPropertiesTpl {
  S volume{};                         ///< m^3
  S mass{};                           ///< kg
  Vec3<S> com = Vec3<S>::Zero();      ///< m
  Mat3<S> inertia = Mat3<S>::Zero();  ///< kg m^2, about com

  /// The same body seen in frame F, given X_FM (M being the frame these properties are in).
  [[nodiscard]] MassPropertiesTpl transformed(const RigidTransform<S>& X_FM) const {
    return {volume, mass, X_FM * com, X_FM.R * inertia * X_FM.R.transpose()};
  }
};
using MassProperties = MassPropertiesTpl<double>;

/// Mass properties of the model in its model frame at its density (solid, uniform).
/// Complexity O(number of primitives).
template <Scalar S>
MassPropertiesTpl<S> mass_properties(const ObjectModelTpl<S>& m) {
  MassPropertiesTpl<S> r;
  const auto z = primitive_centres_z(m);
  Vec3<S> first_moment = Vec3<S>::Zero();
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const S v = std::visit([](const auto& s) { return volume(s); }, m.primitives[i]);
    r.volume += v;
    first_moment += v * Vec3<S>(S(0), S(0), z[i]);
  }
  r.mass = r.volume * m.density;
  if (r.volume > S(0)) r.com = first_moment / r.volume;
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const Mat3<S> Ic = std::visit([](const auto& s) { return unit_inertia(s); }, m.primitives[i]);
    const S v = std::visit([](const auto& s) { return volume(s); }, m.primitives[i]);
    const Vec3<S> d = Vec3<S>(S(0), S(0), z[i]) - r.com;  // parallel-axis shift
    r.inertia += m.density * (Ic + v * (d.squaredNorm() * Mat3<S>::Identity() - d * d.transpose()));
  }
  return r;
}

}  // namespace wbgrasp
