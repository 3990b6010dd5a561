// A robot part's contact that the minimisation leaves far from its target is unreachable unless it
// slid along its face (face_slide, AdjustOptions::slide_gap and slide_max_angle): still at its
// desired distance from the surface, where the surface faces as the contact's normal.
#include <doctest/doctest.h>

#include <numbers>

#include "wbgrasp/adjustment/adjust_keyframes.hpp"

namespace adjustment_face_slide_test {  // each test file's own: unity batches

using namespace wbgrasp;

TEST_CASE("face_slide: a palm slid 8 cm along a box's side is on its face; around the corner or backed off it is not") {
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.15, 0.20, 0.10)}};  // 30 cm across x, 40 cm deep in y
  const PlacedObject object = place_on_table(m);
  const RigidTransform<double> X_WO = object.X_WO();
  const AdjustOptions opt;
  // the left palm's contact on the box's -x face, 15 cm behind its centre, the knuckle 1.5 cm off
  const Vec3<double> centre_W = X_WO * object.X_MO.inverse() * Vec3<double>::Zero();
  const Vec3<double> face_point_W = centre_W + Vec3<double>(-0.15, 0.15, 0);
  KeyframeContact c;
  c.part = BodyPart::left_hand;
  c.p_O = X_WO.inverse() * face_point_W;
  c.n_O = X_WO.R.transpose() * Vec3<double>(-1, 0, 0);
  c.distance = 0.015;
  const auto at = [&](const Vec3<double>& p_W) { return face_slide(object, X_WO, c, p_W); };

  // at its target: nothing to slide
  const FaceSlide on = at(face_point_W + Vec3<double>(-0.015, 0, 0));
  CHECK(on.gap == doctest::Approx(0).epsilon(1e-12));
  CHECK(on.angle == doctest::Approx(0).epsilon(1e-9));
  // 8 cm nearer the robot on the same face, 1.5 cm off it: slid
  const FaceSlide slid = at(face_point_W + Vec3<double>(-0.015, -0.08, 0.01));
  CHECK(slid.gap < 1e-9);
  CHECK(slid.angle < 1e-9);
  CHECK(slid.gap <= opt.slide_gap);
  CHECK(slid.angle <= opt.slide_max_angle);
  // 5 cm out from the face: the part does not touch; not slid
  CHECK(at(face_point_W + Vec3<double>(-0.065, -0.08, 0)).gap == doctest::Approx(0.05));
  CHECK(at(face_point_W + Vec3<double>(-0.065, -0.08, 0)).gap > opt.slide_gap);
  // around the corner, 1.5 cm in front of the near face: the surface there faces the robot, 90 degrees off
  const FaceSlide corner = at(centre_W + Vec3<double>(-0.10, -0.215, 0));
  CHECK(corner.gap < 1e-9);
  CHECK(corner.angle == doctest::Approx(std::numbers::pi / 2));
  CHECK(corner.angle > opt.slide_max_angle);
  // a deepened contact (desired 5 mm inside): 1.5 cm off the face is 2 cm from it
  c.desired_distance = -0.005;
  CHECK(at(face_point_W + Vec3<double>(-0.015, -0.08, 0)).gap == doctest::Approx(0.02));
}

}  // namespace adjustment_face_slide_test
