// wbgrasp: a grasp sequence's first touch, with its object still at rest.
//
// The first keyframe in which a robot part touches the object is recorded at a contact event, and
// a demonstration merges the events of a grasp closing into one keyframe (reduce_keyframes.hpp):
// by the time it is recorded the hand may have moved the object already. The over-shoulder
// template's club had rolled 93 degrees about its axis and moved 30 mm, the under-arm sign 83 mm
// and 49 degrees, the palm-side bottle 12 mm and 7 degrees (the other templates under 8 mm and 2
// degrees). The recorded contacts are in the frame of the object as it then lay. Kept in that
// frame on an object at rest, they put the hand 9 cm from the club; carried to a new object, they
// carry the club's roll with them, harmless on a cylinder and not on a box: the over-shoulder
// lumber's mapped hand sat beside its side face, fingers pointing into the table, and the arm fit
// (penalty 8) that ranks the candidates scored that pose.
//
// reanchor_contacts moves a keyframe's contacts onto the object at another pose, keeping each
// part where it was in the world; at_rest_at_first_touch applies it to a sequence, so that its
// first touch finds the object where it started: the motion the object made before that keyframe
// (rho, in the object's frame) is taken out of it and of every later keyframe, each contact
// projected onto the object at its new pose. For a roll of a cylinder about its axis the
// projection is exact (a symmetry of the shape) and nothing moves in the world; otherwise each
// contact lands on the surface point nearest to where it was.
#pragma once

#include <Eigen/Geometry>
#include <numbers>
#include <optional>

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/placed_object.hpp"

namespace wbgrasp {

/// How far an object may have moved and still count as at rest.
struct RestTolerance {
  double distance = 0.01;                        ///< m
  double rotation = 5 * std::numbers::pi / 180;  ///< rad
};

/// Whether X lies past the tolerance from X_rest.
[[nodiscard]] inline bool moved_from(const RigidTransform<double>& X, const RigidTransform<double>& X_rest,
                                     const RestTolerance& tol = {}) {
  return (X.p - X_rest.p).norm() > tol.distance ||
         Eigen::AngleAxisd(Mat3<double>(X_rest.R.transpose() * X.R)).angle() > tol.rotation;
}

/// Moves the contacts of k (its hands' knuckle contacts too), recorded with the object at X_from,
/// onto the object at X_to: each contact's object point goes to the surface point of the object at
/// X_to nearest to where it was in the world, with that point's normal, and its relative
/// orientation keeps the part's world orientation. `object` gives the shape (its pose is not used).
inline void reanchor_contacts(Keyframe& k, const PlacedObject& object, const RigidTransform<double>& X_from,
                              const RigidTransform<double>& X_to) {
  const RigidTransform<double> X_WM = X_to * (object.X_WO().inverse() * object.X_WM);
  auto move = [&](KeyframeContact& c) {
    const NearestPoint<double> np = nearest_point(object.model, X_WM, Vec3<double>(X_from * c.p_O));
    c.p_O = X_to.inverse() * np.point;
    c.n_O = X_to.R.transpose() * np.normal;
    c.R_PO = Mat3<double>(c.R_PO * X_from.R.transpose() * X_to.R);
  };
  for (KeyframeContact& c : k.contacts) move(c);
  for (HandState& h : k.hands)
    if (h.contact) move(*h.contact);
}

/// The index of the first keyframe in which a robot part (a hand's knuckle contact included)
/// touches the object, or nullopt.
[[nodiscard]] inline std::optional<std::size_t> first_touch(const GraspSequence& seq) {
  for (std::size_t k = 0; k < seq.keyframes.size(); ++k) {
    const Keyframe& kf = seq.keyframes[k];
    for (const KeyframeContact& c : kf.contacts)
      if (role_of(c.part) != BodyPartRole::environment) return k;
    for (const HandState& h : kf.hands)
      if (h.contact) return k;
  }
  return std::nullopt;
}

/// seq with the object at rest at its first touch (file comment): when the object at the first
/// touch lies past `tol` from the first keyframe's pose (the start), that motion rho (X_first =
/// X_start rho) is taken out of the first touch and every later keyframe: pose X rho^-1, contacts
/// re-anchored onto it. Otherwise seq unchanged.
[[nodiscard]] inline GraspSequence at_rest_at_first_touch(GraspSequence seq, const RestTolerance& tol = {}) {
  const std::optional<std::size_t> first = first_touch(seq);
  if (!first || seq.keyframes.empty()) return seq;
  const RigidTransform<double> X_start = seq.keyframes.front().X_WO;
  if (!moved_from(seq.keyframes[*first].X_WO, X_start, tol)) return seq;
  const RigidTransform<double> rho_inv = seq.keyframes[*first].X_WO.inverse() * X_start;
  const PlacedObject object = place_on_table(seq.object);
  for (std::size_t k = *first; k < seq.keyframes.size(); ++k) {
    Keyframe& kf = seq.keyframes[k];
    const RigidTransform<double> X_to = kf.X_WO * rho_inv;
    reanchor_contacts(kf, object, kf.X_WO, X_to);
    kf.X_WO = X_to;
  }
  seq.keyframes[*first].X_WO = X_start;  // exactly, not up to roundoff
  return seq;
}

}  // namespace wbgrasp
