// wbgrasp::simbody, internal: core values to the plain structs of bridge.hpp (C++20 side).
#pragma once

#include "bridge.hpp"
#include "wbgrasp/geometry/placed_object.hpp"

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

}  // namespace wbgrasp::simbody::detail
