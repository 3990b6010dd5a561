// The controlling-part hierarchy of 7.4.1 on a table of cases, and the object pose the
// controlling parts imply: rigidly attached for one part, the mean for several.
#include "wbgrasp/control/controlling_parts.hpp"

#include <doctest/doctest.h>

#include <vector>

namespace control_controlling_parts_test {  // each test file's own: unity batches

using namespace wbgrasp;
using P = BodyPart;

TEST_CASE("controlling_parts: the hierarchy of 7.4.1 on a table of cases") {
  struct Case {
    std::vector<P> touching, expected;
  };
  const std::vector<Case> cases{
      {{}, {}},
      {{P::table}, {}},
      {{P::right_hand, P::table}, {P::right_hand}},
      {{P::left_hand, P::right_hand}, {P::left_hand, P::right_hand}},
      {{P::right_hand, P::right_upper_arm, P::torso}, {P::right_hand}},  // a hand outranks the arm parts
      {{P::left_upper_arm, P::left_lower_arm, P::torso}, {P::left_lower_arm, P::left_upper_arm}},
      {{P::right_upper_arm, P::table}, {P::right_upper_arm}},
      {{P::torso, P::right_shoulder, P::table}, {}},  // immovable parts never control
      {{P::head, P::legs, P::floor}, {}},
      {{P::left_shoulder, P::left_lower_arm}, {P::left_lower_arm}},
  };
  for (const Case& c : cases) {
    CAPTURE(c.touching.size());
    CHECK(controlling_parts(c.touching) == c.expected);
  }
}

namespace {

RigidTransform<double> pose(double angle, Vec3<double> axis, Vec3<double> p) {
  return {Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(), p};
}

/// The contact a part at X_WP would record with an object at X_WO, at object point p_O with normal n_O.
KeyframeContact contact_of(P part, const RigidTransform<double>& X_WP, const RigidTransform<double>& X_WO,
                           Vec3<double> p_O, Vec3<double> n_O, double distance) {
  KeyframeContact c;
  c.part = part;
  c.p_O = p_O;
  c.n_O = n_O.normalized();
  c.distance = distance;
  c.R_PO = X_WP.R.transpose() * X_WO.R;
  c.p_P = X_WP.inverse() * (X_WO * Vec3<double>(c.p_O + distance * c.n_O));
  return c;
}

}  // namespace

TEST_CASE("object_pose_from_parts: one part carries the object rigidly; several average") {
  const RigidTransform<double> X_WO = pose(0.4, {1, 2, 0.5}, {0.1, 0.35, 0.2});
  const RigidTransform<double> X_WH = pose(-0.8, {0, 1, 1}, {0.05, 0.3, 0.3});      // right hand
  const RigidTransform<double> X_WL = pose(1.1, {1, 0, 0.2}, {-0.05, 0.32, 0.28});  // left hand
  const std::vector<KeyframeContact> contacts{
      contact_of(P::right_hand, X_WH, X_WO, {0.02, 0, 0.05}, {0, 0, 1}, 0.025),
      contact_of(P::left_hand, X_WL, X_WO, {-0.04, 0.01, 0}, {-1, 0, 0}, 0.02),
      contact_of(P::table, RigidTransform<double>::identity(), X_WO, {0, 0, -0.05}, {0, 0, -1}, 0),
  };
  // at the recording, every part implies the recorded pose
  auto at_recording = [&](P p) {
    return p == P::right_hand ? X_WH : p == P::left_hand ? X_WL : RigidTransform<double>::identity();
  };
  for (const std::vector<P>& parts : {std::vector<P>{P::right_hand}, std::vector<P>{P::left_hand, P::right_hand}}) {
    const auto X = object_pose_from_parts(contacts, parts, at_recording);
    REQUIRE(X);
    CHECK((X->p - X_WO.p).norm() < 1e-12);
    CHECK((X->R - X_WO.R).norm() < 1e-12);
  }
  // move the right hand: with it alone in control the object follows it rigidly
  const RigidTransform<double> move = pose(0.3, {0, 0, 1}, {0.02, -0.01, 0.05});
  auto moved = [&](P p) { return p == P::right_hand ? move * X_WH : at_recording(p); };
  const auto alone = object_pose_from_parts(contacts, std::vector<P>{P::right_hand}, moved);
  REQUIRE(alone);
  const RigidTransform<double> expected = move * X_WO;
  CHECK((alone->p - expected.p).norm() < 1e-12);
  CHECK((alone->R - expected.R).norm() < 1e-12);
  // with both hands in control: the mean of the moved and the unmoved prediction
  const auto both = object_pose_from_parts(contacts, std::vector<P>{P::left_hand, P::right_hand}, moved);
  REQUIRE(both);
  CHECK((both->p - (expected.p + X_WO.p) / 2).norm() < 1e-12);
  const double a_both = Eigen::AngleAxisd(Mat3<double>(X_WO.R.transpose() * both->R)).angle();
  CHECK(a_both == doctest::Approx(0.15).epsilon(1e-9));  // halfway, for rotations about one axis
  CHECK(((both->R.transpose() * both->R) - Mat3<double>::Identity()).norm() < 1e-12);
  // no contact of a controlling part: no pose
  CHECK_FALSE(object_pose_from_parts(contacts, std::vector<P>{P::torso}, moved));
}

TEST_CASE("mean_pose: the chordal mean of rotations is a rotation, exact for a symmetric pair") {
  const Vec3<double> axis = Vec3<double>(1, -1, 2).normalized();
  const std::vector<RigidTransform<double>> poses{pose(0.2 + 0.5, axis, {0, 0, 0}), pose(0.2 - 0.5, axis, {1, 2, 3})};
  const auto m = mean_pose(poses);
  REQUIRE(m);
  CHECK((m->R - Eigen::AngleAxisd(0.2, axis).toRotationMatrix()).norm() < 1e-12);
  CHECK((m->p - Vec3<double>(0.5, 1, 1.5)).norm() < 1e-15);
  CHECK_FALSE(mean_pose({}));
}

}  // namespace control_controlling_parts_test
