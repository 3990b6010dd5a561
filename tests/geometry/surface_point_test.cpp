#include "wbgrasp/geometry/surface_point.hpp"

#include <doctest/doctest.h>

#include "geometry_oracles.hpp"

namespace geometry_surface_point_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::Rng;

namespace {

/// Ray marching oracle: walk out from the centre along the unit direction u in small steps
/// until the implicit function turns positive, then bisect the last step.
template <class Inside>
double march(const Inside& implicit, const Vec3<double>& u, double size) {
  const double step = size / 200;
  double t = 0;
  while (implicit(Vec3<double>((t + step) * u)) <= 0) t += step;
  double lo = t, hi = t + step;
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (implicit(Vec3<double>(mid * u)) <= 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

template <class Shape>
void check_shape(const Shape& shape, Rng& rng, int n_dirs) {
  const double size = test::shape_size(shape);
  const auto phi = [&](const Vec3<double>& p) { return test::implicit(shape, p); };
  std::vector<Vec3<double>> dirs;
  for (int i = 0; i < n_dirs; ++i) dirs.push_back(rng.unit());
  // Degenerate directions: along the axes (a zero xy part for cylinders and capsules, zeros for boxes).
  for (int k = 0; k < 3; ++k) dirs.push_back(Vec3<double>::Unit(k)), dirs.push_back(-Vec3<double>::Unit(k));
  dirs.emplace_back(1, 1, 0);
  dirs.emplace_back(0, -1, 1);
  for (const Vec3<double>& d : dirs) {
    const Vec3<double> u = d.normalized();
    const double t = march(phi, u, size);
    const Vec3<double> p = surface_point_in_direction(shape, Vec3<double>(3.7 * d));  // length does not matter
    CHECK(surface_distance_in_direction(shape, d) == doctest::Approx(t).epsilon(1e-9));
    CHECK((p - t * u).norm() <= 1e-9 * size);
    CHECK(std::abs(phi(p)) <= 1e-12 * size);
  }
  CHECK(surface_point_in_direction(shape, Vec3<double>::Zero()).isZero());
}

}  // namespace

TEST_CASE("surface_point_in_direction: every primitive agrees with ray marching") {
  Rng rng(41);
  for (int i = 0; i < 6; ++i) {
    check_shape(test::random_shape<Sphere>::make(rng, 0.01, 0.4), rng, 40);
    check_shape(test::random_shape<Box>::make(rng, 0.01, 0.4), rng, 40);
    check_shape(test::random_shape<Cylinder>::make(rng, 0.01, 0.4), rng, 40);
    check_shape(test::random_shape<Capsule>::make(rng, 0.01, 0.4), rng, 40);
  }
}

TEST_CASE("surface_point_in_direction: primitive variant and posed shape") {
  Rng rng(42);
  const Primitive prim = Cylinder{0.05, 0.2};
  const RigidTransform<double> X_WS = rng.pose(0.5);
  for (int i = 0; i < 20; ++i) {
    const Vec3<double> d_W = rng.unit();
    const Vec3<double> p_W = surface_point_in_direction(prim, X_WS, d_W);
    const Vec3<double> p_S = X_WS.inverse() * p_W;
    CHECK(std::abs(test::implicit(prim, p_S)) < 1e-12);
    CHECK((p_W - X_WS.p).normalized().isApprox(d_W, 1e-12));
    Eigen::Isometry3d iso = Eigen::Isometry3d::Identity();
    iso.linear() = X_WS.R;
    iso.translation() = X_WS.p;
    CHECK((surface_point_in_direction(prim, iso, d_W) - p_W).norm() < 1e-12);
  }
}

TEST_CASE("surface_point_in_direction: axis-aligned group box agrees with ray marching") {
  Rng rng(43);
  for (int i = 0; i < 10; ++i) {
    const Vec3<double> lo = rng.in_box(Vec3<double>::Constant(0.5));
    const Vec3<double> size(rng.log_uniform(0.01, 0.4), rng.log_uniform(0.01, 0.4), rng.log_uniform(0.01, 0.4));
    const Eigen::AlignedBox3d box(lo, lo + size);
    const Vec3<double> h = size / 2;
    const auto phi = [&](const Vec3<double>& p) { return (p.cwiseAbs() - h).maxCoeff(); };
    for (int k = 0; k < 30; ++k) {
      const Vec3<double> u = rng.unit();
      const double t = march(phi, u, h.maxCoeff());
      CHECK((surface_point_in_direction(box, u) - box.center() - t * u).norm() <= 1e-9 * h.maxCoeff());
      CHECK((box_surface_point_in_direction(h, u) - t * u).norm() <= 1e-9 * h.maxCoeff());
    }
  }
  SUBCASE("a corner direction of a cube lands on the corner") {
    const Vec3<double> p = box_surface_point_in_direction(Vec3<double>(0.1, 0.1, 0.1), Vec3<double>(1, 1, 1));
    CHECK(p.isApprox(Vec3<double>(0.1, 0.1, 0.1)));
  }
}

TEST_CASE_TEMPLATE("surface_point_in_direction: float and double give the same points", S, float, double) {
  const CylinderTpl<S> c{S(0.05), S(0.2)};
  const Vec3<S> p = surface_point_in_direction(c, Vec3<S>(S(1), S(0), S(1)));
  CHECK(double(p.x()) == doctest::Approx(0.05).epsilon(1e-6));
  CHECK(double(p.z()) == doctest::Approx(0.05).epsilon(1e-6));
  const CapsuleTpl<S> k{S(0.05), S(0.1)};
  CHECK(double(surface_distance_in_direction(k, Vec3<S>::UnitZ())) == doctest::Approx(0.15).epsilon(1e-6));
}

}  // namespace geometry_surface_point_test
