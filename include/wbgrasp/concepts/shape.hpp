// wbgrasp: the convex-shape customisation point.
//
// A convex shape is described, in its own frame, by a support mapping of a convex "core" plus a
// margin: the shape is the core swept by a ball of radius margin. A sphere is a point with a
// margin, a capsule a segment with a margin, a box or cylinder a core with margin 0. The
// distance and penetration queries (geometry/convex_distance.hpp) need nothing else, so a user's
// own convex shape (an ellipsoid, a rounded box) works by specialising shape_traits<T>:
//
//   template <> struct wbgrasp::shape_traits<MyShape> : wbgrasp::convex_shape_traits_base<double> {
//     static Vec3<double> core_support(const MyShape&, const Vec3<double>& dir);
//   };
//
// convex_shape_traits_base supplies margin() = 0 and the support of core plus margin.
#pragma once

#include <concepts>

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// Specialise for a convex shape type. Primary template is empty.
template <class T>
struct shape_traits {};

/// Defaulted base for shape_traits specialisations: margin 0.
template <Scalar S>
struct convex_shape_traits_base {
  using scalar_type = S;
  template <class T>
  static S margin(const T&) {
    return S(0);
  }
};

/// A convex shape: shape_traits<T> gives its scalar, the support point of its core in a
/// direction (any non-zero direction, local frame; the farthest core point along it) and the
/// margin that rounds the core.
template <class T>
concept ConvexShape = requires {
  typename shape_traits<T>::scalar_type;
}
&&Scalar<typename shape_traits<T>::scalar_type>&& requires(const T& s,
                                                           const Vec3<typename shape_traits<T>::scalar_type>& d) {
  { shape_traits<T>::core_support(s, d) } -> std::convertible_to<Vec3<typename shape_traits<T>::scalar_type>>;
  { shape_traits<T>::margin(s) } -> std::convertible_to<typename shape_traits<T>::scalar_type>;
};

template <ConvexShape T>
using shape_scalar_t = typename shape_traits<T>::scalar_type;

/// Support point of the whole shape (core plus margin) in direction d, local frame.
template <ConvexShape T>
[[nodiscard]] Vec3<shape_scalar_t<T>> support_point(const T& shape, const Vec3<shape_scalar_t<T>>& d) {
  using S = shape_scalar_t<T>;
  Vec3<S> p = shape_traits<T>::core_support(shape, d);
  const S m = shape_traits<T>::margin(shape);
  const S n = d.norm();
  if (m > S(0) && n > S(0)) p += (m / n) * d;
  return p;
}

}  // namespace wbgrasp
