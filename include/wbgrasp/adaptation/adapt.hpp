// wbgrasp: adapting a template grasp sequence to a new object (thesis ch. 6): every candidate
// alignment (functional groups x rotations x flip, functional_groups.hpp) scored by the ten
// penalties and ranked by quality (quality.hpp), and the template's keyframes mapped onto the new
// object through the chosen candidate (dimensionally normalised coordinates,
// normalized_coordinates.hpp).
//
// Contacts. Every keyframe's contacts are mapped: the non-hand contacts (table ones included) and
// each hand's knuckle contact (4.3). A contact belongs to the template primitive it lies on; it is
// mapped through that primitive's group, or, if the primitive is left out, through the group
// nearest the contact (6.2.2). Penalties 7 and 10 count the non-table contacts only (the table
// contacts of the new object follow from its placement, not from the template).
//
// The left-right flipped template (6.5): the template mirrored in the world plane x = 0. Its
// object is geometrically the same object in its own frame (every primitive is symmetric in the
// object frame's x = 0 plane: see functional_groups.hpp), so only the contacts change: p_O and n_O
// by D = diag(-1, 1, 1), the part by mirrored(part), p_P by D and R_PO by D R_PO D. This assumes a
// robot built mirror-symmetric, each left link frame the mirror image of the right one (the
// shipped humanoid is; its left joint axes mirror the right ones, so the mirrored configuration
// swaps the two arms' and hands' angle vectors: mirrored_configuration).
//
// The candidate's arm fit (penalties 8 and 9) is computed at the first keyframe in which an arm
// touches the object, with the new object at its start pose (6.4.3); identical mapped contacts
// share one fit (a cache), which is most of the candidates of a multi-primitive object.
//
// The template's first touch, at rest (ours). A demonstration records its first touch once the
// grasp has closed, and the hand may have moved the object by then (over-shoulder's club rolled 93
// degrees about its axis, under-arm's sign was tilted 49 degrees and lifted 77 mm by its handle).
// Its contacts are in the frame of the object as it then lay, while the new object is fitted at
// rest: the club's roll, carried onto a box, put the over-shoulder lumber's hand beside its side
// face with the fingers pointing into the table, and the fit scored that. Both the candidates and
// the mapped sequence therefore use the template with its first touch at rest
// (at_rest_at_first_touch, demonstration/first_touch.hpp; AdaptOptions::at_rest): a roll of the
// touched cylinder about its axis is taken out keeping the hand where it was, any other motion
// was the hand's and the contacts keep their place on the object.
#pragma once

#include <algorithm>
#include <concepts>
#include <map>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "wbgrasp/adaptation/arm_fit.hpp"
#include "wbgrasp/adaptation/functional_groups.hpp"
#include "wbgrasp/adaptation/normalized_coordinates.hpp"
#include "wbgrasp/adaptation/quality.hpp"
#include "wbgrasp/adaptation/volume_ratios.hpp"
#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/demonstration/first_touch.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/robot_traits.hpp"  // the core's RobotModel as a GraspingRobot

namespace wbgrasp {

/// Settings of adaptation.
struct AdaptOptions {
  MatchOptions match;                     ///< which group sets, and the flip
  VolumeSampleOptionsTpl<double> volume;  ///< the volume ratios' sampling
  ArmFitOptionsTpl<double> arm_fit;       ///< penalties 8 and 9
  /// The template's first touch is taken with its object at rest (at_rest_at_first_touch) when it
  /// had moved past this: see the file comment.
  RestTolerance at_rest{};
};

/// One scored candidate (6.4).
struct AdaptationCandidate {
  std::size_t index = 0;  ///< in for_each_match order: a stable name of the candidate
  GroupMatch match;
  Penalties penalties;
  double quality = 0;
  std::size_t salient_pair = 0;  ///< the template group the unscaled ratios line up by (6.4.1)
};

/// Every candidate of a template and a new object, best first (ties in enumeration order).
struct Adaptation {
  std::vector<AdaptationCandidate> candidates;
  int first_arm_keyframe = -1;  ///< the keyframe the arm fit used; -1 if no arm touches the object
  std::size_t arm_fits = 0;     ///< arm fits computed (the rest came from the cache)
  [[nodiscard]] const AdaptationCandidate* best() const { return candidates.empty() ? nullptr : &candidates.front(); }
};

/// The configuration of the mirrored robot (see the file comment): arms and hands swapped.
template <RobotKinematics R>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] Eigen::VectorXd mirrored_configuration(const R& robot, const Eigen::VectorXd& q) {
  Eigen::VectorXd m = q;
  for (Side s : both_sides) {
    set_arm_angles(robot, other(s), arm_angles_of(robot, s, q), m);
    set_hand_angles(robot, other(s), hand_angles_of(robot, s, q), m);
  }
  return m;
}

/// A contact of the template mirrored by the left-right flip (6.5).
[[nodiscard]] inline KeyframeContact mirrored(KeyframeContact c) {
  const Mat3<double> D = flip_mirror<double>();
  c.part = mirrored(c.part);
  c.p_O = D * c.p_O;
  c.n_O = D * c.n_O;
  c.p_P = D * c.p_P;
  c.R_PO = D * c.R_PO * D;
  return c;
}

/// Where the arm fit of a candidate starts (6.4.3): the first arm keyframe's configuration and
/// the preshapes of its hands that touch or grasp, mirrored for a flipped template.
struct InitialGraspStart {
  Eigen::VectorXd q;
  std::array<std::optional<Preshape>, 2> preshapes{};
};
template <RobotKinematics R>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] InitialGraspStart initial_grasp_start(const R& robot, const Keyframe& kf, bool flipped) {
  InitialGraspStart r{flipped ? mirrored_configuration(robot, kf.q) : kf.q, {}};
  for (Side s : both_sides) {
    const HandState& h = kf.hands[index_of(s)];
    if (h.contact || h.grasping) r.preshapes[index_of(flipped ? other(s) : s)] = h.preshape;
  }
  return r;
}

namespace detail {

/// A template contact: where it is in the sequence, and the primitive it lies on.
struct TemplateContactRef {
  std::size_t keyframe = 0;
  int hand = -1;          ///< index_of(Side) for a knuckle contact, -1 for keyframe.contacts[index]
  std::size_t index = 0;  ///< into keyframe.contacts
  bool table = false;
  int primitive = 0;
};

inline const KeyframeContact& contact_of(const GraspSequence& s, const TemplateContactRef& r) {
  const Keyframe& k = s.keyframes[r.keyframe];
  return r.hand >= 0 ? *k.hands[static_cast<std::size_t>(r.hand)].contact : k.contacts[r.index];
}

/// The prepared template: placed, its contacts listed with their primitives, its group shapes.
struct PreparedTemplate {
  PlacedObject placed;
  std::vector<TemplateContactRef> contacts;
  VolumeSamplesTpl<double> samples;
  int first_arm_keyframe = -1;
};

inline PreparedTemplate prepare_template(const GraspSequence& seq, const AdaptOptions& opt) {
  PreparedTemplate t;
  t.placed = place_on_table(seq.object);
  for (std::size_t k = 0; k < seq.keyframes.size(); ++k) {
    const Keyframe& kf = seq.keyframes[k];
    for (std::size_t i = 0; i < kf.contacts.size(); ++i) {
      const KeyframeContact& c = kf.contacts[i];
      t.contacts.push_back({k, -1, i, c.part == BodyPart::table, primitive_of(t.placed.model, t.placed.X_MO, c.p_O)});
    }
    for (Side s : both_sides)
      if (const auto& h = kf.hands[index_of(s)].contact)
        t.contacts.push_back({k, int(index_of(s)), 0, false, primitive_of(t.placed.model, t.placed.X_MO, h->p_O)});
  }
  if (const std::optional<std::size_t> k = first_touch(seq)) t.first_arm_keyframe = int(*k);
  t.samples = make_volume_samples(t.placed.model, t.placed.X_MO, opt.volume);
  return t;
}

/// A template contact mapped through a match: the new contact, and whether it lay on a left-out primitive.
struct MappedContact {
  KeyframeContact contact;  ///< on the new object (part and p_P mirrored for a flipped template)
  bool left_out = false;
  double displacement = 0;  ///< |R_NT p_T - p_N|, lined-up object frames (6.4.2)
};

/// The point lands on the new group's surface (map_contact); where that lies inside another of the
/// new object's primitives (a handle's end sunk in its board), on the object's surface nearest it.
inline MappedContact map_one(const KeyframeContact& original, int primitive, const GroupMatch& m,
                             const std::vector<GroupShape>& shapes_T, const std::vector<GroupShape>& shapes_N,
                             const PlacedObject& T, const PlacedObject& N) {
  KeyframeContact c = m.flipped ? mirrored(original) : original;
  std::optional<std::size_t> g = m.template_groups.group_of(primitive);
  MappedContact r;
  r.left_out = !g.has_value();
  if (!g) g = nearest_group<double>(shapes_T, T.model, T.X_MO, primitive, c.p_O);
  NearestPoint<double> np = map_contact(shapes_T[*g], shapes_N[m.pairing[*g]], m.R_NT, c.p_O);
  if (N.model.primitives.size() > 1) {
    const RigidTransform<double> X_OM = N.X_MO.inverse();
    const NearestPoint<double> on = nearest_point(N.model, X_OM, np.point);
    if (std::abs(on.signed_distance) > 1e-9) np = on;
  }
  r.displacement = (m.R_NT * c.p_O - np.point).norm();
  c.p_O = np.point;
  c.n_O = np.normal;
  c.R_PO = c.R_PO * m.R_NT.transpose();
  r.contact = c;
  return r;
}

inline std::vector<GroupShape> shapes_of(const PlacedObject& o, const GroupSet& s, bool flip) {
  std::vector<GroupShape> r;
  for (const PrimitiveRun& run : s.groups) {
    GroupShape g = group_shape(o.model, o.X_MO, run);
    r.push_back(flip ? mirrored(std::move(g)) : std::move(g));
  }
  return r;
}

}  // namespace detail

namespace detail {

/// The key of an arm fit: the mapped contacts of the first arm keyframe (part, p_O and R_PO
/// rounded to 1e-7) and the flip.
inline std::vector<long long> arm_fit_key(const std::vector<KeyframeContact>& cs, bool flip) {
  std::vector<long long> k{flip ? 1 : 0};
  for (const auto& x : cs) {
    k.push_back(static_cast<long long>(index_of(x.part)));
    for (int i = 0; i < 3; ++i) k.push_back(std::llround(x.p_O[i] * 1e7));
    for (int i = 0; i < 9; ++i) k.push_back(std::llround(x.R_PO(i / 3, i % 3) * 1e7));
  }
  return k;
}

/// Penalties 7 (contact distance) and 10 (left-out contacts) of a match into cand, the first arm keyframe's mapped
/// contacts, and the salient group: the largest template group with non-table contacts (else the
/// largest), into cand.salient_pair.
inline std::vector<KeyframeContact> map_contacts(const GraspSequence& templ, const PreparedTemplate& T,
                                                 const GroupMatch& m, const std::vector<GroupShape>& shapes_T,
                                                 const std::vector<GroupShape>& shapes_N, const PlacedObject& N,
                                                 AdaptationCandidate& cand) {
  std::vector<KeyframeContact> first;
  std::vector<bool> group_has_contact(m.template_groups.size(), false);
  for (const auto& ref : T.contacts) {
    if (ref.table) continue;
    const MappedContact mc = map_one(contact_of(templ, ref), ref.primitive, m, shapes_T, shapes_N, T.placed, N);
    cand.penalties[Penalty::contact_distance] += mc.displacement;
    if (mc.left_out)
      cand.penalties[Penalty::left_out_contacts] += 1;
    else
      group_has_contact[*m.template_groups.group_of(ref.primitive)] = true;
    if (int(ref.keyframe) == T.first_arm_keyframe) first.push_back(mc.contact);
  }
  double best_volume = -1;
  for (int pass = 0; pass < 2 && best_volume < 0; ++pass)
    for (std::size_t g = 0; g < shapes_T.size(); ++g)
      if ((pass == 1 || group_has_contact[g]) && shapes_T[g].volume > best_volume)
        best_volume = shapes_T[g].volume, cand.salient_pair = g;
  return first;
}

/// Penalties 1-6 of a match (the mismatched volume ratios) into cand.
inline void volume_penalties(const PreparedTemplate& T, const PlacedObject& object,
                             const VolumeSamplesTpl<double>& samples_N, const GroupMatch& m,
                             AdaptationCandidate& cand) {
  std::vector<std::pair<PrimitiveRun, PrimitiveRun>> pairs;
  for (std::size_t g = 0; g < m.template_groups.size(); ++g)
    pairs.emplace_back(m.template_groups.groups[g], m.object_groups.groups[m.pairing[g]]);
  const VolumeRatiosTpl<double> v = mismatched_volume_ratios(T.placed.model, T.placed.X_MO, T.samples, object.model,
                                                             object.X_MO, samples_N, pairs, m.R_NT, cand.salient_pair);
  cand.penalties[Penalty::unscaled_template] = v.unscaled_template;
  cand.penalties[Penalty::unscaled_object] = v.unscaled_object;
  cand.penalties[Penalty::scaled_template] = v.scaled_template;
  cand.penalties[Penalty::scaled_object] = v.scaled_object;
  cand.penalties[Penalty::part_scaled_template] = v.part_scaled_template;
  cand.penalties[Penalty::part_scaled_object] = v.part_scaled_object;
}

}  // namespace detail

/// Scores every candidate alignment of the template sequence with the new object (6.2-6.5) and
/// ranks them by quality with coefficients c. The robot is the one the template was recorded on.
/// Complexity: O(candidates x (contacts + volume samples x primitives)) plus one arm fit per
/// distinct first-keyframe mapping (fits are cached by the mapped contacts).
template <GraspingRobot R>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] Adaptation adapt_candidates(const R& robot, const GraspSequence& recorded,
                                                   const PlacedObject& object, const QualityCoefficients& c,
                                                   const AdaptOptions& opt = {}) {
  const GraspSequence templ = at_rest_at_first_touch(recorded, opt.at_rest);
  Adaptation out;
  const detail::PreparedTemplate T = detail::prepare_template(templ, opt);
  out.first_arm_keyframe = T.first_arm_keyframe;
  const VolumeSamplesTpl<double> samples_N = make_volume_samples(object.model, object.X_MO, opt.volume);
  const MatchObject view_T = match_object(T.placed.model, T.placed.X_WM, T.placed.X_MO);
  const MatchObject view_N = match_object(object.model, object.X_WM, object.X_MO);
  robot_data_t<R> data = robot_traits<R>::make_data(robot);
  std::map<std::vector<long long>, std::pair<double, double>> fit_cache;  // awkwardness, collision

  std::size_t index = 0;
  for_each_match(view_T, view_N, opt.match, [&](const GroupMatch& m) {
    AdaptationCandidate cand;
    cand.index = index++;
    cand.match = m;
    const std::vector<GroupShape> shapes_T = detail::shapes_of(T.placed, m.template_groups, m.flipped);
    const std::vector<GroupShape> shapes_N = detail::shapes_of(object, m.object_groups, false);
    const std::vector<KeyframeContact> first = detail::map_contacts(templ, T, m, shapes_T, shapes_N, object, cand);
    detail::volume_penalties(T, object, samples_N, m, cand);
    // penalties 8 and 9 (6.4.3, 6.4.4)
    if (T.first_arm_keyframe >= 0 && !first.empty()) {
      const auto key = detail::arm_fit_key(first, m.flipped);
      auto it = fit_cache.find(key);
      if (it == fit_cache.end()) {
        const Keyframe& kf = templ.keyframes[static_cast<std::size_t>(T.first_arm_keyframe)];
        const auto [q0, preshapes] = initial_grasp_start(robot, kf, m.flipped);
        const ArmFitTpl<double> fit =
            fit_initial_grasp(robot, data, q0, object.X_WO(), object.model, object.X_WM,
                              std::span<const KeyframeContact>(first), preshapes, opt.arm_fit);
        it = fit_cache.emplace(key, std::make_pair(fit.awkwardness, fit.collision)).first;
        ++out.arm_fits;
      }
      cand.penalties[Penalty::awkwardness] = it->second.first;
      cand.penalties[Penalty::collision] = it->second.second;
    }
    cand.quality = quality(cand.penalties, c);
    out.candidates.push_back(std::move(cand));
  });
  std::stable_sort(out.candidates.begin(), out.candidates.end(),
                   [](const AdaptationCandidate& a, const AdaptationCandidate& b) { return a.quality > b.quality; });
  return out;
}

/// The template sequence mapped onto the new object through a candidate match: every keyframe's
/// contacts mapped (6.3), parts, hands and configuration mirrored for a flipped template, and an
/// initial guess of the object's pose per keyframe for adjustment (ch. 7): the new object's start
/// pose while the template object has not moved (within 1 mm and 1 degree), afterwards the start
/// pose moved by the template object's own displacement since its start: its translation in the
/// world, its turn in its own frame carried to the new object's frame by the match's lined-up
/// rotation R_NT (a turn applied in the world frame instead rolls a club about its axis but
/// pitches a bat lying at another angle, 90 degrees into the table). A guess, named so:
/// adjustment decides the real pose.
template <RobotKinematics R>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] GraspSequence map_sequence(const R& robot, const GraspSequence& recorded,
                                                  const PlacedObject& object, const GroupMatch& m,
                                                  const RestTolerance& at_rest = {}) {
  const GraspSequence templ = at_rest_at_first_touch(recorded, at_rest);
  const PlacedObject T = place_on_table(templ.object);
  const std::vector<GroupShape> shapes_T = detail::shapes_of(T, m.template_groups, m.flipped);
  const std::vector<GroupShape> shapes_N = detail::shapes_of(object, m.object_groups, false);
  GraspSequence out;
  out.name = templ.name + " -> " + object.model.name;
  out.template_id = templ.template_id;
  out.robot = templ.robot;
  out.object = object.model;
  const RigidTransform<double> X_WT0 = templ.keyframes.empty() ? T.X_WO() : templ.keyframes.front().X_WO;
  const RigidTransform<double> X_WN0 = object.X_WO();
  const Mat3<double> D = flip_mirror<double>();
  for (const Keyframe& k : templ.keyframes) {
    Keyframe n = k;
    if (m.flipped) {
      n.q = mirrored_configuration(robot, k.q);
      for (PartChange& e : n.events) e.part = mirrored(e.part);
      for (BodyPart& p : n.touching) p = mirrored(p);
      std::sort(n.touching.begin(), n.touching.end());
      std::swap(n.hands[0], n.hands[1]);
    }
    for (std::size_t i = 0; i < k.contacts.size(); ++i)
      n.contacts[i] = detail::map_one(k.contacts[i], primitive_of(T.model, T.X_MO, k.contacts[i].p_O), m, shapes_T,
                                      shapes_N, T, object)
                          .contact;
    for (Side s : both_sides)
      if (const auto& h = k.hands[index_of(s)].contact)
        n.hands[index_of(m.flipped ? other(s) : s)].contact =
            detail::map_one(*h, primitive_of(T.model, T.X_MO, h->p_O), m, shapes_T, shapes_N, T, object).contact;
    // the object's pose: still at the start, or the start moved by the template's displacement
    RigidTransform<double> X_WT = k.X_WO;
    RigidTransform<double> X_WT0m = X_WT0;
    if (m.flipped) {
      X_WT = {D * X_WT.R * D, D * X_WT.p};
      X_WT0m = {D * X_WT0.R * D, D * X_WT0.p};
    }
    const double moved = (X_WT.p - X_WT0m.p).norm();
    const double turned = Eigen::AngleAxisd(X_WT.R * X_WT0m.R.transpose()).angle();
    if (moved < 1e-3 && turned < deg_to_rad(1.0))
      n.X_WO = X_WN0;
    else  // the template's turn in its own frame, carried to the new object's by the match's R_NT
      n.X_WO = {X_WN0.R * m.R_NT * (X_WT0m.R.transpose() * X_WT.R) * m.R_NT.transpose(), X_WN0.p + (X_WT.p - X_WT0m.p)};
    out.keyframes.push_back(std::move(n));
  }
  return out;
}

}  // namespace wbgrasp
