// The object frame of thesis 3.4.2, rule by rule, tie-breaks included.
#include <doctest/doctest.h>

#include <random>

#include "wbgrasp/geometry.hpp"

namespace geometry_object_frame_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {
ObjectModel make(std::vector<Primitive> prims, V rpy_deg = V::Zero()) {
  ObjectModel m;
  m.name = "t";
  m.primitives = std::move(prims);
  m.placement.rpy = rpy_deg * (std::numbers::pi / 180);
  return m;
}
Mat3<double> frame_W(const ObjectModel& m) { return place_on_table(m).X_WO().R; }
bool near(const V& a, const V& b) { return (a - b).norm() < 1e-9; }
}  // namespace

TEST_CASE("object_frame: origin at the centre of mass") {
  const ObjectModel m = make({Box{V(0.05, 0.05, 0.02)}, Sphere{0.01}});
  const PlacedObject o = place_on_table(m);
  CHECK((o.X_WO().p - o.com_W()).norm() < 1e-12);
  CHECK((o.X_MO.p - mass_properties(m).com).norm() < 1e-12);
}

TEST_CASE("object_frame: a lone sphere takes the world axes whatever its rotation") {
  CHECK(frame_W(make({Sphere{0.04}}, V(30, 40, 50))).isApprox(Mat3<double>::Identity(), 1e-12));
}

TEST_CASE("object_frame: a lone cylinder's z is its axis, the sign closest to +z, then +x, then -y") {
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}})).col(2), V::UnitZ()));
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}}, V(180, 0, 0))).col(2), V::UnitZ()));  // upside down: still +z
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}}, V(0, 90, 0))).col(2), V::UnitX()));   // lying along x
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}}, V(0, -90, 0))).col(2), V::UnitX()));
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}}, V(-90, 0, 0))).col(2), -V::UnitY()));  // lying along y
  CHECK(near(frame_W(make({Cylinder{0.03, 0.1}}, V(90, 0, 0))).col(2), -V::UnitY()));
  // lying at 30 deg of yaw: +x wins over -x
  const V z = frame_W(make({Cylinder{0.03, 0.1}}, V(0, 90, 30))).col(2);
  CHECK(z.x() > 0);
  CHECK(std::abs(z.z()) < 1e-12);
}

TEST_CASE("object_frame: a lone box's z is parallel to the faces with the two closest dimensions") {
  // 0.3 long along model x, 0.1 x 0.1 across: cylinder-like along x
  CHECK(near(frame_W(make({Box{V(0.15, 0.05, 0.05)}})).col(2), V::UnitX()));
  // a flat 0.2 x 0.2 x 0.02 plate: the two closest dimensions are x and y, so z is the thin axis
  CHECK(near(frame_W(make({Box{V(0.1, 0.1, 0.01)}})).col(2), V::UnitZ()));
  // a cube: every axis is possible; +z wins, x is the face normal closest to +x
  const Mat3<double> R = frame_W(make({Box{V(0.05, 0.05, 0.05)}}, V(0, 0, 30)));
  CHECK(near(R.col(2), V::UnitZ()));
  CHECK(R.col(0).x() == doctest::Approx(std::cos(30 * std::numbers::pi / 180)));
  // a cube yawed 60 deg: the face normal closest to +x is now model -y rotated (cos 30 along x)
  const Mat3<double> R60 = frame_W(make({Box{V(0.05, 0.05, 0.05)}}, V(0, 0, 60)));
  CHECK(R60.col(0).x() == doctest::Approx(std::cos(30 * std::numbers::pi / 180)));
  CHECK(R60.col(0).y() < 0);
}

TEST_CASE("object_frame: several primitives: z along the line, toward the farther bounding-box extent") {
  // big box at the bottom, small sphere on top: the top of the sphere is farther from the COM
  const ObjectModel up = make({Box{V(0.05, 0.05, 0.05)}, Sphere{0.02}});
  CHECK(near(frame_W(up).col(2), V::UnitZ()));
  // the same object listed the other way round and turned upside down stands the same way
  const ObjectModel flipped = make({Sphere{0.02}, Box{V(0.05, 0.05, 0.05)}}, V(180, 0, 0));
  CHECK(near(frame_W(flipped).col(2), V::UnitZ()));
  // lying along world x with the sphere toward -x: z points to -x
  const ObjectModel lying = make({Box{V(0.05, 0.05, 0.05)}, Sphere{0.02}}, V(0, -90, 0));
  CHECK(near(frame_W(lying).col(2), -V::UnitX()));
  // a hammer: heavy head on a long handle; the handle's end is farther from the COM
  const ObjectModel hammer = make({Cylinder{0.012, 0.14}, Box{V(0.06, 0.015, 0.015)}}, V(0, 90, 0));
  CHECK(near(frame_W(hammer).col(2), -V::UnitX()));
}

TEST_CASE("object_frame: a symmetric line of primitives breaks the tie toward +z, then +x, then -y") {
  const std::vector<Primitive> dumbbell{Sphere{0.03}, Cylinder{0.01, 0.1}, Sphere{0.03}};
  CHECK(near(frame_W(make(dumbbell)).col(2), V::UnitZ()));
  CHECK(near(frame_W(make(dumbbell, V(0, 90, 0))).col(2), V::UnitX()));
  CHECK(near(frame_W(make(dumbbell, V(90, 0, 0))).col(2), -V::UnitY()));
}

TEST_CASE("object_frame: with a box, x is a box face normal and without one it is the projection of +x") {
  // a sign: box panel on a cylinder handle, standing, yawed 20 deg
  const Mat3<double> sign = frame_W(make({Cylinder{0.015, 0.06}, Box{V(0.15, 0.01, 0.1)}}, V(0, 0, 20)));
  const Mat3<double> R_WM = rotation_from_rpy(V(0, 0, 20 * std::numbers::pi / 180));
  CHECK(near(sign.col(0), R_WM.col(0)));
  // a bottle lying along y (roll 90 takes model z to world -y): z toward the neck, x = +x
  const Mat3<double> bottle = frame_W(make({Cylinder{0.03, 0.08}, Cylinder{0.01, 0.03}}, V(90, 0, 0)));
  CHECK(near(bottle.col(2), -V::UnitY()));
  CHECK(near(bottle.col(0), V::UnitX()));
}

TEST_CASE("object_frame: always a right-handed orthonormal frame") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.01, 0.15), a(-180, 180);
  for (int k = 0; k < 300; ++k) {
    std::vector<Primitive> prims;
    const int n = 1 + static_cast<int>(rng() % 3);
    for (int i = 0; i < n; ++i) {
      switch (rng() % 3) {
        case 0:
          prims.push_back(Sphere{u(rng)});
          break;
        case 1:
          prims.push_back(Cylinder{u(rng), u(rng)});
          break;
        default:
          prims.push_back(Box{V(u(rng), u(rng), u(rng))});
      }
    }
    const Mat3<double> R = frame_W(make(prims, V(a(rng), a(rng), a(rng))));
    CHECK((R.transpose() * R - Mat3<double>::Identity()).norm() < 1e-9);
    CHECK(R.determinant() == doctest::Approx(1.0));
  }
}

}  // namespace geometry_object_frame_test
