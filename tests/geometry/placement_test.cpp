// Resting on the table and the world bounding box, against dense surface samples.
#include <doctest/doctest.h>

#include <random>

#include "wbgrasp/geometry.hpp"

namespace geometry_placement_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {
// Dense sample of a primitive's surface in its own frame.
std::vector<V> surface_sample(const Primitive& p) {
  std::vector<V> out;
  const int n = 60;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        for (int i = 0; i <= n; ++i)
          for (int j = 0; j <= n; ++j) {
            const double a = double(i) / n, b = double(j) / n;
            if constexpr (std::is_same_v<T, Sphere>) {
              const double th = std::numbers::pi * a, ph = 2 * std::numbers::pi * b;
              out.push_back(s.radius * V(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
            } else if constexpr (std::is_same_v<T, Cylinder>) {
              const double ph = 2 * std::numbers::pi * b;
              out.push_back(V(s.radius * std::cos(ph), s.radius * std::sin(ph), s.half_length * (2 * a - 1)));
            } else {
              const V h = s.half_extents;
              for (int f = 0; f < 3; ++f)
                for (double sg : {-1.0, 1.0}) {
                  V q;
                  q[f] = sg * h[f];
                  q[(f + 1) % 3] = h[(f + 1) % 3] * (2 * a - 1);
                  q[(f + 2) % 3] = h[(f + 2) % 3] * (2 * b - 1);
                  out.push_back(q);
                }
            }
          }
      },
      p);
  return out;
}
}  // namespace

TEST_CASE("bounding_box: exact, and tight against dense surface samples, under random poses") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.01, 0.12), a(-3.2, 3.2);
  for (int k = 0; k < 40; ++k) {
    ObjectModel m;
    m.primitives = {Cylinder{u(rng), u(rng)}, Box{V(u(rng), u(rng), u(rng))}, Sphere{u(rng)}};
    m.placement.rpy = V(a(rng), a(rng), a(rng));
    const PlacedObject o = place_on_table(m);
    AlignedBox3<double> sampled;
    const auto X_MP = primitive_poses(m);
    for (std::size_t i = 0; i < m.primitives.size(); ++i)
      for (const V& q : surface_sample(m.primitives[i])) sampled.extend(o.X_WM * (X_MP[i] * q));
    CHECK((sampled.min() - o.box_W.min()).minCoeff() > -1e-12);  // the box holds every sample
    CHECK((o.box_W.max() - sampled.max()).minCoeff() > -1e-12);
    CHECK((o.box_W.min() - sampled.min()).cwiseAbs().maxCoeff() < 2e-3);
    CHECK((o.box_W.max() - sampled.max()).cwiseAbs().maxCoeff() < 2e-3);
    // resting on its lowest point, centre of mass over the requested position
    CHECK(o.box_W.min().z() == doctest::Approx(0.0).epsilon(1e-12));
    CHECK(o.com_W().x() == doctest::Approx(m.placement.position_xy.x()));
    CHECK(o.com_W().y() == doctest::Approx(m.placement.position_xy.y()));
  }
}

TEST_CASE("rotation_from_rpy: roll, pitch, yaw about fixed x, y, z, and back") {
  // a cylinder lying along world x has pitch 90; roll 90 turns model y up
  CHECK(rotation_from_rpy(V(0, std::numbers::pi / 2, 0)).col(2).isApprox(V::UnitX()));
  CHECK(rotation_from_rpy(V(std::numbers::pi / 2, 0, 0)).col(1).isApprox(V::UnitZ()));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> a(-3.1, 3.1), p(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const V rpy(a(rng), p(rng), a(rng));
    CHECK((rpy_from_rotation(rotation_from_rpy(rpy)) - rpy).norm() < 1e-9);
  }
  for (double pitch : {std::numbers::pi / 2, -std::numbers::pi / 2}) {
    const Mat3<double> R = rotation_from_rpy(V(0.4, pitch, 0.3));
    CHECK(rotation_from_rpy(rpy_from_rotation(R)).isApprox(R, 1e-9));
  }
}

}  // namespace geometry_placement_test
