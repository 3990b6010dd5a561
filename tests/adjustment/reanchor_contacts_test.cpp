// The first keyframe with contact keeps the object at its resting pose (7.1); its contacts,
// recorded where the demonstration's hand had already moved the object, are moved onto the object
// at rest (detail::reanchor_contacts).
#include <doctest/doctest.h>

#include <numbers>

#include "wbgrasp/adjustment/adjust_keyframes.hpp"

namespace adjustment_reanchor_contacts_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

/// A contact of `part` at the surface point of the object at X_WO nearest to q_W, the part turned
/// by R_WP.
KeyframeContact contact_near(const PlacedObject& object, const RigidTransform<double>& X_WO, const Vec3<double>& q_W,
                             const Mat3<double>& R_WP, BodyPart part) {
  const RigidTransform<double> X_WM = X_WO * (object.X_WO().inverse() * object.X_WM);
  const NearestPoint<double> np = nearest_point(object.model, X_WM, q_W);
  KeyframeContact c;
  c.part = part;
  c.p_O = X_WO.inverse() * np.point;
  c.n_O = X_WO.R.transpose() * np.normal;
  c.R_PO = R_WP.transpose() * X_WO.R;
  c.distance = 0.02;
  return c;
}

}  // namespace

TEST_CASE("reanchor_contacts: a club turned about its axis and raised has its contacts moved onto the club at rest") {
  ObjectModel m;
  m.primitives = {Cylinder{0.016, 0.45}};  // upright: its axis is the world's z
  const PlacedObject object = place_on_table(m);
  const RigidTransform<double> X_rest = object.X_WO();
  // the demonstration's club at its first contact: turned 90 degrees about its own axis, 11 mm up
  RigidTransform<double> X_moved;
  const Vec3<double> axis_point = object.com_W();
  const Mat3<double> turn = Eigen::AngleAxisd(std::numbers::pi / 2, Vec3<double>::UnitZ()).toRotationMatrix();
  X_moved.R = turn * X_rest.R;
  X_moved.p = turn * (X_rest.p - axis_point) + axis_point + Vec3<double>(0, 0, 0.011);
  const Mat3<double> R_WP = Eigen::AngleAxisd(0.7, Vec3<double>(1, 2, 3).normalized()).toRotationMatrix();

  Keyframe k;
  k.contacts.push_back(
      contact_near(object, X_moved, axis_point + Vec3<double>(0.1, 0.02, 0.05), R_WP, BodyPart::right_upper_arm));
  k.hands[index_of(Side::right)].contact =
      contact_near(object, X_moved, axis_point + Vec3<double>(-0.03, 0.08, -0.1), R_WP, BodyPart::right_hand);
  const Keyframe before = k;
  detail::reanchor_contacts(k, object, X_moved, X_rest);

  auto check = [&](const KeyframeContact& was, const KeyframeContact& now) {
    // a point of the turned club's side is a point of the resting club's side: the same world point
    CHECK((X_rest * now.p_O - X_moved * was.p_O).norm() < 1e-9);
    // and the same outward normal, within the nearest-point query's approximation for a point on
    // the boundary itself (NearestPoint::exact; measured 0.03 here)
    CHECK((X_rest.R * now.n_O - X_moved.R * was.n_O).norm() < 0.05);
    // the part keeps its world orientation
    CHECK((Mat3<double>(X_rest.R * now.R_PO.transpose()) - Mat3<double>(X_moved.R * was.R_PO.transpose())).norm() <
          1e-12);
    CHECK(now.distance == was.distance);
    // and in the object's frame the contact has moved (kept there it would be a quarter turn away)
    CHECK((now.p_O - was.p_O).norm() > 0.01);
  };
  check(before.contacts[0], k.contacts[0]);
  check(*before.hands[index_of(Side::right)].contact, *k.hands[index_of(Side::right)].contact);
}

TEST_CASE("reanchor_contacts: an object that has not moved keeps its contacts") {
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.25, 0.1, 0.15)}};
  const PlacedObject object = place_on_table(m);
  const RigidTransform<double> X = object.X_WO();
  Keyframe k;
  k.contacts.push_back(contact_near(object, X, object.com_W() + Vec3<double>(0.2, 0.01, 0.02), Mat3<double>::Identity(),
                                    BodyPart::left_hand));
  const Keyframe before = k;
  detail::reanchor_contacts(k, object, X, X);
  CHECK((k.contacts[0].p_O - before.contacts[0].p_O).norm() < 1e-12);
  CHECK((k.contacts[0].n_O - before.contacts[0].n_O).norm() < 1e-12);
  CHECK((k.contacts[0].R_PO - before.contacts[0].R_PO).norm() < 1e-12);
}

}  // namespace adjustment_reanchor_contacts_test
