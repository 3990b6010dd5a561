#include "wbgrasp/adaptation/normalized_coordinates.hpp"

#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "../geometry/geometry_oracles.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/surface_point.hpp"

namespace adaptation_normalized_coordinates_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::Rng;

namespace {

constexpr double kSqrt2 = std::numbers::sqrt2;

/// The group of a one-primitive model whose object frame is taken as its model frame (X_MO = I):
/// the primitive centred at the origin with its own axes. Figure 6.7 is about the DNC alone, not
/// about which object frame 3.4.2 would pick for the box.
template <Scalar S = double>
GroupShapeTpl<S> lone(const PrimitiveTpl<S>& p, const RigidTransform<S>& X_MO = {}) {
  ObjectModelTpl<S> m;
  m.primitives = {p};
  return group_shape(m, X_MO, PrimitiveRun{0, 0});
}

template <Scalar S>
double tol_of() {
  return std::is_same_v<S, float> ? 2e-6 : 1e-12;  // metres, for objects of about 0.1 m
}

template <Scalar S>
double dist(const Vec3<S>& a, const Vec3<double>& b) {
  return (a.template cast<double>() - b).norm();
}

/// The 24 rotations that are signed permutations.
std::vector<Mat3<double>> signed_permutations() {
  std::vector<Mat3<double>> out;
  const std::array<std::array<int, 3>, 6> perms{{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Mat3<double> R = Mat3<double>::Zero();
      for (int i = 0; i < 3; ++i) R(i, p[static_cast<std::size_t>(i)]) = (signs >> i) & 1 ? -1.0 : 1.0;
      if (R.determinant() > 0) out.push_back(R);
    }
  return out;
}

/// A uniformly random point on a primitive's surface (its own frame) and the outward normal there.
struct SurfacePoint {
  Vec3<double> p, n;
};
SurfacePoint random_surface_point(const Sphere& s, Rng& rng) {
  const Vec3<double> u = rng.unit();
  return {s.radius * u, u};
}
SurfacePoint random_surface_point(const Box& b, Rng& rng) {
  const Vec3<double> h = b.half_extents;
  const int axis = rng.integer(0, 2);
  const double side = rng.integer(0, 1) ? 1.0 : -1.0;
  Vec3<double> p = rng.in_box(h), n = Vec3<double>::Zero();
  p[axis] = side * h[axis];
  n[axis] = side;
  return {p, n};
}
SurfacePoint random_surface_point(const Cylinder& c, Rng& rng) {
  const double a = rng.uniform(0, 2 * std::numbers::pi);
  if (rng.uniform(0, 1) < 0.6)
    return {Vec3<double>(c.radius * std::cos(a), c.radius * std::sin(a), rng.uniform(-c.half_length, c.half_length)),
            Vec3<double>(std::cos(a), std::sin(a), 0)};
  const double rho = c.radius * std::sqrt(rng.uniform(0, 1)), side = rng.integer(0, 1) ? 1.0 : -1.0;
  return {Vec3<double>(rho * std::cos(a), rho * std::sin(a), side * c.half_length), Vec3<double>(0, 0, side)};
}

/// A pose of the object frame in the model frame as 3.4.2 produces them: a signed permutation
/// and an offset.
RigidTransform<double> random_frame(Rng& rng) {
  const auto perms = signed_permutations();
  return {perms[static_cast<std::size_t>(rng.integer(0, static_cast<int>(perms.size()) - 1))],
          rng.in_box(Vec3<double>::Constant(0.2))};
}

/// Maps 200 random surface points of a random posed primitive to themselves, and checks
/// point_from_normalized against surface_point.hpp's independent ray exits for random directions.
template <class Shape>
void check_round_trip(std::uint64_t seed) {
  Rng rng(seed);
  int n = 0;
  for (int shape = 0; shape < 4; ++shape) {
    const Shape s = test::random_shape<Shape>::make(rng, 0.01, 0.4);
    const GroupShape g = lone<double>(s, random_frame(rng));
    const RigidTransform<double>& X_OP = g.X_OP.front();
    const double size = test::shape_size(s);
    for (int i = 0; i < 50; ++i, ++n) {
      const SurfacePoint sp = random_surface_point(s, rng);
      const Vec3<double> p_O = X_OP * sp.p, n_O = X_OP.R * sp.n;
      const NearestPoint<double> r = map_contact(g, g, Mat3<double>::Identity(), p_O);
      CHECK((r.point - p_O).norm() <= 1e-12);
      CHECK((r.normal - n_O).norm() <= 1e-12);
      CHECK(r.primitive == 0);
      CHECK(r.signed_distance == 0.0);
      CHECK(r.exact);
      // Any direction: the point is surface_point_in_direction's along d scaled by the box, the
      // normal is outward (a step out leaves the shape, a step in enters it).
      const Vec3<double> d = rng.unit();
      const NearestPoint<double> q = point_from_normalized(g, d);
      const Vec3<double> expected = surface_point_in_direction(s, X_OP, Vec3<double>(d.cwiseProduct(g.box.sizes())));
      CHECK((q.point - expected).norm() <= 1e-12);
      const Vec3<double> x_P = X_OP.inverse() * q.point, n_P = X_OP.R.transpose() * q.normal;
      CHECK(std::abs(test::implicit(s, x_P)) <= 1e-12);
      CHECK(test::implicit(s, Vec3<double>(x_P + 1e-4 * size * n_P)) > 0);
      CHECK(test::implicit(s, Vec3<double>(x_P - 1e-4 * size * n_P)) < 0);
      CHECK(std::abs(q.normal.norm() - 1) <= 1e-12);
    }
  }
  CHECK(n == 200);
}

}  // namespace

// ---- Figure 6.7: a contact on the top edge of a cylinder carried to a box ---------------------
//
// Cylinder r = 0.03, length 0.1 (axis z): bounding box b = (0.06, 0.06, 0.10).
// Box of full size b' = (0.2, 0.1, 0.06), half (0.1, 0.05, 0.03).
//
// Top rim (0.03, 0, 0.05): s = (0.5, 0, 0.5), d = (1, 0, 1)/sqrt2. On the box v = d .* b' is
// along (0.2, 0, 0.06); the ray leaves the box at t_x = 0.1/0.2 = t_z = 0.03/0.06 = 0.5, both
// faces at once: the middle of the top +x edge, (0.1, 0, 0.03), normal the edge bisector
// (1, 0, 1)/sqrt2.
//
// Rim at 45 degrees (r/sqrt2, r/sqrt2, h/2): s = (1/(2 sqrt2), 1/(2 sqrt2), 1/2), so d is along
// (1, 1, sqrt2): d = (1, 1, sqrt2)/2. v is along (0.2, 0.1, 0.06 sqrt2); the exits per axis are
// t_x = 0.1/0.2 = 0.5, t_y = 0.05/0.1 = 0.5, t_z = 0.03/(0.06 sqrt2) = 0.5/sqrt2 < 0.5, so the ray
// leaves through the top face, at 0.5/sqrt2 (0.2, 0.1, 0.06 sqrt2) = (0.1/sqrt2, 0.05/sqrt2, 0.03)
// = (0.070711, 0.035355, 0.03): on the top face's diagonal, 1/sqrt2 of the way to the corner,
// not at the corner (the cylinder's rim scales to the ellipse inscribed in the box's top face).
//
// Side point (0.03, 0, 0): d = (1, 0, 0), v along +x: the centre of the +x face, (0.1, 0, 0).
//
// Backwards, the box's top corner (0.1, 0.05, 0.03): d = (1, 1, 1)/sqrt3, v along
// (0.06, 0.06, 0.1) on the cylinder; the side is reached at t = 0.03/(0.06 sqrt2) = 1/(2 sqrt2)
// (in units of v), before the cap (t = 0.05/0.1 = 1/2), so the point is (0.06, 0.06, 0.1)/(2 sqrt2)
// = (r/sqrt2, r/sqrt2, (h/2)/sqrt2) = (0.021213, 0.021213, 0.035355) with normal (1, 1, 0)/sqrt2:
// on the side, 71% of the way up, not on the top edge as the thesis's text says ("if the contact
// point had been at say, the top right corner, the new contact point would lie on the cylinder's
// top edge"). The literal definition cannot reach the rim from a corner: the diagonal direction
// of the unit cube meets the inscribed cylinder's side at height 0.5/sqrt2.
TEST_CASE_TEMPLATE("normalized_coordinates: Figure 6.7, a cylinder's top edge maps to a box's top edge", S, float,
                   double) {
  const double tol = tol_of<S>();
  const GroupShapeTpl<S> cyl = lone<S>(CylinderTpl<S>{S(0.03), S(0.05)});
  const GroupShapeTpl<S> box = lone<S>(BoxTpl<S>{Vec3<S>(S(0.1), S(0.05), S(0.03))});
  const Mat3<S> I = Mat3<S>::Identity();
  CHECK(dist<S>(cyl.box.sizes(), Vec3<double>(0.06, 0.06, 0.1)) <= tol);

  SUBCASE("top rim on the x axis: the middle of the top +x edge") {
    const Vec3<S> p(S(0.03), S(0), S(0.05));
    CHECK(dist<S>(normalized_coordinates(cyl, p), Vec3<double>(1, 0, 1) / kSqrt2) <= tol);
    const NearestPoint<S> r = map_contact(cyl, box, I, p);
    CHECK(dist<S>(r.point, Vec3<double>(0.1, 0, 0.03)) <= tol);
    CHECK(r.normal.x() > S(0));
    CHECK(r.normal.z() > S(0));
    CHECK(dist<S>(r.normal, Vec3<double>(1, 0, 1) / kSqrt2) <= 10 * tol);
    CHECK(r.primitive == 0);
    CHECK(r.signed_distance == S(0));
    CHECK(r.exact);
  }
  SUBCASE("top rim at 45 degrees: the top face, 1/sqrt2 of the way along the diagonal to the corner") {
    const Vec3<S> p(S(0.03 / kSqrt2), S(0.03 / kSqrt2), S(0.05));
    CHECK(dist<S>(normalized_coordinates(cyl, p), Vec3<double>(1, 1, kSqrt2) / 2) <= tol);
    const NearestPoint<S> r = map_contact(cyl, box, I, p);
    CHECK(dist<S>(r.point, Vec3<double>(0.1 / kSqrt2, 0.05 / kSqrt2, 0.03)) <= tol);
    CHECK(dist<S>(r.normal, Vec3<double>::UnitZ()) <= tol);
  }
  SUBCASE("side point: the centre of the +x face") {
    const NearestPoint<S> r = map_contact(cyl, box, I, Vec3<S>(S(0.03), S(0), S(0)));
    CHECK(dist<S>(r.point, Vec3<double>(0.1, 0, 0)) <= tol);
    CHECK(dist<S>(r.normal, Vec3<double>::UnitX()) <= tol);
  }
  SUBCASE("backwards: the box's top corner lands on the cylinder's side, not its rim") {
    const Vec3<S> corner(S(0.1), S(0.05), S(0.03));
    CHECK(dist<S>(normalized_coordinates(box, corner), Vec3<double>(1, 1, 1) / std::sqrt(3.0)) <= tol);
    const NearestPoint<S> r = map_contact(box, cyl, I, corner);
    CHECK(dist<S>(r.point, Vec3<double>(0.03 / kSqrt2, 0.03 / kSqrt2, 0.05 / kSqrt2)) <= tol);
    CHECK(dist<S>(r.normal, Vec3<double>(1, 1, 0) / kSqrt2) <= tol);
  }
}

// ---- Figure 6.8: the sign's handle (one primitive) to the paddle's handle (two) ---------------
//
// The sign handle: a cylinder r = 0.0135, length 0.10, lying as the sign template lies
// (rpy 90, 0, -90 degrees). The paddle's handle: the first two primitives of
// examples/data/objects/paddle.json, a ball r = 0.02 at the bottom and a cylinder r = 0.015,
// length 0.12 on it, lying as the paddle lies (rpy 90, 0, 30 degrees). Model z: ball centre 0,
// cylinder centre 0.02 + 0.06 = 0.08, top 0.14, bottom -0.02; centre of mass
// c = 0.08 V_cyl / (V_ball + V_cyl) = 0.0574; the top is farther from it (0.0826 against 0.0774),
// so the object frame's z is the model z, origin at c. The group's box in O: x, y in +-0.02 (the
// ball), z from -0.02 - c to 0.14 - c; full sizes (0.04, 0.04, 0.16), centre z 0.06 - c.
//
// Mid-side of the sign handle (r, 0, 0): d = (1, 0, 0), the box point is (0.02, 0, 0.06 - c);
// the handle cylinder is nearest (0.005 away; the ball sqrt(0.02^2 + 0.06^2) - 0.02 = 0.043), so
// the contact is (0.015, 0, 0.06 - c) on primitive 1, normal +x, moved by 0.005 (not exact).
// Bottom cap centre (0, 0, -h/2): d = -z, the box point is the ball's bottom pole (0, 0, -0.02 - c),
// on primitive 0. Side points (r cos a, r sin a, z): s = (cos a / 2, sin a / 2, z / 0.1), v along
// (0.02 cos a, 0.02 sin a, 1.6 z); for a = 0 the ray meets the box's +x face at height 1.6 z above
// the box centre, the same fraction z / 0.05 of the half height as on the template; the cylinder
// keeps that height wherever it is nearest and spans it (z >= -0.025: box points at model z >= 0.02,
// where the ball is 0.0083 away). Lower down the ball is nearest; its points are all below the
// cylinder's, so the mapped height is monotone in the template height.
TEST_CASE("normalized_coordinates: Figure 6.8, the sign's handle maps to the paddle's ball and handle") {
  ObjectModel sign;
  sign.primitives = {Cylinder{0.0135, 0.05}};
  sign.placement.rpy = Vec3<double>(deg_to_rad(90.0), 0, deg_to_rad(-90.0));
  const PlacedObject sign_po = place_on_table(sign);
  const GroupShape from = group_shape(sign_po.model, sign_po.X_MO, {0, 0});

  ObjectModel paddle;
  paddle.primitives = {Sphere{0.02}, Cylinder{0.015, 0.06}};
  paddle.placement.rpy = Vec3<double>(deg_to_rad(90.0), 0, deg_to_rad(30.0));
  const PlacedObject paddle_po = place_on_table(paddle);
  const GroupShape to = group_shape(paddle_po.model, paddle_po.X_MO, {0, 1});

  const double v_ball = volume(Sphere{0.02}), v_cyl = volume(Cylinder{0.015, 0.06});
  const double c = 0.08 * v_cyl / (v_ball + v_cyl);
  CHECK(c == doctest::Approx(0.0574).epsilon(1e-3));
  REQUIRE((paddle_po.X_MO.R.col(2) - Vec3<double>::UnitZ()).norm() < 1e-12);  // O's z is the model z
  CHECK((paddle_po.X_MO.p - Vec3<double>(0, 0, c)).norm() < 1e-12);
  CHECK((to.box.sizes() - Vec3<double>(0.04, 0.04, 0.16)).norm() < 1e-12);
  CHECK((to.box.center() - Vec3<double>(0, 0, 0.06 - c)).norm() < 1e-12);
  CHECK((from.box.sizes() - Vec3<double>(0.027, 0.027, 0.1)).norm() < 1e-12);
  CHECK(from.centre().norm() < 1e-12);
  const Mat3<double> I = Mat3<double>::Identity();

  SUBCASE("mid-side maps onto the handle cylinder's side") {
    const NearestPoint<double> r = map_contact(from, to, I, Vec3<double>(0.0135, 0, 0));
    CHECK(r.primitive == 1);
    CHECK((r.point - Vec3<double>(0.015, 0, 0.06 - c)).norm() < 1e-12);
    CHECK((r.normal - Vec3<double>::UnitX()).norm() < 1e-12);
    CHECK(r.signed_distance == doctest::Approx(0.005));
    CHECK_FALSE(r.exact);
  }
  SUBCASE("bottom cap centre maps onto the ball's bottom, top cap centre onto the handle's top") {
    const NearestPoint<double> bottom = map_contact(from, to, I, Vec3<double>(0, 0, -0.05));
    CHECK(bottom.primitive == 0);
    CHECK((bottom.point - Vec3<double>(0, 0, -0.02 - c)).norm() < 1e-12);
    CHECK((bottom.normal + Vec3<double>::UnitZ()).norm() < 1e-12);
    CHECK(bottom.exact);
    const NearestPoint<double> top = map_contact(from, to, I, Vec3<double>(0, 0, 0.05));
    CHECK(top.primitive == 1);
    CHECK((top.point - Vec3<double>(0, 0, 0.14 - c)).norm() < 1e-12);
    CHECK((top.normal - Vec3<double>::UnitZ()).norm() < 1e-12);
  }
  SUBCASE("side points keep their side and their order along the axis") {
    const double r0 = 0.0135;
    for (double deg : {0.0, 60.0, 135.0, 200.0, 290.0}) {
      const double a = deg_to_rad(deg);
      double last_z = -1;
      int last_prim = 0;
      for (int k = 0; k <= 20; ++k) {
        const double z = -0.05 + 0.1 * k / 20;
        const NearestPoint<double> r = map_contact(from, to, I, Vec3<double>(r0 * std::cos(a), r0 * std::sin(a), z));
        CAPTURE(deg);
        CAPTURE(k);
        for (int i = 0; i < 2; ++i) {
          const double t = i == 0 ? std::cos(a) : std::sin(a);
          if (std::abs(t) > 1e-9)
            CHECK(r.point[i] * t > 0);
          else
            CHECK(std::abs(r.point[i]) < 1e-12);
        }
        CHECK(r.point.z() >= last_z - 1e-12);
        CHECK(r.primitive >= last_prim);
        last_z = r.point.z();
        last_prim = r.primitive;
        if (deg == 0.0 && z >= -0.025) {  // on the cylinder, at the same relative height
          CHECK(r.primitive == 1);
          CHECK((r.point.z() - (0.06 - c)) / 0.08 == doctest::Approx(z / 0.05).epsilon(1e-12));
        }
        if (k == 0) CHECK(r.primitive == 0);
        if (k == 20) CHECK(r.primitive == 1);
      }
    }
  }
}

// ---- Figure 6.9: a hammer (the palm-top template) to a box, with both groupings -------------
//
// Hammer: a handle cylinder r = 0.015, length 0.25, with a box head 0.1 x 0.03 x 0.03 (long
// along model x) on top. It lies along world x (pitch 90 degrees: model z to world +x) with its
// head standing on end (model x vertical), which is what the thesis describes: the bounding box
// reaches 0.05 above and below the handle's axis (the head), so it is "far away from the top of
// the handle", while across the handle it is the head's 0.03, which is the handle's diameter: "it
// touches the sides of the handle". (Lying on the side of its head instead, the head's 0.03
// thickness would be the handle's diameter again and the box top would touch the handle top.)
//
// Model z: handle centre 0, head centre 0.14; centre of mass 0.14 V_head / (V_handle + V_head) =
// 0.04725. The whole-hammer box spans model z from -0.125 to 0.155 (0.28 long, centre 0.015);
// the contact, on top of the handle at mid-length (model z = 0), is 0.015 from the box centre
// toward the handle's end, 0.015 below the box top (the head) and 0.015 from either side face.
// The nearest box-surface point is on a side face (the two tie; nearest_point takes the + face of
// the object frame's x axis), so in world terms the DNC is along
//   (-0.015/0.28, +-0.015/0.03, 0.015/0.1) = (-0.05357, +-0.5, 0.15)   (world x, y, z)
// and on the box lying flat (0.2 x 0.08 x 0.06, long along world x), lined up with the hammer
// (the relative rotation that keeps world directions, a signed permutation), v is along
//   (-0.05357 * 0.2, +-0.5 * 0.08, 0.15 * 0.06) = (-0.010714, +-0.04, 0.009):
// the ray leaves through the side face y = +-0.04 (t = 1 against 9.3 for x and 3.3 for z), at
// box centre + (-0.010714, +-0.04, 0.009), with a horizontal normal: "the contact point on the box
// is on the side of the box rather than on top".
// With only the handle as the group (a single primitive, centred at mid-length), the contact is
// straight up from the centre: d = up, and on the box v = up: the centre of the top face.
TEST_CASE("normalized_coordinates: Figure 6.9, the hammer's handle-top contact goes to the box's side or top") {
  ObjectModel hammer;
  hammer.primitives = {Cylinder{0.015, 0.125}, Box{Vec3<double>(0.05, 0.015, 0.015)}};
  hammer.placement.position_xy = {0.0, 0.30};
  hammer.placement.rpy = Vec3<double>(0, std::numbers::pi / 2, 0);
  const PlacedObject ham = place_on_table(hammer);

  ObjectModel box_m;
  box_m.primitives = {Box{Vec3<double>(0.1, 0.04, 0.03)}};
  box_m.placement.position_xy = {0.2, 0.35};
  const PlacedObject box = place_on_table(box_m);

  const RigidTransform<double> X_WO_h = ham.X_WO(), X_WO_b = box.X_WO();
  // The lined-up rotation: template object-frame vectors to new object-frame vectors, keeping
  // world directions. Both frames are world-aligned here, so it is a signed permutation.
  const Mat3<double> R = X_WO_b.R.transpose() * X_WO_h.R;
  for (int i = 0; i < 3; ++i) {
    CHECK(std::abs(R.row(i).cwiseAbs().sum() - 1) < 1e-12);
    CHECK(std::abs(R.row(i).cwiseAbs().maxCoeff() - 1) < 1e-12);
  }

  // The contact: on top of the handle, at mid-length.
  const Vec3<double> handle_centre_W = ham.X_WM * Vec3<double>::Zero();
  CHECK(handle_centre_W.z() == doctest::Approx(0.05));  // the head stands 0.1 tall on the table
  const Vec3<double> p_W = handle_centre_W + Vec3<double>(0, 0, 0.015);
  const Vec3<double> p_O = X_WO_h.inverse() * p_W;
  CHECK(std::abs(nearest_point(ham.model, ham.X_WM, p_W).signed_distance) < 1e-12);

  const GroupShape whole = group_shape(ham.model, ham.X_MO, {0, 1});
  const GroupShape handle = group_shape(ham.model, ham.X_MO, {0, 0});
  const GroupShape target = group_shape(box.model, box.X_MO, {0, 0});
  const Vec3<double> box_centre_W(0.2, 0.35, 0.03);
  CHECK((X_WO_b.p - box_centre_W).norm() < 1e-12);

  SUBCASE("the whole hammer as one group: the contact goes to a side face of the box") {
    CHECK((X_WO_h.R * whole.box.sizes()).cwiseAbs().isApprox(Vec3<double>(0.28, 0.03, 0.1), 1e-12));
    const Vec3<double> d_W = X_WO_h.R * normalized_coordinates(whole, p_O);
    const double side = d_W.y() > 0 ? 1.0 : -1.0;
    CHECK((d_W - Vec3<double>(-0.015 / 0.28, side * 0.5, 0.15).normalized()).norm() < 1e-12);
    const NearestPoint<double> r = map_contact(whole, target, R, p_O);
    const Vec3<double> n_W = X_WO_b.R * r.normal, x_W = X_WO_b * r.point;
    CHECK(std::abs(n_W.z()) < 1e-12);  // horizontal: a side face
    CHECK((n_W - side * Vec3<double>::UnitY()).norm() < 1e-12);
    CHECK((x_W - box_centre_W - Vec3<double>(-0.015 / 0.28 * 0.2, side * 0.04, 0.009)).norm() < 1e-12);
    CHECK(r.signed_distance == 0.0);
  }
  SUBCASE("only the handle as the group: the contact goes to the top face of the box") {
    CHECK((X_WO_h.R * normalized_coordinates(handle, p_O) - Vec3<double>::UnitZ()).norm() < 1e-12);
    const NearestPoint<double> r = map_contact(handle, target, R, p_O);
    const Vec3<double> n_W = X_WO_b.R * r.normal, x_W = X_WO_b * r.point;
    CHECK((n_W - Vec3<double>::UnitZ()).norm() < 1e-12);  // up: the top face
    CHECK((x_W - Vec3<double>(0.2, 0.35, 0.06)).norm() < 1e-12);
  }
}

// ---- round trips -------------------------------------------------------------------------------

TEST_CASE("normalized_coordinates: a sphere mapped to itself keeps 200 random surface points") {
  check_round_trip<Sphere>(601);
}
TEST_CASE("normalized_coordinates: a cylinder mapped to itself keeps 200 random surface points") {
  check_round_trip<Cylinder>(602);
}
TEST_CASE("normalized_coordinates: a box mapped to itself keeps 200 random surface points") {
  check_round_trip<Box>(603);
}

TEST_CASE("normalized_coordinates: box corners and edges and cylinder rims map to themselves with bisector normals") {
  const GroupShape box = lone<double>(Box{Vec3<double>(0.1, 0.04, 0.025)});
  const GroupShape cyl = lone<double>(Cylinder{0.03, 0.07});
  const Mat3<double> I = Mat3<double>::Identity();
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0})
      for (double sz : {-1.0, 1.0}) {
        const Vec3<double> corner(sx * 0.1, sy * 0.04, sz * 0.025);
        const NearestPoint<double> r = map_contact(box, box, I, corner);
        CHECK((r.point - corner).norm() < 1e-12);
        CHECK((r.normal - Vec3<double>(sx, sy, sz) / std::sqrt(3.0)).norm() < 1e-12);
        const Vec3<double> edge(sx * 0.1, 0.013, sz * 0.025);
        const NearestPoint<double> e = map_contact(box, box, I, edge);
        CHECK((e.point - edge).norm() < 1e-12);
        CHECK((e.normal - Vec3<double>(sx, 0, sz) / kSqrt2).norm() < 1e-12);
      }
  for (double deg = 0; deg < 360; deg += 37) {
    const double a = deg_to_rad(deg);
    for (double sz : {-1.0, 1.0}) {
      const Vec3<double> rim(0.03 * std::cos(a), 0.03 * std::sin(a), sz * 0.07);
      const NearestPoint<double> r = map_contact(cyl, cyl, I, rim);
      CHECK((r.point - rim).norm() < 1e-12);
      CHECK((r.normal - Vec3<double>(std::cos(a), std::sin(a), sz) / kSqrt2).norm() < 1e-12);
    }
  }
}

TEST_CASE("normalized_coordinates: a group that fills its box (two stacked equal boxes) maps to itself") {
  ObjectModel m;
  m.primitives = {Box{Vec3<double>(0.06, 0.03, 0.02)}, Box{Vec3<double>(0.06, 0.03, 0.05)}};
  Rng rng(604);
  const GroupShape g = group_shape(m, random_frame(rng), {0, 1});
  REQUIRE_FALSE(g.single());
  const Box hull{Vec3<double>(0.06, 0.03, 0.07)};      // the union, centred at model z = 0.05
  const RigidTransform<double> X_OM = g.X_OP.front();  // primitive 0 sits at the model origin
  for (int i = 0; i < 200; ++i) {
    const SurfacePoint sp = random_surface_point(hull, rng);
    const Vec3<double> p_O = X_OM * Vec3<double>(sp.p + Vec3<double>(0, 0, 0.05));
    const NearestPoint<double> r = map_contact(g, g, Mat3<double>::Identity(), p_O);
    CHECK((r.point - p_O).norm() < 1e-12);
    CHECK((r.normal - X_OM.R * sp.n).norm() < 1e-12);
    CHECK(r.exact);
    CHECK(std::abs(r.signed_distance) < 1e-12);
    CHECK(r.primitive == (sp.p.z() + 0.05 < 0.02 ? 0 : 1));
  }
}

TEST_CASE("normalized_coordinates: mapped to its copy turned by a signed permutation, a point turns with it") {
  Rng rng(605);
  const std::vector<Primitive> shapes{Box{Vec3<double>(0.1, 0.04, 0.025)}, Cylinder{0.03, 0.08}};
  // 90 degrees about z, 90 degrees about x, and the cyclic x -> y -> z.
  std::vector<Mat3<double>> turns(3);
  turns[0] << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  turns[1] << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  turns[2] << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  for (const Primitive& prim : shapes)
    for (const Mat3<double>& R : turns) {
      const GroupShape g1 = lone<double>(prim);
      // Frame O2 with p_O2 = R p_O1: X_MO2 = X_MO1 X_O1O2 = (R^T, 0).
      const GroupShape g2 = lone<double>(prim, RigidTransform<double>{R.transpose(), Vec3<double>::Zero()});
      CHECK((g2.box.sizes() - R.cwiseAbs() * g1.box.sizes()).norm() < 1e-12);
      for (int i = 0; i < 200; ++i) {
        const SurfacePoint sp = std::visit([&](const auto& s) { return random_surface_point(s, rng); }, prim);
        const NearestPoint<double> r = map_contact(g1, g2, R, sp.p);
        CHECK((r.point - R * sp.p).norm() < 1e-12);
        CHECK((r.normal - R * sp.n).norm() < 1e-12);
      }
    }
}

// ---- degenerate input --------------------------------------------------------------------------

TEST_CASE("normalized_coordinates: centres, far points and flat boxes give finite answers") {
  const Mat3<double> I = Mat3<double>::Identity();
  ObjectModel two;
  two.primitives = {Sphere{0.02}, Cylinder{0.015, 0.06}};
  const GroupShape multi = group_shape(two, RigidTransform<double>{}, {0, 1});
  const std::vector<GroupShape> groups{lone<double>(Sphere{0.05}),
                                       lone<double>(Box{Vec3<double>(0.1, 0.04, 0.025)}),
                                       lone<double>(Cylinder{0.03, 0.08}),
                                       multi,
                                       lone<double>(Box{Vec3<double>(0.1, 0.05, 0.0)}),
                                       lone<double>(Box{Vec3<double>(0.1, 0.05, 1e-12)})};
  const auto on_surface = [](const GroupShape& g, const Vec3<double>& x) {
    double phi = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < g.primitives.size(); ++k)
      phi = std::min(phi, test::implicit(g.primitives[k], Vec3<double>(g.X_OP[k].inverse() * x)));
    return std::abs(phi) < 1e-12;
  };
  SUBCASE("the centre gives a unit vector (a single primitive's centre is first projected onto its surface)") {
    for (const GroupShape& g : groups) {
      const Vec3<double> d = normalized_coordinates(g, g.centre());
      CHECK(d.allFinite());
      CHECK(std::abs(d.norm() - 1) < 1e-12);
      CHECK(point_from_normalized(g, Vec3<double>::Zero()).point.allFinite());
      CHECK(std::abs(point_from_normalized(g, Vec3<double>::Zero()).normal.norm() - 1) < 1e-12);
    }
  }
  SUBCASE("every pair of groups, for centres, surface-ish, far and tiny points") {
    const std::vector<Vec3<double>> points{Vec3<double>::Zero(),         Vec3<double>(0, 0, 0.04),
                                           Vec3<double>(1e3, -2e3, 5e2), Vec3<double>(-1e-300, 0, 1e-300),
                                           Vec3<double>(0.1, 0.05, 0),   Vec3<double>(0.05, 0, 1e-13),
                                           Vec3<double>(0, 0, -1e8)};
    for (const GroupShape& a : groups)
      for (const GroupShape& b : groups)
        for (const Vec3<double>& p : points) {
          const Vec3<double> d = normalized_coordinates(a, p);
          CHECK(d.allFinite());
          CHECK(std::abs(d.norm() - 1) < 1e-12);
          const NearestPoint<double> r = map_contact(a, b, I, p);
          CHECK(r.point.allFinite());
          CHECK(r.normal.allFinite());
          CHECK(std::isfinite(r.signed_distance));
          CHECK(std::abs(r.normal.norm() - 1) < 1e-12);
          if (b.single()) CHECK(on_surface(b, r.point));
        }
  }
  SUBCASE("a flat box: its top face points map across it and into its plane") {
    const GroupShape& flat = groups[4];
    const NearestPoint<double> r = map_contact(groups[2], flat, I, Vec3<double>(0.03, 0, 0.08));  // rim
    CHECK((r.point - Vec3<double>(0.1, 0, 0)).norm() < 1e-12);  // the flat box's +x edge
    CHECK((r.normal - Vec3<double>::UnitX()).norm() < 1e-12);
    const NearestPoint<double> up = point_from_normalized(flat, Vec3<double>::UnitZ());
    CHECK(up.point.norm() < 1e-12);  // the centre is on the sheet
    CHECK((up.normal - Vec3<double>::UnitZ()).norm() < 1e-12);
  }
}

// ---- contacts on primitives left out of every group (6.2.2) ---------------------------------

// A cylinder (r 0.03, length 0.1), a ball (r 0.04) and another such cylinder, stacked: model z of
// the centres 0, 0.09, 0.18; the ball touches the lower cylinder's top cap (z 0.05) and the upper
// one's bottom cap (z 0.13) at its poles.
TEST_CASE("nearest_group: a contact on a left-out primitive goes to the nearest group") {
  ObjectModel m;
  m.primitives = {Cylinder{0.03, 0.05}, Sphere{0.04}, Cylinder{0.03, 0.05}};
  const PlacedObject po = place_on_table(m);
  const RigidTransform<double> X_OM = po.X_MO.inverse();
  const auto at = [&](double x, double y, double z) { return Vec3<double>(X_OM * Vec3<double>(x, y, z)); };
  const GroupShape g0 = group_shape(m, po.X_MO, {0, 0}), g2 = group_shape(m, po.X_MO, {2, 2});
  const GroupShape g01 = group_shape(m, po.X_MO, {0, 1});
  const double s60 = std::sin(deg_to_rad(60.0));

  SUBCASE("primitive_of") {
    CHECK(primitive_of(m, po.X_MO, at(0.03, 0, 0)) == 0);
    CHECK(primitive_of(m, po.X_MO, at(0, -0.04, 0.09)) == 1);
    CHECK(primitive_of(m, po.X_MO, at(0.01, 0, 0.23)) == 2);
    CHECK(primitive_of(m, po.X_MO, at(0, 0, 0.13)) == 1);  // the pole touching primitive 2: the lower index
    CHECK(primitive_of(ObjectModel{}, po.X_MO, at(0, 0, 0)) == -1);
  }
  SUBCASE("lower and upper hemisphere") {
    const std::vector<GroupShape> groups{g0, g2};
    // (0.0346, 0, 0.07): 0.0205 from the lower cylinder's rim, 0.060 from the upper one's.
    const Vec3<double> low = at(0.04 * s60, 0, 0.07), high = at(0.04 * s60, 0, 0.11);
    CHECK(primitive_of(m, po.X_MO, low) == 1);
    CHECK(nearest_group<double>(groups, m, po.X_MO, 1, low) == 0);
    CHECK(nearest_group<double>(groups, m, po.X_MO, 1, high) == 1);
    CHECK(nearest_group<double>(groups, m, po.X_MO, -1, high) == 1);
  }
  SUBCASE("the equator is as near to both: the lower run wins, in either order") {
    const Vec3<double> eq = at(0, 0.04, 0.09);
    CHECK(nearest_group(std::span<const GroupShape>(std::vector<GroupShape>{g0, g2}), m, po.X_MO, 1, eq) == 0);
    CHECK(nearest_group(std::span<const GroupShape>(std::vector<GroupShape>{g2, g0}), m, po.X_MO, 1, eq) == 1);
  }
  SUBCASE("touching two groups: the one nearest in model index") {
    const std::vector<GroupShape> groups{g01, g2};
    const Vec3<double> pole = at(0, 0, 0.13);
    CHECK(nearest_group<double>(groups, m, po.X_MO, 1, pole) == 0);
    CHECK(nearest_group<double>(groups, m, po.X_MO, 2, pole) == 1);
    CHECK(nearest_group<double>(groups, m, po.X_MO, -1, pole) == 0);  // primitive_of says 1
  }
  SUBCASE("no groups") { CHECK(nearest_group<double>(std::vector<GroupShape>{}, m, po.X_MO, 1, at(0, 0, 0.09)) == 0); }
}

}  // namespace adaptation_normalized_coordinates_test
