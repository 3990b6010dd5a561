// wbgrasp: the primitive shapes (thesis 3.4.1) and the capsule of the robot's links.
//
// Every shape is centred on its own frame; a cylinder's and a capsule's axis is the local z
// axis. Sizes are SI (metres). Box keeps half extents; the object file's "size" is the full
// edge lengths and is halved at the edge (io/object_json.hpp).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>

#include "wbgrasp/concepts/shape.hpp"

namespace wbgrasp {

/// A ball of radius `radius` about the frame origin.
template <Scalar S>
struct SphereTpl {
  S radius{};
};

/// A box with half edge lengths `half_extents` along local x, y, z.
template <Scalar S>
struct BoxTpl {
  Vec3<S> half_extents = Vec3<S>::Zero();
};

/// A solid circular cylinder of `radius`, its axis the local z axis, from -half_length to +half_length.
template <Scalar S>
struct CylinderTpl {
  S radius{};
  S half_length{};
};

/// The set of points within `radius` of the segment from (0,0,-half_length) to (0,0,half_length).
template <Scalar S>
struct CapsuleTpl {
  S radius{};
  S half_length{};
};

using Sphere = SphereTpl<double>;
using Box = BoxTpl<double>;
using Cylinder = CylinderTpl<double>;
using Capsule = CapsuleTpl<double>;

namespace detail {
template <Scalar S>
S sign_or_plus(S v) {
  return v < S(0) ? S(-1) : S(1);
}
}  // namespace detail

template <Scalar S>
struct shape_traits<SphereTpl<S>> : convex_shape_traits_base<S> {
  static Vec3<S> core_support(const SphereTpl<S>&, const Vec3<S>&) { return Vec3<S>::Zero(); }
  static S margin(const SphereTpl<S>& s) { return s.radius; }
};

template <Scalar S>
struct shape_traits<CapsuleTpl<S>> : convex_shape_traits_base<S> {
  static Vec3<S> core_support(const CapsuleTpl<S>& c, const Vec3<S>& d) {
    return {S(0), S(0), detail::sign_or_plus(d.z()) * c.half_length};
  }
  static S margin(const CapsuleTpl<S>& c) { return c.radius; }
};

template <Scalar S>
struct shape_traits<BoxTpl<S>> : convex_shape_traits_base<S> {
  static Vec3<S> core_support(const BoxTpl<S>& b, const Vec3<S>& d) {
    return {detail::sign_or_plus(d.x()) * b.half_extents.x(), detail::sign_or_plus(d.y()) * b.half_extents.y(),
            detail::sign_or_plus(d.z()) * b.half_extents.z()};
  }
};

template <Scalar S>
struct shape_traits<CylinderTpl<S>> : convex_shape_traits_base<S> {
  static Vec3<S> core_support(const CylinderTpl<S>& c, const Vec3<S>& d) {
    const S r = std::hypot(d.x(), d.y());
    const S z = detail::sign_or_plus(d.z()) * c.half_length;
    if (r <= S(0)) return {c.radius, S(0), z};  // any rim point is a support point; pick one
    return {c.radius * d.x() / r, c.radius * d.y() / r, z};
  }
};

// ---- per-shape properties -------------------------------------------------------------------

/// Volume in m^3.
template <Scalar S>
S volume(const SphereTpl<S>& s) {
  return S(4) / S(3) * std::numbers::pi_v<S> * s.radius * s.radius * s.radius;
}
template <Scalar S>
S volume(const BoxTpl<S>& b) {
  return S(8) * b.half_extents.prod();
}
template <Scalar S>
S volume(const CylinderTpl<S>& c) {
  return std::numbers::pi_v<S> * c.radius * c.radius * S(2) * c.half_length;
}
template <Scalar S>
S volume(const CapsuleTpl<S>& c) {
  return volume(CylinderTpl<S>{c.radius, c.half_length}) + volume(SphereTpl<S>{c.radius});
}

/// Inertia tensor about the shape's centre, local frame, per unit density (multiply by density).
template <Scalar S>
Mat3<S> unit_inertia(const SphereTpl<S>& s) {
  return Mat3<S>::Identity() * (S(2) / S(5) * volume(s) * s.radius * s.radius);
}
template <Scalar S>
Mat3<S> unit_inertia(const BoxTpl<S>& b) {
  const Vec3<S> e = S(2) * b.half_extents;  // full edges
  const S m = volume(b);
  return Vec3<S>(m / S(12) * (e.y() * e.y() + e.z() * e.z()), m / S(12) * (e.x() * e.x() + e.z() * e.z()),
                 m / S(12) * (e.x() * e.x() + e.y() * e.y()))
      .asDiagonal();
}
template <Scalar S>
Mat3<S> unit_inertia(const CylinderTpl<S>& c) {
  const S m = volume(c);
  const S L = S(2) * c.half_length;
  const S ixx = m * (S(3) * c.radius * c.radius + L * L) / S(12);
  return Vec3<S>(ixx, ixx, m * c.radius * c.radius / S(2)).asDiagonal();
}

/// Half extents of the shape's bounding box in its own frame.
template <Scalar S>
Vec3<S> local_half_extents(const SphereTpl<S>& s) {
  return Vec3<S>::Constant(s.radius);
}
template <Scalar S>
Vec3<S> local_half_extents(const BoxTpl<S>& b) {
  return b.half_extents;
}
template <Scalar S>
Vec3<S> local_half_extents(const CylinderTpl<S>& c) {
  return {c.radius, c.radius, c.half_length};
}
template <Scalar S>
Vec3<S> local_half_extents(const CapsuleTpl<S>& c) {
  return {c.radius, c.radius, c.half_length + c.radius};
}

/// Half extents, along the axes of frame F, of the tight axis-aligned box of the shape rotated
/// by R_FS (exact for every primitive, not the box of the rotated local box).
template <Scalar S>
Vec3<S> rotated_half_extents(const SphereTpl<S>& s, const Mat3<S>&) {
  return Vec3<S>::Constant(s.radius);
}
template <Scalar S>
Vec3<S> rotated_half_extents(const BoxTpl<S>& b, const Mat3<S>& R) {
  return R.cwiseAbs() * b.half_extents;
}
template <Scalar S>
Vec3<S> rotated_half_extents(const CylinderTpl<S>& c, const Mat3<S>& R) {
  const Vec3<S> a = R.col(2);
  Vec3<S> h;
  for (int i = 0; i < 3; ++i)
    h[i] = c.radius * std::sqrt(std::max(S(0), S(1) - a[i] * a[i])) + c.half_length * std::abs(a[i]);
  return h;
}
template <Scalar S>
Vec3<S> rotated_half_extents(const CapsuleTpl<S>& c, const Mat3<S>& R) {
  return R.col(2).cwiseAbs() * c.half_length + Vec3<S>::Constant(c.radius);
}

/// Half length of the shape along its local z axis (how primitives stack, 3.4.1).
template <Scalar S>
S axial_half_length(const SphereTpl<S>& s) {
  return s.radius;
}
template <Scalar S>
S axial_half_length(const BoxTpl<S>& b) {
  return b.half_extents.z();
}
template <Scalar S>
S axial_half_length(const CylinderTpl<S>& c) {
  return c.half_length;
}

constexpr std::string_view shape_name(const auto& shape) {
  using T = std::remove_cvref_t<decltype(shape)>;
  if constexpr (requires { shape.half_extents; })
    return "box";
  else if constexpr (std::is_same_v<T, SphereTpl<decltype(shape.radius)>>)
    return "sphere";
  else if constexpr (std::is_same_v<T, CylinderTpl<decltype(shape.radius)>>)
    return "cylinder";
  else
    return "capsule";
}

}  // namespace wbgrasp
