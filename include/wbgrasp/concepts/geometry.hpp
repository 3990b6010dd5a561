// wbgrasp: geometry customisation points.
//
// The core computes in Eigen of a floating-point scalar. A user's own point, rotation and
// transform types plug in at the API boundary through traits specialisations, the way
// Boost.Graph adapts a foreign graph through graph_traits: specialise
//
//   wbgrasp::point_traits<P>      scalar_type, get(p, i), make(x, y, z)
//   wbgrasp::rotation_traits<R>   scalar_type, to_matrix(r), from_matrix(m)
//   wbgrasp::transform_traits<X>  scalar_type, point_type, rotation_type,
//                                 rotation(x), translation(x), make(r, p)
//
// and the algorithms constrained on Point3 / Rotation3 / Transform3 accept your types. The
// default Eigen specialisations live in geometry/eigen_traits.hpp. Convex shapes are a second
// customisation point (shape_traits<T>, see concepts/shape.hpp).
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <type_traits>

namespace wbgrasp {

/// A real scalar the algorithms can compute in (float, double, long double).
template <class S>
concept Scalar = std::floating_point<S>;

/// Specialise for a point/vector type with three coordinates. Primary template is empty.
template <class P>
struct point_traits {};
/// Specialise for a 3-D rotation type. Primary template is empty.
template <class R>
struct rotation_traits {};
/// Specialise for a rigid transform type. Primary template is empty.
template <class X>
struct transform_traits {};

template <class S>
using Vec3 = Eigen::Matrix<S, 3, 1>;
template <class S>
using Mat3 = Eigen::Matrix<S, 3, 3>;

/// A type adapted as a 3-D point: point_traits<P> names its scalar, reads coordinate i and
/// builds a point from three coordinates.
template <class P>
concept Point3 = requires {
  typename point_traits<P>::scalar_type;
}
&&Scalar<typename point_traits<P>::scalar_type>&& requires(const P& p, typename point_traits<P>::scalar_type s) {
  { point_traits<P>::get(p, 0) } -> std::convertible_to<typename point_traits<P>::scalar_type>;
  { point_traits<P>::make(s, s, s) } -> std::same_as<P>;
};

/// A type adapted as a 3-D rotation: converts to and from a 3x3 rotation matrix.
template <class R>
concept Rotation3 = requires {
  typename rotation_traits<R>::scalar_type;
}
&&Scalar<typename rotation_traits<R>::scalar_type>&& requires(const R& r,
                                                              const Mat3<typename rotation_traits<R>::scalar_type>& m) {
  { rotation_traits<R>::to_matrix(r) } -> std::convertible_to<Mat3<typename rotation_traits<R>::scalar_type>>;
  { rotation_traits<R>::from_matrix(m) } -> std::same_as<R>;
};

/// A type adapted as a rigid transform X_AB: the pose of frame B in frame A, made of a
/// rotation and a translation, that maps a point p_B to p_A = R p_B + t.
template <class X>
concept Transform3 = requires {
  typename transform_traits<X>::scalar_type;
  typename transform_traits<X>::point_type;
  typename transform_traits<X>::rotation_type;
}
&&Scalar<typename transform_traits<X>::scalar_type>&& Point3<typename transform_traits<X>::point_type>&&
    Rotation3<typename transform_traits<X>::rotation_type>&& requires(
        const X& x, const typename transform_traits<X>::rotation_type& r,
        const typename transform_traits<X>::point_type& p) {
  { transform_traits<X>::rotation(x) } -> std::convertible_to<typename transform_traits<X>::rotation_type>;
  { transform_traits<X>::translation(x) } -> std::convertible_to<typename transform_traits<X>::point_type>;
  { transform_traits<X>::make(r, p) } -> std::same_as<X>;
};

template <Point3 P>
using point_scalar_t = typename point_traits<P>::scalar_type;
template <Transform3 X>
using transform_scalar_t = typename transform_traits<X>::scalar_type;

/// Rigid transform in the core's own representation: rotation matrix and translation.
/// Monogram names: X_AB maps points of B to A.
template <Scalar S>
struct RigidTransform {
  Mat3<S> R = Mat3<S>::Identity();
  Vec3<S> p = Vec3<S>::Zero();

  [[nodiscard]] Vec3<S> operator*(const Vec3<S>& p_B) const { return R * p_B + p; }
  [[nodiscard]] RigidTransform operator*(const RigidTransform& X_BC) const { return {R * X_BC.R, R * X_BC.p + p}; }
  [[nodiscard]] RigidTransform inverse() const { return {R.transpose(), -(R.transpose() * p)}; }
  [[nodiscard]] static RigidTransform identity() { return {}; }
  [[nodiscard]] static RigidTransform translation(const Vec3<S>& t) { return {Mat3<S>::Identity(), t}; }
};

/// Converts an adapted point into the core's Eigen vector.
template <Point3 P>
[[nodiscard]] Vec3<point_scalar_t<P>> to_eigen(const P& p) {
  using T = point_traits<P>;
  return {static_cast<point_scalar_t<P>>(T::get(p, 0)), static_cast<point_scalar_t<P>>(T::get(p, 1)),
          static_cast<point_scalar_t<P>>(T::get(p, 2))};
}

/// Converts a core vector into an adapted point type P.
template <Point3 P>
[[nodiscard]] P from_eigen(const Vec3<point_scalar_t<P>>& v) {
  return point_traits<P>::make(v.x(), v.y(), v.z());
}

/// Converts an adapted transform into the core's RigidTransform.
template <Transform3 X>
[[nodiscard]] RigidTransform<transform_scalar_t<X>> to_rigid(const X& x) {
  using T = transform_traits<X>;
  using R = typename T::rotation_type;
  using P = typename T::point_type;
  return {rotation_traits<R>::to_matrix(T::rotation(x)).template cast<transform_scalar_t<X>>(),
          to_eigen<P>(T::translation(x)).template cast<transform_scalar_t<X>>()};
}

/// Converts a core RigidTransform into an adapted transform type X.
template <Transform3 X>
[[nodiscard]] X from_rigid(const RigidTransform<transform_scalar_t<X>>& x) {
  using T = transform_traits<X>;
  using R = typename T::rotation_type;
  using P = typename T::point_type;
  return T::make(rotation_traits<R>::from_matrix(x.R.template cast<typename rotation_traits<R>::scalar_type>()),
                 from_eigen<P>(x.p.template cast<point_scalar_t<P>>()));
}

}  // namespace wbgrasp
