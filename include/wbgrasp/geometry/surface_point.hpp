// wbgrasp: the surface point of a primitive in a given direction from its centre.
//
// Thesis 6.3 (dimensionally normalised coordinates): a contact is carried to a new primitive by
// scaling its direction from the centre by the new bounding box and taking "the closest point on
// the primitive in the direction of v", i.e. where the ray from the centre along v leaves the
// primitive. Every primitive is star-shaped about its centre, so that point is unique. For a
// multi-primitive functional group the same is done on the group's axis-aligned bounding box.
//
// All functions take the direction in the shape's frame (any non-zero length; it is normalised);
// a zero direction gives the centre. Complexity O(1).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

#include "wbgrasp/geometry/detail/primitive_scalar.hpp"
#include "wbgrasp/geometry/eigen_traits.hpp"
#include "wbgrasp/geometry/object_model.hpp"

namespace wbgrasp {

namespace detail {
/// t = min over i with u_i != 0 of h_i / |u_i|: where the ray t u leaves the box of half extents h.
template <Scalar S>
S box_ray_extent(const Vec3<S>& h, const Vec3<S>& u) {
  S t = std::numeric_limits<S>::infinity();
  for (int i = 0; i < 3; ++i)
    if (u[i] != S(0)) t = std::min(t, h[i] / std::abs(u[i]));
  return std::isfinite(t) ? t : S(0);
}
}  // namespace detail

/// Distance from the centre to the surface along the direction dir (shape frame): the t >= 0
/// with t * dir / |dir| on the boundary. 0 for a zero direction.
/// Sphere: r. Box: min_i h_i / |u_i|. Cylinder: min(r / |u_xy|, h / |u_z|). Capsule: the side
/// r / |u_xy| if it lands within the segment, else the hemispherical cap, t = h|u_z| + sqrt(r^2 -
/// h^2 (1 - u_z^2)), the far root of |t u - (0, 0, +-h)| = r.
template <Scalar S>
[[nodiscard]] S surface_distance_in_direction(const SphereTpl<S>& s, const std::type_identity_t<Vec3<S>>& dir) {
  return dir.squaredNorm() > S(0) ? s.radius : S(0);
}
template <Scalar S>
[[nodiscard]] S surface_distance_in_direction(const BoxTpl<S>& b, const std::type_identity_t<Vec3<S>>& dir) {
  const S n = dir.norm();
  return n > S(0) ? detail::box_ray_extent<S>(b.half_extents, dir / n) : S(0);
}
template <Scalar S>
[[nodiscard]] S surface_distance_in_direction(const CylinderTpl<S>& c, const std::type_identity_t<Vec3<S>>& dir) {
  const S n = dir.norm();
  if (!(n > S(0))) return S(0);
  const S rho = std::hypot(dir.x(), dir.y()) / n, uz = std::abs(dir.z()) / n;
  S t = std::numeric_limits<S>::infinity();
  if (rho > S(0)) t = c.radius / rho;
  if (uz > S(0)) t = std::min(t, c.half_length / uz);
  return t;
}
template <Scalar S>
[[nodiscard]] S surface_distance_in_direction(const CapsuleTpl<S>& c, const std::type_identity_t<Vec3<S>>& dir) {
  const S n = dir.norm();
  if (!(n > S(0))) return S(0);
  const S rho = std::hypot(dir.x(), dir.y()) / n, uz = std::abs(dir.z()) / n;
  if (rho > S(0)) {
    const S t = c.radius / rho;
    if (t * uz <= c.half_length) return t;
  }
  const S hz = c.half_length * uz;
  return hz + std::sqrt(std::max(S(0), c.radius * c.radius - c.half_length * c.half_length + hz * hz));
}
template <Scalar S>
[[nodiscard]] S surface_distance_in_direction(const PrimitiveTpl<S>& p, const std::type_identity_t<Vec3<S>>& dir) {
  return std::visit([&](const auto& s) { return surface_distance_in_direction(s, dir); }, p);
}

/// The surface point of a primitive in direction dir from its centre, shape frame.
/// Template Shape: SphereTpl, BoxTpl, CylinderTpl, CapsuleTpl or PrimitiveTpl of scalar S.
template <class Shape, Scalar S = detail::primitive_scalar_t<Shape>>
requires requires(const Shape& s, const Vec3<S>& d) {
  { surface_distance_in_direction(s, d) } -> std::same_as<S>;
}
[[nodiscard]] Vec3<S> surface_point_in_direction(const Shape& shape, const std::type_identity_t<Vec3<S>>& dir) {
  const S n = dir.norm();
  if (!(n > S(0))) return Vec3<S>::Zero();
  return (surface_distance_in_direction(shape, dir) / n) * dir;
}

/// The same for a shape posed by X_WS: dir_W in the world, the point returned in the world.
template <class Shape, Scalar S>
requires requires(const Shape& s, const Vec3<S>& d) {
  { surface_distance_in_direction(s, d) } -> std::same_as<S>;
}
[[nodiscard]] Vec3<S> surface_point_in_direction(const Shape& shape, const RigidTransform<S>& X_WS,
                                                 const std::type_identity_t<Vec3<S>>& dir_W) {
  return X_WS * surface_point_in_direction(shape, Vec3<S>(X_WS.R.transpose() * dir_W));
}

/// The same, the pose given as any adapted transform type X.
template <class Shape, Transform3 X>
requires(!std::same_as<X, RigidTransform<transform_scalar_t<X>>>) &&
    requires(const Shape& s, const Vec3<transform_scalar_t<X>>& d) {
  surface_distance_in_direction(s, d);
}
[[nodiscard]] Vec3<transform_scalar_t<X>> surface_point_in_direction(const Shape& shape, const X& X_WS,
                                                                     const Vec3<transform_scalar_t<X>>& dir_W) {
  return surface_point_in_direction(shape, to_rigid(X_WS), dir_W);
}

/// The surface point, in direction dir from the centre, of the box with half extents
/// `half_extents` centred at the origin (the group bounding boxes of 6.3 in their own axes).
template <Scalar S>
[[nodiscard]] Vec3<S> box_surface_point_in_direction(const Vec3<S>& half_extents,
                                                     const std::type_identity_t<Vec3<S>>& dir) {
  const S n = dir.norm();
  if (!(n > S(0))) return Vec3<S>::Zero();
  return detail::box_ray_extent<S>(half_extents, dir / n) * (dir / n);
}

/// The surface point of an axis-aligned box in direction dir from its centre (same frame as the box).
template <Scalar S>
[[nodiscard]] Vec3<S> surface_point_in_direction(const Eigen::AlignedBox<S, 3>& box,
                                                 const std::type_identity_t<Vec3<S>>& dir) {
  return box.center() + box_surface_point_in_direction<S>(S(0.5) * box.sizes(), dir);
}

}  // namespace wbgrasp
