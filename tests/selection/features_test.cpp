// The eight features of thesis 5.2, their rotations and their scaling.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "wbgrasp/selection/features.hpp"

namespace selection_features_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

template <class S>
ObjectModelTpl<S> one(PrimitiveTpl<S> p, Vec3<S> rpy_deg = Vec3<S>::Zero()) {
  ObjectModelTpl<S> m;
  m.name = "test";
  m.primitives = {p};
  m.placement.rpy = rpy_deg * (std::numbers::pi_v<S> / S(180));
  return m;
}

template <class S>
void check_close(const FeatureVectorTpl<S>& got, const std::array<double, 8>& want, double rel) {
  for (int i = 0; i < 8; ++i) {
    CAPTURE(i);
    CHECK(static_cast<double>(got[i]) == doctest::Approx(want[static_cast<std::size_t>(i)]).epsilon(rel));
  }
}

}  // namespace

TEST_CASE_TEMPLATE("features: a standing box against hand-computed values", S, float, double) {
  // 4 x 6 x 30 cm at density 267: m = 267 * 0.04 * 0.06 * 0.3 = 0.19224 kg
  const auto o = place_on_table(one<S>(BoxTpl<S>{Vec3<S>(S(0.02), S(0.03), S(0.15))}));
  const double m = 267 * 0.04 * 0.06 * 0.3;
  const double tol = std::is_same_v<S, float> ? 1e-5 : 1e-12;
  // a lone box's z is the axis whose other two edges are closest (3.4.2): model z, vertical
  check_close<S>(features(o),
                 {m, 0.04, 0.06, 0.3, m * (0.06 * 0.06 + 0.3 * 0.3) / 12, m * (0.04 * 0.04 + 0.3 * 0.3) / 12,
                  m * (0.04 * 0.04 + 0.06 * 0.06) / 12, 1},
                 tol);
}

TEST_CASE_TEMPLATE("features: the same box lying on its side (roll 90) is not vertical", S, float, double) {
  const auto o = place_on_table(one<S>(BoxTpl<S>{Vec3<S>(S(0.02), S(0.03), S(0.15))}, Vec3<S>(S(90), S(0), S(0))));
  const double m = 267 * 0.04 * 0.06 * 0.3;
  const double tol = std::is_same_v<S, float> ? 1e-5 : 1e-12;
  // Rx(90): model y -> world z, model z -> world -y
  const std::array<double, 8> want{m,
                                   0.04,
                                   0.3,
                                   0.06,
                                   m * (0.06 * 0.06 + 0.3 * 0.3) / 12,
                                   m * (0.04 * 0.04 + 0.06 * 0.06) / 12,
                                   m * (0.04 * 0.04 + 0.3 * 0.3) / 12,
                                   0};
  check_close<S>(features(o), want, tol);
}

TEST_CASE_TEMPLATE("features: a cylinder standing and lying along x", S, float, double) {
  const double r = 0.03, L = 0.2;
  const double m = 267 * std::numbers::pi * r * r * L;
  const double side = m * (3 * r * r + L * L) / 12, axial = m * r * r / 2;
  const double tol = std::is_same_v<S, float> ? 1e-5 : 1e-12;
  const CylinderTpl<S> c{S(r), S(L / 2)};
  check_close<S>(features(place_on_table(one<S>(c))), {m, 2 * r, 2 * r, L, side, side, axial, 1}, tol);
  // pitch 90: the axis along world x (in float, cos 90 deg is 4e-8, and the bounding box's
  // sqrt(1 - a_x^2) turns that into 1e-4 of the radius)
  const auto lying = place_on_table(one<S>(c, Vec3<S>(S(0), S(90), S(0))));
  const FeatureVectorTpl<S> f = features(lying);
  check_close<S>(f, {m, L, 2 * r, 2 * r, axial, side, side, 0}, std::is_same_v<S, float> ? 2e-4 : tol);
}

TEST_CASE("features: the flag follows the object frame's z axis, not the model's") {
  // a mug-like object of two primitives lying on its side: the frame's z runs along the line of primitives
  ObjectModel m;
  m.name = "t";
  m.primitives = {Cylinder{0.04, 0.05}, Sphere{0.02}};
  CHECK(features(place_on_table(m))[7] == 1.0);
  m.placement.rpy = Vec3<double>(std::numbers::pi / 2, 0, 0);
  CHECK(features(place_on_table(m))[7] == 0.0);
  // tilted 40 degrees from vertical: still nearer the world z than x or y
  m.placement.rpy = Vec3<double>(deg_to_rad(40.0), 0, 0);
  CHECK(features(place_on_table(m))[7] == 1.0);
  m.placement.rpy = Vec3<double>(deg_to_rad(50.0), 0, 0);
  CHECK(features(place_on_table(m))[7] == 0.0);
}

TEST_CASE_TEMPLATE("rotated_features: +-90 degrees swap the x and y sizes and Ixx and Iyy exactly", S, float, double) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.01, 0.15), yaw(-45, 45);
  for (int k = 0; k < 30; ++k) {
    ObjectModelTpl<S> m;
    m.name = "t";
    m.primitives = {CylinderTpl<S>{S(u(rng)), S(u(rng))}, BoxTpl<S>{Vec3<S>(S(u(rng)), S(u(rng)), S(u(rng)))}};
    m.placement.rpy = Vec3<S>(k % 3 == 0 ? S(0) : std::numbers::pi_v<S> / 2, S(0), deg_to_rad(S(yaw(rng))));
    m.placement.position_xy = {S(u(rng)), S(0.2) + S(u(rng))};
    const auto o = place_on_table(m);
    const auto f = rotated_features(o);
    CHECK(f[0] == features(o));
    for (std::size_t r = 1; r < 3; ++r) {
      CAPTURE(r);
      CHECK(f[r][0] == f[0][0]);  // mass
      CHECK(f[r][1] == f[0][2]);  // x size <- y size
      CHECK(f[r][2] == f[0][1]);
      CHECK(f[r][3] == f[0][3]);
      CHECK(f[r][4] == f[0][5]);  // Ixx <- Iyy
      CHECK(f[r][5] == f[0][4]);
      CHECK(f[r][6] == f[0][6]);
      CHECK(f[r][7] == f[0][7]);
    }
  }
}

TEST_CASE("rotated_features: the same as placing the object turned by 90 degrees") {
  ObjectModel m;
  m.name = "t";
  m.primitives = {Box{Vec3<double>(0.03, 0.08, 0.02)}, Cylinder{0.01, 0.06}};
  m.placement.rpy = Vec3<double>(std::numbers::pi / 2, 0, deg_to_rad(20.0));
  const PlacedObject o = place_on_table(m);
  for (Rotation r : {Rotation::plus_90, Rotation::minus_90}) {
    ObjectModel turned = m;
    turned.placement.rpy.z() += deg_to_rad(static_cast<double>(degrees(r)));
    const FeatureVector want = features(place_on_table(turned));
    const FeatureVector got = features(o, r);
    CAPTURE(name_of(r));
    CHECK((got - want).cwiseAbs().maxCoeff() < 1e-12);
    // a 20 degree yaw is not axis-aligned: a plain swap would be right here only by the symmetry of the box
    CHECK(got[1] == doctest::Approx(features(o)[2]));
  }
}

TEST_CASE("rotations: names, degrees and exact matrices") {
  CHECK(degrees(Rotation::plus_90) == 90);
  CHECK(degrees(Rotation::minus_90) == -90);
  CHECK(name_of(Rotation::minus_90) == "-90");
  CHECK(rotation_from_degrees(90) == Rotation::plus_90);
  CHECK(!rotation_from_degrees(45));
  const Mat3<double> R = rotation_matrix<double>(Rotation::plus_90);
  CHECK(R * Vec3<double>::UnitX() == Vec3<double>::UnitY());
  CHECK(rotation_matrix<double>(Rotation::minus_90) * Vec3<double>::UnitX() == -Vec3<double>::UnitY());
  for (Rotation r : all_rotations) CHECK(all_rotations[index_of(r)] == r);
  for (Feature f : all_features) CHECK(!name_of(f).empty());
  CHECK(name_of(Feature::inertia_yy) == "inertia_yy_kg_m2");
}

TEST_CASE("feature scaling: names, log and standardisation") {
  for (FeatureScaling s : all_feature_scalings) CHECK(feature_scaling_from_name(name_of(s)) == s);
  CHECK(!feature_scaling_from_name("zscore"));

  std::vector<FeatureVector> raw(2);
  raw[0] << 1, 0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3, 1;
  raw[1] << 8, 0.2, 0.2, 0.2, 32e-3, 32e-3, 32e-3, 1;  // twice the size: 8x the mass, 32x the inertia

  const FeatureScaler plain = fit_feature_scaler<double>(FeatureScaling::raw, raw);
  CHECK(plain(raw[1]) == raw[1]);

  const FeatureScaler lg = fit_feature_scaler<double>(FeatureScaling::log, raw);
  const FeatureVector d = lg(raw[1]) - lg(raw[0]);
  CHECK(d[0] == doctest::Approx(3 * std::log(2.0)));
  CHECK(d[1] == doctest::Approx(std::log(2.0)));
  CHECK(d[4] == doctest::Approx(5 * std::log(2.0)));
  CHECK(d[7] == 0);
  CHECK(std::isfinite(lg(FeatureVector::Zero())[0]));  // <= 0 does not become -inf

  const FeatureScaler st = fit_feature_scaler<double>(FeatureScaling::log_standardised, raw);
  for (int i = 0; i < 7; ++i) {
    CAPTURE(i);
    CHECK(st(raw[0])[i] == doctest::Approx(-1));  // two points: z scores -1 and +1
    CHECK(st(raw[1])[i] == doctest::Approx(1));
  }
  CHECK(st.deviation[7] == 1);  // the flag has no spread here: deviation 1, not 0 or noise
  CHECK(st(raw[0])[7] == 0);

  const FeatureScaler z = fit_feature_scaler<double>(FeatureScaling::standardised, raw);
  CHECK(z(raw[1])[0] == doctest::Approx(1));
  CHECK(z.mean[0] == doctest::Approx(4.5));

  const FeatureScaler empty =
      fit_feature_scaler<double>(FeatureScaling::log_standardised, std::vector<FeatureVector>{});
  CHECK(empty.deviation == FeatureVector::Ones());
}

TEST_CASE("feature vectors: the range concept takes other element types") {
  static_assert(FeatureVectorRange<std::vector<FeatureVector>, double>);
  static_assert(FeatureVectorRange<std::vector<std::array<double, 8>>, double>);
  static_assert(FeatureVectorRange<std::vector<std::array<float, 8>>, double>);
  static_assert(FeatureVectorRange<std::array<FeatureVectorTpl<float>, 3>, float>);
  static_assert(!FeatureVectorRange<std::vector<double>, double>);  // a range of numbers, not of vectors
  static_assert(!FeatureVectorRange<FeatureVector, double>);
  std::vector<std::array<double, 8>> v{{1, 2, 3, 4, 5, 6, 7, 0}, {3, 2, 3, 4, 5, 6, 7, 1}};
  const FeatureScaler sc = fit_feature_scaler<double>(FeatureScaling::standardised, v);
  CHECK(sc.mean[0] == 2);
  CHECK(sc.deviation[0] == 1);
}

}  // namespace selection_features_test
