#include <doctest/doctest.h>

#include "wbgrasp/geometry.hpp"

namespace geometry_object_model_test {  // each test file's own: unity batches

using namespace wbgrasp;

TEST_CASE("object_model: primitives stack touching along model z") {
  ObjectModel m;
  m.primitives = {Sphere{0.02}, Cylinder{0.015, 0.06}, Box{Vec3<double>(0.1, 0.01, 0.125)}};
  const auto z = primitive_centres_z(m);
  CHECK(z[0] == doctest::Approx(0));
  CHECK(z[1] == doctest::Approx(0.08));
  CHECK(z[2] == doctest::Approx(0.08 + 0.06 + 0.125));
}

}  // namespace geometry_object_model_test
