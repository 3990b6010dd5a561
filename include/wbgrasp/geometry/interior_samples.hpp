// wbgrasp: inside tests and points of a regular grid inside a primitive or an object.
//
// Thesis 6.4.1 (mismatched volume ratios) fills each object with "tiny spheres" and counts how
// many of one object's lie inside the other. We fill with the cell centres of a regular cubic
// grid of spacing h: each sample stands for a cell of volume h^3, so count * h^3 approximates the
// volume, with an error of order h times the surface area.
//
// The grid is anchored deterministically: it covers the shape's bounding box in its own frame
// with n_i = ceil(2 e_i / h) cells along axis i (e the box's half extents), centred on the box, so
// the cell centres are c + (k - (n_i - 1) / 2) h, k = 0 .. n_i - 1. The same shape and h give the
// same points, symmetric about the box centre.
#pragma once

#include <Eigen/Geometry>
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

/// Whether the point p_S (shape frame) lies in the closed shape. Complexity O(1).
template <Scalar S>
[[nodiscard]] bool contains(const SphereTpl<S>& s, const std::type_identity_t<Vec3<S>>& p_S) {
  return p_S.squaredNorm() <= s.radius * s.radius;
}
template <Scalar S>
[[nodiscard]] bool contains(const BoxTpl<S>& b, const std::type_identity_t<Vec3<S>>& p_S) {
  return (p_S.cwiseAbs().array() <= b.half_extents.array()).all();
}
template <Scalar S>
[[nodiscard]] bool contains(const CylinderTpl<S>& c, const std::type_identity_t<Vec3<S>>& p_S) {
  return std::abs(p_S.z()) <= c.half_length && p_S.x() * p_S.x() + p_S.y() * p_S.y() <= c.radius * c.radius;
}
template <Scalar S>
[[nodiscard]] bool contains(const CapsuleTpl<S>& c, const std::type_identity_t<Vec3<S>>& p_S) {
  const S dz = std::max(S(0), std::abs(p_S.z()) - c.half_length);
  return p_S.x() * p_S.x() + p_S.y() * p_S.y() + dz * dz <= c.radius * c.radius;
}
template <Scalar S>
[[nodiscard]] bool contains(const PrimitiveTpl<S>& p, const std::type_identity_t<Vec3<S>>& p_S) {
  return std::visit([&](const auto& s) { return contains(s, p_S); }, p);
}

/// Whether p_M (model frame) lies in the object, the union of its primitives. Complexity O(n).
template <Scalar S>
[[nodiscard]] bool contains(const ObjectModelTpl<S>& m, const std::type_identity_t<Vec3<S>>& p_M) {
  const std::vector<S> z = primitive_centres_z(m);
  for (std::size_t i = 0; i < m.primitives.size(); ++i)
    if (contains(m.primitives[i], Vec3<S>(p_M - Vec3<S>(S(0), S(0), z[i])))) return true;
  return false;
}

namespace detail {

/// Calls f(p) for each cell centre of the grid of spacing h anchored on `box` (see the header
/// comment). Nothing for an empty box or a spacing that is not positive and finite.
template <Scalar S, class F>
void for_each_grid_cell_centre(const Eigen::AlignedBox<S, 3>& box, S h, F&& f) {
  if (box.isEmpty() || !(h > S(0)) || !std::isfinite(h)) return;
  const Vec3<S> c = box.center();
  Eigen::Vector3i n;
  for (int i = 0; i < 3; ++i) {
    // A size that is a whole number of cells takes exactly that many, despite rounding of size / h.
    const S cells = box.sizes()[i] / h;
    n[i] = std::max(1, static_cast<int>(std::ceil(cells - S(64) * std::numeric_limits<S>::epsilon() * cells)));
  }
  const Vec3<S> start = c - S(0.5) * h * Vec3<S>(S(n.x() - 1), S(n.y() - 1), S(n.z() - 1));
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) f(Vec3<S>(start + h * Vec3<S>(S(i), S(j), S(k))));
}

template <Scalar S>
Eigen::AlignedBox<S, 3> centred_box(const Vec3<S>& e) {
  return Eigen::AlignedBox<S, 3>(-e, e);
}

}  // namespace detail

/// Cell centres of the grid of spacing h (anchored on the shape's bounding box) that lie inside
/// the shape, in the shape's frame. Template Shape: SphereTpl, BoxTpl, CylinderTpl, CapsuleTpl
/// or PrimitiveTpl of scalar S. Empty for h <= 0.
/// Complexity O(V_box / h^3) time, O(V / h^3) memory.
template <class Shape, Scalar S = detail::primitive_scalar_t<Shape>>
requires requires(const Shape& s, const Vec3<S>& p) {
  { contains(s, p) } -> std::same_as<bool>;
}
[[nodiscard]] std::vector<Vec3<S>> interior_samples(const Shape& shape, std::type_identity_t<S> h) {
  Vec3<S> e;
  if constexpr (requires { local_half_extents(shape); })
    e = local_half_extents(shape);
  else
    e = std::visit([](const auto& s) { return local_half_extents(s); }, shape);
  std::vector<Vec3<S>> out;
  detail::for_each_grid_cell_centre(detail::centred_box(e), h, [&](const Vec3<S>& p) {
    if (contains(shape, p)) out.push_back(p);
  });
  return out;
}

/// The same, the samples mapped into the world by the shape's pose X_WS (the grid stays aligned
/// with the shape's own axes).
template <class Shape, Scalar S>
requires requires(const Shape& s, const Vec3<S>& p) {
  { contains(s, p) } -> std::same_as<bool>;
}
[[nodiscard]] std::vector<Vec3<S>> interior_samples(const Shape& shape, const RigidTransform<S>& X_WS,
                                                    std::type_identity_t<S> h) {
  std::vector<Vec3<S>> out = interior_samples(shape, h);
  for (Vec3<S>& p : out) p = X_WS * p;
  return out;
}

/// Cell centres of the grid of spacing h, anchored on the object's bounding box in its model
/// frame, that lie inside the object (any of its primitives), in the model frame. Each point is
/// listed once, however many primitives contain it. Empty for h <= 0.
/// Complexity O(n V_box / h^3) for n primitives.
template <Scalar S>
[[nodiscard]] std::vector<Vec3<S>> interior_samples(const ObjectModelTpl<S>& m, std::type_identity_t<S> h) {
  std::vector<Vec3<S>> out;
  if (m.primitives.empty()) return out;
  detail::for_each_grid_cell_centre(bounding_box(m, RigidTransform<S>::identity()), h, [&](const Vec3<S>& p) {
    if (contains(m, p)) out.push_back(p);
  });
  return out;
}

/// The same, mapped into the world by the model's pose X_WM (the grid stays aligned with the
/// model frame, so the samples are a rigid image of the model-frame ones).
template <Scalar S>
[[nodiscard]] std::vector<Vec3<S>> interior_samples(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_WM,
                                                    std::type_identity_t<S> h) {
  std::vector<Vec3<S>> out = interior_samples(m, h);
  for (Vec3<S>& p : out) p = X_WM * p;
  return out;
}

/// The same, the pose given as any adapted transform type X.
template <Scalar S, Transform3 X>
requires(!std::same_as<X, RigidTransform<S>> && std::same_as<transform_scalar_t<X>, S>)
    [[nodiscard]] std::vector<Vec3<S>> interior_samples(const ObjectModelTpl<S>& m, const X& X_WM,
                                                        std::type_identity_t<S> h) {
  return interior_samples(m, to_rigid(X_WM), h);
}

}  // namespace wbgrasp
