// wbgrasp: placing an object on the table, and its world bounding box (thesis 3.4, 5.2).
#pragma once

#include <Eigen/Geometry>
#include <limits>

#include "wbgrasp/geometry/mass_properties.hpp"

namespace wbgrasp {

template <Scalar S>
using AlignedBox3 = Eigen::AlignedBox<S, 3>;

/// Exact axis-aligned bounding box, in frame F, of the model posed by X_FM.
template <Scalar S>
AlignedBox3<S> bounding_box(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_FM) {
  AlignedBox3<S> box;
  const auto X_MP = primitive_poses(m);
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const RigidTransform<S> X_FP = X_FM * X_MP[i];
    const Vec3<S> h = std::visit([&](const auto& s) { return rotated_half_extents(s, X_FP.R); }, m.primitives[i]);
    box.extend(X_FP.p - h);
    box.extend(X_FP.p + h);
  }
  return box;
}

/// Pose X_WM of the model resting on the table z = 0 at its placement: rotated by the
/// placement's roll-pitch-yaw, its centre of mass over placement.position_xy, its lowest point on
/// the table. (Whether it would stay so under gravity is resting_pose.hpp's question.)
/// `com_M` is the model's centre of mass (mass_properties(m).com), for callers that have it.
template <Scalar S>
RigidTransform<S> table_pose(const ObjectModelTpl<S>& m, const Vec3<S>& com_M) {
  RigidTransform<S> X_WM;
  X_WM.R = rotation_from_rpy(m.placement.rpy);
  const Vec3<S> com_rot = X_WM.R * com_M;
  const AlignedBox3<S> box = bounding_box(m, RigidTransform<S>{X_WM.R, Vec3<S>::Zero()});
  X_WM.p =
      Vec3<S>(m.placement.position_xy.x() - com_rot.x(), m.placement.position_xy.y() - com_rot.y(), -box.min().z());
  return X_WM;
}

template <Scalar S>
RigidTransform<S> table_pose(const ObjectModelTpl<S>& m) {
  return table_pose(m, mass_properties(m).com);
}

}  // namespace wbgrasp
