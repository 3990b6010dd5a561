#include "wbgrasp/geometry/convex_distance.hpp"

#include <doctest/doctest.h>

#include <map>
#include <string>

#include "geometry_oracles.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"

using namespace wbgrasp;
using wbgrasp::test::cast_pose;
using wbgrasp::test::Rng;

namespace {

// A user's own shapes through the customisation point: the same capsule and sphere, but not
// recognised by the closed-form path, so they exercise GJK and EPA on segment and point cores.
struct UserCapsule {
  double radius, half_length;
};
struct UserPoint {
  double radius;
};

}  // namespace

template <>
struct wbgrasp::shape_traits<UserCapsule> : wbgrasp::convex_shape_traits_base<double> {
  static Vec3<double> core_support(const UserCapsule& c, const Vec3<double>& d) {
    return {0, 0, d.z() < 0 ? -c.half_length : c.half_length};
  }
  static double margin(const UserCapsule& c) { return c.radius; }
};
template <>
struct wbgrasp::shape_traits<UserPoint> : wbgrasp::convex_shape_traits_base<double> {
  static Vec3<double> core_support(const UserPoint&, const Vec3<double>&) { return Vec3<double>::Zero(); }
  static double margin(const UserPoint& c) { return c.radius; }
};

static_assert(ConvexShape<UserCapsule> && ConvexShape<Box> && ConvexShape<CylinderTpl<float>>);

namespace {

struct Stats {
  int separated = 0, penetrating = 0, max_iterations = 0;
  double slack_apart = 0, slack_overlapping = 0;  // (sd - Minkowski oracle) / scale, >= 0 up to tol
  std::map<std::string, int> status;
};

std::string status_name(DistanceStatus s) {
  switch (s) {
    case DistanceStatus::closed_form:
      return "closed_form";
    case DistanceStatus::gjk:
      return "gjk";
    case DistanceStatus::epa:
      return "epa";
    case DistanceStatus::flat:
      return "flat";
    case DistanceStatus::gjk_iteration_limit:
      return "gjk_iteration_limit";
    case DistanceStatus::epa_iteration_limit:
      return "epa_iteration_limit";
    case DistanceStatus::epa_degenerate:
      return "epa_degenerate";
  }
  return "?";
}

template <class Shape>
double implicit_posed(const Shape& s, const RigidTransform<double>& X_WS, const Vec3<double>& p_W) {
  return test::implicit(s, Vec3<double>(X_WS.inverse() * p_W));
}

/// Checks one query against the oracles. `tol` is absolute (metres).
///  * invariants: unit normal, p_WB - p_WA = sd n, witnesses on the boundaries;
///  * certificate: sd = -(h_A(n) + h_B(-n)) for the normal returned (so sd is achieved by a
///    direction and cannot exceed the truth), and sd >= max over many sampled unit directions of
///    -(h_A(n) + h_B(-n)) (the Minkowski-difference boundary distance, refined locally);
///  * apart: sd against the least exact point-to-B distance over a dense sample of A's surface.
template <class A, class B>
void check_query(const A& a, const RigidTransform<double>& X_WA, const B& b, const RigidTransform<double>& X_WB,
                 double tol, bool dense, Stats& st) {
  const double scale = test::shape_size(a) + test::shape_size(b);
  using S = shape_scalar_t<A>;
  const DistanceResult<S> r = distance(a, cast_pose<S>(X_WA), b, cast_pose<S>(X_WB));
  const double sd = r.signed_distance;
  const Vec3<double> n = r.normal.template cast<double>(), pa = r.p_WA.template cast<double>(),
                     pb = r.p_WB.template cast<double>();
  st.status[status_name(r.status)]++;
  st.max_iterations = std::max(st.max_iterations, r.iterations);
  CHECK(r.converged);
  CHECK(std::abs(n.norm() - 1) < 1e-4);
  CHECK((pb - pa - sd * n).norm() <= tol);
  CHECK(std::abs(implicit_posed(a, X_WA, pa)) <= tol);
  CHECK(std::abs(implicit_posed(b, X_WB, pb)) <= tol);
  const double cert = -(test::support_value(a, X_WA, n) + test::support_value(b, X_WB, Vec3<double>(-n)));
  CHECK(std::abs(sd - cert) <= tol);
  const double oracle = test::minkowski_oracle(a, X_WA, b, X_WB, dense ? 600 : 150);
  CHECK(sd >= oracle - tol);
  double& slack = oracle > 0 ? st.slack_apart : st.slack_overlapping;
  slack = std::max(slack, (sd - oracle) / scale);
  (oracle > 0 ? st.separated : st.penetrating)++;
  if (oracle > tol && dense) {
    const double size = std::max(test::shape_size(a), test::shape_size(b));
    const double spacing = test::shape_size(a) / 25;
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3<double>& s : test::surface_samples(a, spacing))
      nearest = std::min(nearest,
                         double(nearest_point(b, cast_pose<S>(X_WB), Vec3<S>((X_WA * s).cast<S>())).signed_distance));
    CHECK(sd <= nearest + tol);
    CHECK(sd >= nearest - spacing);
    // The witness on A is exactly sd from B.
    CHECK(std::abs(double(nearest_point(b, cast_pose<S>(X_WB), r.p_WA).signed_distance) - sd) <= tol + 1e-7 * size);
  }
}

template <class A, class B>
void check_random_pair(std::uint64_t seed, int n_configs, double rel_tol, Stats& st) {
  Rng rng(seed);
  for (int i = 0; i < n_configs; ++i) {
    const A a = test::random_shape<A>::make(rng, 0.02, 0.3);
    const B b = test::random_shape<B>::make(rng, 0.02, 0.3);
    const double ra = local_half_extents(a).template cast<double>().norm(),
                 rb = local_half_extents(b).template cast<double>().norm();
    const RigidTransform<double> X_WA = rng.pose(0.5);
    RigidTransform<double> X_WB = rng.pose(0.0);
    X_WB.p = X_WA.p + rng.uniform(0, 1.1) * (ra + rb) * rng.unit();
    check_query(a, X_WA, b, X_WB, rel_tol * (ra + rb), i % 4 == 0, st);
  }
}

template <class A, class B>
void run_pair(std::uint64_t seed, int n_configs, double rel_tol) {
  Stats st;
  check_random_pair<A, B>(seed, n_configs, rel_tol, st);
  CHECK(st.separated > 0);
  CHECK(st.penetrating > 0);
  // The oracle bounds sd from below and the certificate from above (sd is achieved by the
  // normal returned): a small slack pins sd between them.
  CHECK(st.slack_apart <= rel_tol);
  CHECK(st.slack_overlapping <= rel_tol);
  std::string s;
  for (const auto& [k, v] : st.status) s += k + "=" + std::to_string(v) + " ";
  MESSAGE(shape_name(A{}) << "-" << shape_name(B{}) << ": " << st.separated << " apart, " << st.penetrating
                          << " overlapping, oracle slack / scale: apart " << st.slack_apart << ", overlapping "
                          << st.slack_overlapping << ", max iterations " << st.max_iterations << ", " << s);
}

template <Scalar S>
double rel_tol_of() {
  return std::is_same_v<S, float> ? 3e-4 : 1e-8;
}

template <class A, Scalar S>
void run_with_all(std::uint64_t seed, int n) {
  run_pair<A, SphereTpl<S>>(seed + 1, n, rel_tol_of<S>());
  run_pair<A, CapsuleTpl<S>>(seed + 2, n, rel_tol_of<S>());
  run_pair<A, BoxTpl<S>>(seed + 3, n, rel_tol_of<S>());
  run_pair<A, CylinderTpl<S>>(seed + 4, n, rel_tol_of<S>());
}

}  // namespace

TEST_CASE_TEMPLATE("distance: sphere against every shape, random poses, against the oracles", S, float, double) {
  run_with_all<SphereTpl<S>, S>(100, std::is_same_v<S, float> ? 12 : 24);
}
TEST_CASE_TEMPLATE("distance: capsule against every shape, random poses, against the oracles", S, float, double) {
  run_with_all<CapsuleTpl<S>, S>(200, std::is_same_v<S, float> ? 12 : 24);
}
TEST_CASE_TEMPLATE("distance: box against every shape, random poses, against the oracles", S, float, double) {
  run_with_all<BoxTpl<S>, S>(300, std::is_same_v<S, float> ? 12 : 24);
}
TEST_CASE_TEMPLATE("distance: cylinder against every shape, random poses, against the oracles", S, float, double) {
  run_with_all<CylinderTpl<S>, S>(400, std::is_same_v<S, float> ? 12 : 24);
}

TEST_CASE("distance: many random pairs" * doctest::test_suite("slow")) {
  run_with_all<BoxTpl<double>, double>(500, 60);
  run_with_all<CylinderTpl<double>, double>(600, 60);
  run_with_all<CapsuleTpl<double>, double>(700, 60);
}

TEST_CASE("distance: user shapes run GJK and EPA on point and segment cores") {
  Rng rng(800);
  Stats st;
  for (int i = 0; i < 30; ++i) {
    const UserCapsule a{rng.log_uniform(0.02, 0.2), rng.log_uniform(0.02, 0.3)};
    const UserCapsule b{rng.log_uniform(0.02, 0.2), rng.log_uniform(0.02, 0.3)};
    const RigidTransform<double> X_WA = rng.pose(0.5);
    RigidTransform<double> X_WB = rng.pose(0);
    X_WB.p = X_WA.p + rng.uniform(0, 1.0) * (a.radius + b.radius + a.half_length + b.half_length) * rng.unit();
    const auto r = distance(a, X_WA, b, X_WB);
    const auto closed = distance(Capsule{a.radius, a.half_length}, X_WA, Capsule{b.radius, b.half_length}, X_WB);
    CHECK(r.converged);
    CHECK(closed.status == DistanceStatus::closed_form);
    CHECK(r.signed_distance == doctest::Approx(closed.signed_distance).epsilon(1e-9));
    check_query(Capsule{a.radius, a.half_length}, X_WA, Capsule{b.radius, b.half_length}, X_WB, 1e-9, i % 6 == 0, st);
    const auto rp = distance(UserPoint{a.radius}, X_WA, b, X_WB);
    const auto cp = distance(Sphere{a.radius}, X_WA, Capsule{b.radius, b.half_length}, X_WB);
    CHECK(rp.signed_distance == doctest::Approx(cp.signed_distance).epsilon(1e-9));
  }
  SUBCASE("a point core against boxes and cylinders agrees with the sphere's closed form") {
    int overlapping = 0;
    for (int i = 0; i < 40; ++i) {
      const UserPoint a{rng.log_uniform(0.01, 0.2)};
      const Box box = test::random_shape<Box>::make(rng, 0.02, 0.3);
      const Cylinder cyl = test::random_shape<Cylinder>::make(rng, 0.02, 0.3);
      const RigidTransform<double> X_WB = rng.pose(0.3);
      const RigidTransform<double> X_WA =
          RigidTransform<double>::translation(X_WB.p + rng.uniform(0, 0.5) * rng.unit());
      for (const auto& [gjk, closed] :
           {std::pair{distance(a, X_WA, box, X_WB), distance(Sphere{a.radius}, X_WA, box, X_WB)},
            std::pair{distance(cyl, X_WB, a, X_WA), distance(cyl, X_WB, Sphere{a.radius}, X_WA)}}) {
        CHECK(gjk.converged);
        CHECK(gjk.status != DistanceStatus::closed_form);
        CHECK(closed.status == DistanceStatus::closed_form);
        CHECK(std::abs(gjk.signed_distance - closed.signed_distance) <= 1e-9);
        CHECK((gjk.p_WA - closed.p_WA).norm() <= 1e-4);  // witnesses are unique up to ties
        overlapping += closed.signed_distance < 0;
      }
    }
    CHECK(overlapping > 10);
  }
  SUBCASE("crossing segments: the difference of the cores is flat, depth is the sum of the radii") {
    RigidTransform<double> X_WB;
    X_WB.R = Eigen::AngleAxisd(0.7, Vec3<double>::UnitX()).toRotationMatrix();
    const auto r = distance(UserCapsule{0.05, 0.2}, RigidTransform<double>{}, UserCapsule{0.03, 0.1}, X_WB);
    CHECK(r.status == DistanceStatus::flat);
    CHECK(r.signed_distance == doctest::Approx(-0.08));
    CHECK(std::abs(r.normal.x()) == doctest::Approx(1));
    const auto c = distance(Capsule{0.05, 0.2}, RigidTransform<double>{}, Capsule{0.03, 0.1}, X_WB);
    CHECK(c.signed_distance == doctest::Approx(-0.08));
    CHECK(std::abs(c.normal.x()) == doctest::Approx(1));
  }
  SUBCASE("coincident points: depth is the sum of the radii, the normal deterministic") {
    const auto r = distance(UserPoint{0.05}, RigidTransform<double>{}, UserPoint{0.03}, RigidTransform<double>{});
    CHECK(r.signed_distance == doctest::Approx(-0.08));
    CHECK(r.normal.norm() == doctest::Approx(1));
    const auto c = distance(Sphere{0.05}, RigidTransform<double>{}, Sphere{0.03}, RigidTransform<double>{});
    CHECK(c.signed_distance == doctest::Approx(-0.08));
  }
}

namespace {

/// B resting on the top face of a large axis-aligned box A (true distance 0) or lifted by `gap`.
template <class B>
RigidTransform<double> on_top_of(const Box& a, const B& b, const Mat3<double>& R_WB, const Vec3<double>& xy,
                                 double gap) {
  RigidTransform<double> X_WB{R_WB, Vec3<double>::Zero()};
  const double lowest = -test::support_value(b, X_WB, -Vec3<double>::UnitZ());
  X_WB.p = Vec3<double>(xy.x(), xy.y(), a.half_extents.z() - lowest + gap);
  return X_WB;
}

template <class B>
void check_touching(const B& b, Rng& rng) {
  const Box a{Vec3<double>(0.6, 0.5, 0.3)};
  for (int i = 0; i < 6; ++i) {
    const Mat3<double> R = i == 0 ? Mat3<double>::Identity() : rng.rotation();
    const RigidTransform<double> X_WB = on_top_of(a, b, R, rng.in_box(Vec3<double>(0.2, 0.2, 0)), 0);
    const auto r = distance(a, RigidTransform<double>{}, b, X_WB);
    CHECK(r.converged);
    CHECK(std::abs(r.signed_distance) <= 1e-9);
    CHECK(r.normal.z() == doctest::Approx(1).epsilon(1e-6));
    const auto rev = distance(b, X_WB, a, RigidTransform<double>{});
    CHECK(std::abs(rev.signed_distance) <= 1e-9);
    CHECK(rev.normal.z() == doctest::Approx(-1).epsilon(1e-6));
  }
}

}  // namespace

TEST_CASE("distance: touching shapes have distance 0 and the contact normal") {
  Rng rng(900);
  check_touching(Sphere{0.05}, rng);
  check_touching(Capsule{0.04, 0.1}, rng);
  check_touching(Box{Vec3<double>(0.1, 0.05, 0.08)}, rng);
  check_touching(Cylinder{0.06, 0.1}, rng);
  SUBCASE("touching spheres and parallel capsules") {
    const auto s = distance(Sphere{0.1}, RigidTransform<double>{}, Sphere{0.2},
                            RigidTransform<double>::translation(Vec3<double>(0.3, 0, 0)));
    CHECK(std::abs(s.signed_distance) < 1e-15);
    const auto c = distance(Capsule{0.1, 0.3}, RigidTransform<double>{}, Capsule{0.2, 0.1},
                            RigidTransform<double>::translation(Vec3<double>(0, 0.3, 0.2)));
    CHECK(std::abs(c.signed_distance) < 1e-15);
    CHECK(c.normal.isApprox(Vec3<double>::UnitY()));
  }
  SUBCASE("parallel cylinders touching along a line, coaxial cylinders touching cap to cap") {
    const auto side = distance(Cylinder{0.1, 0.3}, RigidTransform<double>{}, Cylinder{0.05, 0.2},
                               RigidTransform<double>::translation(Vec3<double>(0.15, 0, 0.1)));
    CHECK(std::abs(side.signed_distance) < 1e-9);
    const auto cap = distance(Cylinder{0.1, 0.3}, RigidTransform<double>{}, Cylinder{0.05, 0.2},
                              RigidTransform<double>::translation(Vec3<double>(0.02, 0.01, 0.5)));
    CHECK(std::abs(cap.signed_distance) < 1e-9);
    CHECK(cap.normal.isApprox(Vec3<double>::UnitZ(), 1e-9));
  }
}

TEST_CASE("distance: axis-aligned parallel boxes match the closed form") {
  Rng rng(1000);
  for (int i = 0; i < 200; ++i) {
    const Box a = test::random_shape<Box>::make(rng, 0.02, 0.3), b = test::random_shape<Box>::make(rng, 0.02, 0.3);
    const Vec3<double> sum = a.half_extents + b.half_extents;
    Vec3<double> c = rng.in_box(1.3 * sum);
    if (i % 5 == 0) c[i % 3] = (i % 2 ? 1 : -1) * sum[i % 3];  // face to face, exactly touching
    const Vec3<double> gap = c.cwiseAbs() - sum;
    // Apart: the Euclidean norm of the positive gaps; overlapping: the least overlap.
    const double expected = gap.maxCoeff() > 0 ? gap.cwiseMax(0).norm() : gap.maxCoeff();
    const RigidTransform<double> X_WA = RigidTransform<double>::translation(Vec3<double>(0.3, -0.2, 0.1));
    const auto r = distance(a, X_WA, b, RigidTransform<double>::translation(X_WA.p + c));
    CHECK(r.converged);
    CHECK(std::abs(r.signed_distance - expected) <= 1e-12);
    if (expected < 0) {
      int k = 0;
      gap.maxCoeff(&k);
      CHECK(std::abs(r.normal[k]) == doctest::Approx(1));
      CHECK(r.normal[k] * c[k] >= 0);
    }
  }
  SUBCASE("identical boxes at the same pose: depth is the least full edge") {
    const Box a{Vec3<double>(0.1, 0.2, 0.3)};
    const auto r = distance(a, RigidTransform<double>{}, a, RigidTransform<double>{});
    CHECK(r.signed_distance == doctest::Approx(-0.2));
    CHECK(std::abs(r.normal.x()) == doctest::Approx(1));
  }
}

TEST_CASE("distance: one shape fully inside the other") {
  Rng rng(1100);
  const Box big{Vec3<double>(0.4, 0.3, 0.35)};
  for (int i = 0; i < 20; ++i) {
    const double r = rng.log_uniform(0.005, 0.05);
    const Vec3<double> c = rng.in_box(big.half_extents - Vec3<double>::Constant(r + 0.01));
    const double expected = -((big.half_extents - c.cwiseAbs()).minCoeff() + r);
    const auto in = distance(big, RigidTransform<double>{}, Sphere{r}, RigidTransform<double>::translation(c));
    CHECK(in.signed_distance == doctest::Approx(expected).epsilon(1e-9));
    const auto out = distance(Sphere{r}, RigidTransform<double>::translation(c), big, RigidTransform<double>{});
    CHECK(out.signed_distance == doctest::Approx(expected).epsilon(1e-9));
  }
  Stats st;
  for (int i = 0; i < 12; ++i) {
    const Cylinder cyl = test::random_shape<Cylinder>::make(rng, 0.01, 0.05);
    const Box box = test::random_shape<Box>::make(rng, 0.01, 0.05);
    const RigidTransform<double> X{rng.rotation(), rng.in_box(Vec3<double>::Constant(0.2))};
    check_query(big, RigidTransform<double>{}, cyl, X, 1e-9, false, st);
    check_query(box, X, Cylinder{0.3, 0.3}, RigidTransform<double>{}, 1e-9, false, st);
    check_query(Capsule{0.02, 0.05}, X, Cylinder{0.3, 0.3}, RigidTransform<double>{}, 1e-9, false, st);
  }
  CHECK(st.penetrating == 36);
}

TEST_CASE("distance: a 1 mm shape against a 1 m one") {
  const Box big{Vec3<double>(1.0, 1.0, 1.0)};
  const Cylinder big_cyl{1.0, 1.0};
  for (double gap : {5e-4, 1e-6, 0.0, -3e-4}) {
    const double r = 1e-3;
    const RigidTransform<double> X_small = RigidTransform<double>::translation(Vec3<double>(0.3, -0.2, 1.0 + r + gap));
    const RigidTransform<double> X_tilted{Eigen::AngleAxisd(0.4, Vec3<double>(1, 2, 3).normalized()).toRotationMatrix(),
                                          Vec3<double>(0.1, 0.2, 0.3)};
    CHECK(std::abs(distance(Sphere{r}, X_small, big, RigidTransform<double>{}).signed_distance - gap) <= 1e-12);
    CHECK(std::abs(distance(big, RigidTransform<double>{}, Sphere{r}, X_small).signed_distance - gap) <= 1e-12);
    CHECK(std::abs(distance(Box{Vec3<double>::Constant(r)}, X_small, big, RigidTransform<double>{}).signed_distance -
                   gap) <= 1e-12);
    CHECK(std::abs(distance(Cylinder{r, r}, X_small, big_cyl, RigidTransform<double>{}).signed_distance - gap) <=
          1e-12);
    CHECK(std::abs(distance(big_cyl, RigidTransform<double>{}, Capsule{r, 0}, X_small).signed_distance - gap) <= 1e-12);
    // The same, the pair rotated and moved rigidly as one.
    const auto r1 = distance(Box{Vec3<double>::Constant(r)}, X_tilted * X_small, big_cyl, X_tilted);
    CHECK(std::abs(r1.signed_distance - gap) <= 1e-12);
    CHECK(r1.normal.isApprox(X_tilted.R * Vec3<double>(0, 0, -1), 1e-6));
  }
  Rng rng(1200);
  Stats st;
  for (int i = 0; i < 12; ++i) {
    const Box small{
        Vec3<double>(rng.log_uniform(5e-4, 2e-3), rng.log_uniform(5e-4, 2e-3), rng.log_uniform(5e-4, 2e-3))};
    const Cylinder small_cyl{rng.log_uniform(5e-4, 2e-3), rng.log_uniform(5e-4, 2e-3)};
    const RigidTransform<double> X_WS{
        rng.rotation(), Vec3<double>(rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5), 1.0 + rng.uniform(-2e-3, 3e-3))};
    check_query(small, X_WS, big_cyl, RigidTransform<double>{}, 1e-11, i % 3 == 0, st);
    check_query(big, RigidTransform<double>{}, small_cyl, X_WS, 1e-11, i % 3 == 0, st);
  }
  CHECK(st.separated > 0);
  CHECK(st.penetrating > 0);
}

TEST_CASE("distance: cylinders in closed-form configurations") {
  const Cylinder a{0.1, 0.3}, b{0.05, 0.2};
  SUBCASE("parallel axes side by side") {
    for (double d : {0.2, 0.15, 0.14, 0.1}) {
      const auto r =
          distance(a, RigidTransform<double>{}, b, RigidTransform<double>::translation(Vec3<double>(0, d, 0.05)));
      CHECK(std::abs(r.signed_distance - (d - 0.15)) <= 1e-9);
    }
  }
  SUBCASE("perpendicular axes, apart across y") {
    RigidTransform<double> X{Eigen::AngleAxisd(M_PI / 2, Vec3<double>::UnitY()).toRotationMatrix(),
                             Vec3<double>(0, 0.25, 0)};
    const auto r = distance(a, RigidTransform<double>{}, b, X);
    CHECK(std::abs(r.signed_distance - 0.1) <= 1e-9);
  }
  SUBCASE("coaxial, cap to cap, overlapping") {
    const auto r =
        distance(a, RigidTransform<double>{}, b, RigidTransform<double>::translation(Vec3<double>(0, 0, 0.45)));
    CHECK(std::abs(r.signed_distance + 0.05) <= 1e-9);
    CHECK(r.normal.isApprox(Vec3<double>::UnitZ(), 1e-9));
  }
}

TEST_CASE("distance: Eigen isometry poses give the same answer") {
  Rng rng(1300);
  const Box a{Vec3<double>(0.1, 0.2, 0.05)};
  const Cylinder b{0.04, 0.1};
  const RigidTransform<double> X_WA = rng.pose(0.3), X_WB = rng.pose(0.3);
  const auto iso = [](const RigidTransform<double>& X) {
    Eigen::Isometry3d i = Eigen::Isometry3d::Identity();
    i.linear() = X.R;
    i.translation() = X.p;
    return i;
  };
  const auto r = distance(a, X_WA, b, X_WB);
  CHECK(distance(a, iso(X_WA), b, iso(X_WB)).signed_distance == doctest::Approx(r.signed_distance));
  CHECK(distance(a, X_WA, b, iso(X_WB)).signed_distance == doctest::Approx(r.signed_distance));
}

TEST_CASE_TEMPLATE("distance_to_object: least distance over the primitives, exact when apart", S, float, double) {
  ObjectModelTpl<S> m;
  m.primitives = {CylinderTpl<S>{S(0.04), S(0.1)}, SphereTpl<S>{S(0.05)},
                  BoxTpl<S>{Vec3<S>(S(0.06), S(0.03), S(0.04))}};
  Rng rng(1400);
  const double tol = std::is_same_v<S, float> ? 1e-4 : 1e-9;
  int apart = 0, deep = 0;
  for (int i = 0; i < 24; ++i) {
    const RigidTransform<double> X_WM = rng.pose(0.2);
    const RigidTransform<double> X_WS{
        rng.rotation(), X_WM * Vec3<double>(rng.in_box(Vec3<double>(0.15, 0.15, 0.3)) + Vec3<double>(0, 0, 0.15))};
    const CapsuleTpl<S> cap{S(0.02), S(0.05)};
    const ObjectDistanceResult<S> r = distance_to_object(cap, cast_pose<S>(X_WS), m, cast_pose<S>(X_WM));
    CHECK(r.converged);
    REQUIRE(r.primitive >= 0);
    // Oracle: the brute-force min over the primitives, each checked against its own oracle above.
    double best = std::numeric_limits<double>::infinity();
    const auto X_MP = primitive_poses(m);
    for (std::size_t k = 0; k < m.primitives.size(); ++k)
      std::visit(
          [&](const auto& p) {
            best = std::min(best,
                            double(distance(cap, cast_pose<S>(X_WS), p, cast_pose<S>(X_WM) * X_MP[k]).signed_distance));
          },
          m.primitives[k]);
    CHECK(std::abs(double(r.signed_distance) - best) <= tol);
    if (r.signed_distance > 0) {
      ++apart;
      // Apart: also against the union's dense surface sampled from the capsule's surface.
      double nearest = std::numeric_limits<double>::infinity();
      for (const Vec3<double>& s : test::surface_samples(cap, 0.004)) {
        const Vec3<double> p_W = X_WS * s;
        for (std::size_t k = 0; k < m.primitives.size(); ++k)
          std::visit(
              [&](const auto& p) {
                const auto np = nearest_point(p, (cast_pose<S>(X_WM) * X_MP[k]), Vec3<S>(p_W.cast<S>()));
                nearest = std::min(nearest, double(np.signed_distance));
              },
              m.primitives[k]);
      }
      CHECK(double(r.signed_distance) <= nearest + tol);
      CHECK(double(r.signed_distance) >= nearest - 0.004);
    } else {
      ++deep;
    }
  }
  CHECK(apart > 0);
  CHECK(deep > 0);
}
