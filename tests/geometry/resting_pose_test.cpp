// Settling on the table by quasi-static tipping, checked by physical reasoning and against an
// independent contact oracle built from the exact shapes.
#include <doctest/doctest.h>

#include <numbers>

#include "geometry_oracles.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/geometry/resting_pose.hpp"

namespace geometry_resting_pose_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::contact_points;
using wbgrasp::test::inside_support;
using V = Vec3<double>;

namespace {

template <class T>
ObjectModelTpl<T> model_of(std::vector<PrimitiveTpl<T>> prims, Vec3<T> rpy = Vec3<T>::Zero()) {
  ObjectModelTpl<T> m;
  m.name = "test";
  m.primitives = std::move(prims);
  m.placement.rpy = rpy;
  return m;
}

double deg(double d) { return d * std::numbers::pi / 180; }

double lowest_z(const ObjectModel& m, const RigidTransform<double>& X_WM) { return bounding_box(m, X_WM).min().z(); }

}  // namespace

TEST_CASE_TEMPLATE("rest_on_table: a box standing on its face stays, placement untouched", T, float, double) {
  auto m = model_of<T>({BoxTpl<T>{Vec3<T>(T(0.05), T(0.08), T(0.12))}}, Vec3<T>(T(0), T(0), T(0.3)));
  m.placement.position_xy = {T(0.05), T(0.33)};
  const auto r = rest_on_table(m);
  CHECK_FALSE(r.tipped);
  CHECK(r.converged);
  CHECK(r.steps == 0);
  CHECK(r.placement.rpy == m.placement.rpy);
  CHECK(r.placement.position_xy == m.placement.position_xy);
  CHECK(r.support_polygon.size() == 4);
  CHECK(r.support_margin == doctest::Approx(0.05).epsilon(1e-4));  // half the short edge
  CHECK(r.X_WM.p.z() == doctest::Approx(0.12));
}

TEST_CASE_TEMPLATE("rest_on_table: a thin board tilted onto its thin edge tips to lie flat on its big face", T, float,
                   double) {
  // 30 cm wide, 20 cm tall, 1 cm thick; leaning 10 deg about x it stands on one long bottom edge
  // with its centre of mass 1.2 cm beyond it, so it falls onto its big face.
  auto m = model_of<T>({BoxTpl<T>{Vec3<T>(T(0.15), T(0.005), T(0.1))}}, Vec3<T>(T(deg(10)), T(0), T(0)));
  const auto r = rest_on_table(m);
  CHECK(r.tipped);
  CHECK(r.converged);
  CHECK(r.steps == 1);
  const Mat3<T> R = r.X_WM.R;
  CHECK(std::abs(R.col(1).z()) == doctest::Approx(1).epsilon(1e-5));  // thickness vertical
  ObjectModelTpl<T> rested = m;
  rested.placement = r.placement;
  const Vec3<T> com = r.X_WM * mass_properties(rested).com;
  CHECK(com.z() == doctest::Approx(0.005).epsilon(1e-4));
  CHECK(bounding_box(rested, r.X_WM).min().z() == doctest::Approx(0).epsilon(1e-5));
  CHECK(r.support_polygon.size() == 4);
  CHECK(r.support_margin == doctest::Approx(0.1).epsilon(1e-3));  // half its 20 cm height
  // it turned about the bottom edge toward -y, the way it leant
  CHECK(com.y() < T(0.30) - T(0.01));
}

TEST_CASE("rest_on_table: an upright thin board balanced on its 1 cm edge face stays") {
  auto m = model_of<double>({Box{V(0.15, 0.005, 0.1)}});
  const auto r = rest_on_table(m);
  CHECK_FALSE(r.tipped);
  CHECK(r.support_margin == doctest::Approx(0.005));
}

TEST_CASE("rest_on_table: a cube resting on an edge falls back onto the nearer face") {
  for (double roll : {20.0, 30.0, -35.0, 60.0}) {
    CAPTURE(roll);
    auto m = model_of<double>({Box{V(0.05, 0.05, 0.05)}}, V(deg(roll), 0, 0));
    const auto r = rest_on_table(m);
    CHECK(r.tipped);
    CHECK(r.steps == 1);
    // one face down: some box axis is vertical, and the centre is 5 cm up
    const Mat3<double> R = r.X_WM.R;
    CHECK(R.cwiseAbs().row(2).maxCoeff() == doctest::Approx(1).epsilon(1e-9));
    CHECK((r.X_WM * V::Zero()).z() == doctest::Approx(0.05));
    // it turned back through less than 45 deg: the face that was nearer the table is down
    const double turned =
        std::acos(std::clamp((rotation_from_rpy(m.placement.rpy).transpose() * R).trace() / 2 - 0.5, -1.0, 1.0));
    CHECK(turned == doctest::Approx(deg(std::abs(roll) <= 45 ? std::abs(roll) : 90 - std::abs(roll))).epsilon(1e-9));
  }
}

TEST_CASE("rest_on_table: a horizontal dumbbell of a big ball and a thin rod tilts until the rod's end touches") {
  // Ball r = 6 cm at the bottom of the stack, rod r = 1 cm, 20 cm long; laid along world x.
  auto m = model_of<double>({Sphere{0.06}, Cylinder{0.01, 0.10}}, V(0, deg(90), 0));
  const auto r = rest_on_table(m);
  REQUIRE(r.tipped);
  CHECK(r.converged);
  // Rolling on the ball, the rod's far rim point (0.26 m out, 1 cm below the axis) reaches the
  // table when 0.2602 sin(2.20 deg + tilt) = 0.06: tilt = 11.13 deg.
  const V axis = r.X_WM.R.col(2);
  const double tilt = std::asin(-axis.z()) * 180 / std::numbers::pi;
  CHECK(tilt == doctest::Approx(11.13).epsilon(0.1));
  // both the ball and the rod's end touch the table
  ObjectModel rested = m;
  rested.placement = r.placement;
  const auto X_MP = primitive_poses(rested);
  const double ball_z = (r.X_WM * X_MP[0]).p.z() - 0.06;
  CHECK(ball_z == doctest::Approx(0).epsilon(1e-9));
  const RigidTransform<double> X_Wrod = r.X_WM * X_MP[1];
  const double rod_z = X_Wrod.p.z() - std::abs(X_Wrod.R.col(2).z()) * 0.10 - 0.01 * X_Wrod.R.col(2).head<2>().norm();
  CHECK(std::abs(rod_z) < 1e-3);
  const V com = r.X_WM * mass_properties(rested).com;
  CHECK(inside_support(contact_points(rested, r.X_WM, 1e-3), com, 1e-4));
  CHECK(r.support_margin == doctest::Approx(0).scale(1));  // neutral: it is symmetric about its line
  CHECK_FALSE(rest_on_table(rested).tipped);
}

TEST_CASE("rest_on_table: a lying cylinder stays (neutral on its contact line)") {
  for (double yaw : {0.0, 0.4, -1.1}) {
    auto m = model_of<double>({Cylinder{0.03, 0.1}}, V(0, deg(90), yaw));
    const auto r = rest_on_table(m);
    CHECK_FALSE(r.tipped);
    CHECK(r.support_margin == doctest::Approx(0).scale(1));
    CHECK(r.support_polygon.size() == 2);
  }
}

TEST_CASE("rest_on_table: a lone ball stays, and so does a ball on a flat-bottomed stand") {
  CHECK_FALSE(rest_on_table(model_of<double>({Sphere{0.05}}, V(0.3, -0.2, 1.0))).tipped);
  CHECK_FALSE(rest_on_table(model_of<double>({Cylinder{0.02, 0.01}, Sphere{0.08}})).tipped);
}

TEST_CASE("rest_on_table: a hammer lying on its head stays, its handle in the air") {
  // Head: 10 cm cube; handle r = 1 cm, 30 cm long. The centre of mass is 1.7 cm from the head's
  // centre along the handle, inside the head's 5 cm half-width.
  auto m = model_of<double>({Box{V(0.05, 0.05, 0.05)}, Cylinder{0.01, 0.15}}, V(0, deg(90), 0.2));
  const auto r = rest_on_table(m);
  CHECK_FALSE(r.tipped);
  CHECK(r.support_margin == doctest::Approx(0.05 - 0.0172).epsilon(0.02));
}

TEST_CASE("rest_on_table: a ball on a stick with a small box at its end rolls until the box lands on an edge") {
  // Along y: ball r = 6 cm, stick r = 1 cm, 10 cm long, box 6 cm. The box hangs 3 cm above the
  // table; the object rolls on the ball toward it. Turned about its line by 20 deg, the box first
  // lands on one corner, then turns about the line from the ball's centre to that corner until a
  // second corner lands.
  for (double roll_about_line : {0.0, 20.0}) {
    CAPTURE(roll_about_line);
    const Mat3<double> R =
        (Eigen::AngleAxisd(deg(roll_about_line), V::UnitY()) * Eigen::AngleAxisd(-std::numbers::pi / 2, V::UnitX()))
            .toRotationMatrix();
    auto m = model_of<double>({Sphere{0.06}, Cylinder{0.01, 0.05}, Box{V(0.03, 0.03, 0.03)}}, rpy_from_rotation(R));
    const auto r = rest_on_table(m);
    CHECK(r.tipped);
    CHECK(r.converged);
    CHECK(r.steps == (roll_about_line == 0 ? 1 : 2));
    ObjectModel rested = m;
    rested.placement = r.placement;
    CHECK(lowest_z(rested, r.X_WM) == doctest::Approx(0).scale(1));
    const auto X_MP = primitive_poses(rested);
    CHECK((r.X_WM * X_MP[0]).p.z() == doctest::Approx(0.06));  // the ball touches
    const auto contacts = contact_points(rested, r.X_WM, 1e-9);
    CHECK(contacts.size() == 3);  // the ball and two corners of the box
    const V com = r.X_WM * mass_properties(rested).com;
    CHECK(inside_support(contacts, com, 0));
    CHECK(r.support_margin > 0.001);
    CHECK_FALSE(rest_on_table(rested).tipped);
  }
}

TEST_CASE("rest_on_table: the result round-trips through the placement and respects the step cap") {
  auto m = model_of<double>({Sphere{0.06}, Cylinder{0.01, 0.10}}, V(0, deg(90), 0.3));
  const auto r = rest_on_table(m);
  ObjectModel rested = m;
  rested.placement = r.placement;
  const auto again = rest_on_table(rested);
  CHECK_FALSE(again.tipped);  // a rested object rests
  CHECK((table_pose(rested).R - r.X_WM.R).norm() < 1e-12);
  CHECK((r.X_WM * mass_properties(rested).com).head<2>().isApprox(r.placement.position_xy, 1e-12));

  RestRequest capped;
  capped.max_steps = 0;
  const auto c = rest_on_table(m, capped);
  CHECK_FALSE(c.converged);
  CHECK_FALSE(c.tipped);
  CHECK(c.support_margin < 0);
}

TEST_CASE("rest_on_table: random objects come to rest with the lowest point on the table, COM over the support") {
  RandomObjectSettings s;
  s.eliminate_unstable = false;
  int tipped = 0;
  for (int i = 0; i < 100; ++i) {
    CAPTURE(i);
    // start from the drawn orientation before settling
    RandomObjectDraw d = random_object(s, 2024, i);
    ObjectModel start = d.model;
    start.placement.rpy = d.start_rpy;
    const RestResult r = rest_on_table(start);
    tipped += r.tipped;
    CHECK(r.converged);
    CHECK(r.support_margin >= -1e-6);
    ObjectModel rested = start;
    rested.placement = r.placement;
    CHECK(lowest_z(rested, r.X_WM) == doctest::Approx(0).scale(1));
    const V com = r.X_WM * mass_properties(rested).com;
    CHECK(inside_support(contact_points(rested, r.X_WM, 1e-4), com, 1e-3));
    CHECK(com.z() <= (table_pose(start) * mass_properties(start).com).z() + 1e-12);  // tipping only lowers it
    CHECK_FALSE(rest_on_table(rested).tipped);
  }
  CHECK(tipped > 10);  // about 3 in 10 tip
}

}  // namespace geometry_resting_pose_test
