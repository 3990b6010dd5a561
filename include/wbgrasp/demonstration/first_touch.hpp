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
// at_rest_at_first_touch takes that motion out of the first touch, reading it as the demonstration
// did it: a roll of a round part (a cylinder about its axis) turns freely in the fingers and rolls
// along the table, so the object moved in the hand, which stayed where it was: the contacts are
// moved onto the object at rest keeping each part where it was in the world (reanchor_contacts);
// every other motion (the under-arm sign tilted 49 degrees and lifted 77 mm by its handle) the hand
// carried, so the contacts keep their place on the object.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <optional>
#include <variant>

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

namespace detail {

/// Where a robot part touches the object in k: a hand's knuckle contact point, else its first
/// robot-part contact's (object frame); nullopt when no robot part touches it.
[[nodiscard]] inline std::optional<Vec3<double>> touch_point(const Keyframe& k) {
  for (const HandState& h : k.hands)
    if (h.contact) return h.contact->p_O;
  for (const KeyframeContact& c : k.contacts)
    if (role_of(c.part) != BodyPartRole::environment) return c.p_O;
  return std::nullopt;
}


/// The angle of R's twist about the unit axis a (the swing-twist decomposition of its quaternion).
[[nodiscard]] inline double twist_angle(const Mat3<double>& R, const Vec3<double>& a) {
  const Eigen::Quaterniond q(R);
  return 2 * std::atan2(q.vec().dot(a), q.w());
}

}  // namespace detail

/// The index of the first keyframe in which a robot part (a hand's knuckle contact included)
/// touches the object, or nullopt.
[[nodiscard]] inline std::optional<std::size_t> first_touch(const GraspSequence& seq) {
  for (std::size_t k = 0; k < seq.keyframes.size(); ++k)
    if (detail::touch_point(seq.keyframes[k])) return k;
  return std::nullopt;
}

/// seq with the object at rest at its first touch (file comment). When the object at the first
/// touch lies past `tol` from the start keyframe's pose, with rho its motion in its own frame
/// (X_first = X_start rho):
///  - a roll: when the touched primitive (nearest the first touch's knuckle contact) is a cylinder
///    and rho turns it about its axis by more than tol.rotation, the object turned in the hand
///    (rolling on the table, which carries it along: the club rolled 93 degrees and came 28 mm
///    toward the robot), and the hand stayed: the first touch's contacts are moved onto the object
///    at the start keeping every part where it was in the world (reanchor_contacts);
///  - otherwise the hand carried the object: the contacts keep their place on it.
/// Either way the first touch's pose becomes the start; later keyframes are left as recorded (the
/// grasp closed, the object moves with the hand from there).
/// Otherwise seq unchanged.
[[nodiscard]] inline GraspSequence at_rest_at_first_touch(GraspSequence seq, const RestTolerance& tol = {}) {
  const std::optional<std::size_t> first = first_touch(seq);
  if (!first || seq.keyframes.empty()) return seq;
  Keyframe& k = seq.keyframes[*first];
  const RigidTransform<double> X_start = seq.keyframes.front().X_WO;
  if (!moved_from(k.X_WO, X_start, tol)) return seq;
  const PlacedObject object = place_on_table(seq.object);
  if (const std::optional<Vec3<double>> p = detail::touch_point(k)) {
    const RigidTransform<double> X_OM = object.X_MO.inverse();
    const int i = nearest_point(object.model, X_OM, *p).primitive;
    if (i >= 0 && std::holds_alternative<Cylinder>(object.model.primitives[static_cast<std::size_t>(i)])) {
      const Vec3<double> axis = (X_OM * primitive_poses(object.model)[static_cast<std::size_t>(i)]).R.col(2);
      if (std::abs(detail::twist_angle(Mat3<double>(X_start.R.transpose() * k.X_WO.R), axis)) > tol.rotation)
        reanchor_contacts(k, object, k.X_WO, X_start);
    }
  }
  k.X_WO = X_start;
  return seq;
}

}  // namespace wbgrasp
