// wbgrasp: the six mismatched volume ratios of a functional group match (thesis 6.4.1).
//
// A candidate match lines up a template object T and a new object N: an ordered list of group
// pairs (a run of T's primitives, a run of N's), a relative rotation R_NT taking vectors of T's
// object frame to N's object frame (a signed permutation, 6.2.1), the primitives of each object
// left out of every group, and the salient pair (the pair whose template group is the largest
// template group with non-table contacts; the caller decides and passes its index).
//
// The thesis fills both objects with "tiny spheres" and counts, for each object, the fraction of
// its spheres that do not collide with the other object, under three ways of overlaying them.
// Our spheres are the cell centres of a regular grid on each primitive, every cell of an object of
// the same volume (geometry/interior_samples.hpp; finer across thin boards, see
// VolumeSampleOptionsTpl), made once per object (make_volume_samples) and kept in the object frame
// O; everything below happens in the object frames, the template's points being mapped into N's
// object frame and N's points back into T's.
//
// The three overlays, each an affine map x_N = A (x_T - c_T) + c_N of T's object frame into N's:
//   * unscaled: one rigid map for the whole template, A = R_NT, c_T and c_N the centres of volume
//     (GroupShapeTpl::com) of the salient template group and its new group (6.4.1: "translated
//     so that the salient template group and its corresponding group in the new object have
//     their COMs at the same point"); sizes unchanged.
//   * scaled: one map per group pair g, A_g = Sc_g R_NT with Sc_g = diag(size_N / (|R_NT| size_T))
//     per object axis (size the groups' object-frame bounding boxes), and c = GroupShapeTpl::centre()
//     (the primitive's centre for a single primitive, the bounding box's centre for a group), so
//     the template group's bounding box exactly fills the new group's. (The thesis says the
//     groups' COMs are made to coincide; for a box to fill a box exactly their centres must, so
//     we take the centre the rest of chapter 6 lines groups up by. For a single primitive the
//     two agree.)
//   * part-scaled: the same with the uniform scale s_g = min over the axes of size_N / (|R_NT|
//     size_T), A_g = s_g R_NT: the template group's box fits inside the new group's, its
//     relative dimensions kept.
//
// Collisions. A template point collides if, mapped into N's frame (in the scaled and part-scaled
// overlays by its own group's map), it lies inside one of N's primitives that belong to a group
// (any group, not only the partner of the point's own). A new point
// collides if it lies inside the mapped template: in the unscaled overlay it is mapped back by
// the inverse of the one rigid map and tested against T's in-group primitives; in the scaled and
// part-scaled overlays it is mapped back by the inverse map of each template group g in turn and
// tested against g's primitives. Inside tests are contains() of geometry/interior_samples.hpp
// (closed shapes).
//
// Left-out primitives (in no group). Unscaled and part-scaled: their points count 1/2 each toward
// the total, never collide (so count as non-colliding) and make no point of the other object
// collide. In the part-scaled overlay they move with, and are scaled by, the nearest template
// group (nearest_group: by distance in model index, ties to the group listed first, the lower
// one when groups are listed bottom first); since they neither
// collide nor cause collisions, where they go changes no ratio, and volume_maps only reports it
// (for drawing Figure 6.10). Scaled: left-out primitives are ignored altogether, neither counted
// nor colliding (as contacts on them are ignored when mapping contacts).
//
// Each ratio is (weighted non-colliding points) / (weighted points) of that object, in [0, 1]; a
// ratio whose total weight is 0 is 1 (nothing of that object is matched).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "wbgrasp/adaptation/group_shape.hpp"
#include "wbgrasp/geometry/interior_samples.hpp"

namespace wbgrasp {

// ---- the samples -------------------------------------------------------------------------------

/// How make_volume_samples fills an object with points.
///
/// Equal cells. Every point stands for a grid cell of the same volume h^3 throughout the object,
/// so point counts weigh primitives by volume as the thesis's equal spheres do (a left-out
/// primitive's half weight is half its point count).
///
/// Thin primitives. A cubic grid coarser than a board is thick leaves it one or two layers, and
/// two boards lined up face to face can then miss each other completely (two layers at +-h/2 lie
/// outside a board thinner than h). So along a primitive's thin local axes (those shorter than
/// cells_across_thin * h: a box's edge, a cylinder's diameter or length) the grid spacing is
/// that length / cells_across_thin, and the primitive's other axes are coarsened to keep the cell
/// volume h^3: a board 0.015 m thick gets 3 layers (the middle one on its mid-plane) whatever h.
/// A primitive thin along every axis (smaller than 3 h all round, a sphere thinner than 3 h) keeps
/// the cubic grid. The grid is interior_samples of the primitive stretched by h / spacing per
/// local axis, the points then stretched back.
///
/// The cell size. With `spacing` > 0, h = spacing. Otherwise
///   h0 = min(largest edge of the object's model-frame bounding box / cells_along_largest,
///            cbrt(object volume / max_samples)),
/// and while the object has more than max_samples points, h grows by cbrt(count / max_samples)
/// (at least 1 %), so the object gets at most (and about) max_samples points.
///
/// The default of 400 points per object keeps one mismatched_volume_ratios call for two
/// three-primitive objects at about 13 us of CPU (benchmarks/adaptation/bench_volume_ratios.cpp),
/// so the ~150 candidates of a template and a new object cost 2-3 ms. The ratios then carry a
/// discretisation error of up to about 1.5 / n for n grid layers along the overlap's edge (n is
/// 7 to 12 for compact objects at 400 points: 0.545 for an analytic 0.5 in the tests; a fine grid
/// of h = 2.5 mm gives 0.5).
template <Scalar S>
struct VolumeSampleOptionsTpl {
  S spacing{0};                   ///< m; > 0: the cell size h, no search
  S cells_along_largest{12};      ///< h0 <= largest bounding-box edge / this
  S cells_across_thin{3};         ///< layers across a thin axis (odd: one on the mid-plane); 0: cubic grids
  std::size_t max_samples = 400;  ///< h grows until the object has at most this many points
};
using VolumeSampleOptions = VolumeSampleOptionsTpl<double>;

/// An object's interior points for the volume ratios, in its object frame O, listed primitive by
/// primitive: primitive i's points are points[offsets[i]] .. points[offsets[i + 1] - 1]. Every
/// point stands for the same volume spacing^3.
template <Scalar S>
struct VolumeSamplesTpl {
  S spacing{};                       ///< cell size h (cell volume h^3), m
  std::vector<Vec3<S>> points;       ///< object frame O, m
  std::vector<std::size_t> offsets;  ///< primitive count + 1 entries, offsets.front() == 0
  std::vector<Vec3<S>> cells;        ///< per primitive: grid spacing along its local x, y, z, m

  [[nodiscard]] std::size_t primitive_count() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  /// Number of points of primitive i.
  [[nodiscard]] std::size_t count(std::size_t i) const { return offsets[i + 1] - offsets[i]; }
  /// The points of primitive i.
  [[nodiscard]] std::span<const Vec3<S>> of(std::size_t i) const {
    return std::span<const Vec3<S>>(points).subspan(offsets[i], count(i));
  }
  /// Number of points of the primitives [run.first, run.last].
  [[nodiscard]] std::size_t count(PrimitiveRun run) const {
    return offsets[static_cast<std::size_t>(run.last) + 1] - offsets[static_cast<std::size_t>(run.first)];
  }
  /// The points of the primitives [run.first, run.last], contiguous.
  [[nodiscard]] std::span<const Vec3<S>> of(PrimitiveRun run) const {
    return std::span<const Vec3<S>>(points).subspan(offsets[static_cast<std::size_t>(run.first)], count(run));
  }
};
using VolumeSamples = VolumeSamplesTpl<double>;

namespace detail {

/// Grid spacing along the local axes of primitive p for cell size h (see VolumeSampleOptionsTpl):
/// h along every axis, except thin axes (extent < k h), which get extent / k, the other axes then
/// coarsened alike to keep the product h^3. A cylinder's two radial axes go together.
template <Scalar S>
Vec3<S> primitive_cell(const PrimitiveTpl<S>& p, S h, S k) {
  Vec3<S> cell = Vec3<S>::Constant(h);
  if (!(k > S(0)) || std::holds_alternative<SphereTpl<S>>(p)) return cell;
  const Vec3<S> ext = S(2) * std::visit([](const auto& s) { return local_half_extents(s); }, p);
  std::array<bool, 3> thin{};
  for (int i = 0; i < 3; ++i) thin[static_cast<std::size_t>(i)] = ext[i] < k * h;
  if (std::holds_alternative<CylinderTpl<S>>(p)) thin[1] = thin[0];
  int free_axes = 0;
  S product(1);
  for (int i = 0; i < 3; ++i) {
    if (thin[static_cast<std::size_t>(i)]) {
      cell[i] = ext[i] / k;
      product *= cell[i];
    } else {
      ++free_axes;
    }
  }
  if (free_axes == 0 || free_axes == 3) return Vec3<S>::Constant(h);  // none thin, or thin all round
  const S coarse = std::pow(h * h * h / product, S(1) / S(free_axes));
  for (int i = 0; i < 3; ++i)
    if (!thin[static_cast<std::size_t>(i)]) cell[i] = coarse;
  return cell;
}

/// The primitive stretched by sigma along its local axes (sigma_x == sigma_y for a cylinder).
template <Scalar S>
PrimitiveTpl<S> stretched(const PrimitiveTpl<S>& p, const Vec3<S>& sigma) {
  if (const auto* b = std::get_if<BoxTpl<S>>(&p)) return BoxTpl<S>{b->half_extents.cwiseProduct(sigma)};
  if (const auto* c = std::get_if<CylinderTpl<S>>(&p))
    return CylinderTpl<S>{c->radius * sigma.x(), c->half_length * sigma.z()};
  return p;  // spheres are never stretched
}

/// The points of primitive p on the grid of per-axis spacing `cell`, in its own frame:
/// interior_samples of the primitive stretched by h / cell, stretched back.
template <Scalar S>
std::vector<Vec3<S>> primitive_points(const PrimitiveTpl<S>& p, S h, const Vec3<S>& cell) {
  if ((cell.array() == h).all()) return interior_samples(p, h);
  const Vec3<S> sigma = Vec3<S>::Constant(h).cwiseQuotient(cell);
  std::vector<Vec3<S>> pts = interior_samples(stretched(p, sigma), h);
  for (Vec3<S>& q : pts) q = q.cwiseQuotient(sigma);
  return pts;
}

template <Scalar S>
std::size_t object_point_count(const ObjectModelTpl<S>& m, S h, S k) {
  std::size_t n = 0;
  for (const auto& p : m.primitives) n += primitive_points(p, h, primitive_cell(p, h, k)).size();
  return n;
}

}  // namespace detail

/// The cell size h make_volume_samples uses for model m (see VolumeSampleOptionsTpl); 0 for a
/// model without primitives.
/// Complexity O(k V / h^3) for k (a few) growth steps.
template <Scalar S>
[[nodiscard]] S volume_sample_spacing(const ObjectModelTpl<S>& m, const VolumeSampleOptionsTpl<S>& options = {}) {
  if (options.spacing > S(0)) return options.spacing;
  if (m.primitives.empty()) return S(0);
  const S largest = bounding_box(m, RigidTransform<S>::identity()).sizes().maxCoeff();
  S vol(0);
  for (const auto& p : m.primitives) vol += std::visit([](const auto& s) { return volume(s); }, p);
  const std::size_t cap = std::max<std::size_t>(1, options.max_samples);
  S h = std::min(largest / options.cells_along_largest, std::cbrt(vol / S(cap)));
  if (!(h > S(0)) || !std::isfinite(h)) return S(0);
  for (int step = 0; step < 200; ++step) {
    const std::size_t n = detail::object_point_count(m, h, options.cells_across_thin);
    if (n <= cap) break;
    h *= std::max(S(1.01), std::cbrt(S(n) / S(cap)));
  }
  return h;
}

/// The volume samples of model m in its object frame, whose pose in the model frame is X_MO
/// (PlacedObject::X_MO): each primitive's grid points (see VolumeSampleOptionsTpl), posed by
/// X_OP = X_MO^{-1} X_MP.
/// Complexity O(k V / h^3) time (see volume_sample_spacing), O(points) memory.
template <Scalar S>
[[nodiscard]] VolumeSamplesTpl<S> make_volume_samples(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_MO,
                                                      const VolumeSampleOptionsTpl<S>& options = {}) {
  VolumeSamplesTpl<S> out;
  out.spacing = volume_sample_spacing(m, options);
  out.offsets.push_back(0);
  const auto X_MP = primitive_poses(m);
  const RigidTransform<S> X_OM = X_MO.inverse();
  for (std::size_t i = 0; i < m.primitives.size(); ++i) {
    const RigidTransform<S> X_OP = X_OM * X_MP[i];
    const Vec3<S> cell = detail::primitive_cell(m.primitives[i], out.spacing, options.cells_across_thin);
    for (const Vec3<S>& p : detail::primitive_points(m.primitives[i], out.spacing, cell))
      out.points.push_back(X_OP * p);
    out.offsets.push_back(out.points.size());
    out.cells.push_back(cell);
  }
  return out;
}

// ---- the overlays ------------------------------------------------------------------------------

/// An affine map x_N = A x_T + t from T's object frame into N's.
template <Scalar S>
struct AffineMapTpl {
  Mat3<S> A = Mat3<S>::Identity();
  Vec3<S> t = Vec3<S>::Zero();
  [[nodiscard]] Vec3<S> operator()(const Vec3<S>& x) const { return A * x + t; }
  /// The inverse map. Precondition: A invertible (a rotation times a positive diagonal here).
  [[nodiscard]] AffineMapTpl inverse() const {
    const Mat3<S> Ai = A.inverse();
    return {Ai, -(Ai * t)};
  }
  /// The map x -> A (x - from) + to.
  [[nodiscard]] static AffineMapTpl centred(const Mat3<S>& A, const Vec3<S>& from, const Vec3<S>& to) {
    return {A, to - A * from};
  }
};
using AffineMap = AffineMapTpl<double>;

/// The three overlays of a match, maps from T's object frame into N's (see the header comment).
template <Scalar S>
struct VolumeMapsTpl {
  AffineMapTpl<S> unscaled;                  ///< the whole template
  std::vector<AffineMapTpl<S>> scaled;       ///< per group pair
  std::vector<AffineMapTpl<S>> part_scaled;  ///< per group pair
  std::vector<int> part_scaled_group;        ///< per template primitive: the pair whose map moves it
};
using VolumeMaps = VolumeMapsTpl<double>;

/// The index of the run of `runs` nearest to primitive i by model index (0 for a primitive in the
/// run; else how many steps from the run's nearer end), ties to the run listed first; -1 when
/// `runs` is empty. Complexity O(runs).
[[nodiscard]] inline int nearest_group(std::span<const PrimitiveRun> runs, int i) {
  int best = -1;
  int best_d = std::numeric_limits<int>::max();
  for (std::size_t g = 0; g < runs.size(); ++g) {
    const int d = i < runs[g].first ? runs[g].first - i : (i > runs[g].last ? i - runs[g].last : 0);
    if (d < best_d) {
      best_d = d;
      best = static_cast<int>(g);
    }
  }
  return best;
}

namespace detail {

/// Per-axis scale taking the box of size size_T, rotated by R_NT, onto the box of size size_N
/// (1 along an axis where the rotated template box has no extent).
template <Scalar S>
Vec3<S> box_fit_scale(const Vec3<S>& size_T, const Vec3<S>& size_N, const Mat3<S>& R_NT) {
  const Vec3<S> rotated = R_NT.cwiseAbs() * size_T;
  Vec3<S> sc;
  for (int i = 0; i < 3; ++i) sc[i] = rotated[i] > S(0) ? size_N[i] / rotated[i] : S(1);
  return sc;
}

template <Scalar S>
void check_match(std::size_t n_T, std::size_t n_N, std::size_t salient) {
  if (n_T != n_N)
    throw std::invalid_argument("mismatched_volume_ratios: " + std::to_string(n_T) + " template groups but " +
                                std::to_string(n_N) + " new groups");
  if (n_T > 0 && salient >= n_T)
    throw std::invalid_argument("mismatched_volume_ratios: salient pair " + std::to_string(salient) + " of " +
                                std::to_string(n_T));
}

}  // namespace detail

/// The maps of the three overlays for group shapes groups_T[g] <-> groups_N[g] (object frames)
/// and relative rotation R_NT; template_primitive_count sizes part_scaled_group.
/// Throws std::invalid_argument when the spans differ in length or salient is out of range.
/// Complexity O(groups + template primitives x groups).
template <Scalar S>
[[nodiscard]] VolumeMapsTpl<S> volume_maps(std::span<const GroupShapeTpl<S>> groups_T,
                                           std::span<const GroupShapeTpl<S>> groups_N, const Mat3<S>& R_NT,
                                           std::size_t salient, std::size_t template_primitive_count = 0) {
  detail::check_match<S>(groups_T.size(), groups_N.size(), salient);
  VolumeMapsTpl<S> m;
  if (!groups_T.empty()) m.unscaled = AffineMapTpl<S>::centred(R_NT, groups_T[salient].com, groups_N[salient].com);
  std::vector<PrimitiveRun> runs;
  for (std::size_t g = 0; g < groups_T.size(); ++g) {
    const GroupShapeTpl<S>& gt = groups_T[g];
    const GroupShapeTpl<S>& gn = groups_N[g];
    const Vec3<S> sc = detail::box_fit_scale<S>(gt.box.sizes(), gn.box.sizes(), R_NT);
    m.scaled.push_back(AffineMapTpl<S>::centred(sc.asDiagonal() * R_NT, gt.centre(), gn.centre()));
    m.part_scaled.push_back(AffineMapTpl<S>::centred(sc.minCoeff() * R_NT, gt.centre(), gn.centre()));
    runs.push_back(gt.run);
  }
  for (std::size_t i = 0; i < template_primitive_count; ++i)
    m.part_scaled_group.push_back(nearest_group(runs, static_cast<int>(i)));
  return m;
}

// ---- the ratios --------------------------------------------------------------------------------

/// The six mismatched volume ratios of 6.4.1, each the fraction (weighted as in the header
/// comment) of that object's points not colliding with the other object, in [0, 1].
template <Scalar S>
struct VolumeRatiosTpl {
  S unscaled_template{1};
  S unscaled_object{1};
  S scaled_template{1};
  S scaled_object{1};
  S part_scaled_template{1};
  S part_scaled_object{1};
};
using VolumeRatios = VolumeRatiosTpl<double>;

namespace detail {

/// A solid a point is tested against: the primitive, and the affine map taking a point of the
/// source frame into the primitive's own frame.
template <Scalar S>
struct VolumeTarget {
  const PrimitiveTpl<S>* shape = nullptr;
  Mat3<S> M = Mat3<S>::Identity();
  Vec3<S> b = Vec3<S>::Zero();
};

/// Appends the primitives of group g, posed in the destination frame by g.X_OP, as targets of
/// points of the source frame that the map `to_destination` takes into the destination frame.
template <Scalar S>
void add_targets(std::vector<VolumeTarget<S>>& out, const GroupShapeTpl<S>& g, const AffineMapTpl<S>& to_destination) {
  for (std::size_t k = 0; k < g.primitives.size(); ++k) {
    const Mat3<S> Rt = g.X_OP[k].R.transpose();
    out.push_back({&g.primitives[k], Rt * to_destination.A, Rt * (to_destination.t - g.X_OP[k].p)});
  }
}

/// How many of `points` lie in at least one target. Points go in chunks, and each target's shape
/// is dispatched once per chunk, so the inner loop is one concrete contains().
/// Complexity O(points x targets), no allocation.
template <Scalar S>
std::size_t count_colliding(std::span<const Vec3<S>> points, std::span<const VolumeTarget<S>> targets) {
  constexpr std::size_t chunk = 256;
  std::array<bool, chunk> hit{};
  std::size_t total = 0;
  for (std::size_t start = 0; start < points.size(); start += chunk) {
    const std::size_t len = std::min(chunk, points.size() - start);
    const Vec3<S>* p = points.data() + start;
    std::fill_n(hit.begin(), len, false);
    std::size_t left = len;
    for (const VolumeTarget<S>& t : targets) {
      if (left == 0) break;
      std::visit(
          [&](const auto& shape) {
            for (std::size_t i = 0; i < len; ++i)
              if (!hit[i] && contains(shape, Vec3<S>(t.M * p[i] + t.b))) {
                hit[i] = true;
                --left;
              }
          },
          *t.shape);
    }
    total += len - left;
  }
  return total;
}

/// Points of the primitives of `samples` in no run of `groups`.
template <Scalar S>
std::size_t left_out_count(const VolumeSamplesTpl<S>& samples, std::span<const GroupShapeTpl<S>> groups) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < samples.primitive_count(); ++i) {
    bool grouped = false;
    for (const auto& g : groups) grouped = grouped || g.run.contains(static_cast<int>(i));
    if (!grouped) n += samples.count(i);
  }
  return n;
}

/// (grouped - colliding + w left_out) / (grouped + w left_out), 1 when the denominator is 0.
template <Scalar S>
S weighted_ratio(std::size_t grouped, std::size_t colliding, std::size_t left_out, S w) {
  const S total = S(grouped) + w * S(left_out);
  if (!(total > S(0))) return S(1);
  return std::clamp((S(grouped - colliding) + w * S(left_out)) / total, S(0), S(1));
}

}  // namespace detail

/// The six ratios from precomputed pieces: the two objects' samples (object frames), the group
/// shapes of each pair in their objects' frames (groups_T[g] <-> groups_N[g], group_shape with
/// the same X_MO the samples were made with), R_NT and the salient pair's index.
/// Preconditions: the runs of each object are disjoint and within its primitives; R_NT is
/// orthogonal (normally a signed permutation; a reflection does no harm). Throws std::invalid_argument when the spans
/// differ in length or salient >= groups (with groups). With no group pairs every ratio is 1. Complexity O((n_T + n_N)
/// x (P_T + P_N)) for n points and P primitives, three passes (one per overlay); allocates only the few solids tested
/// against (one per group pair and primitive).
template <Scalar S>
[[nodiscard]] VolumeRatiosTpl<S> mismatched_volume_ratios(const VolumeSamplesTpl<S>& samples_T,
                                                          std::span<const GroupShapeTpl<S>> groups_T,
                                                          const VolumeSamplesTpl<S>& samples_N,
                                                          std::span<const GroupShapeTpl<S>> groups_N,
                                                          const Mat3<S>& R_NT, std::size_t salient) {
  detail::check_match<S>(groups_T.size(), groups_N.size(), salient);
  VolumeRatiosTpl<S> r;
  const std::size_t G = groups_T.size();
  if (G == 0) return r;

  const S half(0.5);
  const std::size_t left_T = detail::left_out_count(samples_T, groups_T);
  const std::size_t left_N = detail::left_out_count(samples_N, groups_N);
  std::size_t grouped_T = 0, grouped_N = 0;
  for (std::size_t g = 0; g < G; ++g) {
    grouped_T += samples_T.count(groups_T[g].run);
    grouped_N += samples_N.count(groups_N[g].run);
  }

  std::size_t prims_T = 0, prims_N = 0;
  for (std::size_t g = 0; g < G; ++g) {
    prims_T += groups_T[g].primitives.size();
    prims_N += groups_N[g].primitives.size();
  }
  std::vector<detail::VolumeTarget<S>> targets;
  targets.reserve(std::max(prims_T, prims_N));

  // Unscaled: one rigid map T -> N through the salient groups' centres of volume.
  {
    const AffineMapTpl<S> to_N = AffineMapTpl<S>::centred(R_NT, groups_T[salient].com, groups_N[salient].com);
    const AffineMapTpl<S> to_T =
        AffineMapTpl<S>::centred(R_NT.transpose(), groups_N[salient].com, groups_T[salient].com);
    targets.clear();
    for (std::size_t g = 0; g < G; ++g) detail::add_targets(targets, groups_N[g], to_N);
    std::size_t hit_T = 0;
    for (std::size_t g = 0; g < G; ++g) hit_T += detail::count_colliding<S>(samples_T.of(groups_T[g].run), targets);
    targets.clear();
    for (std::size_t g = 0; g < G; ++g) detail::add_targets(targets, groups_T[g], to_T);
    std::size_t hit_N = 0;
    for (std::size_t g = 0; g < G; ++g) hit_N += detail::count_colliding<S>(samples_N.of(groups_N[g].run), targets);
    r.unscaled_template = detail::weighted_ratio(grouped_T, hit_T, left_T, half);
    r.unscaled_object = detail::weighted_ratio(grouped_N, hit_N, left_N, half);
  }

  // Scaled (uniform = false) and part-scaled (uniform = true): one map per group pair.
  const auto per_group = [&](bool uniform, std::size_t& hit_T, std::size_t& hit_N) {
    hit_T = hit_N = 0;
    const auto map_of = [&](std::size_t g) {
      const Vec3<S> sc = detail::box_fit_scale<S>(groups_T[g].box.sizes(), groups_N[g].box.sizes(), R_NT);
      const Mat3<S> A = uniform ? Mat3<S>(sc.minCoeff() * R_NT) : Mat3<S>(sc.asDiagonal() * R_NT);
      return AffineMapTpl<S>::centred(A, groups_T[g].centre(), groups_N[g].centre());
    };
    // template points of group g against every in-group new primitive, through g's map
    for (std::size_t g = 0; g < G; ++g) {
      const AffineMapTpl<S> to_N = map_of(g);
      targets.clear();
      for (std::size_t h = 0; h < G; ++h) detail::add_targets(targets, groups_N[h], to_N);
      hit_T += detail::count_colliding<S>(samples_T.of(groups_T[g].run), targets);
    }
    // new points against each template group g, through the inverse of g's map
    targets.clear();
    for (std::size_t g = 0; g < G; ++g) {
      const AffineMapTpl<S> to_N = map_of(g);
      const Mat3<S> Ai = to_N.A.inverse();
      detail::add_targets(targets, groups_T[g], AffineMapTpl<S>{Ai, -(Ai * to_N.t)});
    }
    for (std::size_t g = 0; g < G; ++g) hit_N += detail::count_colliding<S>(samples_N.of(groups_N[g].run), targets);
  };

  std::size_t hit_T = 0, hit_N = 0;
  per_group(false, hit_T, hit_N);
  r.scaled_template = detail::weighted_ratio(grouped_T, hit_T, std::size_t{0}, S(0));
  r.scaled_object = detail::weighted_ratio(grouped_N, hit_N, std::size_t{0}, S(0));
  per_group(true, hit_T, hit_N);
  r.part_scaled_template = detail::weighted_ratio(grouped_T, hit_T, left_T, half);
  r.part_scaled_object = detail::weighted_ratio(grouped_N, hit_N, left_N, half);
  return r;
}

/// The six ratios of a match of template T (object frame pose X_MO_T in its model frame, samples
/// samples_T made with that X_MO) and new object N: pairs[g] = (template run, new run), R_NT
/// taking T's object-frame vectors to N's, salient the index of the salient pair (the caller's
/// choice: the largest template group with non-table contacts). Builds the group shapes and calls
/// the overload above; see it for preconditions, throws and complexity (plus O(pairs) small
/// allocations for the group shapes: hoist them with group_shape when one pairing is scored
/// under many rotations).
template <Scalar S>
[[nodiscard]] VolumeRatiosTpl<S> mismatched_volume_ratios(const ObjectModelTpl<S>& T, const RigidTransform<S>& X_MO_T,
                                                          const VolumeSamplesTpl<S>& samples_T,
                                                          const ObjectModelTpl<S>& N, const RigidTransform<S>& X_MO_N,
                                                          const VolumeSamplesTpl<S>& samples_N,
                                                          std::span<const std::pair<PrimitiveRun, PrimitiveRun>> pairs,
                                                          const Mat3<S>& R_NT, std::size_t salient) {
  detail::check_match<S>(pairs.size(), pairs.size(), salient);
  std::vector<GroupShapeTpl<S>> gT, gN;
  gT.reserve(pairs.size());
  gN.reserve(pairs.size());
  for (const auto& [run_T, run_N] : pairs) {
    gT.push_back(group_shape(T, X_MO_T, run_T));
    gN.push_back(group_shape(N, X_MO_N, run_N));
  }
  return mismatched_volume_ratios<S>(samples_T, gT, samples_N, gN, R_NT, salient);
}

}  // namespace wbgrasp
