// wbgrasp: functional groups, and the ways a template and a new object line up (thesis 6.1-6.2, 6.5).
//
// A functional group set of an object is an ordered list of disjoint groups, each a run of
// contiguous primitives (6.2.2: "functional groups must consist of contiguous primitives");
// primitives in no group are left out (ignored, 6.2.2). A candidate alignment (a "match") of a
// template with a new object is a group set of each with the same number of groups, one of the
// three rotations of the template about the world z axis (6.2.1: 0, +90 and -90 degrees), and
// whether the template is left-right flipped (6.5). With more than one group, the line through
// the template's primitives, once rotated, must be parallel to the new object's (6.2.2); the groups
// are then paired in their order along that line. Lines are undirected (which end a file lists
// first is the author's choice, not geometry): two objects lying along the same axis line up
// under the 0 rotation only, two lying across each other under both +90 and -90, with opposite
// pairings.
//
// Which group sets exist is a reading of 6.2.2, and the thesis's own counts do not pin one down
// (4 sets for two primitives, Figure 6.5; 40 sign-paddle matches, 80 with the flip; 197 for two
// three-primitive objects). GroupSetRules selects the reading:
//  - thesis(): a one-group set is a single primitive or the whole object; a multi-group set is a
//    run of adjacent groups (no primitive skipped between two groups). Counts: 4 sets for two
//    primitives, 9 for three; sign-paddle 40 (80 flipped); two three-primitive objects 65 per
//    template side (130 with the flip), not 197. No reading tried gives all three numbers. (The 40
//    needs the two objects lying along the same axis; lying across each other they give 44.)
//  - contiguous_runs() (the default): a one-group set may also be any contiguous run of
//    primitives (e.g. a paddle's ball and handle together, as the best match of Figure 6.6 uses).
//    Counts: 4 for two primitives, 11 for three; sign-paddle 58 (116 flipped); two three-primitive
//    objects 125 per template side.
//
// Frames: everything is in each object's frame O (3.4.2). The rotation of a match is the
// signed-permutation matrix R_NT = A_N^T Rz(theta) A_T taking template object-frame vectors to new
// object-frame vectors, where A_X is the object frame's world rotation snapped to the nearest
// signed permutation ("aligning each object's coordinate frame with the global coordinate frame",
// 6.2.1). The flipped template is the template mirrored in the world plane x = 0 (the plane
// between the arms): its object frame is R_WO' = M R_WO D with M = D = diag(-1, 1, 1), so a point
// p_O of the template is D p_O on the flipped one.
#pragma once

#include <array>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wbgrasp/adaptation/group_shape.hpp"

namespace wbgrasp {

/// A functional group set: groups in model order, disjoint; primitives in none are left out.
struct GroupSet {
  int primitive_count = 0;
  std::vector<PrimitiveRun> groups;

  [[nodiscard]] std::size_t size() const { return groups.size(); }
  /// Index of the group holding primitive i, or nullopt if it is left out.
  [[nodiscard]] std::optional<std::size_t> group_of(int i) const {
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (groups[g].contains(i)) return g;
    return std::nullopt;
  }
  /// The left-out primitives, in model order.
  [[nodiscard]] std::vector<int> left_out() const {
    std::vector<int> r;
    for (int i = 0; i < primitive_count; ++i)
      if (!group_of(i)) r.push_back(i);
    return r;
  }
  friend bool operator==(const GroupSet&, const GroupSet&) = default;
};

/// "[0-1][2]" style text: each group's primitive range in brackets, in model order.
[[nodiscard]] inline std::string to_string(const GroupSet& s) {
  std::string r;
  for (const PrimitiveRun& g : s.groups) {
    // appended piece by piece ("[" + std::to_string(..) trips GCC 12's -Wrestrict false positive)
    r += '[';
    r += std::to_string(g.first);
    if (g.last != g.first) {
      r += '-';
      r += std::to_string(g.last);
    }
    r += ']';
  }
  return r;
}

/// Which group sets an object has (see the file comment for the two readings and their counts).
struct GroupSetRules {
  /// A one-group set may be any contiguous run; otherwise only a single primitive or the whole object.
  bool any_run_as_single_group = true;
  /// Multi-group sets may leave primitives out between two groups (the groups stay contiguous runs).
  bool gaps_between_groups = false;

  /// The reading that reproduces the thesis's 4 and 40/80.
  [[nodiscard]] static constexpr GroupSetRules thesis() { return {false, false}; }
  /// The default: contiguous multi-primitive single groups too.
  [[nodiscard]] static constexpr GroupSetRules contiguous_runs() { return {true, false}; }
  friend constexpr bool operator==(const GroupSetRules&, const GroupSetRules&) = default;
};

[[nodiscard]] constexpr std::string_view name_of(const GroupSetRules& r) {
  if (r == GroupSetRules::thesis()) return "thesis";
  if (r == GroupSetRules::contiguous_runs()) return "contiguous-runs";
  return r.gaps_between_groups ? "custom-with-gaps" : "custom";
}
[[nodiscard]] constexpr std::optional<GroupSetRules> group_set_rules_from_name(std::string_view n) {
  if (n == "thesis") return GroupSetRules::thesis();
  if (n == "contiguous-runs") return GroupSetRules::contiguous_runs();
  if (n == "with-gaps") return GroupSetRules{true, true};
  return std::nullopt;
}

namespace detail {

template <class F>
void extend_group_sets(int n, const GroupSetRules& rules, GroupSet& current, int next_first, F& f) {
  // current holds >= 1 group; try every next group starting at or after next_first
  const int lo = next_first;
  const int hi = rules.gaps_between_groups ? n - 1 : std::min(next_first, n - 1);
  for (int a = lo; a <= hi && a < n; ++a)
    for (int b = a; b < n; ++b) {
      current.groups.push_back({a, b});
      f(static_cast<const GroupSet&>(current));
      extend_group_sets(n, rules, current, b + 1, f);
      current.groups.pop_back();
    }
}

}  // namespace detail

/// Calls visit(const GroupSet&) for every functional group set of an object of n primitives under
/// `rules`: the one-group sets first (in model order of their first, then last primitive), then
/// the multi-group sets depth first. Complexity O(number of sets x n); the set passed is only
/// valid during the call.
template <class Visitor>
requires std::invocable<Visitor&, const GroupSet&>
void for_each_group_set(int n, const GroupSetRules& rules, Visitor&& visit) {
  GroupSet s{n, {}};
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      const bool allowed = rules.any_run_as_single_group || a == b || (a == 0 && b == n - 1);
      if (!allowed) continue;
      s.groups = {{a, b}};
      visit(static_cast<const GroupSet&>(s));
    }
  // multi-group sets: a first group, then at least one more
  auto multi = [&](const GroupSet& g) {
    if (g.size() >= 2) visit(g);
  };
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      s.groups = {{a, b}};
      detail::extend_group_sets(n, rules, s, b + 1, multi);
    }
}

/// Every functional group set of an object of n primitives, in for_each_group_set's order.
[[nodiscard]] inline std::vector<GroupSet> group_sets(int n, const GroupSetRules& rules = {}) {
  std::vector<GroupSet> r;
  for_each_group_set(n, rules, [&](const GroupSet& s) { r.push_back(s); });
  return r;
}

// ---- rotations and the lined-up frames ---------------------------------------------------------

/// The three rotations of the template about the world z axis (6.2.1).
enum class TemplateRotation : std::uint8_t { none, plus_90, minus_90 };
inline constexpr std::array<TemplateRotation, 3> all_template_rotations{
    TemplateRotation::none, TemplateRotation::plus_90, TemplateRotation::minus_90};

[[nodiscard]] constexpr int degrees_of(TemplateRotation r) {
  return r == TemplateRotation::none ? 0 : r == TemplateRotation::plus_90 ? 90 : -90;
}
[[nodiscard]] constexpr std::optional<TemplateRotation> template_rotation_from_degrees(int d) {
  for (TemplateRotation r : all_template_rotations)
    if (degrees_of(r) == d) return r;
  return std::nullopt;
}

/// The rotation about world z by a multiple of 90 degrees, exactly (no rounding in the entries).
template <Scalar S>
[[nodiscard]] Mat3<S> world_z_rotation(TemplateRotation r) {
  Mat3<S> R = Mat3<S>::Identity();
  if (r == TemplateRotation::none) return R;
  const S s = r == TemplateRotation::plus_90 ? S(1) : S(-1);
  R << S(0), -s, S(0), s, S(0), S(0), S(0), S(0), S(1);
  return R;
}

/// The proper signed permutation matrix nearest R (largest trace(A^T R) of the 24), ties to the
/// first in a fixed order. Complexity O(1).
template <Scalar S>
[[nodiscard]] Mat3<S> snap_to_axes(const Mat3<S>& R) {
  static constexpr std::array<std::array<int, 3>, 6> perms{
      {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  Mat3<S> best = Mat3<S>::Identity();
  S best_score = -std::numeric_limits<S>::infinity();
  for (const auto& p : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Mat3<S> A = Mat3<S>::Zero();
      for (int c = 0; c < 3; ++c) A(p[static_cast<std::size_t>(c)], c) = (signs >> c) & 1 ? S(-1) : S(1);
      if (A.determinant() < S(0)) continue;
      const S score = (A.transpose() * R).trace();
      if (score > best_score + S(1e-12)) best_score = score, best = A;
    }
  return best;
}

/// The mirror D = diag(-1, 1, 1) of the left-right flip (6.5), in object and part frames alike.
template <Scalar S>
[[nodiscard]] Mat3<S> flip_mirror() {
  return Vec3<S>(S(-1), S(1), S(1)).asDiagonal();
}

/// An object as the matcher sees it: its model, its object frame, the world rotation of that
/// frame snapped to the axes, and the line through its primitives (model z) in the object frame.
template <Scalar S>
struct MatchObjectTpl {
  const ObjectModelTpl<S>* model = nullptr;
  RigidTransform<S> X_MO;              ///< object frame in the model frame
  Mat3<S> A_WO = Mat3<S>::Identity();  ///< snap_to_axes(R_WO)
  Vec3<S> axis_O = Vec3<S>::UnitZ();   ///< model +z (primitive 0 toward the last) in the object frame
  bool flipped = false;                ///< the mirror image of the object (6.5)

  [[nodiscard]] int primitive_count() const { return static_cast<int>(model->primitives.size()); }
};
using MatchObject = MatchObjectTpl<double>;

/// The matcher's view of a placed object (its model must outlive the view).
template <Scalar S>
[[nodiscard]] MatchObjectTpl<S> match_object(const ObjectModelTpl<S>& model, const RigidTransform<S>& X_WM,
                                             const RigidTransform<S>& X_MO) {
  MatchObjectTpl<S> o;
  o.model = &model;
  o.X_MO = X_MO;
  o.A_WO = snap_to_axes<S>(X_WM.R * X_MO.R);
  o.axis_O = X_MO.R.transpose() * Vec3<S>::UnitZ();
  return o;
}

/// The left-right flipped view: world rotation M A D, axis D a (file comment).
template <Scalar S>
[[nodiscard]] MatchObjectTpl<S> flipped(MatchObjectTpl<S> o) {
  const Mat3<S> D = flip_mirror<S>();
  o.A_WO = D * o.A_WO * D;  // M = D numerically
  o.axis_O = D * o.axis_O;
  o.flipped = !o.flipped;
  return o;
}

/// The lined-up rotation R_NT = A_N^T Rz A_T of template view T and new object N (file comment).
template <Scalar S>
[[nodiscard]] Mat3<S> lined_up_rotation(const MatchObjectTpl<S>& T, const MatchObjectTpl<S>& N, TemplateRotation r) {
  return N.A_WO.transpose() * world_z_rotation<S>(r) * T.A_WO;
}

/// One candidate alignment of 6.2: group sets of both, the rotation, the flip, and the pairing.
template <Scalar S>
struct GroupMatchTpl {
  GroupSet template_groups;
  GroupSet object_groups;
  TemplateRotation rotation = TemplateRotation::none;
  bool flipped = false;
  /// Template group i is paired with object group pairing[i].
  std::vector<std::size_t> pairing;
  Mat3<S> R_NT = Mat3<S>::Identity();  ///< template (flipped if so) object frame -> new object frame
};
using GroupMatch = GroupMatchTpl<double>;

/// Options of match enumeration.
struct MatchOptions {
  GroupSetRules rules = GroupSetRules::contiguous_runs();
  bool include_flipped = true;  ///< also the left-right flipped template (6.5)
};

/// Calls visit(const GroupMatchTpl<S>&) for every valid match (6.2.2) of the template view T with
/// the new object view N: same number of groups; with two or more groups, the rotated template
/// line parallel to the new object's, groups paired in order along it. Order: unflipped template
/// first, then flipped; within each, template sets in for_each_group_set order, then object sets,
/// then the rotations 0, +90, -90. Complexity O(sets_T x sets_N x 3 x groups).
template <Scalar S, class Visitor>
requires std::invocable < Visitor&, const GroupMatchTpl<S>
& > void for_each_match(const MatchObjectTpl<S>& T, const MatchObjectTpl<S>& N, const MatchOptions& options,
                        Visitor&& visit) {
  const std::vector<GroupSet> sets_T = group_sets(T.primitive_count(), options.rules);
  const std::vector<GroupSet> sets_N = group_sets(N.primitive_count(), options.rules);
  GroupMatchTpl<S> m;
  for (int flip = 0; flip < (options.include_flipped ? 2 : 1); ++flip) {
    const MatchObjectTpl<S> view = flip ? flipped(T) : T;
    m.flipped = view.flipped;
    for (const GroupSet& st : sets_T)
      for (const GroupSet& sn : sets_N) {
        if (st.size() != sn.size()) continue;
        for (TemplateRotation r : all_template_rotations) {
          const Mat3<S> R_NT = lined_up_rotation(view, N, r);
          S along = S(1);
          if (st.size() >= 2) {
            along = (R_NT * view.axis_O).dot(N.axis_O);
            if (std::abs(along) < S(1) - S(1e-6)) continue;  // the lines are not parallel
          }
          m.template_groups = st;
          m.object_groups = sn;
          m.rotation = r;
          m.R_NT = R_NT;
          m.pairing.resize(st.size());
          for (std::size_t i = 0; i < st.size(); ++i) m.pairing[i] = along > S(0) ? i : st.size() - 1 - i;
          visit(static_cast<const GroupMatchTpl<S>&>(m));
        }
      }
  }
}

/// Every valid match, in for_each_match's order.
template <Scalar S>
[[nodiscard]] std::vector<GroupMatchTpl<S>> matches(const MatchObjectTpl<S>& T, const MatchObjectTpl<S>& N,
                                                    const MatchOptions& options = {}) {
  std::vector<GroupMatchTpl<S>> r;
  for_each_match(T, N, options, [&](const GroupMatchTpl<S>& m) { r.push_back(m); });
  return r;
}

/// The group shape of a flipped template: every pose and the box mirrored by D (file comment).
/// Primitives are symmetric in their own x = 0 plane, so the mirrored primitive is the same shape.
template <Scalar S>
[[nodiscard]] GroupShapeTpl<S> mirrored(GroupShapeTpl<S> g) {
  const Mat3<S> D = flip_mirror<S>();
  for (RigidTransform<S>& X : g.X_OP) X = {D * X.R * D, D * X.p};
  const Vec3<S> lo = D * g.box.min(), hi = D * g.box.max();
  g.box = AlignedBox3<S>(lo.cwiseMin(hi), lo.cwiseMax(hi));
  g.com = D * g.com;
  return g;
}

}  // namespace wbgrasp
