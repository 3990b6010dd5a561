// wbgrasp: an object's primitives posed in the world, with their local bounding boxes, and the
// conservative test that prunes shape-primitive distance queries (keyframe fitting 6.4.3-6.4.4,
// keyframe adjustment 7.1).
#pragma once

#include <variant>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp {

/// One object primitive posed in the world, with its local bounding box for pruning.
template <Scalar S>
struct PosedPrimitive {
  PrimitiveTpl<S> shape;
  RigidTransform<S> X_WP;
  Vec3<S> half_extents = Vec3<S>::Zero();  ///< of the primitive's bounding box in its own frame
};

template <Scalar S>
std::vector<PosedPrimitive<S>> posed_primitives(const ObjectModelTpl<S>& object, const RigidTransform<S>& X_WM) {
  std::vector<PosedPrimitive<S>> out;
  const std::vector<RigidTransform<S>> X_MP = primitive_poses(object);
  out.reserve(object.primitives.size());
  for (std::size_t i = 0; i < object.primitives.size(); ++i) {
    const Vec3<S> h = std::visit([](const auto& p) { return local_half_extents(p); }, object.primitives[i]);
    out.push_back({object.primitives[i], X_WM * X_MP[i], h});
  }
  return out;
}

/// Whether the shape (segment a b swept by radius r, world) may overlap the primitive: the
/// segment's box in the primitive's frame, grown by r, meets the primitive's box (conservative).
template <Scalar S>
bool may_overlap(const PosedPrimitive<S>& p, const Vec3<S>& a, const Vec3<S>& b, S r) {
  const Vec3<S> a_P = p.X_WP.R.transpose() * (a - p.X_WP.p), b_P = p.X_WP.R.transpose() * (b - p.X_WP.p);
  const Vec3<S> lo = a_P.cwiseMin(b_P).array() - r, hi = a_P.cwiseMax(b_P).array() + r;
  return (lo.array() <= p.half_extents.array()).all() && (hi.array() >= -p.half_extents.array()).all();
}

}  // namespace wbgrasp
