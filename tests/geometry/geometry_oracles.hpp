// Brute-force oracles and seeded random shapes for the geometry kernel tests.
//
// The oracles are deliberately naive and independent of the code under test: implicit functions
// whose zero set is the surface, dense surface samples, ray marching and support functions.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <vector>

#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/shapes.hpp"

namespace wbgrasp::test {

/// Seeded random numbers for shapes and poses.
struct Rng {
  std::mt19937_64 gen;
  explicit Rng(std::uint64_t seed) : gen(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen); }
  double log_uniform(double lo, double hi) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(gen); }
  Vec3<double> unit() {
    std::normal_distribution<double> n;
    Vec3<double> v;
    do v = Vec3<double>(n(gen), n(gen), n(gen));
    while (v.norm() < 1e-6);
    return v.normalized();
  }
  Vec3<double> in_box(const Vec3<double>& e) {
    return {uniform(-e.x(), e.x()), uniform(-e.y(), e.y()), uniform(-e.z(), e.z())};
  }
  Mat3<double> rotation() {
    std::normal_distribution<double> n;
    Eigen::Quaterniond q(n(gen), n(gen), n(gen), n(gen));
    return q.normalized().toRotationMatrix();
  }
  RigidTransform<double> pose(double spread) { return {rotation(), in_box(Vec3<double>::Constant(spread))}; }
};

template <Scalar S>
RigidTransform<S> cast_pose(const RigidTransform<double>& X) {
  return {X.R.cast<S>(), X.p.cast<S>()};
}

// ---- random shapes (sizes in metres, log-uniform so that thin and fat shapes both occur) -------

template <class Shape>
struct random_shape;
template <Scalar S>
struct random_shape<SphereTpl<S>> {
  static SphereTpl<S> make(Rng& r, double lo, double hi) { return {S(r.log_uniform(lo, hi))}; }
};
template <Scalar S>
struct random_shape<BoxTpl<S>> {
  static BoxTpl<S> make(Rng& r, double lo, double hi) {
    return {Vec3<double>(r.log_uniform(lo, hi), r.log_uniform(lo, hi), r.log_uniform(lo, hi)).cast<S>()};
  }
};
template <Scalar S>
struct random_shape<CylinderTpl<S>> {
  static CylinderTpl<S> make(Rng& r, double lo, double hi) {
    return {S(r.log_uniform(lo, hi)), S(r.log_uniform(lo, hi))};
  }
};
template <Scalar S>
struct random_shape<CapsuleTpl<S>> {
  static CapsuleTpl<S> make(Rng& r, double lo, double hi) {
    return {S(r.log_uniform(lo, hi)), S(r.log_uniform(lo, hi))};
  }
};

// ---- implicit functions: < 0 inside, 0 exactly on the surface, > 0 outside (not distances) ----

template <Scalar S>
double implicit(const SphereTpl<S>& s, const Vec3<double>& p) {
  return p.norm() - double(s.radius);
}
template <Scalar S>
double implicit(const BoxTpl<S>& b, const Vec3<double>& p) {
  return (p.cwiseAbs() - b.half_extents.template cast<double>()).maxCoeff();
}
template <Scalar S>
double implicit(const CylinderTpl<S>& c, const Vec3<double>& p) {
  return std::max(std::hypot(p.x(), p.y()) - double(c.radius), std::abs(p.z()) - double(c.half_length));
}
template <Scalar S>
double implicit(const CapsuleTpl<S>& c, const Vec3<double>& p) {
  const double z = std::clamp(p.z(), -double(c.half_length), double(c.half_length));
  return (p - Vec3<double>(0, 0, z)).norm() - double(c.radius);
}
template <Scalar S>
double implicit(const PrimitiveTpl<S>& p, const Vec3<double>& q) {
  return std::visit([&](const auto& s) { return implicit(s, q); }, p);
}

template <class Shape>
double shape_size(const Shape& s) {
  return local_half_extents(s).template cast<double>().maxCoeff();
}

// ---- dense surface samples, shape frame; `spacing` bounds the gap between neighbours --------

namespace detail {
inline void fibonacci_cap(std::vector<Vec3<double>>& out, const Vec3<double>& c, double r, double spacing,
                          double z_min_unit) {
  // points of the sphere |x - c| = r with (x - c).z / r >= z_min_unit
  const double area = 2 * std::numbers::pi * r * r * (1 - z_min_unit);
  const int n = std::max(8, static_cast<int>(std::ceil(1.5 * area / (spacing * spacing))));
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - (1 - z_min_unit) * (i + 0.5) / n;
    const double rho = std::sqrt(std::max(0.0, 1 - z * z));
    out.push_back(c + r * Vec3<double>(rho * std::cos(golden * i), rho * std::sin(golden * i), z));
  }
}
inline int steps(double len, double spacing) { return std::max(1, static_cast<int>(std::ceil(len / spacing))); }
}  // namespace detail

template <Scalar S>
std::vector<Vec3<double>> surface_samples(const SphereTpl<S>& s, double spacing) {
  std::vector<Vec3<double>> out;
  detail::fibonacci_cap(out, Vec3<double>::Zero(), s.radius, spacing, -1.0);
  return out;
}
template <Scalar S>
std::vector<Vec3<double>> surface_samples(const BoxTpl<S>& b, double spacing) {
  std::vector<Vec3<double>> out;
  const Vec3<double> h = b.half_extents.template cast<double>();
  for (int a = 0; a < 3; ++a) {
    const int i1 = (a + 1) % 3, i2 = (a + 2) % 3;
    const int n1 = detail::steps(2 * h[i1], spacing), n2 = detail::steps(2 * h[i2], spacing);
    for (double side : {-1.0, 1.0})
      for (int u = 0; u <= n1; ++u)
        for (int v = 0; v <= n2; ++v) {
          Vec3<double> p;
          p[a] = side * h[a];
          p[i1] = -h[i1] + 2 * h[i1] * u / n1;
          p[i2] = -h[i2] + 2 * h[i2] * v / n2;
          out.push_back(p);
        }
  }
  return out;
}
template <Scalar S>
std::vector<Vec3<double>> surface_samples(const CylinderTpl<S>& c, double spacing) {
  std::vector<Vec3<double>> out;
  const double r = c.radius, h = c.half_length;
  const int nt = detail::steps(2 * std::numbers::pi * r, spacing), nz = detail::steps(2 * h, spacing);
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k <= nz; ++k) {
      const double t = 2 * std::numbers::pi * i / nt;
      out.emplace_back(r * std::cos(t), r * std::sin(t), -h + 2 * h * k / nz);
    }
  const int nr = detail::steps(r, spacing);
  for (double side : {-1.0, 1.0}) {
    out.emplace_back(0, 0, side * h);
    for (int j = 1; j <= nr; ++j) {
      const double rho = r * j / nr;
      const int n = detail::steps(2 * std::numbers::pi * rho, spacing);
      for (int i = 0; i < n; ++i) {
        const double t = 2 * std::numbers::pi * (i + 0.5 * j) / n;
        out.emplace_back(rho * std::cos(t), rho * std::sin(t), side * h);
      }
    }
  }
  return out;
}
template <Scalar S>
std::vector<Vec3<double>> surface_samples(const CapsuleTpl<S>& c, double spacing) {
  std::vector<Vec3<double>> out;
  const double r = c.radius, h = c.half_length;
  const int nt = detail::steps(2 * std::numbers::pi * r, spacing), nz = detail::steps(2 * h, spacing);
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k <= nz; ++k) {
      const double t = 2 * std::numbers::pi * i / nt;
      out.emplace_back(r * std::cos(t), r * std::sin(t), -h + 2 * h * k / nz);
    }
  std::vector<Vec3<double>> cap;
  detail::fibonacci_cap(cap, Vec3<double>::Zero(), r, spacing, 0.0);
  for (const Vec3<double>& p : cap) {
    out.push_back(p + Vec3<double>(0, 0, h));
    out.emplace_back(p.x(), p.y(), -p.z() - h);
  }
  return out;
}

/// Surface samples of an object's union, model frame: samples of every primitive that are not
/// strictly inside another primitive (by more than `tol`).
template <Scalar S>
std::vector<Vec3<double>> union_surface_samples(const ObjectModelTpl<S>& m, double spacing, double tol) {
  std::vector<Vec3<double>> out;
  const auto z = primitive_centres_z(m);
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const Vec3<double> c(0, 0, double(z[i]));
    const auto pts = std::visit([&](const auto& s) { return surface_samples(s, spacing); }, m.primitives[i]);
    for (const Vec3<double>& p : pts) {
      bool covered = false;
      for (std::size_t j = 0; j < m.primitives.size() && !covered; ++j)
        covered = j != i && implicit(m.primitives[j], Vec3<double>(p + c - Vec3<double>(0, 0, double(z[j])))) < -tol;
      if (!covered) out.push_back(p + c);
    }
  }
  return out;
}

/// Implicit function of an object's union, model frame (min over primitives).
template <Scalar S>
double implicit(const ObjectModelTpl<S>& m, const Vec3<double>& p_M) {
  const auto z = primitive_centres_z(m);
  double v = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m.primitives.size(); ++i)
    v = std::min(v, implicit(m.primitives[i], Vec3<double>(p_M - Vec3<double>(0, 0, double(z[i])))));
  return v;
}

/// Support function h(n) = max over the posed shape of n . x (world), by the shape's own support mapping.
template <class Shape>
double support_value(const Shape& s, const RigidTransform<double>& X_WS, const Vec3<double>& n_W) {
  using S = shape_scalar_t<Shape>;
  const Vec3<S> d = (X_WS.R.transpose() * n_W).cast<S>();
  return n_W.dot(X_WS * support_point(s, d).template cast<double>());
}

/// Directions spread evenly over the unit sphere (Fibonacci).
inline std::vector<Vec3<double>> sphere_directions(int n) {
  std::vector<Vec3<double>> out;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
  for (int i = 0; i < n; ++i) {
    const double z = 1 - 2 * (i + 0.5) / n, rho = std::sqrt(1 - z * z);
    out.emplace_back(rho * std::cos(golden * i), rho * std::sin(golden * i), z);
  }
  return out;
}

/// The Minkowski-difference oracle of the signed distance: sd = max over unit n of
/// -(h_A(n) + h_B(-n)) (the separating-axis gap when apart, minus the least depth when
/// overlapping). Brute force over `n_dirs` directions spread over the sphere plus the classic
/// separating-axis candidates (the shapes' local axes and their cross products, both signs),
/// then a local random search around the best. Every direction tried gives a lower bound on sd.
template <class A, class B>
double minkowski_oracle(const A& a, const RigidTransform<double>& X_WA, const B& b, const RigidTransform<double>& X_WB,
                        int n_dirs, Vec3<double>* best_n = nullptr) {
  const auto f = [&](const Vec3<double>& n) { return -(support_value(a, X_WA, n) + support_value(b, X_WB, -n)); };
  std::vector<Vec3<double>> dirs = sphere_directions(n_dirs);
  for (int i = 0; i < 3; ++i) {
    dirs.push_back(X_WA.R.col(i));
    dirs.push_back(X_WB.R.col(i));
    for (int j = 0; j < 3; ++j) {
      const Vec3<double> c = X_WA.R.col(i).cross(X_WB.R.col(j));
      if (c.norm() > 1e-9) dirs.push_back(c.normalized());
    }
  }
  Vec3<double> best = Vec3<double>::UnitZ();
  double fb = -std::numeric_limits<double>::infinity();
  for (const Vec3<double>& d : dirs)
    for (const Vec3<double>& n : {d, Vec3<double>(-d)}) {
      const double v = f(n);
      if (v > fb) fb = v, best = n;
    }
  // The support functions of boxes, segments and cylinders have kinks on the great circles
  // normal to the shapes' local axes, and the optimum often lies on one: search each of those
  // circles in one dimension (dense samples, then a shrinking compass search).
  for (const Mat3<double>* R : {&X_WA.R, &X_WB.R})
    for (int i = 0; i < 3; ++i) {
      const Vec3<double> e = R->col(i), t1 = e.unitOrthogonal(), t2 = e.cross(t1);
      const auto on_circle = [&](double th) { return Vec3<double>(std::cos(th) * t1 + std::sin(th) * t2); };
      double th_best = 0, f_best = -std::numeric_limits<double>::infinity();
      for (int k = 0; k < 180; ++k) {
        const double th = 2 * std::numbers::pi * k / 180, v = f(on_circle(th));
        if (v > f_best) f_best = v, th_best = th;
      }
      for (double step = 2 * std::numbers::pi / 180; step > 1e-13;) {
        const double up = f(on_circle(th_best + step)), down = f(on_circle(th_best - step));
        if (up > f_best && up >= down)
          f_best = up, th_best += step;
        else if (down > f_best)
          f_best = down, th_best -= step;
        else
          step *= 0.5;
      }
      if (f_best > fb) fb = f_best, best = on_circle(th_best);
    }
  // Local refinement: try directions on rings around the best one, recentre on any improvement,
  // shrink the ring when none. Random ring directions (fixed seed), so that the ridges of the
  // non-smooth support functions of boxes and segments cannot stall the search.
  std::mt19937_64 gen(12345);
  std::normal_distribution<double> g;
  int stuck = 0;
  for (double angle = 4.0 / std::sqrt(double(n_dirs)); angle > 1e-12;) {
    const Vec3<double> centre = best;
    bool improved = false;
    for (int k = 0; k < 16; ++k) {
      const Vec3<double> t = Vec3<double>(g(gen), g(gen), g(gen)).cross(centre).normalized();
      const Vec3<double> n = (centre + (k < 12 ? angle : angle / 4) * t).normalized();
      const double v = f(n);
      if (v > fb) fb = v, best = n, improved = true;
    }
    if (!improved || ++stuck > 20) angle *= 0.6, stuck = 0;
  }
  if (best_n) *best_n = best;
  return fb;
}

// ---- resting on the table -------------------------------------------------------------------

/// World points where the exact object, posed by X_WM, is within tol of the table z = 0: box
/// corners, dense rim points of cylinders and their exact lowest rim points, the lowest point of
/// each sphere. Independent of the sample rest_on_table uses.
inline std::vector<Vec3<double>> contact_points(const ObjectModel& m, const RigidTransform<double>& X_WM, double tol) {
  std::vector<Vec3<double>> out;
  const auto X_MP = primitive_poses(m);
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const RigidTransform<double> X_WP = X_WM * X_MP[i];
    std::vector<Vec3<double>> pts;
    if (const auto* s = std::get_if<Sphere>(&m.primitives[i])) {
      pts.push_back(X_WP.p - Vec3<double>(0, 0, s->radius));
    } else if (const auto* c = std::get_if<Cylinder>(&m.primitives[i])) {
      for (double side : {-1.0, 1.0}) {
        for (int k = 0; k < 1024; ++k) {
          const double a = 2 * std::numbers::pi * k / 1024;
          pts.push_back(X_WP * Vec3<double>(c->radius * std::cos(a), c->radius * std::sin(a), side * c->half_length));
        }
        const Vec3<double> down = -X_WP.R.row(2).transpose();
        if (down.head<2>().norm() > 1e-9)
          pts.push_back(X_WP * (Vec3<double>(0, 0, side * c->half_length) +
                                c->radius * Vec3<double>(down.x(), down.y(), 0) / down.head<2>().norm()));
      }
    } else {
      const Vec3<double> h = std::get<Box>(m.primitives[i]).half_extents;
      for (int k = 0; k < 8; ++k)
        pts.push_back(X_WP * Vec3<double>(k & 1 ? h.x() : -h.x(), k & 2 ? h.y() : -h.y(), k & 4 ? h.z() : -h.z()));
    }
    for (const Vec3<double>& p : pts)
      if (p.z() <= tol) out.push_back(p);
  }
  return out;
}

/// Brute force: g is in the convex hull of the points' x, y (less `slack`) iff no horizontal
/// direction has every point more than `slack` behind g.
inline bool inside_support(const std::vector<Vec3<double>>& pts, const Vec3<double>& g, double slack) {
  for (int k = 0; k < 360; ++k) {
    const double a = 2 * std::numbers::pi * k / 360;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    double best = -1e9;
    for (const Vec3<double>& p : pts) best = std::max(best, (p.head<2>() - g.head<2>()).dot(u));
    if (best < -slack) return false;
  }
  return true;
}

/// Brute force: how far g lies inside the convex hull of the points' x, y (negative outside): the
/// least, over 720 horizontal directions u, of the points' farthest reach beyond g along u.
inline double support_depth(const std::vector<Vec3<double>>& pts, const Vec3<double>& g) {
  double depth = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 720; ++k) {
    const double a = 2 * std::numbers::pi * k / 720;
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    double best = -std::numeric_limits<double>::infinity();
    for (const Vec3<double>& p : pts) best = std::max(best, (p.head<2>() - g.head<2>()).dot(u));
    depth = std::min(depth, best);
  }
  return depth;
}

}  // namespace wbgrasp::test
