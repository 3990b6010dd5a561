#include "wbgrasp/geometry/nearest_point.hpp"

#include <doctest/doctest.h>

#include <limits>

#include "geometry_oracles.hpp"

namespace geometry_nearest_point_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::Rng;

namespace {

template <Scalar S>
double tolerance_of() {
  return std::is_same_v<S, float> ? 2e-5 : 1e-12;  // relative to the shape's size
}

/// Checks nearest_point(shape, p) against the brute-force oracles for points around the shape:
/// the sign agrees with the implicit function, the point lies on the surface, p = point + sd n,
/// the normal is outward, and no dense surface sample is nearer than |sd| (while the nearest
/// sample is within the sampling gap).
template <class Shape>
void check_against_oracle(const Shape& shape, Rng& rng, int n_queries, bool dense) {
  using S = shape_scalar_t<Shape>;
  const double size = test::shape_size(shape);
  const double tol = tolerance_of<S>() * size * 4;
  const double spacing = size / 25;
  const std::vector<Vec3<double>> samples = dense ? test::surface_samples(shape, spacing) : std::vector<Vec3<double>>{};
  const Vec3<double> e = local_half_extents(shape).template cast<double>();
  int inside = 0;
  for (int q = 0; q < n_queries; ++q) {
    const Vec3<double> p = rng.in_box(1.6 * e);
    const NearestPoint<S> r = nearest_point(shape, Vec3<S>(p.cast<S>()));
    const Vec3<double> x = r.point.template cast<double>(), n = r.normal.template cast<double>();
    const double sd = r.signed_distance;
    const double phi = test::implicit(shape, p);
    if (std::abs(phi) > tol) CHECK((sd < 0) == (phi < 0));
    inside += phi < 0;
    CHECK(std::abs(test::implicit(shape, x)) <= tol);
    CHECK((x + sd * n - p).norm() <= tol);
    CHECK(std::abs(n.norm() - 1) <= tol / size);
    // Outward: a small step along the normal leaves the shape, a step against it enters.
    CHECK(test::implicit(shape, Vec3<double>(x + 1e-3 * size * n)) > 0);
    CHECK(test::implicit(shape, Vec3<double>(x - 1e-3 * size * n)) < 0);
    if (dense) {
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3<double>& s : samples) nearest = std::min(nearest, (s - p).norm());
      CHECK(std::abs(sd) <= nearest + tol);
      CHECK(std::abs(sd) >= nearest - spacing);
    }
  }
  CHECK(inside > 0);
  CHECK(inside < n_queries);
}

template <class Shape>
void check_random_shapes(std::uint64_t seed, int n_shapes, int n_queries, int n_dense) {
  Rng rng(seed);
  for (int i = 0; i < n_shapes; ++i)
    check_against_oracle(test::random_shape<Shape>::make(rng, 0.01, 0.4), rng, i < n_dense ? n_queries : 4 * n_queries,
                         i < n_dense);
}

}  // namespace

TEST_CASE_TEMPLATE("nearest_point: sphere, random points agree with dense surface sampling", S, float, double) {
  check_random_shapes<SphereTpl<S>>(11, 8, 40, 3);
}
TEST_CASE_TEMPLATE("nearest_point: box, random points agree with dense surface sampling", S, float, double) {
  check_random_shapes<BoxTpl<S>>(12, 8, 40, 3);
}
TEST_CASE_TEMPLATE("nearest_point: cylinder, random points agree with dense surface sampling", S, float, double) {
  check_random_shapes<CylinderTpl<S>>(13, 8, 40, 3);
}
TEST_CASE_TEMPLATE("nearest_point: capsule, random points agree with dense surface sampling", S, float, double) {
  check_random_shapes<CapsuleTpl<S>>(14, 8, 40, 3);
}

TEST_CASE("nearest_point: degenerate query points pick a documented answer") {
  SUBCASE("sphere centre gives the +z pole at depth r") {
    const auto r = nearest_point(Sphere{0.1}, Vec3<double>::Zero());
    CHECK(r.signed_distance == doctest::Approx(-0.1));
    CHECK(r.point.isApprox(Vec3<double>(0, 0, 0.1)));
  }
  SUBCASE("box centre of a cube goes out through +x") {
    const auto r = nearest_point(Box{Vec3<double>(0.1, 0.1, 0.1)}, Vec3<double>::Zero());
    CHECK(r.signed_distance == doctest::Approx(-0.1));
    CHECK(r.normal.isApprox(Vec3<double>::UnitX()));
  }
  SUBCASE("a point on a box face has distance 0 and the face normal") {
    const auto r = nearest_point(Box{Vec3<double>(0.1, 0.2, 0.3)}, Vec3<double>(0.05, -0.2, 0.1));
    CHECK(r.signed_distance == doctest::Approx(0));
    CHECK(r.normal.isApprox(-Vec3<double>::UnitY()));
  }
  SUBCASE("cylinder axis point goes out through the side when the side is nearer") {
    const auto r = nearest_point(Cylinder{0.05, 0.2}, Vec3<double>(0, 0, 0.01));
    CHECK(r.signed_distance == doctest::Approx(-0.05));
    CHECK(r.normal.isApprox(Vec3<double>::UnitX()));
  }
  SUBCASE("cylinder rim, outside diagonally") {
    const auto r = nearest_point(Cylinder{0.05, 0.2}, Vec3<double>(0.08, 0, 0.24));
    CHECK(r.signed_distance == doctest::Approx(0.05));
    CHECK(r.point.isApprox(Vec3<double>(0.05, 0, 0.2)));
  }
  SUBCASE("capsule axis point goes out along +x") {
    const auto r = nearest_point(Capsule{0.03, 0.1}, Vec3<double>(0, 0, 0.05));
    CHECK(r.signed_distance == doctest::Approx(-0.03));
    CHECK(r.point.isApprox(Vec3<double>(0.03, 0, 0.05)));
  }
}

TEST_CASE("nearest_point: posed shape answers in the world, also through an Eigen isometry") {
  Rng rng(21);
  const Box box{Vec3<double>(0.1, 0.05, 0.2)};
  for (int i = 0; i < 20; ++i) {
    const RigidTransform<double> X_WS = rng.pose(0.5);
    const Vec3<double> p_W = X_WS.p + rng.in_box(Vec3<double>::Constant(0.3));
    const auto r = nearest_point(box, X_WS, p_W);
    const auto local = nearest_point(box, Vec3<double>(X_WS.inverse() * p_W));
    CHECK(r.signed_distance == doctest::Approx(local.signed_distance));
    CHECK((r.point - X_WS * local.point).norm() < 1e-12);
    CHECK((p_W - r.point - r.signed_distance * r.normal).norm() < 1e-12);
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = X_WS.R;
    iso.translation() = X_WS.p;
    CHECK(nearest_point(box, iso, p_W).signed_distance == doctest::Approx(r.signed_distance));
  }
}

namespace {

ObjectModel random_object(Rng& rng) {
  ObjectModel m;
  const int n = rng.integer(1, 3);
  for (int i = 0; i < n; ++i) {
    switch (rng.integer(0, 2)) {
      case 0:
        m.primitives.push_back(Sphere{rng.log_uniform(0.02, 0.1)});
        break;
      case 1:
        m.primitives.push_back(Cylinder{rng.log_uniform(0.02, 0.1), rng.log_uniform(0.02, 0.1)});
        break;
      default:
        m.primitives.push_back(
            Box{Vec3<double>(rng.log_uniform(0.02, 0.1), rng.log_uniform(0.02, 0.1), rng.log_uniform(0.02, 0.1))});
    }
  }
  return m;
}

}  // namespace

TEST_CASE("nearest_point: object, exact outside and bounded inside against the union's dense surface") {
  Rng rng(31);
  int inside_total = 0, inside_exact = 0;
  for (int k = 0; k < 10; ++k) {
    const ObjectModel m = random_object(rng);
    const RigidTransform<double> X_WM = rng.pose(0.3);
    const AlignedBox3<double> box = bounding_box(m, RigidTransform<double>::identity());
    const double size = box.sizes().maxCoeff(), spacing = size / 40, tol = 1e-9 * size;
    const std::vector<Vec3<double>> samples = test::union_surface_samples(m, spacing, 1e-9);
    const auto X_MP = primitive_poses(m);
    for (int q = 0; q < 60; ++q) {
      const Vec3<double> p_M = box.center() + rng.in_box(0.7 * box.sizes());
      const NearestPoint<double> r = nearest_point(m, X_WM, Vec3<double>(X_WM * p_M));
      const Vec3<double> x_M = X_WM.inverse() * r.point, n_M = X_WM.R.transpose() * r.normal;
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3<double>& s : samples) nearest = std::min(nearest, (s - p_M).norm());
      const double phi = test::implicit(m, p_M);
      CHECK((X_WM * p_M - r.point - r.signed_distance * r.normal).norm() <= tol);
      CHECK(std::abs(test::implicit(m, x_M)) <= tol);  // on the union's boundary
      CHECK(test::implicit(m, Vec3<double>(x_M + 1e-4 * n_M)) > 0);
      if (phi > tol) {
        CHECK(r.signed_distance > 0);
        CHECK(r.exact);
        CHECK(r.signed_distance <= nearest + tol);
        CHECK(r.signed_distance >= nearest - spacing);
      } else if (phi < -tol) {
        ++inside_total;
        CHECK(r.signed_distance < 0);
        // Never deeper than a true boundary point, never shallower than the deepest primitive.
        CHECK(-r.signed_distance >= nearest - spacing);
        double deepest = 0;
        for (std::size_t i = 0; i < m.primitives.size(); ++i)
          deepest = std::max(deepest, -nearest_point(m.primitives[i], X_MP[i], p_M).signed_distance);
        CHECK(-r.signed_distance >= deepest - tol);
        inside_exact += -r.signed_distance <= nearest + tol;
      }
    }
  }
  CHECK(inside_total > 50);
  // The approximation only errs below the contact discs: most interior points are exact.
  CHECK(inside_exact >= 0.8 * inside_total);
  MESSAGE("object interior points matching the oracle: " << inside_exact << " of " << inside_total);
}

TEST_CASE("nearest_point: object of two stacked equal boxes treats the shared face as interior") {
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.1, 0.1, 0.05)}, Box{Vec3<double>(0.1, 0.1, 0.05)}};
  // Just below the shared face z = 0.05, in the middle: nearest boundary is a side face 0.1 away
  // in the union (the shared face is interior), not the shared face 0.001 away.
  const auto r = nearest_point(m, RigidTransform<double>::identity(), Vec3<double>(0, 0.02, 0.049));
  CHECK(r.signed_distance == doctest::Approx(-0.08));
  CHECK(r.normal.isApprox(Vec3<double>::UnitY()));
}

}  // namespace geometry_nearest_point_test
