#include "wbgrasp/geometry/interior_samples.hpp"

#include <doctest/doctest.h>

#include <set>
#include <tuple>

#include "geometry_oracles.hpp"
#include "wbgrasp/geometry/mass_properties.hpp"

namespace geometry_interior_samples_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::Rng;

namespace {

/// count * h^3 against the exact volume, and every sample inside by the oracle.
template <class Shape>
void check_volume(const Shape& shape, double h, double rel) {
  const auto pts = interior_samples(shape, h);
  for (const Vec3<double>& p : pts) CHECK(test::implicit(shape, p) <= 1e-12);
  CHECK(double(pts.size()) * h * h * h == doctest::Approx(volume(shape)).epsilon(rel));
}

}  // namespace

TEST_CASE("contains: agrees with the implicit-function oracle at random points") {
  Rng rng(51);
  for (int i = 0; i < 5; ++i) {
    const Sphere s = test::random_shape<Sphere>::make(rng, 0.02, 0.3);
    const Box b = test::random_shape<Box>::make(rng, 0.02, 0.3);
    const Cylinder c = test::random_shape<Cylinder>::make(rng, 0.02, 0.3);
    const Capsule k = test::random_shape<Capsule>::make(rng, 0.02, 0.3);
    for (int q = 0; q < 200; ++q) {
      const Vec3<double> p = rng.in_box(Vec3<double>::Constant(0.5));
      CHECK(contains(s, p) == (test::implicit(s, p) <= 0));
      CHECK(contains(b, p) == (test::implicit(b, p) <= 0));
      CHECK(contains(c, p) == (test::implicit(c, p) <= 0));
      CHECK(contains(k, p) == (test::implicit(k, p) <= 0));
    }
  }
}

TEST_CASE("interior_samples: count * h^3 approaches each primitive's volume") {
  // About 20 cells across the smallest dimension: the boundary error is a few per cent.
  check_volume(Sphere{0.1}, 0.01, 0.03);
  check_volume(Box{Vec3<double>(0.1, 0.05, 0.2)}, 0.005, 0.001);  // cells tile a box whose edges are multiples of h
  check_volume(Box{Vec3<double>(0.1, 0.053, 0.2)}, 0.005, 0.06);
  check_volume(Cylinder{0.05, 0.1}, 0.005, 0.03);
  check_volume(Capsule{0.04, 0.1}, 0.004, 0.03);
  SUBCASE("the error shrinks with the spacing") {
    const Sphere s{0.1};
    const double coarse = std::abs(double(interior_samples(s, 0.02).size()) * 8e-6 / volume(s) - 1);
    const double fine = std::abs(double(interior_samples(s, 0.005).size()) * 1.25e-7 / volume(s) - 1);
    CHECK(fine < coarse);
    CHECK(fine < 0.01);
  }
}

TEST_CASE_TEMPLATE("interior_samples: random primitives within a few per cent of the volume", S, float, double) {
  Rng rng(52);
  for (int i = 0; i < 4; ++i) {
    const auto s = test::random_shape<SphereTpl<S>>::make(rng, 0.03, 0.2);
    const auto c = test::random_shape<CylinderTpl<S>>::make(rng, 0.03, 0.2);
    const auto b = test::random_shape<BoxTpl<S>>::make(rng, 0.03, 0.2);
    for (double v_ratio :
         {double(interior_samples(s, S(s.radius / 15)).size()) * std::pow(s.radius / 15, 3) / volume(s),
          double(interior_samples(c, S(std::min(c.radius, c.half_length) / 15)).size()) *
              std::pow(std::min(c.radius, c.half_length) / 15, 3) / volume(c),
          double(interior_samples(b, S(b.half_extents.minCoeff() / 15)).size()) *
              std::pow(b.half_extents.minCoeff() / 15, 3) / volume(b)})
      CHECK(v_ratio == doctest::Approx(1).epsilon(0.05));
  }
}

TEST_CASE("interior_samples: object of stacked primitives counts shared cells once") {
  ObjectModel m;
  m.primitives = {Cylinder{0.04, 0.1}, Sphere{0.05}, Box{Vec3<double>(0.06, 0.03, 0.04)}};
  const double h = 0.004;
  const auto pts = interior_samples(m, h);
  std::set<std::tuple<long, long, long>> cells;
  for (const Vec3<double>& p : pts) {
    CHECK(test::implicit(m, p) <= 1e-12);
    cells.emplace(std::lround(p.x() / h * 2), std::lround(p.y() / h * 2), std::lround(p.z() / h * 2));
  }
  CHECK(cells.size() == pts.size());
  CHECK(double(pts.size()) * h * h * h == doctest::Approx(mass_properties(m).volume).epsilon(0.03));
}

TEST_CASE("interior_samples: posed samples are the rigid image of the model-frame ones") {
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.05, 0.05, 0.05)}, Cylinder{0.03, 0.08}};
  Rng rng(53);
  const RigidTransform<double> X_WM = rng.pose(0.4);
  const auto local = interior_samples(m, 0.01);
  const auto world = interior_samples(m, X_WM, 0.01);
  REQUIRE(local.size() == world.size());
  for (std::size_t i = 0; i < local.size(); ++i) CHECK((world[i] - X_WM * local[i]).norm() < 1e-12);
  CHECK(interior_samples(m, 0.0).empty());
  CHECK(interior_samples(Sphere{0.1}, -1.0).empty());
}

TEST_CASE("interior_samples: the grid is deterministic and symmetric about the box centre") {
  const auto a = interior_samples(Cylinder{0.05, 0.07}, 0.01);
  const auto b = interior_samples(Cylinder{0.05, 0.07}, 0.01);
  REQUIRE(a.size() == b.size());
  Vec3<double> sum = Vec3<double>::Zero();
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i] == b[i]);
    sum += a[i];
  }
  CHECK(sum.norm() < 1e-12);
}

}  // namespace geometry_interior_samples_test
