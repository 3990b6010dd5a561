// wbgrasp: dimensionally normalised coordinates (thesis 6.3): carrying a contact point from a
// template's functional group to the matched functional group of a new object.
//
// The dimensionally normalised coordinates (DNC) of a contact are "a unit-normalized vector in the
// direction of a contact point on the surface of a primitive, after that primitive has been scaled
// to fit inside a cube": with b the full sizes of the group's bounding box, p the contact relative
// to the group's centre,
//
//   s = (p_x / b_x, p_y / b_y, p_z / b_z),   d = s / |s|.
//
// On the new group the direction is expanded by the new box, v = (d_x b'_x, d_y b'_y, d_z b'_z),
// and the new contact is the surface point in the direction of v from the new centre. A lone
// primitive is star-shaped about its centre (sphere, box and cylinder are convex and centred), so
// that point is where the ray along v leaves it, and is unique. A multi-primitive group goes
// through the surface of its bounding box: the template contact is first moved to the nearest
// point of the box surface, and on the new group the ray meets the box surface and the contact is
// then the nearest point of the nearest primitive of the group (6.3, Figures 6.8 and 6.9).
//
// Everything is in the object frame O of each object (3.4.2), in which a group's bounding box is
// tight (adaptation/group_shape.hpp). The rotation between the two lined-up objects (6.2) is a
// signed permutation R_to_from taking template object-frame vectors to new object-frame vectors.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <type_traits>
#include <variant>

#include "wbgrasp/adaptation/group_shape.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"

namespace wbgrasp {

namespace detail {

/// Relative tolerance of the DNC ties (edges, rims, equal distances): a few hundred rounding units.
template <Scalar S>
constexpr S dnc_tie_tolerance() {
  return S(256) * std::numeric_limits<S>::epsilon();
}

/// A surface point of a shape where a ray from its centre leaves it, and the outward normal there.
template <Scalar S>
struct RayExit {
  Vec3<S> point;
  Vec3<S> normal;
};

/// v scaled so that its largest component is +-1 (keeps |v| finite for huge or tiny v), or zero.
template <Scalar S>
Vec3<S> unit_max(const Vec3<S>& v) {
  const S m = v.cwiseAbs().maxCoeff();
  return m > S(0) && std::isfinite(m) ? Vec3<S>(v / m) : Vec3<S>::Zero();
}

/// Where the ray from the centre along v (non-zero) leaves the sphere: r v / |v|, normal v / |v|.
template <Scalar S>
RayExit<S> ray_exit(const SphereTpl<S>& s, const Vec3<S>& v) {
  const Vec3<S> u = unit_max(v).normalized();
  return {s.radius * u, u};
}

/// Where the ray from the centre along v (non-zero) leaves the box: t u with u = v / |v| and
/// t = min over u_i != 0 of h_i / |u_i|. The coordinates of the faces it leaves through (those
/// within the tie tolerance of t) are set to exactly +-h_i, and the normal is the normalised sum
/// of their normals: a face normal inside a face, the bisector on an edge, the diagonal at a corner.
/// A zero half extent (a flat box) along a direction with u_i != 0 gives t = 0: the centre.
template <Scalar S>
RayExit<S> ray_exit(const BoxTpl<S>& b, const Vec3<S>& v) {
  const Vec3<S> u = unit_max(v).normalized();
  const Vec3<S>& h = b.half_extents;
  S t = std::numeric_limits<S>::infinity();
  for (int i = 0; i < 3; ++i)
    if (u[i] != S(0)) t = std::min(t, h[i] / std::abs(u[i]));
  if (!std::isfinite(t)) t = S(0);
  RayExit<S> e{t * u, Vec3<S>::Zero()};
  const S limit = t * (S(1) + dnc_tie_tolerance<S>());
  for (int i = 0; i < 3; ++i)
    if (u[i] != S(0) && h[i] <= limit * std::abs(u[i])) {
      const S side = u[i] < S(0) ? S(-1) : S(1);
      e.point[i] = side * h[i];
      e.normal[i] = side;
    }
  e.normal.normalize();
  return e;
}

/// Where the ray from the centre along v (non-zero) leaves the cylinder (axis z): t u with
/// t = min(r / |u_xy|, h / |u_z|). On the side the radial coordinates are set to exactly radius r,
/// on a cap z to exactly +-h; on the rim (both within the tie tolerance) the normal is the
/// normalised sum of the radial and the cap normal.
template <Scalar S>
RayExit<S> ray_exit(const CylinderTpl<S>& c, const Vec3<S>& v) {
  const Vec3<S> u = unit_max(v).normalized();
  const S rho = std::hypot(u.x(), u.y()), uz = std::abs(u.z());
  const S inf = std::numeric_limits<S>::infinity();
  const S t_side = rho > S(0) ? c.radius / rho : inf;
  const S t_cap = uz > S(0) ? c.half_length / uz : inf;
  S t = std::min(t_side, t_cap);
  if (!std::isfinite(t)) t = S(0);
  RayExit<S> e{t * u, Vec3<S>::Zero()};
  const S limit = t * (S(1) + dnc_tie_tolerance<S>());
  if (rho > S(0) && t_side <= limit) {
    const S ex = u.x() / rho, ey = u.y() / rho;
    e.point.x() = c.radius * ex;
    e.point.y() = c.radius * ey;
    e.normal += Vec3<S>(ex, ey, S(0));
  }
  if (uz > S(0) && t_cap <= limit) {
    const S side = u.z() < S(0) ? S(-1) : S(1);
    e.point.z() = side * c.half_length;
    e.normal.z() += side;
  }
  e.normal.normalize();
  return e;
}

/// The DNC of r (relative to the centre) for box sizes b: r / b component-wise, normalised.
/// Axes of no extent (b_i <= 8 eps max b, a flat box) contribute 0: there is nothing to
/// normalise by. A zero result (the centre) gives +z.
template <Scalar S>
Vec3<S> normalise_by_sizes(const Vec3<S>& r, const Vec3<S>& b) {
  const S b_max = b.maxCoeff();
  Vec3<S> s = r;
  if (b_max > S(0)) {
    const S floor = S(8) * std::numeric_limits<S>::epsilon() * b_max;
    for (int i = 0; i < 3; ++i) s[i] = b[i] > floor ? r[i] / b[i] : S(0);
  }
  s = unit_max(s);
  if (!(s.cwiseAbs().maxCoeff() > S(0))) return Vec3<S>::UnitZ();
  return s.normalized();
}

}  // namespace detail

/// The dimensionally normalised coordinates (6.3) of the point p_O (object frame) for group g:
/// a unit vector along g's object-frame axes.
///
/// Single primitive (g.single()): s = (p_O - g.centre()) / g.box.sizes() component-wise,
/// d = s / |s|, where p_O is first moved to the nearest point of the primitive's surface: a
/// recorded contact lies off the surface by the contact's penetration or gap, and on a thin box
/// the DNC of a point 0.5 mm off a face is that of a point several millimetres along it (the ray
/// from the centre through it leaves the box elsewhere), so the projection makes the mapping of a
/// surface point exact and that of a nearby point stable.
/// Multi-primitive group: p_O is first moved to the nearest point of the surface of g's bounding
/// box (clamped when outside; projected onto the nearest face when inside, ties to the lower
/// axis and, at a zero coordinate, to the + face, as nearest_point(BoxTpl) does), then scaled the
/// same way relative to the box centre.
///
/// A zero vector (a group's centre) gives +z (a single primitive's centre is first projected onto
/// its surface, by nearest_point's tie rules); an axis of zero extent (a flat group) contributes
/// 0. Never NaN for finite input. Complexity O(1), no allocation.
template <Scalar S>
[[nodiscard]] Vec3<S> normalized_coordinates(const GroupShapeTpl<S>& g, const std::type_identity_t<Vec3<S>>& p_O) {
  const Vec3<S> b = g.box.sizes();
  if (g.single()) {
    const RigidTransform<S>& X_OP = g.X_OP.front();
    const Vec3<S> p_P = X_OP.R.transpose() * (p_O - X_OP.p);
    const Vec3<S> on_surface = X_OP * nearest_point(g.primitives.front(), p_P).point;
    return detail::normalise_by_sizes<S>(Vec3<S>(on_surface - g.centre()), b);
  }
  const Vec3<S> c = g.box.center();
  const Vec3<S> q = nearest_point(BoxTpl<S>{S(0.5) * b}, Vec3<S>(p_O - c)).point;  // relative to c
  return detail::normalise_by_sizes<S>(q, b);
}

/// The new contact on group g (object frame) for the dimensionally normalised coordinates d,
/// given along g's object-frame axes (any length; a zero d is taken as +z).
///
/// v = d scaled component-wise by g.box.sizes() (where that vanishes, a flat box's zero axis,
/// v = d).
/// Single primitive: the point where the ray from g.centre() along v leaves the primitive, exact
/// for sphere, box and cylinder, with its outward normal (on a box edge or corner or a cylinder
/// rim, the normalised sum of the normals of the faces that meet there); signed_distance 0,
/// exact true, primitive = g.run.first.
/// Multi-primitive group: q, the point where the ray from the box centre along v meets the box
/// surface; the result is the nearest point to q of the group's primitive nearest to q
/// (nearest_point on the primitive posed by g.X_OP, ties to the lower index), with that query's
/// normal, primitive = its model index (g.run.first + k), and signed_distance = the distance from q
/// to that primitive (>= 0 up to rounding, since the primitives lie in the box), so that
/// q = point + signed_distance * normal. `exact` says the box-surface point lies on the primitive
/// (signed_distance within 1e-12 of the box size in double, 1e-5 in float): false where the group
/// does not fill its box there and the contact was moved onto the nearest primitive (the case
/// of Figure 6.9 where the mapping degrades).
///
/// Complexity O(1) and no allocation for a single primitive, O(group size) for a group.
template <Scalar S>
[[nodiscard]] NearestPoint<S> point_from_normalized(const GroupShapeTpl<S>& g, const std::type_identity_t<Vec3<S>>& d) {
  const Vec3<S> b = g.box.sizes();
  Vec3<S> dir = d;
  if (!(dir.cwiseAbs().maxCoeff() > S(0))) dir = Vec3<S>::UnitZ();  // zero or NaN
  Vec3<S> v = dir.cwiseProduct(b);
  if (!(v.cwiseAbs().maxCoeff() > S(0))) v = dir;
  NearestPoint<S> r;
  if (g.single()) {
    const RigidTransform<S>& X = g.X_OP.front();
    const Vec3<S> v_P = X.R.transpose() * v;
    const auto e = std::visit([&](const auto& s) { return detail::ray_exit(s, v_P); }, g.primitives.front());
    r.point = X * e.point;
    r.normal = X.R * e.normal;
    r.signed_distance = S(0);
    r.primitive = g.run.first;
    r.exact = true;
    return r;
  }
  const Vec3<S> q = g.box.center() + detail::ray_exit(BoxTpl<S>{S(0.5) * b}, v).point;
  r.signed_distance = std::numeric_limits<S>::infinity();
  for (std::size_t k = 0; k < g.primitives.size(); ++k) {
    const NearestPoint<S> n = nearest_point(g.primitives[k], g.X_OP[k], q);
    if (n.signed_distance < r.signed_distance) {
      r = n;
      r.primitive = g.run.first + static_cast<int>(k);
    }
  }
  const S tol = (std::is_same_v<S, float> ? S(1e-5) : S(1e-12)) * b.maxCoeff();
  r.exact = r.signed_distance <= tol;
  return r;
}

/// Maps the contact p_from (object frame of the template object) on the template group `from` to
/// the new group `to` (object frame of the new object): d_from = normalized_coordinates(from,
/// p_from), d_to = R_to_from d_from, point_from_normalized(to, d_to).
///
/// R_to_from is the relative rotation of the lined-up objects (6.2), a signed permutation taking
/// template object-frame vectors to new object-frame vectors. Because it is a signed permutation,
/// scaling then rotating equals rotating then scaling by the permuted sizes:
///   R (s .* b) = (R s) .* (|R| b),
/// so the thesis's "expand by the new bounding box" may be read in either frame; in particular a
/// group mapped to its own copy turned by R sends every surface point p to R p (tested).
/// Complexity O(group sizes).
template <Scalar S>
[[nodiscard]] NearestPoint<S> map_contact(const GroupShapeTpl<S>& from, const GroupShapeTpl<S>& to,
                                          const std::type_identity_t<Mat3<S>>& R_to_from,
                                          const std::type_identity_t<Vec3<S>>& p_from) {
  return point_from_normalized(to, Vec3<S>(R_to_from * normalized_coordinates(from, p_from)));
}

/// Which primitive of model m the contact point p_O (object frame, the object frame posed in the
/// model frame by X_MO) lies on: the primitive of least |signed distance| to it, ties (within a
/// few hundred rounding units of the object's size) to the lower index. -1 for a model without
/// primitives. Complexity O(primitives), no allocation.
template <Scalar S>
[[nodiscard]] int primitive_of(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_MO,
                               const std::type_identity_t<Vec3<S>>& p_O) {
  const Vec3<S> p_M = X_MO * p_O;
  S scale = S(0), z = S(0);
  for (const auto& prim : m.primitives) {
    const Vec3<S> h = std::visit([](const auto& s) { return local_half_extents(s); }, prim);
    scale = std::max(scale, S(2) * h.maxCoeff());
  }
  for (const auto& prim : m.primitives) scale += S(2) * primitive_axial_half_length(prim);
  const S tol = detail::dnc_tie_tolerance<S>() * scale;
  int best = -1;
  S best_d = std::numeric_limits<S>::infinity();
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const S h = primitive_axial_half_length(m.primitives[i]);
    if (i > 0) z += primitive_axial_half_length(m.primitives[i - 1]) + h;  // as primitive_centres_z
    const S d = std::abs(nearest_point(m.primitives[i], Vec3<S>(p_M - Vec3<S>(S(0), S(0), z))).signed_distance);
    if (d < best_d - tol) {
      best_d = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

/// The group a contact on a primitive left out of every functional group is mapped through:
/// "mapped onto the nearest functional group to the primitive" (6.2.2). That is the group whose
/// primitives come nearest the contact point p_O (object frame): the least, over the group's
/// primitives, of the distance of p_O to the posed primitive, clamped at 0 (a point on or in a
/// group's primitive is at distance 0). Ties (within a few hundred rounding units of the groups'
/// size) go to the group nearest in model index to `primitive` (0 for a group that contains it),
/// then to the lower run.first. `primitive` < 0 means "find it": primitive_of(m, X_MO, p_O).
/// Returns the index into `groups`, or groups.size() when groups is empty.
/// Complexity O(primitives of the groups) (plus O(primitives of m) when `primitive` < 0), no
/// allocation.
template <Scalar S>
[[nodiscard]] std::size_t nearest_group(std::type_identity_t<std::span<const GroupShapeTpl<S>>> groups,
                                        const ObjectModelTpl<S>& m, const RigidTransform<S>& X_MO, int primitive,
                                        const std::type_identity_t<Vec3<S>>& p_O) {
  if (primitive < 0) primitive = primitive_of(m, X_MO, p_O);
  S scale = S(0);
  for (const auto& g : groups) scale = std::max(scale, g.box.sizes().maxCoeff());
  const S tol = detail::dnc_tie_tolerance<S>() * scale;
  const auto index_gap = [&](const PrimitiveRun& run) {
    return run.contains(primitive) ? 0 : (primitive < run.first ? run.first - primitive : primitive - run.last);
  };
  std::size_t best = groups.size();
  S best_d = std::numeric_limits<S>::infinity();
  int best_gap = 0;
  for (std::size_t j = 0; j < groups.size(); ++j) {
    const GroupShapeTpl<S>& g = groups[j];
    S d = std::numeric_limits<S>::infinity();
    for (std::size_t k = 0; k < g.primitives.size(); ++k)
      d = std::min(d, std::max(S(0), nearest_point(g.primitives[k], g.X_OP[k], p_O).signed_distance));
    const int gap = index_gap(g.run);
    const bool better =
        best == groups.size() || d < best_d - tol ||
        (d <= best_d + tol && (gap < best_gap || (gap == best_gap && g.run.first < groups[best].run.first)));
    if (better) {
      best = j;
      best_d = d;
      best_gap = gap;
    }
  }
  return best;
}

}  // namespace wbgrasp
