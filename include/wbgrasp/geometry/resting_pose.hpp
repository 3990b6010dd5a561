// wbgrasp: how an object settles on the table under gravity, by quasi-static tipping (thesis 5.6.2).
//
// The thesis lets its random test objects "tip over due to gravity" in the simulator. This header
// decides the same thing from geometry alone, so an object can be written down already at rest:
// a geometric approximation of the physics, not a simulation. The object is replaced by the
// convex hull of a set of balls: each sphere is itself (exact); a box is its 8 corners (exact);
// a cylinder is its two rim circles, each a regular polygon of points, plus the exact lowest
// point of each rim in the starting pose (so a lying cylinder's contact line is exact). Tipping is
// then exact for that hull and repeats until the object is stable:
//
//   1. the support set is every ball within a tolerance of the table z = 0 (lowest on it);
//   2. stable if the centre of mass projects into the 2-D convex hull of the support set's contact
//      points, or lies within a small tolerance outside it (a lying cylinder over its contact line
//      is neutral and counts as stable; so, as in any quasi-static model, does a box balanced
//      exactly on an edge or a corner, which the simulator would topple; a support_margin of
//      about 0 flags both);
//   3. otherwise find the hull point n nearest the centre-of-mass projection g. On an edge, the
//      object turns about the line through the centres of the edge's two balls (for points, the
//      edge itself; a ball stays tangent to the table: it rolls); at a single support ball, about
//      the horizontal line through its centre perpendicular to g - n. It turns the way gravity
//      turns it, by exactly the angle at which the next ball reaches the table; then back to 1.
//
// Each step lowers the centre of mass, so the loop ends; it is capped all the same. What is
// approximate: a cylinder rolling on its rim rolls over the rim polygon (orientation right to
// 2 pi / rim_samples), and it models no dynamics: no friction or sliding, no momentum that would
// carry an object past its next resting face, and the x, y it ends at is that of a body turning
// about its support, not of one rolling without slipping. The simulator can refine the result.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "wbgrasp/geometry/placement.hpp"

namespace wbgrasp {

/// Settings of rest_on_table. Tolerances are relative to the object's size L, the largest edge of
/// its model-frame bounding box.
template <Scalar S>
struct RestRequestTpl {
  int rim_samples = 256;  ///< points on each cylinder rim circle
  /// A ball less than support_tolerance * L (plus twice the sag of the rim polygons, so that a rim
  /// touching between two samples counts) above the table touches it.
  S support_tolerance = std::sqrt(std::numeric_limits<S>::epsilon());
  /// The centre of mass may project up to balance_tolerance * L outside the support polygon and
  /// still count as stable (neutral and knife-edge balance).
  S balance_tolerance = std::sqrt(std::numeric_limits<S>::epsilon());
  int max_steps = 1000;  ///< cap on tipping steps
};
using RestRequest = RestRequestTpl<double>;

/// What rest_on_table found.
template <Scalar S>
struct RestResultTpl {
  /// The resting placement: world x, y of the centre of mass and roll-pitch-yaw, as in the object
  /// file. Equal to the model's own placement, bit for bit, when it did not tip.
  TablePlacementTpl<S> placement;
  RigidTransform<S> X_WM;  ///< table_pose of the model at `placement` (exact lowest point on z = 0)
  bool tipped = false;     ///< whether it turned at all
  int steps = 0;           ///< tipping steps taken
  bool converged = true;   ///< false: max_steps were taken without reaching a stable pose
  /// Signed horizontal distance, m, of the centre-of-mass projection from the boundary of the
  /// support polygon at the end: positive inside, zero on it (a lying cylinder), negative outside
  /// (only within balance_tolerance, or when not converged).
  S support_margin{};
  /// The support polygon at the end: world x, y of the contact points, counter-clockwise (one or
  /// two points when the support is a point or a line).
  std::vector<Eigen::Matrix<S, 2, 1>> support_polygon;
};
using RestResult = RestResultTpl<double>;

namespace detail {

template <Scalar S>
using Vec2 = Eigen::Matrix<S, 2, 1>;

template <Scalar S>
S cross2(const Vec2<S>& a, const Vec2<S>& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Indices of the convex hull of points in the plane by Andrew's monotone chain, counter-clockwise,
/// without collinear or repeated points; one or two indices for degenerate input. O(n log n).
template <Scalar S>
std::vector<std::size_t> convex_hull_2d(const std::vector<Vec2<S>>& pts) {
  std::vector<std::size_t> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto less = [&](std::size_t a, std::size_t b) {
    return pts[a].x() < pts[b].x() || (pts[a].x() == pts[b].x() && pts[a].y() < pts[b].y());
  };
  std::sort(idx.begin(), idx.end(), less);
  idx.erase(std::unique(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return pts[a] == pts[b]; }),
            idx.end());
  if (idx.size() < 3) return idx;
  std::vector<std::size_t> h(2 * idx.size());
  std::size_t k = 0;
  auto turn = [&](std::size_t o, std::size_t a, std::size_t b) { return cross2<S>(pts[a] - pts[o], pts[b] - pts[o]); };
  for (std::size_t i = 0; i < idx.size(); ++i) {  // lower chain
    while (k >= 2 && turn(h[k - 2], h[k - 1], idx[i]) <= S(0)) --k;
    h[k++] = idx[i];
  }
  for (std::size_t i = idx.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && turn(h[k - 2], h[k - 1], idx[i]) <= S(0)) --k;
    h[k++] = idx[i];
  }
  h.resize(k - 1);  // the last point repeats the first
  if (h.size() == 2 && pts[h[0]] == pts[h[1]]) h.resize(1);
  return h;
}

/// The point of a convex polygon nearest to g: the point, g's signed distance from the boundary
/// (positive inside), and the polygon vertices a, b (positions in `poly`) of the edge it lies on,
/// with a == b when it is a vertex. Complexity O(polygon size).
template <Scalar S>
struct PolygonNearest {
  Vec2<S> point;
  S signed_distance{};
  std::size_t a = 0, b = 0;
};

template <Scalar S>
PolygonNearest<S> nearest_on_polygon(const std::vector<Vec2<S>>& poly, const Vec2<S>& g) {
  PolygonNearest<S> best{poly.front(), (g - poly.front()).norm(), 0, 0};
  const std::size_t n = poly.size();
  bool inside = n >= 3;
  const std::size_t edges = n == 2 ? 1 : (n >= 3 ? n : 0);
  for (std::size_t i = 0; i < edges; ++i) {
    const std::size_t j = (i + 1) % n;
    const Vec2<S> e = poly[j] - poly[i];
    const S ee = e.squaredNorm();
    const S t = ee > S(0) ? std::clamp((g - poly[i]).dot(e) / ee, S(0), S(1)) : S(0);
    const Vec2<S> c = poly[i] + t * e;
    const S dist = (g - c).norm();
    if (dist < best.signed_distance) {
      best = {c, dist, i, j};
      if (t <= S(0)) best.b = i;  // at a vertex
      if (t >= S(1)) best.a = j;
    }
    if (cross2<S>(e, g - poly[i]) < S(0)) inside = false;
  }
  if (!inside) best.signed_distance = -best.signed_distance;
  return best;
}

/// A ball of the object's stand-in hull, model frame (radius 0: a point).
template <Scalar S>
struct SampleBall {
  Vec3<S> centre;
  S radius{};
};

/// The balls whose convex hull stands for the object (see the top of this header), model frame,
/// with the cylinders' exact lowest rim points for orientation R_WM. O(rim_samples) per cylinder.
template <Scalar S>
std::vector<SampleBall<S>> stand_in_balls(const ObjectModelTpl<S>& m, const Mat3<S>& R_WM, int rim_samples) {
  const Vec3<S> down_M = -R_WM.row(2).transpose();  // world -z in the model frame
  const std::vector<S> zc = primitive_centres_z(m);
  const int n_rim = std::max(3, rim_samples);
  std::vector<Vec2<S>> circle(static_cast<std::size_t>(n_rim));  // the unit rim polygon
  for (int k = 0; k < n_rim; ++k) {
    const S phi = S(2) * std::numbers::pi_v<S> * S(k) / S(n_rim);
    circle[static_cast<std::size_t>(k)] = {std::cos(phi), std::sin(phi)};
  }
  std::vector<SampleBall<S>> out;
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const Vec3<S> c(S(0), S(0), zc[i]);
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, SphereTpl<S>>) {
            out.push_back({c, s.radius});
          } else if constexpr (std::is_same_v<T, CylinderTpl<S>>) {
            const Vec2<S> radial = down_M.template head<2>();
            for (S side : {S(-1), S(1)}) {
              const Vec3<S> rim = c + Vec3<S>(S(0), S(0), side * s.half_length);
              for (const Vec2<S>& u : circle) out.push_back({rim + s.radius * Vec3<S>(u.x(), u.y(), S(0)), S(0)});
              if (radial.norm() > S(1e-6))  // not upright: the rim's lowest point
                out.push_back({rim + (s.radius / radial.norm()) * Vec3<S>(radial.x(), radial.y(), S(0)), S(0)});
            }
          } else {
            const Vec3<S> h = s.half_extents;
            for (int k = 0; k < 8; ++k)
              out.push_back(
                  {c + Vec3<S>((k & 1) ? h.x() : -h.x(), (k & 2) ? h.y() : -h.y(), (k & 4) ? h.z() : -h.z()), S(0)});
          }
        },
        m.primitives[i]);
  }
  return out;
}

/// Smallest angle in (0, pi) at which B cos(t) + C sin(t) reaches D, coming down from B > D at
/// t = 0; infinity if it never does.
template <Scalar S>
S first_descent_to(S B, S C, S D) {
  const S amp = std::hypot(B, C);
  if (amp <= S(0) || std::abs(D) > amp) return std::numeric_limits<S>::infinity();
  const S two_pi = S(2) * std::numbers::pi_v<S>;
  const S phi = std::atan2(C, B);
  const S alpha = std::acos(std::clamp(D / amp, S(-1), S(1)));
  S best = std::numeric_limits<S>::infinity();
  for (S t : {phi - alpha, phi + alpha}) {
    t = std::fmod(t, two_pi);
    if (t < S(0)) t += two_pi;
    if (t > S(0) && t < std::numbers::pi_v<S>) best = std::min(best, t);
  }
  return best;
}

/// rest_on_table's height tolerance for a ball to count as touching (a fraction of the object's
/// size plus twice the largest rim polygon's sag) and its balance tolerance.
template <Scalar S>
std::pair<S, S> rest_tolerances(const ObjectModelTpl<S>& m, const RestRequestTpl<S>& req) {
  const S size = std::max(bounding_box(m, RigidTransform<S>{}).sizes().maxCoeff(), std::numeric_limits<S>::min());
  S rim_sag = S(0);  // largest gap between a rim circle and its polygon
  for (const auto& p : m.primitives)
    if (const auto* c = std::get_if<CylinderTpl<S>>(&p))
      rim_sag =
          std::max(rim_sag, c->radius * (S(1) - std::cos(std::numbers::pi_v<S> / S(std::max(3, req.rim_samples)))));
  return {req.support_tolerance * size + S(2) * rim_sag, req.balance_tolerance * size};
}

/// The stand-in balls at a pose: world centres and heights above the table.
template <Scalar S>
struct BallsAt {
  std::vector<Vec3<S>> c_W;
  std::vector<S> h;
};

/// Lowers X_WM until its lowest ball touches z = 0, and returns the balls there.
template <Scalar S>
BallsAt<S> lower_onto_table(const std::vector<SampleBall<S>>& balls, RigidTransform<S>& X_WM) {
  BallsAt<S> at{std::vector<Vec3<S>>(balls.size()), std::vector<S>(balls.size())};
  S h_min = std::numeric_limits<S>::infinity();
  for (std::size_t i = 0; i < balls.size(); ++i) {
    at.c_W[i] = X_WM * balls[i].centre;
    h_min = std::min(h_min, at.c_W[i].z() - balls[i].radius);
  }
  X_WM.p.z() -= h_min;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    at.c_W[i].z() -= h_min;
    at.h[i] = at.c_W[i].z() - balls[i].radius;
  }
  return at;
}

/// One tip (see the top of this header): about the support edge (balls i, j; a vertex when
/// i == j) nearest the centre of mass, signed so that it goes down, by the angle at which the
/// next ball reaches the table. False when no ball would (impossible for a solid object).
template <Scalar S>
bool tip_once(const std::vector<SampleBall<S>>& balls, const BallsAt<S>& at, std::size_t i, std::size_t j,
              const PolygonNearest<S>& near, const Vec3<S>& com_W, S z_tol, RigidTransform<S>& X_WM) {
  const Vec3<S> o = at.c_W[i];
  Vec3<S> axis;
  if (i != j) {
    axis = (at.c_W[j] - at.c_W[i]).normalized();
  } else {
    const Vec2<S> d = (com_W.template head<2>() - near.point).normalized();
    axis = Vec3<S>(-d.y(), d.x(), S(0));  // z cross d
  }
  if (axis.cross(com_W - o).z() > S(0)) axis = -axis;
  // Ball k's height after turning by t about (o, axis): its centre is o + v_par + v_perp cos t +
  // (axis x v) sin t with v = c_k - o; it reaches the table when that height equals its radius.
  S angle = std::numeric_limits<S>::infinity();
  for (std::size_t k = 0; k < balls.size(); ++k) {
    if (at.h[k] <= z_tol) continue;  // touching already: on the axis, or rising
    const Vec3<S> v = at.c_W[k] - o;
    const Vec3<S> v_par = v.dot(axis) * axis;
    angle = std::min(angle, first_descent_to((v - v_par).z(), axis.cross(v).z(), balls[k].radius - o.z() - v_par.z()));
  }
  if (!(angle < std::numbers::pi_v<S>)) return false;
  const Mat3<S> R_turn = Eigen::AngleAxis<S>(angle, axis).toRotationMatrix();
  X_WM.R = Eigen::Quaternion<S>(R_turn * X_WM.R).normalized().toRotationMatrix();
  X_WM.p = R_turn * (X_WM.p - o) + o;
  return true;
}

}  // namespace detail

/// How the model, put down on the table at m.placement (table_pose: lowest point on z = 0, centre
/// of mass over placement.position_xy), settles under gravity if it would tip: a geometric,
/// quasi-static approximation of the physics (see the top of this header); the simulator can
/// refine it.
///
/// @tparam S   scalar
/// @param m    the object; its placement is the starting pose
/// @param req  rim sampling, tolerances, step cap
/// @return     the resting placement and pose, whether and how often it tipped, the final support
///             polygon and the centre of mass's margin in it
///
/// Complexity O(steps * N) for N = 2 rim_samples per cylinder + 8 per box + 1 per sphere, plus
/// O(k log k) per step for the k balls in contact. Thesis 5.6.2 ("allowed to tip over due to gravity").
template <Scalar S>
RestResultTpl<S> rest_on_table(const ObjectModelTpl<S>& m, const RestRequestTpl<S>& req = {}) {
  using detail::Vec2;
  RestResultTpl<S> res;
  res.placement = m.placement;
  if (m.primitives.empty()) {
    res.X_WM.R = rotation_from_rpy(m.placement.rpy);
    res.X_WM.p = Vec3<S>(m.placement.position_xy.x(), m.placement.position_xy.y(), S(0));
    return res;
  }
  const RigidTransform<S> X_start = table_pose(m);
  const Vec3<S> com_M = mass_properties(m).com;
  const auto [z_tol, balance_tol] = detail::rest_tolerances(m, req);
  const std::vector<detail::SampleBall<S>> balls = detail::stand_in_balls(m, X_start.R, req.rim_samples);

  RigidTransform<S> X_WM = X_start;
  Vec3<S> com_W;
  for (;;) {
    const detail::BallsAt<S> at = detail::lower_onto_table(balls, X_WM);
    com_W = X_WM * com_M;
    std::vector<std::size_t> support;
    std::vector<Vec2<S>> contact;
    for (std::size_t i = 0; i < balls.size(); ++i)
      if (at.h[i] <= z_tol) {
        support.push_back(i);
        contact.push_back(at.c_W[i].template head<2>());
      }
    const std::vector<std::size_t> hull = detail::convex_hull_2d(contact);
    res.support_polygon.clear();
    for (std::size_t k : hull) res.support_polygon.push_back(contact[k]);
    const detail::PolygonNearest<S> near =
        detail::nearest_on_polygon(res.support_polygon, Vec2<S>(com_W.template head<2>()));
    res.support_margin = near.signed_distance;
    if (near.signed_distance >= -balance_tol) break;  // stable
    if (res.steps >= req.max_steps ||
        !detail::tip_once(balls, at, support[hull[near.a]], support[hull[near.b]], near, com_W, z_tol, X_WM)) {
      res.converged = false;
      break;
    }
    res.tipped = true;
    ++res.steps;
  }

  if (res.tipped) {
    res.placement.rpy = rpy_from_rotation(X_WM.R);
    res.placement.position_xy = com_W.template head<2>();
  }
  ObjectModelTpl<S> rested;  // table_pose needs only the primitives, density and placement
  rested.primitives = m.primitives;
  rested.density = m.density;
  rested.placement = res.placement;
  res.X_WM = table_pose(rested);
  return res;
}

}  // namespace wbgrasp
