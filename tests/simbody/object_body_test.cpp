// The core's mass properties are what Simbody integrates: a free body, really stepped.
#include <doctest/doctest.h>

#include "wbgrasp/geometry.hpp"
#include "wbgrasp/simbody/object_body.hpp"

namespace simbody_object_body_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {
PlacedObject paddle() {
  ObjectModel m;
  m.name = "paddle";
  m.primitives = {Sphere{0.02}, Cylinder{0.015, 0.06}, Box{V(0.1, 0.01, 0.125)}};
  m.placement.rpy = V(1.5707963267948966, 0, 0.5235987755982988);
  return place_on_table(m);
}
}  // namespace

TEST_CASE("fly_free: the centre of mass falls g t^2 / 2 in Simbody") {
  const PlacedObject o = paddle();
  const auto r = simbody::fly_free(o, V::Zero(), 0.5, true);
  CHECK(r.com_W.x() == doctest::Approx(o.com_W().x()).epsilon(1e-9));
  CHECK(r.com_W.y() == doctest::Approx(o.com_W().y()).epsilon(1e-9));
  CHECK(o.com_W().z() - r.com_W.z() == doctest::Approx(0.5 * 9.81 * 0.25).epsilon(1e-6));
  CHECK(r.steps > 0);
}

TEST_CASE("fly_free: Simbody's angular momentum of a spinning object is the core's I_W w") {
  const PlacedObject o = paddle();
  const V w(1.0, -2.0, 0.5);  // about no principal axis
  const auto r = simbody::fly_free(o, w, 0.2, false);
  const V L = o.inertia_W() * w;  // conserved in free flight
  CHECK((r.angular_momentum_W - L).norm() < 1e-6 * L.norm());
  CHECK(r.kinetic_energy == doctest::Approx(0.5 * w.dot(L)).epsilon(1e-6));
  CHECK((r.com_W - o.com_W()).norm() < 1e-7);  // no gravity: the centre of mass stays
}

TEST_CASE("simbody_version: the adapter links Simbody 3.7") { CHECK(simbody::simbody_version() == "3.7"); }

}  // namespace simbody_object_body_test
