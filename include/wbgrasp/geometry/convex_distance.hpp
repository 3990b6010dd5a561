// wbgrasp: signed distance and penetration depth between two convex shapes, with witness points.
//
// Used for the robot's collision spheres and capsules against the object's primitives (keyframe
// adjustment, thesis 7.2; roadmap validity, 8) and for contact geometry.
//
// Every shape is a convex core swept by a ball of radius margin (concepts/shape.hpp): a sphere is
// a point plus its radius, a capsule a segment plus its radius, a box or cylinder its own core
// with margin 0. The query works on the cores and adds the margins analytically:
//
//   * if the cores are apart by d_c, the shapes' signed distance is d_c - m_A - m_B (exact: the
//     Minkowski difference of the shapes is that of the cores grown by a ball of m_A + m_B), so
//     shallow penetrations of rounded shapes need no penetration solver;
//   * if the cores overlap with depth delta, the shapes' depth is delta + m_A + m_B.
//
// Sphere and capsule pairs (point and segment cores) are solved in closed form (segment-segment
// closest points), and so is a sphere against any primitive (its centre's signed distance to the
// primitive, geometry/nearest_point.hpp, minus its radius). Every other pair runs GJK (Gilbert, Johnson and Keerthi
// 1988, in the distance form of van den Bergen 1999, "A fast and robust GJK implementation for collision detection of
// convex objects") on the cores; when the cores overlap, EPA (van den Bergen 2001, "Proximity
// queries and penetration depth computation on 3D game objects") expands GJK's simplex into a
// polytope inside the Minkowski difference until its nearest face touches the difference's boundary.
//
// Everything is computed in A's frame, so rounding depends on the shapes' sizes and their
// separation, not on where they are in the world. Tolerances are relative: GJK stops when the
// gap between its upper bound |v| and lower bound v.w/|v| on the core distance is below
// relative_tolerance * (|v| + the smaller shape's size), never below a few machine epsilons
// times the largest coordinate seen; EPA stops likewise on its depth bounds. So a 1 mm sphere
// touching a 1 m box is resolved to relative_tolerance * 1 mm, not to 1 m's rounding.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "wbgrasp/concepts/shape.hpp"
#include "wbgrasp/geometry/eigen_traits.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/shapes.hpp"

namespace wbgrasp {

namespace detail {
template <Scalar S>
S default_relative_tolerance() {
  // 1.5e-10 for double, 3.5e-6 for float: well below what callers need, and GJK/EPA stop early
  // anyway when rounding stalls their progress.
  return S(0.01) * std::sqrt(std::numeric_limits<S>::epsilon());
}
}  // namespace detail

/// Settings of a distance query (coal style: a Request in, a Result out).
template <Scalar S = double>
struct DistanceRequest {
  int max_iterations = 128;      ///< GJK iterations before giving up (status gjk_iteration_limit)
  int max_epa_iterations = 256;  ///< EPA expansions before giving up (status epa_iteration_limit)
  /// Relative accuracy of the distance (and the depth): the solvers stop when their upper and
  /// lower bounds differ by less than this fraction of the distance plus this fraction of the
  /// smaller shape's size (and never ask for less than rounding error).
  S relative_tolerance = detail::default_relative_tolerance<S>();
};

/// How a distance query ended.
enum class DistanceStatus {
  closed_form,          ///< spheres and capsules, or a sphere against a primitive: exact in closed form
  gjk,                  ///< cores apart: GJK converged
  epa,                  ///< cores overlap: EPA converged
  flat,                 ///< cores overlap and their Minkowski difference is flat: core depth 0, exact
  gjk_iteration_limit,  ///< GJK hit max_iterations: the best upper bound found is returned
  epa_iteration_limit,  ///< EPA hit max_epa_iterations: its best lower bound on the depth is returned
  epa_degenerate,       ///< EPA's polytope broke down numerically: its best lower bound is returned
};

/// The answer of a distance query; every point and vector is in the world frame.
template <Scalar S = double>
struct DistanceResult {
  /// Distance between the shapes when apart (>= 0); minus the penetration depth when they
  /// overlap (the length of the shortest translation of B that separates them), m.
  S signed_distance = std::numeric_limits<S>::infinity();
  /// Witness point on A's boundary: the point nearest B when apart; when overlapping, the point
  /// of A deepest inside B along the normal.
  Vec3<S> p_WA = Vec3<S>::Zero();
  /// Witness point on B's boundary, likewise. Always p_WB - p_WA = signed_distance * normal.
  Vec3<S> p_WB = Vec3<S>::Zero();
  /// Unit normal from A to B: translating B by t * normal increases the signed distance by t
  /// (apart: to first order; overlapping: depth * normal is the shortest separating translation).
  /// Where every direction qualifies (coincident sphere centres), a deterministic choice.
  Vec3<S> normal = Vec3<S>::UnitZ();
  int iterations = 0;  ///< GJK plus EPA iterations (0 in closed form)
  DistanceStatus status = DistanceStatus::closed_form;
  bool converged = false;  ///< the result meets the requested tolerance

  [[nodiscard]] S penetration_depth() const { return signed_distance < S(0) ? -signed_distance : S(0); }
};

/// The answer of distance_to_object: the nearest (or deepest) primitive's result and its index.
template <Scalar S = double>
struct ObjectDistanceResult : DistanceResult<S> {
  int primitive = -1;  ///< index into the object's primitives; -1 for an object with none
};

namespace detail {

/// Smallest rounding floor, relative to a configuration of size `scale`.
template <Scalar S>
S rounding_floor(S scale) {
  return S(32) * std::numeric_limits<S>::epsilon() * std::max(scale, std::numeric_limits<S>::min());
}

/// Sizes seen during a query, from the support points (A's frame): the largest coordinate (for
/// rounding) and the extent of each shape (for the absolute part of the tolerance).
template <Scalar S>
struct QueryScales {
  S coordinates{}, margin_a{}, margin_b{};
  S size_a = margin_a, size_b = margin_b;

  void grow(const Vec3<S>& sa, const Vec3<S>& sb, const Vec3<S>& p_AB) {
    coordinates = std::max({coordinates, sa.template lpNorm<Eigen::Infinity>(), sb.template lpNorm<Eigen::Infinity>()});
    size_a = std::max(size_a, sa.norm() + margin_a);
    size_b = std::max(size_b, (sb - p_AB).norm() + margin_b);
  }
  /// Below this, differences are rounding noise.
  S floor() const { return rounding_floor(coordinates); }
  /// The absolute accuracy asked of a distance or depth near zero: relative_tolerance times the
  /// smaller shape's size (near touching, a relative accuracy of the distance itself would ask
  /// GJK for ever more digits of a vanishing number), never below the rounding floor.
  S absolute(S relative_tolerance) const { return std::max(floor(), relative_tolerance * std::min(size_a, size_b)); }
};

/// A vertex of the Minkowski difference of the cores, w = a - b, with the support points it
/// came from (all in A's frame).
template <Scalar S>
struct SupportVertex {
  Vec3<S> w = Vec3<S>::Zero(), a = Vec3<S>::Zero(), b = Vec3<S>::Zero();
};

/// The cores of A and B, B posed in A's frame by (R_AB, p_AB).
template <class A, class B, Scalar S>
struct CorePair {
  const A& shape_a;
  const B& shape_b;
  Mat3<S> R_AB;
  Vec3<S> p_AB;

  /// Support vertex of core_A - core_B in direction d (A's frame).
  SupportVertex<S> support(const Vec3<S>& d) const {
    const Vec3<S> sa = shape_traits<A>::core_support(shape_a, d);
    const Vec3<S> d_B = -(R_AB.transpose() * d);
    const Vec3<S> sb = R_AB * Vec3<S>(shape_traits<B>::core_support(shape_b, d_B)) + p_AB;
    return {sa - sb, sa, sb};
  }
};

/// A simplex of up to four vertices with the barycentric weights of its point nearest the origin.
template <Scalar S>
struct Simplex {
  std::array<SupportVertex<S>, 4> v;
  std::array<S, 4> lambda{};
  int size = 0;

  Vec3<S> point() const {
    return weighted([](const SupportVertex<S>& x) -> const Vec3<S>& { return x.w; });
  }
  Vec3<S> point_a() const {
    return weighted([](const SupportVertex<S>& x) -> const Vec3<S>& { return x.a; });
  }
  Vec3<S> point_b() const {
    return weighted([](const SupportVertex<S>& x) -> const Vec3<S>& { return x.b; });
  }

  void set(const SupportVertex<S>& x) { v[0] = x, lambda[0] = S(1), size = 1; }
  void set(const SupportVertex<S>& x, const SupportVertex<S>& y, S t) {
    v[0] = x, v[1] = y, lambda[0] = S(1) - t, lambda[1] = t, size = 2;
  }
  void set(const SupportVertex<S>& x, const SupportVertex<S>& y, const SupportVertex<S>& z, S lx, S ly, S lz) {
    v[0] = x, v[1] = y, v[2] = z, lambda[0] = lx, lambda[1] = ly, lambda[2] = lz, size = 3;
  }

 private:
  template <class F>
  Vec3<S> weighted(F get) const {
    Vec3<S> p = Vec3<S>::Zero();
    for (int i = 0; i < size; ++i) p += lambda[i] * get(v[i]);
    return p;
  }
};

/// Nearest point to the origin of the segment xy; out gets the smallest sub-simplex holding it.
template <Scalar S>
void nearest_on_segment(const SupportVertex<S>& x, const SupportVertex<S>& y, Simplex<S>& out) {
  const Vec3<S> xy = y.w - x.w;
  const S den = xy.squaredNorm();
  const S t = den > S(0) ? -x.w.dot(xy) / den : S(0);
  if (t <= S(0))
    out.set(x);
  else if (t >= S(1))
    out.set(y);
  else
    out.set(x, y, t);
}

/// Nearest point to the origin of the triangle xyz, by its Voronoi regions (Ericson, "Real-Time
/// Collision Detection" 5.1.5, with the face weights written as triple products n . (b x c),
/// which keep their accuracy for thin triangles). A triangle too thin to have a face region
/// falls back to the best of its edges.
template <Scalar S>
void nearest_on_triangle(const SupportVertex<S>& x, const SupportVertex<S>& y, const SupportVertex<S>& z,
                         Simplex<S>& out) {
  const Vec3<S>&a = x.w, &b = y.w, &c = z.w;
  const Vec3<S> ab = b - a, ac = c - a;
  const S d1 = -ab.dot(a), d2 = -ac.dot(a);
  if (d1 <= S(0) && d2 <= S(0)) return out.set(x);
  const S d3 = -ab.dot(b), d4 = -ac.dot(b);
  if (d3 >= S(0) && d4 <= d3) return out.set(y);
  const S d5 = -ab.dot(c), d6 = -ac.dot(c);
  if (d6 >= S(0) && d5 <= d6) return out.set(z);
  const Vec3<S> n = ab.cross(ac);
  const S va = n.dot(b.cross(c)), vb = n.dot(c.cross(a)), vc = n.dot(a.cross(b));
  if (vc <= S(0) && d1 >= S(0) && d3 <= S(0)) return out.set(x, y, d1 / (d1 - d3));
  if (vb <= S(0) && d2 >= S(0) && d6 <= S(0)) return out.set(x, z, d2 / (d2 - d6));
  if (va <= S(0) && d4 - d3 >= S(0) && d5 - d6 >= S(0)) return out.set(y, z, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const S den = va + vb + vc;  // = |n|^2
  const S eps = std::numeric_limits<S>::epsilon();
  if (!(den > S(16) * eps * eps * ab.squaredNorm() * ac.squaredNorm())) {
    Simplex<S> best, s;
    nearest_on_segment(x, y, best);
    for (const auto& [p, q] : {std::pair{&x, &z}, std::pair{&y, &z}}) {
      nearest_on_segment(*p, *q, s);
      if (s.point().squaredNorm() < best.point().squaredNorm()) best = s;
    }
    out = best;
    return;
  }
  out.set(x, y, z, va / den, vb / den, vc / den);
}

/// Nearest point to the origin of the tetrahedron s.v[0..3]; returns true if the origin lies in
/// it (s is then left as the full tetrahedron). A flat tetrahedron is treated as its four faces.
template <Scalar S>
bool nearest_on_tetrahedron(Simplex<S>& s) {
  static constexpr int faces[4][4] = {{0, 1, 2, 3}, {0, 3, 1, 2}, {0, 2, 3, 1}, {1, 3, 2, 0}};
  const auto& V = s.v;
  const Vec3<S> e1 = V[1].w - V[0].w, e2 = V[2].w - V[0].w, e3 = V[3].w - V[0].w;
  const S det = e1.cross(e2).dot(e3);
  const S eps = std::numeric_limits<S>::epsilon();
  const bool flat = !(std::abs(det) > S(16) * eps * e1.norm() * e2.norm() * e3.norm());
  bool any_outside = false;
  Simplex<S> best, cand;
  S best_d2 = std::numeric_limits<S>::infinity();
  for (const auto& f : faces) {
    const Vec3<S>& a = V[f[0]].w;
    const Vec3<S> n = (V[f[1]].w - a).cross(V[f[2]].w - a);
    const S side_origin = -n.dot(a), side_opposite = n.dot(V[f[3]].w - a);
    if (!flat && !(side_origin * side_opposite < S(0))) continue;  // origin on the inner side of this face
    any_outside = true;
    nearest_on_triangle(V[f[0]], V[f[1]], V[f[2]], cand);
    const S d2 = cand.point().squaredNorm();
    if (d2 < best_d2) best_d2 = d2, best = cand;
  }
  if (!any_outside) {
    s.size = 4;
    return true;
  }
  s = best;
  return false;
}

/// Replaces s by its sub-simplex nearest the origin; true if the origin is inside (4 vertices).
template <Scalar S>
bool reduce_simplex(Simplex<S>& s) {
  switch (s.size) {
    case 1:
      s.lambda[0] = S(1);
      return false;
    case 2: {
      const auto x = s.v[0], y = s.v[1];
      nearest_on_segment(x, y, s);
      return false;
    }
    case 3: {
      const auto x = s.v[0], y = s.v[1], z = s.v[2];
      nearest_on_triangle(x, y, z, s);
      return false;
    }
    default:
      return nearest_on_tetrahedron(s);
  }
}

enum class GjkOutcome { separated, overlap, iteration_limit };

/// GJK distance between the cores: on return s holds the simplex whose weighted point is the
/// nearest point of the Minkowski difference to the origin (separated), or a simplex containing
/// the origin to within the rounding floor (overlap). `sc` tracks the sizes seen.
template <class A, class B, Scalar S>
GjkOutcome gjk(const CorePair<A, B, S>& P, const Vec3<S>& d0, const DistanceRequest<S>& req, Simplex<S>& s,
               QueryScales<S>& sc, int& iterations) {
  s.set(P.support(d0));
  sc.grow(s.v[0].a, s.v[0].b, P.p_AB);
  Vec3<S> v = s.v[0].w;
  for (iterations = 0; iterations < req.max_iterations; ++iterations) {
    const S floor = sc.floor();
    const S vn = v.norm();
    if (vn <= floor) return GjkOutcome::overlap;
    const SupportVertex<S> w = P.support(-v);
    sc.grow(w.a, w.b, P.p_AB);
    const S lower = v.dot(w.w) / vn;  // lower bound on the core distance
    if (vn - lower <= req.relative_tolerance * vn + sc.absolute(req.relative_tolerance)) return GjkOutcome::separated;
    for (int i = 0; i < s.size; ++i)
      if ((s.v[i].w - w.w).squaredNorm() <= floor * floor) return GjkOutcome::separated;  // nothing new
    const Simplex<S> before = s;
    s.v[s.size] = w;
    ++s.size;
    if (reduce_simplex(s)) return GjkOutcome::overlap;
    const Vec3<S> v_new = s.point();
    if (!(v_new.squaredNorm() < vn * vn)) {  // no progress: rounding has the last word
      s = before;
      return GjkOutcome::separated;
    }
    v = v_new;
  }
  return GjkOutcome::iteration_limit;
}

/// What EPA found: the core depth (>= 0 up to rounding), the outward normal of the Minkowski
/// difference there (= the direction B must move), and the core witness points (A's frame).
template <Scalar S>
struct EpaAnswer {
  S depth{};
  Vec3<S> normal = Vec3<S>::UnitZ();
  Vec3<S> a = Vec3<S>::Zero(), b = Vec3<S>::Zero();
  DistanceStatus status = DistanceStatus::epa;
  int iterations = 0;
};

/// A unit vector perpendicular to the unit vector u.
template <Scalar S>
Vec3<S> any_perpendicular(const Vec3<S>& u) {
  int k = 0;
  u.cwiseAbs().minCoeff(&k);
  return u.cross(Vec3<S>::Unit(k)).normalized();
}

/// Of the unit vectors perpendicular to the unit vector u, the one nearest `prefer` (or any).
template <Scalar S>
Vec3<S> perpendicular_towards(const Vec3<S>& u, const Vec3<S>& prefer) {
  const Vec3<S> p = prefer - prefer.dot(u) * u;
  const S n = p.norm();
  return n > S(1e-3) * prefer.norm() && n > S(0) ? Vec3<S>(p / n) : any_perpendicular(u);
}

/// EPA on the cores, starting from GJK's simplex (which holds the origin to within `floor`).
template <class A, class B, Scalar S>
EpaAnswer<S> epa(const CorePair<A, B, S>& P, const Simplex<S>& start, const DistanceRequest<S>& req,
                 const QueryScales<S>& sc) {
  EpaAnswer<S> ans;
  const S floor = sc.floor(), accuracy = sc.absolute(req.relative_tolerance);
  std::vector<SupportVertex<S>> V(start.v.begin(), start.v.begin() + start.size);
  V.reserve(static_cast<std::size_t>(req.max_epa_iterations) + 8);

  // Direction B should move if the difference turns out flat: away from A's centre.
  const Vec3<S> towards_b = P.p_AB;
  const auto flat_answer = [&](const Vec3<S>& n) {
    ans.depth = S(0);
    ans.normal = n;
    ans.a = start.point_a();
    ans.b = start.point_b();
    ans.status = DistanceStatus::flat;
    return ans;
  };

  // 1. Grow the simplex to a tetrahedron, searching the directions it does not yet span; if the
  // difference has no extent in some direction it is flat there and the core depth is 0.
  if (V.size() == 1) {
    SupportVertex<S> best;
    S best_d = -S(1);
    for (int k = 0; k < 3; ++k)
      for (S sgn : {S(1), S(-1)}) {
        const SupportVertex<S> x = P.support(sgn * Vec3<S>::Unit(k));
        const S d = (x.w - V[0].w).norm();
        if (d > best_d) best_d = d, best = x;
      }
    if (!(best_d > floor)) {  // the difference is a point: every direction has depth 0
      const S n = towards_b.norm();
      return flat_answer(n > S(0) ? Vec3<S>(towards_b / n) : Vec3<S>::UnitZ());
    }
    V.push_back(best);
  }
  if (V.size() == 2) {
    const Vec3<S> u = (V[1].w - V[0].w).normalized();
    const Vec3<S> e1 = any_perpendicular(u), e2 = u.cross(e1);
    SupportVertex<S> best;
    S best_d = -S(1);
    for (const Vec3<S>& d : {e1, Vec3<S>(-e1), e2, Vec3<S>(-e2)}) {
      const SupportVertex<S> x = P.support(d);
      const Vec3<S> r = x.w - V[0].w;
      const S dist = (r - r.dot(u) * u).norm();
      if (dist > best_d) best_d = dist, best = x;
    }
    if (!(best_d > floor)) return flat_answer(perpendicular_towards(u, towards_b));  // a segment
    V.push_back(best);
  }
  if (V.size() == 3) {
    const Vec3<S> n = (V[1].w - V[0].w).cross(V[2].w - V[0].w).normalized();
    const SupportVertex<S> up = P.support(n), down = P.support(Vec3<S>(-n));
    const S h_up = n.dot(up.w - V[0].w), h_down = -n.dot(down.w - V[0].w);
    if (!(std::max(h_up, h_down) > floor)) return flat_answer(n.dot(towards_b) < S(0) ? Vec3<S>(-n) : n);
    V.push_back(h_up >= h_down ? up : down);
  }

  // 2. The polytope: triangles with outward normals (checked against the centroid).
  struct Face {
    std::array<int, 3> v;
    Vec3<S> n;  // outward unit normal
    S d;        // distance of its plane from the origin (negative if the origin is outside)
    bool alive;
  };
  std::vector<Face> F;
  F.reserve(4 + 2 * static_cast<std::size_t>(req.max_epa_iterations) + 8);
  const Vec3<S> centroid = (V[0].w + V[1].w + V[2].w + V[3].w) / S(4);
  const auto make_face = [&](int i, int j, int k) {
    Vec3<S> n = (V[j].w - V[i].w).cross(V[k].w - V[i].w);
    const S len = n.norm();
    Face f{{i, j, k}, Vec3<S>::Zero(), std::numeric_limits<S>::infinity(), true};
    if (len > S(0)) {
      f.n = n / len;
      f.d = f.n.dot(V[i].w);
    }
    return f;
  };
  for (const auto& t : {std::array{0, 1, 2}, std::array{0, 3, 1}, std::array{0, 2, 3}, std::array{1, 3, 2}}) {
    Face f = make_face(t[0], t[1], t[2]);
    if (f.n.dot(centroid - V[t[0]].w) > S(0)) f = make_face(t[0], t[2], t[1]);
    F.push_back(f);
  }

  // 3. Expand the nearest face until the support point along its normal adds nothing.
  std::vector<std::pair<int, int>> edges;
  std::vector<int> region, candidates;
  int best = -1;
  for (ans.iterations = 0;; ++ans.iterations) {
    best = -1;
    for (int i = 0; i < static_cast<int>(F.size()); ++i)
      if (F[i].alive && (best < 0 || F[i].d < F[best].d)) best = i;
    if (best < 0 || !std::isfinite(F[best].d)) {
      ans.status = DistanceStatus::epa_degenerate;
      best = -1;
      break;
    }
    const Face f = F[best];  // a copy: F grows below
    if (ans.iterations >= req.max_epa_iterations) {
      ans.status = DistanceStatus::epa_iteration_limit;
      break;
    }
    const SupportVertex<S> w = P.support(f.n);
    const S h = f.n.dot(w.w);  // support value: an upper bound on the depth
    if (h - f.d <= req.relative_tolerance * std::abs(f.d) + accuracy) break;  // converged
    bool duplicate = false;
    for (const SupportVertex<S>& x : V) duplicate = duplicate || (x.w - w.w).squaredNorm() <= floor * floor;
    if (duplicate) break;
    // Faces seen from w go: the nearest face and the visible faces connected to it through
    // shared edges (a flood fill, so that rounding cannot make the removed region fall apart).
    region.assign(1, best);
    candidates.clear();
    for (int i = 0; i < static_cast<int>(F.size()); ++i)
      if (F[i].alive && i != best && F[i].n.dot(w.w - V[F[i].v[0]].w) > floor) candidates.push_back(i);
    const auto adjacent = [&](const Face& g, const Face& h) {
      for (int e = 0; e < 3; ++e)
        for (int k = 0; k < 3; ++k)
          if (g.v[e] == h.v[(k + 1) % 3] && g.v[(e + 1) % 3] == h.v[k]) return true;
      return false;
    };
    for (bool grew = true; grew;) {
      grew = false;
      for (auto it = candidates.begin(); it != candidates.end();) {
        const bool touches = std::any_of(region.begin(), region.end(), [&](int r) { return adjacent(F[*it], F[r]); });
        if (touches) {
          region.push_back(*it);
          it = candidates.erase(it);
          grew = true;
        } else {
          ++it;
        }
      }
    }
    // The horizon: edges of the region not shared by two of its faces.
    edges.clear();
    for (int i : region)
      for (int e = 0; e < 3; ++e) {
        const std::pair<int, int> edge{F[i].v[e], F[i].v[(e + 1) % 3]};
        const auto twin = std::find(edges.begin(), edges.end(), std::pair{edge.second, edge.first});
        if (twin != edges.end())
          edges.erase(twin);
        else
          edges.push_back(edge);
      }
    // A disc of k faces has k + 2 boundary edges; anything else means the polytope stopped being
    // convex in floating point. Keep the polytope we had.
    if (edges.size() != region.size() + 2) {
      ans.status = DistanceStatus::epa_degenerate;
      break;
    }
    const int iw = static_cast<int>(V.size());
    V.push_back(w);
    for (int i : region) F[i].alive = false;
    std::erase_if(F, [](const Face& g) { return !g.alive; });  // keep the scans short
    for (const auto& [i, j] : edges) F.push_back(make_face(i, j, iw));
  }
  if (best < 0) return ans;

  // 4. The answer. Faces in the same plane (a box face split in two triangles) or nearly so (a
  // curved surface) tie for nearest; take, of the faces within tolerance of the nearest plane,
  // the one whose triangle comes nearest the origin: it holds the origin's projection, whose
  // barycentric weights give the witnesses.
  const S band = req.relative_tolerance * std::abs(F[best].d) + accuracy;
  Simplex<S> nearest, cand;
  S nearest_d2 = std::numeric_limits<S>::infinity();
  int chosen = best;
  for (int i = 0; i < static_cast<int>(F.size()); ++i) {
    if (!(F[i].alive && F[i].d <= F[best].d + band) && i != best) continue;
    detail::nearest_on_triangle(V[F[i].v[0]], V[F[i].v[1]], V[F[i].v[2]], cand);
    const S d2 = cand.point().squaredNorm();
    if (d2 < nearest_d2) nearest_d2 = d2, nearest = cand, chosen = i;
  }
  ans.depth = F[chosen].d;
  ans.normal = F[chosen].n;
  ans.a = nearest.point_a();
  ans.b = nearest.point_b();
  return ans;
}

/// Shapes whose core is a point or a segment on the local z axis (spheres, capsules).
template <class T>
struct segment_core : std::false_type {};
template <Scalar S>
struct segment_core<SphereTpl<S>> : std::true_type {
  static S half_length(const SphereTpl<S>&) { return S(0); }
};
template <Scalar S>
struct segment_core<CapsuleTpl<S>> : std::true_type {
  static S half_length(const CapsuleTpl<S>& c) { return c.half_length; }
};

template <class T>
struct is_sphere : std::false_type {};
template <Scalar S>
struct is_sphere<SphereTpl<S>> : std::true_type {};

/// Shapes with an exact nearest_point (geometry/nearest_point.hpp).
template <class T, class S>
concept has_nearest_point = requires(const T& t, const Vec3<S>& p) {
  { nearest_point(t, p) } -> std::same_as<NearestPoint<S>>;
};

/// Closest points a = p + s u, b = q + t w of the segments p + [-1, 1] h_p u and q + [-1, 1] h_q w
/// (u, w unit). Returns (a, b). Handles points (h = 0) and parallel segments (then the pair
/// nearest the middle of their overlap, so the answer is symmetric).
template <Scalar S>
std::pair<Vec3<S>, Vec3<S>> closest_points_on_segments(const Vec3<S>& p, const Vec3<S>& u, S hp, const Vec3<S>& q,
                                                       const Vec3<S>& w, S hq) {
  const Vec3<S> r = p - q;
  const S b = u.dot(w), c = u.dot(r), f = w.dot(r);
  const S eps = std::numeric_limits<S>::epsilon();
  S s = S(0), t = S(0);
  if (hp <= S(0) && hq <= S(0)) {
    // two points
  } else if (hp <= S(0)) {
    t = std::clamp(f, -hq, hq);
  } else if (hq <= S(0)) {
    s = std::clamp(-c, -hp, hp);
  } else {
    const S den = S(1) - b * b;  // |u x w|^2
    if (den > S(64) * eps) {
      s = std::clamp((b * f - c) / den, -hp, hp);
    } else {
      // Parallel: the middle of the overlap of the projections of q's segment on p's line.
      const S lo = std::max(-hp, -c - hq * std::abs(b)), hi = std::min(hp, -c + hq * std::abs(b));
      s = lo <= hi ? S(0.5) * (lo + hi) : std::clamp(-c, -hp, hp);
    }
    t = std::clamp(b * s + f, -hq, hq);
    s = std::clamp(b * t - c, -hp, hp);
  }
  return {p + s * u, q + t * w};
}

}  // namespace detail

/// Signed distance between two convex shapes posed in the world, with witness points and
/// normal (see DistanceResult): the distance when apart, minus the penetration depth when they
/// overlap.
///
/// Template A, B: ConvexShape types of the same scalar S (SphereTpl, CapsuleTpl, BoxTpl,
/// CylinderTpl or a user's own through shape_traits).
/// \param a, X_WA   shape A and its pose in the world
/// \param b, X_WB   shape B and its pose in the world
/// \param request   iteration caps and relative tolerance
/// \param result    filled in full
///
/// Complexity: O(1) for sphere and capsule pairs and for a sphere against a primitive (closed
/// form); otherwise O(k) support calls for
/// k GJK iterations (a handful for boxes, more for curved shapes, at most max_iterations) plus,
/// when the cores overlap, EPA: O(m^2) for m expansions (at most max_epa_iterations).
/// Reference: GJK (Gilbert et al. 1988; van den Bergen 1999), EPA (van den Bergen 2001).
template <ConvexShape A, ConvexShape B, Scalar S>
requires std::same_as<shape_scalar_t<A>, S> && std::same_as<shape_scalar_t<B>, S>
void distance(const A& a, const RigidTransform<S>& X_WA, const B& b, const RigidTransform<S>& X_WB,
              const DistanceRequest<S>& request, DistanceResult<S>& result) {
  // A sphere against a primitive with an exact nearest point: the centre's signed distance.
  if constexpr (detail::is_sphere<A>::value && !detail::segment_core<B>::value && detail::has_nearest_point<B, S>) {
    const NearestPoint<S> np = nearest_point(b, Vec3<S>(X_WB.R.transpose() * (X_WA.p - X_WB.p)));
    result.normal = -(X_WB.R * np.normal);  // B's outward normal points at A's centre
    result.signed_distance = np.signed_distance - a.radius;
    result.p_WB = X_WB * np.point;
    result.p_WA = X_WA.p + a.radius * result.normal;
    result.iterations = 0;
    result.status = DistanceStatus::closed_form;
    result.converged = true;
    return;
  } else if constexpr (detail::is_sphere<B>::value && !detail::segment_core<A>::value &&
                       detail::has_nearest_point<A, S>) {
    const NearestPoint<S> np = nearest_point(a, Vec3<S>(X_WA.R.transpose() * (X_WB.p - X_WA.p)));
    result.normal = X_WA.R * np.normal;
    result.signed_distance = np.signed_distance - b.radius;
    result.p_WA = X_WA * np.point;
    result.p_WB = X_WB.p - b.radius * result.normal;
    result.iterations = 0;
    result.status = DistanceStatus::closed_form;
    result.converged = true;
    return;
  }
  const RigidTransform<S> X_AB = X_WA.inverse() * X_WB;
  const S m_a = shape_traits<A>::margin(a), m_b = shape_traits<B>::margin(b);
  Vec3<S> a_A, b_A, n_A;  // core witnesses and normal, A's frame
  S core;                 // signed distance of the cores
  result.iterations = 0;

  if constexpr (detail::segment_core<A>::value && detail::segment_core<B>::value) {
    const S h_a = detail::segment_core<A>::half_length(a), h_b = detail::segment_core<B>::half_length(b);
    const Vec3<S> u = Vec3<S>::UnitZ(), w = X_AB.R.col(2);
    std::tie(a_A, b_A) = detail::closest_points_on_segments<S>(Vec3<S>::Zero(), u, h_a, X_AB.p, w, h_b);
    const Vec3<S> v = b_A - a_A;
    core = v.norm();
    const S floor = detail::rounding_floor(std::max({h_a, h_b, X_AB.p.template lpNorm<Eigen::Infinity>()}));
    if (core > floor) {
      n_A = v / core;
    } else {
      // The cores meet: every direction perpendicular to both segments has depth 0 (plus the
      // margins). Choose the one pointing from A's centre towards B's.
      core = S(0);
      const bool a_seg = h_a > S(0), b_seg = h_b > S(0);
      const Vec3<S> x = u.cross(w);
      if (a_seg && b_seg && x.norm() > S(1e-6))
        n_A = x.dot(X_AB.p) < S(0) ? Vec3<S>(-x.normalized()) : Vec3<S>(x.normalized());
      else if (a_seg || b_seg)
        n_A = detail::perpendicular_towards<S>(a_seg ? u : w, X_AB.p);
      else
        n_A = X_AB.p.norm() > S(0) ? Vec3<S>(X_AB.p.normalized()) : Vec3<S>::UnitZ();
    }
    result.status = DistanceStatus::closed_form;
    result.converged = true;
  } else {
    const detail::CorePair<A, B, S> P{a, b, X_AB.R, X_AB.p};
    detail::Simplex<S> s;
    detail::QueryScales<S> scale{X_AB.p.template lpNorm<Eigen::Infinity>(), m_a, m_b};
    const Vec3<S> d0 = X_AB.p.squaredNorm() > S(0) ? X_AB.p : Vec3<S>::UnitX();
    const detail::GjkOutcome g = detail::gjk(P, d0, request, s, scale, result.iterations);
    if (g != detail::GjkOutcome::overlap) {
      a_A = s.point_a();
      b_A = s.point_b();
      const Vec3<S> v = b_A - a_A;
      core = v.norm();
      n_A = core > S(0) ? Vec3<S>(v / core) : Vec3<S>::UnitZ();
      result.status = g == detail::GjkOutcome::separated ? DistanceStatus::gjk : DistanceStatus::gjk_iteration_limit;
    } else {
      const detail::EpaAnswer<S> e = detail::epa(P, s, request, scale);
      a_A = e.a;
      b_A = e.b;
      n_A = e.normal;
      core = -e.depth;
      result.iterations += e.iterations;
      result.status = e.status;
    }
    result.converged = result.status == DistanceStatus::gjk || result.status == DistanceStatus::epa ||
                       result.status == DistanceStatus::flat;
  }

  // Margins: push the core witnesses out along the normal.
  result.signed_distance = core - m_a - m_b;
  result.normal = X_WA.R * n_A;
  result.p_WA = X_WA * Vec3<S>(a_A + m_a * n_A);
  result.p_WB = X_WA * Vec3<S>(b_A - m_b * n_A);
}

/// Convenience: distance with default settings, returning the result.
template <ConvexShape A, ConvexShape B, Scalar S>
requires std::same_as<shape_scalar_t<A>, S> && std::same_as<shape_scalar_t<B>, S>
[[nodiscard]] DistanceResult<S> distance(const A& a, const RigidTransform<S>& X_WA, const B& b,
                                         const RigidTransform<S>& X_WB, const DistanceRequest<S>& request = {}) {
  DistanceResult<S> r;
  distance(a, X_WA, b, X_WB, request, r);
  return r;
}

/// The same, the poses given as any adapted transform types (see concepts/geometry.hpp).
template <ConvexShape A, Transform3 XA, ConvexShape B, Transform3 XB>
requires(!std::same_as<XA, RigidTransform<shape_scalar_t<A>>> || !std::same_as<XB, RigidTransform<shape_scalar_t<A>>>)
    [[nodiscard]] DistanceResult<shape_scalar_t<A>> distance(const A& a, const XA& X_WA, const B& b, const XB& X_WB,
                                                             const DistanceRequest<shape_scalar_t<A>>& request = {}) {
  using S = shape_scalar_t<A>;
  const RigidTransform<S> xa{to_rigid(X_WA).R.template cast<S>(), to_rigid(X_WA).p.template cast<S>()};
  const RigidTransform<S> xb{to_rigid(X_WB).R.template cast<S>(), to_rigid(X_WB).p.template cast<S>()};
  return distance(a, xa, b, xb, request);
}

/// Signed distance from a convex shape to an object (thesis 3.4.1: a union of primitives
/// stacked along model z): the least signed distance over the object's primitives, with that
/// primitive's witnesses and normal (normal from the shape to the object).
///
/// When the shape is apart from the object this is exact (the distance to a union is the least
/// distance to its members). APPROXIMATION when it penetrates: the depth reported is the deepest
/// penetration into any one primitive, a lower bound on the depth into the union (a shape
/// straddling two touching primitives may need to move farther to clear both).
///
/// Complexity: n distance queries for an object of n primitives.
template <ConvexShape T, Scalar S>
requires std::same_as<shape_scalar_t<T>, S>
void distance_to_object(const T& shape, const RigidTransform<S>& X_WS, const ObjectModelTpl<S>& object,
                        const RigidTransform<S>& X_WM, const DistanceRequest<S>& request,
                        ObjectDistanceResult<S>& result) {
  result = ObjectDistanceResult<S>{};
  result.converged = true;
  const std::vector<RigidTransform<S>> X_MP = primitive_poses(object);
  int iterations = 0;
  bool converged = true;
  for (std::size_t i = 0; i < object.primitives.size(); ++i) {
    DistanceResult<S> r;
    const RigidTransform<S> X_WP = X_WM * X_MP[i];
    std::visit([&](const auto& p) { distance(shape, X_WS, p, X_WP, request, r); }, object.primitives[i]);
    iterations += r.iterations;
    converged = converged && r.converged;
    if (r.signed_distance < result.signed_distance || result.primitive < 0) {
      static_cast<DistanceResult<S>&>(result) = r;
      result.primitive = static_cast<int>(i);
    }
  }
  result.iterations = iterations;
  result.converged = converged;
}

/// Convenience: distance_to_object with default settings, returning the result.
template <ConvexShape T, Scalar S>
requires std::same_as<shape_scalar_t<T>, S>
[[nodiscard]] ObjectDistanceResult<S> distance_to_object(const T& shape, const RigidTransform<S>& X_WS,
                                                         const ObjectModelTpl<S>& object, const RigidTransform<S>& X_WM,
                                                         const DistanceRequest<S>& request = {}) {
  ObjectDistanceResult<S> r;
  distance_to_object(shape, X_WS, object, X_WM, request, r);
  return r;
}

/// The same, the poses given as any adapted transform types.
template <ConvexShape T, Transform3 XS, Scalar S, Transform3 XM>
requires std::same_as<shape_scalar_t<T>, S> &&
    (!std::same_as<XS, RigidTransform<S>> || !std::same_as<XM, RigidTransform<S>>)
        [[nodiscard]] ObjectDistanceResult<S> distance_to_object(const T& shape, const XS& X_WS,
                                                                 const ObjectModelTpl<S>& object, const XM& X_WM,
                                                                 const DistanceRequest<S>& request = {}) {
  const auto xs = to_rigid(X_WS);
  const auto xm = to_rigid(X_WM);
  return distance_to_object(shape, RigidTransform<S>{xs.R.template cast<S>(), xs.p.template cast<S>()}, object,
                            RigidTransform<S>{xm.R.template cast<S>(), xm.p.template cast<S>()}, request);
}

}  // namespace wbgrasp
