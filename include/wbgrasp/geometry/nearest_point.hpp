// wbgrasp: nearest surface point and signed distance of a primitive or an object to a query point.
//
// Used to map contacts onto a new object (thesis 6.3: "find the closest point on the nearest
// primitive"), to find the closest point on a group's bounding box (6.3, multi-primitive groups)
// and as the exact point-to-shape oracle of the convex distance tests.
//
// Every query returns a NearestPoint: the nearest point of the shape's boundary, the signed
// distance (negative inside) and the outward unit normal there. Outside, the normal is
// (p - point) / |p - point|; inside, it is the normal of the face the point leaves through; so
//
//   p = point + signed_distance * normal   (outside, inside and on the boundary alike).
//
// Primitive queries take the point in the shape's own frame (centred, axis z); the posed
// overloads take a pose X_WS and a world point and answer in the world.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>
#include <vector>

#include "wbgrasp/geometry/detail/primitive_scalar.hpp"
#include "wbgrasp/geometry/eigen_traits.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/placement.hpp"

namespace wbgrasp {

/// The nearest boundary point of a shape to a query point p.
/// Invariant: p = point + signed_distance * normal.
template <Scalar S = double>
struct NearestPoint {
  Vec3<S> point = Vec3<S>::Zero();    ///< nearest point on the boundary, m
  S signed_distance{};                ///< |p - point|, negative when p is inside, m
  Vec3<S> normal = Vec3<S>::UnitZ();  ///< outward unit normal of the boundary at point
  int primitive = -1;                 ///< objects: index of the primitive point lies on
  bool exact = true;                  ///< objects: false where the inside approximation was used
};

namespace detail {

/// A unit vector perpendicular to the z axis in the direction of (x, y), or +x when (x, y) = 0.
template <Scalar S>
Vec3<S> radial_direction(S x, S y) {
  const S r = std::hypot(x, y);
  if (r > S(0)) return {x / r, y / r, S(0)};
  return Vec3<S>::UnitX();
}

/// Normal from a boundary point q towards an outside point p, or `fallback` when they coincide.
template <Scalar S>
Vec3<S> outward_or(const Vec3<S>& p, const Vec3<S>& q, const Vec3<S>& fallback) {
  const Vec3<S> v = p - q;
  const S n = v.norm();
  return n > S(0) ? Vec3<S>(v / n) : fallback;
}

}  // namespace detail

/// Nearest boundary point of a sphere to p_S (sphere frame).
/// At the centre, where every boundary point is nearest, the +z pole is returned.
/// Complexity O(1).
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const SphereTpl<S>& s, const std::type_identity_t<Vec3<S>>& p_S) {
  const S d = p_S.norm();
  const Vec3<S> n = d > S(0) ? Vec3<S>(p_S / d) : Vec3<S>::UnitZ();
  return {s.radius * n, d - s.radius, n};
}

/// Nearest boundary point of a box to p_S (box frame). Outside: the clamped point. Inside or on
/// the boundary: the projection onto the nearest face (ties go to the lowest axis index, and a
/// zero coordinate to the + face). Complexity O(1).
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const BoxTpl<S>& b, const std::type_identity_t<Vec3<S>>& p_S) {
  const Vec3<S>& h = b.half_extents;
  const Vec3<S> q = p_S.cwiseMax(-h).cwiseMin(h);
  if ((p_S.cwiseAbs().array() > h.array()).any()) {
    const S d = (p_S - q).norm();
    // d > 0 here; the fallback only guards against underflow.
    return {q, d, detail::outward_or<S>(p_S, q, Vec3<S>::UnitZ())};
  }
  int axis = 0;
  S best = h[0] - std::abs(p_S[0]);
  for (int i = 1; i < 3; ++i) {
    const S gap = h[i] - std::abs(p_S[i]);
    if (gap < best) best = gap, axis = i;
  }
  const S side = detail::sign_or_plus(p_S[axis]);
  NearestPoint<S> r{p_S, -best, Vec3<S>::Zero()};
  r.point[axis] = side * h[axis];
  r.normal[axis] = side;
  return r;
}

/// Nearest boundary point of a cylinder (axis z) to p_S (cylinder frame). Outside: the point of
/// the solid nearest to p. Inside or on the boundary: the projection onto the side or onto the
/// nearer cap, whichever is closer (ties go to the side). Complexity O(1).
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const CylinderTpl<S>& c, const std::type_identity_t<Vec3<S>>& p_S) {
  const S rho = std::hypot(p_S.x(), p_S.y());
  const S dr = rho - c.radius;                     // > 0: outside the side
  const S dz = std::abs(p_S.z()) - c.half_length;  // > 0: beyond a cap
  const Vec3<S> e = detail::radial_direction(p_S.x(), p_S.y());
  const S zs = detail::sign_or_plus(p_S.z());
  if (dr > S(0) || dz > S(0)) {
    const Vec3<S> q =
        std::min(rho, c.radius) * e + Vec3<S>(S(0), S(0), std::clamp(p_S.z(), -c.half_length, c.half_length));
    const S d = std::hypot(std::max(dr, S(0)), std::max(dz, S(0)));
    const Vec3<S> fallback = dr > S(0) ? e : Vec3<S>(S(0), S(0), zs);
    return {q, d, detail::outward_or<S>(p_S, q, fallback)};
  }
  if (dr >= dz) return {c.radius * e + Vec3<S>(S(0), S(0), p_S.z()), dr, e};
  return {Vec3<S>(p_S.x(), p_S.y(), zs * c.half_length), dz, Vec3<S>(S(0), S(0), zs)};
}

/// Nearest boundary point of a capsule (segment along z) to p_S (capsule frame). On the axis
/// segment itself, where a whole circle is nearest, the +x side is returned. Complexity O(1).
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const CapsuleTpl<S>& c, const std::type_identity_t<Vec3<S>>& p_S) {
  const Vec3<S> a(S(0), S(0), std::clamp(p_S.z(), -c.half_length, c.half_length));
  const Vec3<S> v = p_S - a;
  const S d = v.norm();
  const Vec3<S> n = d > S(0) ? Vec3<S>(v / d) : Vec3<S>::UnitX();
  return {a + c.radius * n, d - c.radius, n};
}

/// Nearest boundary point of a primitive of an object, p_S in the primitive's frame.
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const PrimitiveTpl<S>& prim, const std::type_identity_t<Vec3<S>>& p_S) {
  return std::visit([&](const auto& s) { return nearest_point(s, p_S); }, prim);
}

/// Nearest boundary point of a shape posed by X_WS to the world point p_W, answered in the world.
/// Template Shape: SphereTpl, BoxTpl, CylinderTpl, CapsuleTpl or PrimitiveTpl of scalar S.
template <class Shape, Scalar S>
requires requires(const Shape& s, const Vec3<S>& p) {
  { nearest_point(s, p) } -> std::same_as<NearestPoint<S>>;
}
[[nodiscard]] NearestPoint<S> nearest_point(const Shape& shape, const RigidTransform<S>& X_WS,
                                            const std::type_identity_t<Vec3<S>>& p_W) {
  NearestPoint<S> r = nearest_point(shape, Vec3<S>(X_WS.R.transpose() * (p_W - X_WS.p)));
  r.point = X_WS * r.point;
  r.normal = X_WS.R * r.normal;
  return r;
}

/// The same, the pose given as any adapted transform type X (see concepts/geometry.hpp).
template <class Shape, Transform3 X>
requires(!std::same_as<X, RigidTransform<transform_scalar_t<X>>>) &&
    requires(const Shape& s, const Vec3<transform_scalar_t<X>>& p) {
  nearest_point(s, p);
}
[[nodiscard]] auto nearest_point(const Shape& shape, const X& X_WS, const Vec3<transform_scalar_t<X>>& p_W) {
  return nearest_point(shape, to_rigid(X_WS), p_W);
}

/// Nearest boundary point of an object (thesis 3.4.1: primitives stacked along model z) posed by
/// X_WM, to the world point p_W.
///
/// Outside the object (p in no primitive) the answer is exact: the distance to a union is the
/// least distance to its members, so it is the nearest point of the nearest primitive.
///
/// Inside, the nearest point of the union's boundary is in general not a primitive's nearest
/// point: part of a primitive's boundary is covered by its neighbour (the contact disc where two
/// primitives touch). APPROXIMATION: we take as candidates, for every primitive containing p, its
/// projections onto each of its faces (box: six faces; cylinder: side and both caps; sphere: the
/// radial point), and for every other primitive its nearest point; we drop the candidates covered
/// by another primitive (inside it or on its boundary, to a tolerance of 1e-6 of the object size
/// in float, 1e-12 in double) and return the nearest of the rest. Every candidate kept is a true
/// boundary point of the union, so the depth returned is an upper bound on the true depth and
/// is exact unless the true nearest point lies on the rim of a covered region (points just below
/// a contact disc). If every candidate is covered, we fall back to the nearest point of the
/// primitive p is deepest in (a lower bound on the depth). `exact` is false inside, except for
/// one-primitive objects, where the answer is exact everywhere.
///
/// Complexity O(n^2) for n primitives inside, O(n) outside.
template <Scalar S>
[[nodiscard]] NearestPoint<S> nearest_point(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_WM,
                                            const std::type_identity_t<Vec3<S>>& p_W) {
  const std::vector<RigidTransform<S>> X_MP = primitive_poses(m);
  const std::size_t n = m.primitives.size();
  if (n == 0) return {p_W, std::numeric_limits<S>::infinity(), Vec3<S>::UnitZ(), -1, false};
  const Vec3<S> p_M = X_WM.R.transpose() * (p_W - X_WM.p);
  // Nearest point of each primitive, model frame.
  std::vector<NearestPoint<S>> near(n);
  std::size_t best = 0;
  for (std::size_t i = 0; i < n; ++i) {
    near[i] = nearest_point(m.primitives[i], X_MP[i], p_M);
    near[i].primitive = static_cast<int>(i);
    if (near[i].signed_distance < near[best].signed_distance) best = i;
  }
  const auto to_world = [&](NearestPoint<S> r) {
    r.point = X_WM * r.point;
    r.normal = X_WM.R * r.normal;
    return r;
  };
  if (near[best].signed_distance >= S(0) || n == 1) return to_world(near[best]);

  // Inside: candidates on the union's boundary (see the APPROXIMATION above).
  const AlignedBox3<S> box = bounding_box(m, RigidTransform<S>::identity());
  const S tol = (std::is_same_v<S, float> ? S(1e-6) : S(1e-12)) * box.sizes().maxCoeff();
  const auto covered = [&](const Vec3<S>& q_M, std::size_t owner) {
    for (std::size_t j = 0; j < n; ++j)
      if (j != owner && nearest_point(m.primitives[j], X_MP[j], q_M).signed_distance <= tol) return true;
    return false;
  };
  NearestPoint<S> out = near[best];
  out.exact = false;
  S out_d = std::numeric_limits<S>::infinity();
  const auto consider = [&](const Vec3<S>& q_M, const Vec3<S>& n_M, std::size_t i) {
    const S d = (p_M - q_M).norm();
    if (d >= out_d || covered(q_M, i)) return;
    out_d = d;
    out = {q_M, -d, n_M, static_cast<int>(i), false};
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (near[i].signed_distance >= S(0)) {
      consider(near[i].point, near[i].normal, i);
      continue;
    }
    const Vec3<S> p_P = p_M - X_MP[i].p;  // primitive poses are pure translations
    std::visit(
        [&](const auto& s) {
          using T = std::remove_cvref_t<decltype(s)>;
          if constexpr (std::is_same_v<T, BoxTpl<S>>) {
            for (int a = 0; a < 3; ++a)
              for (S side : {S(1), S(-1)}) {
                Vec3<S> q = p_P, nn = Vec3<S>::Zero();
                q[a] = side * s.half_extents[a];
                nn[a] = side;
                consider(Vec3<S>(q + X_MP[i].p), nn, i);
              }
          } else if constexpr (std::is_same_v<T, CylinderTpl<S>>) {
            const Vec3<S> e = detail::radial_direction(p_P.x(), p_P.y());
            consider(Vec3<S>(s.radius * e + Vec3<S>(S(0), S(0), p_P.z()) + X_MP[i].p), e, i);
            for (S side : {S(1), S(-1)})
              consider(Vec3<S>(Vec3<S>(p_P.x(), p_P.y(), side * s.half_length) + X_MP[i].p), Vec3<S>(S(0), S(0), side),
                       i);
          } else {
            consider(near[i].point, near[i].normal, i);
          }
        },
        m.primitives[i]);
  }
  return to_world(out);
}

/// The same, the pose given as any adapted transform type X.
template <Scalar S, Transform3 X>
requires(!std::same_as<X, RigidTransform<S>> && std::same_as<transform_scalar_t<X>, S>)
    [[nodiscard]] NearestPoint<S> nearest_point(const ObjectModelTpl<S>& m, const X& X_WM,
                                                const std::type_identity_t<Vec3<S>>& p_W) {
  return nearest_point(m, to_rigid(X_WM), p_W);
}

/// Signed distance of p_S to a shape (negative inside), shape frame: nearest_point(...).signed_distance.
template <class Shape, Scalar S = detail::primitive_scalar_t<Shape>>
requires requires(const Shape& s, const Vec3<S>& p) {
  { nearest_point(s, p) } -> std::same_as<NearestPoint<S>>;
}
[[nodiscard]] S signed_distance(const Shape& shape, const std::type_identity_t<Vec3<S>>& p_S) {
  return nearest_point(shape, p_S).signed_distance;
}

}  // namespace wbgrasp
