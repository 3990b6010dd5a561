// The first keyframe with contact keeps the object at its resting pose (7.1); its contacts,
// recorded where the demonstration's hand had already moved the object, are moved onto the object
// at rest (reanchor_contacts), and its table contacts are the object's own at rest
// (detail::resting_table_contacts), not the template object's mapped ones.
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
  reanchor_contacts(k, object, X_moved, X_rest);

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
  reanchor_contacts(k, object, X, X);
  CHECK((k.contacts[0].p_O - before.contacts[0].p_O).norm() < 1e-12);
  CHECK((k.contacts[0].n_O - before.contacts[0].n_O).norm() < 1e-12);
  CHECK((k.contacts[0].R_PO - before.contacts[0].R_PO).norm() < 1e-12);
}

TEST_CASE("resting_table_contacts: a lying club touches the table at both ends of its line and a box at its corners") {
  ObjectModel club;
  club.primitives = {Cylinder{0.016, 0.45}};
  club.placement.rpy = Vec3<double>(std::numbers::pi / 2, 0, 0);  // lying along the world's y
  ObjectModel box;
  box.primitives = {Box{Vec3<double>(0.25, 0.1, 0.15)}};
  // the club's: its rim samples within the tolerance at each end, the box's its four corners;
  // both span the length that rests on the table
  for (const auto& [m, length] : {std::pair{club, 0.9}, std::pair{box, 0.5}}) {
    const PlacedObject object = place_on_table(m);
    const RigidTransform<double> X = object.X_WO();
    const std::vector<KeyframeContact> cs = detail::resting_table_contacts(object, X);
    REQUIRE(cs.size() >= 2);
    CHECK(cs.size() <= 4);
    double span = 0;
    for (const KeyframeContact& a : cs)
      for (const KeyframeContact& b : cs) span = std::max(span, (a.p_O - b.p_O).norm());
    CHECK(span >= length - 1e-3);
    for (const KeyframeContact& c : cs) {
      CHECK(c.part == BodyPart::table);
      const Vec3<double> p_W = X * c.p_O;
      CHECK(std::abs(p_W.z()) < 1e-9);                               // on the table top
      CHECK((c.p_P - p_W).norm() < 1e-9);                            // the table's point under it
      CHECK((X.R * c.n_O - Vec3<double>(0, 0, -1)).norm() < 1e-12);  // out of the object, down
      CHECK((c.R_PO - X.R).norm() < 1e-12);                          // the table's frame is the world's
      CHECK(std::abs(c.distance) < 1e-9);
      // a point of the object's surface
      const RigidTransform<double> X_WM = object.X_WM;
      CHECK(std::abs(nearest_point(object.model, X_WM, p_W).signed_distance) < 1e-6);
    }
    // posed elsewhere (lifted 3 mm), the same object points with the table points under them on
    // the table top, 3 mm away
    RigidTransform<double> Y = X;
    Y.p += Vec3<double>(0.05, -0.02, 0.003);
    const std::vector<KeyframeContact> moved = detail::resting_table_contacts(object, Y);
    for (std::size_t i = 0; i < cs.size(); ++i) {
      CHECK((moved[i].p_O - cs[i].p_O).norm() < 1e-12);
      CHECK((moved[i].p_P - (Y * cs[i].p_O - Vec3<double>(0, 0, 0.003))).norm() < 1e-9);
      CHECK(moved[i].p_P.z() == 0);
      CHECK(moved[i].distance == doctest::Approx(0.003));
    }
  }
}

TEST_CASE("rest_on_table_contacts: the mapped table contacts give way to the object's own and keep their depth") {
  ObjectModel m;
  m.primitives = {Cylinder{0.016, 0.45}};
  m.placement.rpy = Vec3<double>(std::numbers::pi / 2, 0, 0);
  const PlacedObject object = place_on_table(m);
  const RigidTransform<double> X = object.X_WO();
  // the template's: 14 cm from where this object rests, one deepened by 7.2.2
  Keyframe k;
  KeyframeContact far;
  far.part = BodyPart::table;
  far.p_O = Vec3<double>(0, -0.018, 0.33);
  far.p_P = X * far.p_O + Vec3<double>(0.14, 0, 0);
  k.contacts = {far, far};
  k.contacts[1].desired_distance = -0.004;
  k.contacts.push_back(contact_near(object, X, object.com_W() + Vec3<double>(0, 0.1, 0.05), Mat3<double>::Identity(),
                                    BodyPart::left_upper_arm));
  const KeyframeContact arm = k.contacts.back();
  detail::rest_on_table_contacts(k, object, X);
  int table = 0;
  for (const KeyframeContact& c : k.contacts) {
    if (c.part != BodyPart::table) continue;
    ++table;
    CHECK((c.p_P - X * c.p_O).norm() < 1e-9);
    CHECK(c.desired() == doctest::Approx(-0.004));
  }
  CHECK(table == static_cast<int>(detail::resting_table_contacts(object, X).size()));
  CHECK(k.contacts.size() == static_cast<std::size_t>(table) + 1);  // the arm's contact kept
  CHECK(std::ranges::count_if(k.contacts,
                              [](const KeyframeContact& c) { return c.part == BodyPart::left_upper_arm; }) == 1);

  // a keyframe without table contacts (the object held off the table) gains none
  Keyframe held;
  held.contacts.push_back(arm);
  detail::rest_on_table_contacts(held, object, X);
  CHECK(held.contacts.size() == 1);
}

}  // namespace adjustment_reanchor_contacts_test
