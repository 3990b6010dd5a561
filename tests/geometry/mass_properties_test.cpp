// Mass properties against closed forms and a Monte Carlo oracle.
#include <doctest/doctest.h>

#include <random>

#include "wbgrasp/geometry.hpp"

namespace geometry_mass_properties_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {
bool inside(const Primitive& p, const V& q) {
  return std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Sphere>)
          return q.norm() <= s.radius;
        else if constexpr (std::is_same_v<T, Cylinder>)
          return std::hypot(q.x(), q.y()) <= s.radius && std::abs(q.z()) <= s.half_length;
        else
          return (q.cwiseAbs() - s.half_extents).maxCoeff() <= 0;
      },
      p);
}
}  // namespace

TEST_CASE_TEMPLATE("mass_properties: closed forms of single primitives", S, float, double) {
  ObjectModelTpl<S> m;
  m.primitives = {CylinderTpl<S>{S(0.05), S(0.1)}};
  const auto mp = mass_properties(m);
  const S v = std::numbers::pi_v<S> * S(0.0025) * S(0.2);
  CHECK(mp.volume == doctest::Approx(v).epsilon(1e-5));
  CHECK(mp.mass == doctest::Approx(v * S(267)).epsilon(1e-5));
  CHECK(mp.inertia(2, 2) == doctest::Approx(mp.mass * S(0.0025) / 2).epsilon(1e-5));
  CHECK(mp.inertia(0, 0) == doctest::Approx(mp.mass * (3 * S(0.0025) + S(0.04)) / 12).epsilon(1e-5));
}

TEST_CASE("mass_properties: a stack of three primitives against a Monte Carlo integral") {
  ObjectModel m;
  m.primitives = {Sphere{0.03}, Cylinder{0.012, 0.07}, Box{V(0.09, 0.012, 0.11)}};
  const MassProperties mp = mass_properties(m);
  const AlignedBox3<double> box = bounding_box(m, RigidTransform<double>{});
  const auto z = primitive_centres_z(m);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 400000;
  int hits = 0;
  V first = V::Zero();
  Mat3<double> second = Mat3<double>::Zero();
  for (int i = 0; i < n; ++i) {
    const V q = box.min() + box.sizes().cwiseProduct(V(u(rng), u(rng), u(rng)));
    bool in = false;
    for (std::size_t k = 0; k < m.primitives.size() && !in; ++k) in = inside(m.primitives[k], q - V(0, 0, z[k]));
    if (!in) continue;
    ++hits;
    first += q;
    second += q * q.transpose();
  }
  const double cell = box.volume() / n;
  CHECK(mp.volume == doctest::Approx(hits * cell).epsilon(0.01));
  const V com = first / hits;
  CHECK((mp.com - com).norm() < 1e-3);
  // inertia about the com: rho (tr(C) I - C) with C the second moment about the com
  const Mat3<double> C = second * cell - mp.volume * com * com.transpose();
  const Mat3<double> I = m.density * (C.trace() * Mat3<double>::Identity() - C);
  CHECK((mp.inertia - I).norm() < 0.02 * mp.inertia.norm());
}

TEST_CASE("mass_properties: the world inertia diagonal after placement follows the rotation") {
  ObjectModel m;
  m.primitives = {Cylinder{0.02, 0.15}};
  const double Iaxis = mass_properties(m).inertia(2, 2);
  m.placement.rpy = V(0, std::numbers::pi / 2, 0);  // lying along world x
  const Vec3<double> d = place_on_table(m).inertia_W().diagonal();
  CHECK(d.x() == doctest::Approx(Iaxis));
  CHECK(d.y() == doctest::Approx(d.z()));
  CHECK(d.y() > 10 * d.x());
}

}  // namespace geometry_mass_properties_test
