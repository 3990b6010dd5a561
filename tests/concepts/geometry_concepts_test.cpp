// Concept checks: archetypes, the default Eigen types, and a user-style geometry of its own.
#include <doctest/doctest.h>

#include "wbgrasp/geometry.hpp"

namespace archetype {
// The least a point type must offer: point_traits with scalar_type, get and make.
struct Point {
  Point() = delete;
  explicit Point(int) {}
};
struct Rotation {
  Rotation() = delete;
  explicit Rotation(int) {}
};
struct Transform {
  Transform() = delete;
  explicit Transform(int) {}
};
struct Shape {
  Shape() = delete;
  explicit Shape(int) {}
};
}  // namespace archetype

template <>
struct wbgrasp::point_traits<archetype::Point> {
  using scalar_type = double;
  static double get(const archetype::Point&, int) { return 0; }
  static archetype::Point make(double, double, double) { return archetype::Point(0); }
};
template <>
struct wbgrasp::rotation_traits<archetype::Rotation> {
  using scalar_type = double;
  static Mat3<double> to_matrix(const archetype::Rotation&) { return Mat3<double>::Identity(); }
  static archetype::Rotation from_matrix(const Mat3<double>&) { return archetype::Rotation(0); }
};
template <>
struct wbgrasp::transform_traits<archetype::Transform> {
  using scalar_type = double;
  using point_type = archetype::Point;
  using rotation_type = archetype::Rotation;
  static archetype::Rotation rotation(const archetype::Transform&) { return archetype::Rotation(0); }
  static archetype::Point translation(const archetype::Transform&) { return archetype::Point(0); }
  static archetype::Transform make(const archetype::Rotation&, const archetype::Point&) {
    return archetype::Transform(0);
  }
};
template <>
struct wbgrasp::shape_traits<archetype::Shape> : wbgrasp::convex_shape_traits_base<double> {
  static Vec3<double> core_support(const archetype::Shape&, const Vec3<double>&) { return Vec3<double>::Zero(); }
};

// A user's own geometry: plain structs, a quaternion of its own, float or double.
namespace user {
template <class T>
struct Vec {
  T x, y, z;
};
template <class T>
struct Quat {
  T w, x, y, z;
};
template <class T>
struct Pose {
  Quat<T> q;
  Vec<T> t;
};
// An ellipsoid as a convex shape, known only by its support mapping.
struct Ellipsoid {
  double a, b, c;
};
}  // namespace user

template <class T>
struct wbgrasp::point_traits<user::Vec<T>> {
  using scalar_type = T;
  static T get(const user::Vec<T>& p, int i) { return i == 0 ? p.x : i == 1 ? p.y : p.z; }
  static user::Vec<T> make(T x, T y, T z) { return {x, y, z}; }
};
template <class T>
struct wbgrasp::rotation_traits<user::Quat<T>> {
  using scalar_type = T;
  static Mat3<T> to_matrix(const user::Quat<T>& q) {
    return Eigen::Quaternion<T>(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  }
  static user::Quat<T> from_matrix(const Mat3<T>& m) {
    const Eigen::Quaternion<T> q(m);
    return {q.w(), q.x(), q.y(), q.z()};
  }
};
template <class T>
struct wbgrasp::transform_traits<user::Pose<T>> {
  using scalar_type = T;
  using point_type = user::Vec<T>;
  using rotation_type = user::Quat<T>;
  static user::Quat<T> rotation(const user::Pose<T>& x) { return x.q; }
  static user::Vec<T> translation(const user::Pose<T>& x) { return x.t; }
  static user::Pose<T> make(const user::Quat<T>& q, const user::Vec<T>& t) { return {q, t}; }
};
template <>
struct wbgrasp::shape_traits<user::Ellipsoid> : wbgrasp::convex_shape_traits_base<double> {
  static Vec3<double> core_support(const user::Ellipsoid& e, const Vec3<double>& d) {
    const Vec3<double> s(e.a, e.b, e.c);
    const Vec3<double> sd = s.cwiseProduct(d);
    return s.cwiseProduct(sd) / sd.norm();
  }
};

namespace bad {
struct NoMake {};     // point_traits without make
struct NoSupport {};  // shape_traits without core_support
struct IntScalar {};  // integer coordinates
}  // namespace bad
template <>
struct wbgrasp::point_traits<bad::NoMake> {
  using scalar_type = double;
  static double get(const bad::NoMake&, int) { return 0; }
};
template <>
struct wbgrasp::shape_traits<bad::NoSupport> : wbgrasp::convex_shape_traits_base<double> {};
template <>
struct wbgrasp::point_traits<bad::IntScalar> {
  using scalar_type = int;
  static int get(const bad::IntScalar&, int) { return 0; }
  static bad::IntScalar make(int, int, int) { return {}; }
};

using namespace wbgrasp;
using V3 = Vec3<double>;

// archetypes
static_assert(Point3<archetype::Point>);
static_assert(Rotation3<archetype::Rotation>);
static_assert(Transform3<archetype::Transform>);
static_assert(ConvexShape<archetype::Shape>);
// the default Eigen types, double and float
static_assert(Point3<Eigen::Vector3d> && Point3<Eigen::Vector3f>);
static_assert(Rotation3<Eigen::Matrix3d> && Rotation3<Eigen::Quaterniond> && Rotation3<Eigen::Quaternionf>);
static_assert(Transform3<Eigen::Isometry3d> && Transform3<Eigen::Isometry3f>);
static_assert(Transform3<RigidTransform<double>> && Transform3<RigidTransform<float>>);
static_assert(ConvexShape<Sphere> && ConvexShape<Box> && ConvexShape<Cylinder> && ConvexShape<Capsule>);
static_assert(ConvexShape<SphereTpl<float>> && ConvexShape<BoxTpl<float>>);
// a user's geometry
static_assert(Point3<user::Vec<double>> && Point3<user::Vec<float>>);
static_assert(Rotation3<user::Quat<double>>);
static_assert(Transform3<user::Pose<double>> && Transform3<user::Pose<float>>);
static_assert(ConvexShape<user::Ellipsoid>);
// what must not pass
static_assert(!Point3<int> && !Point3<Eigen::Vector2d> && !Point3<bad::NoMake> && !Point3<bad::IntScalar>);
static_assert(!Rotation3<Eigen::Vector3d> && !Transform3<Eigen::Matrix3d>);
static_assert(!ConvexShape<bad::NoSupport> && !ConvexShape<Eigen::Vector3d>);

// The algorithms instantiate on the archetypes (compile-time check; nothing to run).
[[maybe_unused]] static void instantiate_on_archetypes() {
  const archetype::Transform X(0);
  const RigidTransform<double> core = to_rigid(X);
  [[maybe_unused]] const archetype::Transform back = from_rigid<archetype::Transform>(core);
  [[maybe_unused]] const archetype::Point p = from_eigen<archetype::Point>(to_eigen(archetype::Point(0)));
  [[maybe_unused]] const Vec3<double> s = support_point(archetype::Shape(0), Vec3<double>::UnitX());
}

TEST_CASE_TEMPLATE("to_rigid: a user's pose type round-trips through the core", T, float, double) {
  const Eigen::Quaternion<T> q = Eigen::Quaternion<T>(Eigen::AngleAxis<T>(T(0.7), Vec3<T>(1, 2, 3).normalized()));
  const user::Pose<T> X{{q.w(), q.x(), q.y(), q.z()}, {T(0.1), T(-0.2), T(0.3)}};
  const RigidTransform<T> core = to_rigid(X);
  CHECK((core.R - q.toRotationMatrix()).norm() < T(1e-5));
  const user::Vec<T> p = from_eigen<user::Vec<T>>(core * Vec3<T>::UnitX());
  const Vec3<T> expect = q * Vec3<T>::UnitX() + Vec3<T>(T(0.1), T(-0.2), T(0.3));
  CHECK(p.x == doctest::Approx(expect.x()).epsilon(1e-5));
  CHECK(p.y == doctest::Approx(expect.y()).epsilon(1e-5));
  CHECK(p.z == doctest::Approx(expect.z()).epsilon(1e-5));
  const user::Pose<T> back = from_rigid<user::Pose<T>>(core);
  CHECK(std::abs(std::abs(back.q.w) - std::abs(q.w())) < T(1e-5));
}

TEST_CASE("support_point: a user's ellipsoid is supported like any convex shape") {
  const user::Ellipsoid e{0.3, 0.2, 0.1};
  CHECK(support_point(e, Vec3<double>::UnitX()).isApprox(Vec3<double>(0.3, 0, 0)));
  CHECK(support_point(e, -Vec3<double>::UnitZ()).isApprox(Vec3<double>(0, 0, -0.1)));
  // sphere: a point core with the radius as margin
  CHECK(support_point(Sphere{0.5}, Vec3<double>(0, 3, 4)).isApprox(Vec3<double>(0, 0.3, 0.4)));
  // capsule: a segment core
  CHECK(support_point(Capsule{0.1, 0.2}, Vec3<double>(0, 0, -2)).isApprox(Vec3<double>(0, 0, -0.3)));
}

namespace {
template <class T>
user::Pose<T> user_pose(T angle, const Vec3<T>& axis, const Vec3<T>& t) {
  const Eigen::Quaternion<T> q(Eigen::AngleAxis<T>(angle, axis.normalized()));
  return {{q.w(), q.x(), q.y(), q.z()}, {t.x(), t.y(), t.z()}};
}
}  // namespace

TEST_CASE("distance: a user's ellipsoid and pose type against the core's box, same answer as Eigen poses") {
  const user::Ellipsoid e{0.05, 0.03, 0.02};
  const Box b{V3(0.1, 0.1, 0.1)};
  const auto X_WE = user_pose(0.3, Vec3<double>(1, 1, 0), Vec3<double>(0.3, 0, 0));
  const auto X_WB = user_pose(0.0, Vec3<double>(0, 0, 1), Vec3<double>(0, 0, 0));
  const DistanceResult<double> r = distance(e, X_WE, b, X_WB);
  const DistanceResult<double> ref = distance(e, to_rigid(X_WE), b, to_rigid(X_WB));
  CHECK(r.converged);
  CHECK(r.signed_distance == doctest::Approx(ref.signed_distance));
  // the ellipsoid's nearest point to the box face x = 0.1 is its support point along -x
  const Vec3<double> s = to_rigid(X_WE) * support_point(e, to_rigid(X_WE).R.transpose() * -Vec3<double>::UnitX());
  CHECK(r.signed_distance == doctest::Approx(s.x() - 0.1).epsilon(1e-6));
  CHECK(r.normal.isApprox(-Vec3<double>::UnitX(), 1e-6));
}

TEST_CASE_TEMPLATE("nearest_point: a user's pose type, float and double", T, float, double) {
  const CylinderTpl<T> c{T(0.05), T(0.1)};
  const auto X_WC = user_pose(T(1.5707963), Vec3<T>(0, 1, 0), Vec3<T>(T(0.2), T(0.3), T(0.05)));
  // lying along world x: the point 0.1 m above the axis is 0.05 m from the surface
  const NearestPoint<T> n = nearest_point(c, X_WC, Vec3<T>(T(0.2), T(0.3), T(0.15)));
  CHECK(n.signed_distance == doctest::Approx(0.05).epsilon(1e-4));
  CHECK(n.point.z() == doctest::Approx(0.1).epsilon(1e-4));
}
