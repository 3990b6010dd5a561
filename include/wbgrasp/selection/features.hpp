// wbgrasp: the eight features of thesis 5.2, their three rotations, and how they are scaled.
//
// The features of an object standing on the table (5.2), in this order:
//   0 mass (kg)                                    1-3 world-axis bounding box x, y, z sizes (m)
//   4-6 Ixx, Iyy, Izz: the diagonal of the inertia about the centre of mass, in world axes (kg m^2)
//   7 1 if the object frame's z axis (3.4.2) is nearer the world z axis than the world x and y
//     axes (|z_O . z_W| larger than both |z_O . x_W| and |z_O . y_W|), else 0
// Each database object is also seen rotated by +90 and -90 degrees about the world z axis (5.2):
// for an object whose axes are along the world's, that swaps the x and y sizes and Ixx and Iyy.
// rotated_features computes it by rotating for real (R_z I R_z^T and the bounding box of the
// rotated object), so it is exact for any object; R_z has the exact entries 0 and +-1.
//
// Scaling (not in the thesis). The thesis ranks by the plain sum of squared differences of these
// eight numbers, but says nothing of their units: kilograms, metres and kg m^2 differ by orders
// of magnitude (a 2 cm cork has I ~ 1e-7 kg m^2 and a 1 m bat 0.1 kg m^2), so unscaled, mass alone
// decides among all but the heaviest objects and the inertia terms never count. FeatureScaling
// chooses what the distance compares:
//   raw               the eight numbers as they are (the thesis read literally)
//   log               (the default) the natural log of the seven continuous features, the flag as it is: a
//                     difference is then a ratio (mass grows as L^3 and inertia as L^5, so a 2x
//                     larger object is as far from its neighbour whether it is 1 cm or 1 m), and
//                     the seven are comparable in kind
//   standardised      each of the eight, minus its mean over the database's vectors, divided by
//                     its standard deviation there (the z score): units gone, but a ratio still
//                     counts for more among large objects than among small ones
//   log_standardised  the log, then standardised: ratios, with every dimension weighted by its
//                     spread in the database, so that log-inertia (whose spread is 5/3 that of
//                     log-mass) does not swamp the others; but the 0/1 flag, divided by its
//                     spread (0.49), then costs 4.2 instead of 1
// Why log is the default: on the shipped database it classifies the 14 training objects with the
// widest margin (the runner-up at 5.2x the winner's squared distance at the closest call, against
// 1.4x for log_standardised, 1.7x raw, 3.0x standardised), classifies every example object with
// that object left out (21/21, as log_standardised; raw and standardised 20/21) and the five
// sample objects of examples/data/objects (5/5; the others 4/5, missing the lying mug), and it
// needs no statistics of the database, so a growing database (ch. 10) never moves its metric.
// The means and deviations are taken over all the database's vectors (every entry in its three
// rotations, so x and y get the same statistics) when the database is built, and are kept with
// it (FeatureScalerTpl). A dimension with no spread there (all vectors equal) keeps deviation 1.
// Features of a valid object (sizes and density > 0) are > 0 and their logs finite; a value <=
// 0 is taken as the smallest positive normal number before the log, so nothing becomes -inf.
// The tests report how many training objects (5.5) each scaling classifies correctly.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <limits>
#include <optional>
#include <ranges>
#include <string_view>

#include "wbgrasp/geometry/placed_object.hpp"

namespace wbgrasp {

/// Number of features (5.2).
inline constexpr std::size_t feature_count = 8;

/// The eight features of 5.2, in the order of the feature vector.
enum class Feature : int {
  mass = 0,        ///< kg
  size_x,          ///< world-axis bounding box size along x, m
  size_y,          ///< ... along y, m
  size_z,          ///< ... along z, m
  inertia_xx,      ///< inertia about the centre of mass, world axes, kg m^2
  inertia_yy,      ///< kg m^2
  inertia_zz,      ///< kg m^2
  z_axis_vertical  ///< 1 if the object frame's z axis is nearest the world z axis, else 0
};

inline constexpr std::array<Feature, feature_count> all_features{
    Feature::mass,       Feature::size_x,     Feature::size_y,     Feature::size_z,
    Feature::inertia_xx, Feature::inertia_yy, Feature::inertia_zz, Feature::z_axis_vertical};

/// The name of a feature with its unit, as the tool's JSON spells it ("mass_kg", "size_x_m", ...).
[[nodiscard]] constexpr std::string_view name_of(Feature f) {
  constexpr std::array<std::string_view, feature_count> names{
      "mass_kg",          "size_x_m",         "size_y_m",         "size_z_m",
      "inertia_xx_kg_m2", "inertia_yy_kg_m2", "inertia_zz_kg_m2", "z_axis_vertical"};
  return names[static_cast<std::size_t>(f)];
}

/// The feature vector of 5.2 (see the order in Feature).
template <Scalar S>
using FeatureVectorTpl = Eigen::Matrix<S, static_cast<int>(feature_count), 1>;
using FeatureVector = FeatureVectorTpl<double>;

/// A type that holds one feature vector: v[i] for i in 0..7 converts to S (an Eigen vector,
/// std::array<S, 8>, a span, a row of a user's own matrix type).
template <class V, class S>
concept FeatureVectorOf = requires(const V& v, std::size_t i) {
  { v[i] } -> std::convertible_to<S>;
};

/// A range of feature vectors the nearest-neighbour search and the scaling can read: random
/// access, its size known, each element a FeatureVectorOf<S>. std::vector<FeatureVectorTpl<S>>
/// is one; so is std::vector<std::array<S, 8>> or a view over a user's own storage.
template <class R, class S>
concept FeatureVectorRange = std::ranges::random_access_range<const R> && std::ranges::sized_range<const R> &&
    FeatureVectorOf<std::ranges::range_value_t<const R>, S>;

/// Element i of feature vector v as S.
template <Scalar S, FeatureVectorOf<S> V>
[[nodiscard]] S feature_at(const V& v, std::size_t i) {
  return static_cast<S>(v[i]);
}

// ---- rotations ---------------------------------------------------------------------------------

/// The three rotations of a database object about the world z axis (5.2), in degrees.
enum class Rotation : int { none = 0, plus_90 = 90, minus_90 = -90 };

/// The rotations in the order a database keeps an entry's three vectors.
inline constexpr std::array<Rotation, 3> all_rotations{Rotation::none, Rotation::plus_90, Rotation::minus_90};

/// The rotation in degrees: 0, 90 or -90.
[[nodiscard]] constexpr int degrees(Rotation r) { return static_cast<int>(r); }
/// "0", "+90", "-90".
[[nodiscard]] constexpr std::string_view name_of(Rotation r) {
  return r == Rotation::none ? "0" : r == Rotation::plus_90 ? "+90" : "-90";
}
/// Position of r in all_rotations (0, 1, 2).
[[nodiscard]] constexpr std::size_t index_of(Rotation r) {
  return r == Rotation::none ? 0 : r == Rotation::plus_90 ? 1 : 2;
}
/// The rotation of `deg` degrees (0, 90, -90), if it is one.
[[nodiscard]] constexpr std::optional<Rotation> rotation_from_degrees(int deg) {
  for (Rotation r : all_rotations)
    if (degrees(r) == deg) return r;
  return std::nullopt;
}

/// R_z of the rotation, with exact entries (0, +-1), so that rotated features are exact.
template <Scalar S>
[[nodiscard]] Mat3<S> rotation_matrix(Rotation r) {
  Mat3<S> R = Mat3<S>::Identity();
  if (r == Rotation::none) return R;
  const S s = r == Rotation::plus_90 ? S(1) : S(-1);  // sin of the angle; its cos is 0
  R(0, 0) = S(0);
  R(0, 1) = -s;
  R(1, 0) = s;
  R(1, 1) = S(0);
  return R;
}

// ---- features ----------------------------------------------------------------------------------

namespace detail {

/// 1 if the unit vector z is nearer the world z axis than the world x and y axes, else 0.
template <Scalar S>
S vertical_flag(const Vec3<S>& z) {
  return std::abs(z.z()) > std::abs(z.x()) && std::abs(z.z()) > std::abs(z.y()) ? S(1) : S(0);
}

template <Scalar S>
FeatureVectorTpl<S> assemble_features(S mass, const Vec3<S>& size, const Mat3<S>& inertia, S vertical) {
  FeatureVectorTpl<S> f;
  f << mass, size.x(), size.y(), size.z(), inertia(0, 0), inertia(1, 1), inertia(2, 2), vertical;
  return f;
}

}  // namespace detail

/// The eight features of 5.2 of an object on the table, as it stands. Complexity O(primitives).
template <Scalar S>
[[nodiscard]] FeatureVectorTpl<S> features(const PlacedObjectTpl<S>& o) {
  return detail::assemble_features(o.mass_M.mass, Vec3<S>(o.box_W.sizes()), o.inertia_W(),
                                   detail::vertical_flag(Vec3<S>(o.X_WO().R.col(2))));
}

/// The features of the object rotated by r about the world z axis (5.2): mass the same, the
/// bounding box of the rotated object, R_z I R_z^T's diagonal, the flag of the rotated z axis.
/// For r = none it is features(o). Complexity O(primitives).
template <Scalar S>
[[nodiscard]] FeatureVectorTpl<S> features(const PlacedObjectTpl<S>& o, Rotation r) {
  if (r == Rotation::none) return features(o);
  const Mat3<S> Rz = rotation_matrix<S>(r);
  const RigidTransform<S> X_WM{Rz * o.X_WM.R, Rz * o.X_WM.p};
  const Vec3<S> size = bounding_box(o.model, X_WM).sizes();
  const Mat3<S> I = Rz * o.inertia_W() * Rz.transpose();
  return detail::assemble_features(o.mass_M.mass, size, I, detail::vertical_flag(Vec3<S>(Rz * o.X_WO().R.col(2))));
}

/// The features in the three rotations, in the order of all_rotations (none, +90, -90).
template <Scalar S>
[[nodiscard]] std::array<FeatureVectorTpl<S>, 3> rotated_features(const PlacedObjectTpl<S>& o) {
  return {features(o, Rotation::none), features(o, Rotation::plus_90), features(o, Rotation::minus_90)};
}

// ---- scaling -----------------------------------------------------------------------------------

/// What the distance between feature vectors compares (see the header comment).
enum class FeatureScaling : int { raw, log, standardised, log_standardised };

inline constexpr std::array<FeatureScaling, 4> all_feature_scalings{
    FeatureScaling::raw, FeatureScaling::log, FeatureScaling::standardised, FeatureScaling::log_standardised};

/// "raw", "log", "standardised", "log_standardised".
[[nodiscard]] constexpr std::string_view name_of(FeatureScaling s) {
  switch (s) {
    case FeatureScaling::raw:
      return "raw";
    case FeatureScaling::log:
      return "log";
    case FeatureScaling::standardised:
      return "standardised";
    case FeatureScaling::log_standardised:
      return "log_standardised";
  }
  return "log_standardised";
}
[[nodiscard]] constexpr std::optional<FeatureScaling> feature_scaling_from_name(std::string_view n) {
  for (FeatureScaling s : all_feature_scalings)
    if (name_of(s) == n) return s;
  return std::nullopt;
}

/// True for the scalings that take the log of the seven continuous features.
[[nodiscard]] constexpr bool takes_log(FeatureScaling s) {
  return s == FeatureScaling::log || s == FeatureScaling::log_standardised;
}
/// True for the scalings that standardise by the database's statistics.
[[nodiscard]] constexpr bool standardises(FeatureScaling s) {
  return s == FeatureScaling::standardised || s == FeatureScaling::log_standardised;
}

/// The log of the seven continuous features (values <= 0 taken as the smallest positive normal
/// number), the flag as it is.
template <Scalar S>
[[nodiscard]] FeatureVectorTpl<S> log_features(const FeatureVectorTpl<S>& raw) {
  FeatureVectorTpl<S> f = raw;
  for (int i = 0; i < static_cast<int>(Feature::z_axis_vertical); ++i)
    f[i] = std::log(std::max(f[i], std::numeric_limits<S>::min()));
  return f;
}

/// A feature scaling with its statistics: scaled = (t(raw) - mean) / deviation, where t is the
/// log of the continuous features or nothing; mean 0 and deviation 1 unless standardised. A
/// value (fit it with fit_feature_scaler).
template <Scalar S>
struct FeatureScalerTpl {
  FeatureScaling kind = FeatureScaling::log_standardised;
  FeatureVectorTpl<S> mean = FeatureVectorTpl<S>::Zero();       ///< of t(raw) over the database's vectors
  FeatureVectorTpl<S> deviation = FeatureVectorTpl<S>::Ones();  ///< population standard deviation; 1 if none

  /// The scaled vector of a raw feature vector.
  [[nodiscard]] FeatureVectorTpl<S> operator()(const FeatureVectorTpl<S>& raw) const {
    const FeatureVectorTpl<S> t = takes_log(kind) ? log_features(raw) : raw;
    return ((t - mean).array() / deviation.array()).matrix();
  }
};
using FeatureScaler = FeatureScalerTpl<double>;

/// The scaler of kind `kind` fitted to raw feature vectors (normally a database's, in all three
/// rotations): for a standardising kind the mean and population standard deviation of each
/// dimension after the log (if any); a dimension without spread (deviation within 64 epsilon of
/// max(1, |mean|), i.e. rounding noise) or not finite keeps deviation 1, and an empty range gives
/// mean 0 and deviation 1. Complexity O(n).
template <Scalar S, FeatureVectorRange<S> R>
[[nodiscard]] FeatureScalerTpl<S> fit_feature_scaler(FeatureScaling kind, const R& raw_vectors) {
  FeatureScalerTpl<S> sc;
  sc.kind = kind;
  const std::size_t n = std::ranges::size(raw_vectors);
  if (!standardises(kind) || n == 0) return sc;
  auto transformed = [&](const auto& v) {
    FeatureVectorTpl<S> f;
    for (std::size_t i = 0; i < feature_count; ++i) f[static_cast<int>(i)] = feature_at<S>(v, i);
    return takes_log(kind) ? log_features(f) : f;
  };
  FeatureVectorTpl<S> sum = FeatureVectorTpl<S>::Zero();
  for (const auto& v : raw_vectors) sum += transformed(v);
  sc.mean = sum / static_cast<S>(n);
  FeatureVectorTpl<S> sq = FeatureVectorTpl<S>::Zero();  // two passes: no cancellation
  for (const auto& v : raw_vectors) sq += (transformed(v) - sc.mean).array().square().matrix();
  for (int i = 0; i < static_cast<int>(feature_count); ++i) {
    const S d = std::sqrt(sq[i] / static_cast<S>(n));
    // rounding leaves a constant dimension a deviation of a few ulps, not 0: that is no spread either
    const S noise = S(64) * std::numeric_limits<S>::epsilon() * std::max(S(1), std::abs(sc.mean[i]));
    sc.deviation[i] = std::isfinite(d) && d > noise ? d : S(1);
  }
  return sc;
}

}  // namespace wbgrasp
