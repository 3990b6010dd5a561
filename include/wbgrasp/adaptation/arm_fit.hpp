// wbgrasp: the awkwardness of the initial grasp arm position and its collisions (thesis 6.4.3,
// 6.4.4): two of the ten penalties of a candidate match, both read off one quick fit of the arms to
// the first keyframe in which an arm touches the new object.
//
// The object has not moved yet when an arm first touches it, so its pose is its start pose on the
// table. The desired contacts of that keyframe (mapped onto the new object, 6.3) say where each
// contact point of a hand, lower arm or upper arm should be; fit_initial_grasp
//
//  1. (awkwardness, 6.4.3) minimises, over the angles of each arm that has contacts, how badly the
//     contacts are made, collisions ignored, and returns the objective at the minimum:
//        sum over contacts of |part point(q) - target|  +  orientation_weight * (palm angle error)
//     for hands (metres). A contact the arm cannot reach is made badly, so the value is large;
//  2. (collisions, 6.4.4) at those angles, with each fitted hand in its preshape's open joint
//     vector, scores the penetration of the hand's collision spheres and capsules into the object
//     (weight 1) and below the table top (weight 0.25: "we penalize heavily for collisions between
//     the hand and the object, and less so for the hand and the table"), then makes three quick
//     attempts to push the collisions away and keeps the lowest score ("We do this three times,
//     and take the lowest collision score").
//
// Targets. A contact (demonstration/keyframe.hpp) gives the point p_O on the object (object
// frame), the outward normal n_O there, the point p_P on the part (part frame) and their signed
// distance along the normal, so the part point's target is t_W = X_WO (p_O + distance n_O); for a
// hand p_P is the middle knuckle (on the palm), the distance its usual 1-3 cm off the surface, and
// R_PO the object's orientation in the part frame, so the part frame's target orientation is
// R_WP* = R_WO R_PO^T.
//
// Method and its named approximations:
//  - The minimisation is solve_arm_ik (robot/inverse_kinematics.hpp), one arm at a time,
//    warm-started from q_start with a few seeded restarts (ik_starts; the IK stops at the first
//    start that reaches). A hand target farther from the shoulder than the arm's reach (the sum of
//    its link lengths) gets the warm start only: no restart can do better there. The IK places
//    the arm's palm point and the palm link's orientation, so a hand contact becomes the palm point
//    target X_WP* (X_PA p_palm), X_WP* = (R_WP*, t_W - R_WP* p_P), with X_PA the arm palm point's
//    link in the part frame (both are the palm link in the shipped humanoid: the conversion is
//    exact for points rigidly attached to the palm; it is read off forward kinematics with the hand
//    in its preshape). APPROXIMATION (least squares): the IK minimises |palm error|^2 +
//    orientation_weight^2 (angle error)^2 (the squared form of |e| + w theta), and the awkwardness
//    is then evaluated at the knuckle itself; both are 0 at a reachable contact, and otherwise the
//    knuckle and palm errors differ by at most 2 sin(theta / 2) |p_knuckle - p_palm| (a 4.6 cm
//    lever on the humanoid).
//  - APPROXIMATION (arm-part contacts): the IK places the elbow and palm points, not an arbitrary
//    point of the forearm or upper arm. A side's lower-arm contacts ask for the least-squares
//    translation of forearm and hand carrying their points onto their targets (the mean of
//    t_i - p_i(q)); its upper-arm contacts for the rotation of the whole arm about the shoulder
//    turning their points' offsets onto their targets'. That rigid motion, applied to the elbow
//    point and, on a side without a hand contact, to the palm point and the palm's orientation,
//    gives the IK's targets; they are recomputed at the solution and solved again (arm_part_passes,
//    one warm start each, stopping once the contacts are made). The fixed point converges (a
//    forearm contact 18 cm off: 4.6 cm after one pass, 8 mm after two, 4 mm after three; an
//    upper-arm contact in one pass) but is not an exact minimiser. Beside a hand contact the
//    elbow target has a small weight (arm_part_elbow_weight): it only picks the arm's swivel about
//    the shoulder-wrist line, the hand contact keeps the palm. Every contact's distance is then
//    evaluated exactly at the final angles.
//  - Contacts on parts the arms do not move (torso, shoulders, table, ...) are ignored (counted in
//    ignored_contacts): the thesis's function is over "the contacts between the arm and the
//    object". A side with several hand contacts aims its IK at the first and evaluates all.
//  - Collisions: a shape's depth in the object is its deepest penetration into any one primitive
//    (geometry/convex_distance.hpp's distance_to_object semantics); the table's is the depth of its
//    lowest point below z = 0, for shapes whose lowest point lies over the table top
//    (geometry/table.hpp). By default only the hand's spheres count: they are its contact surfaces
//    in the simulator, and the humanoid's capsules overlap them, so with use_capsules a
//    penetration counts twice (the score is then a consistent measure, not a volume) and a check
//    costs twice as long (capsules against boxes and cylinders run GJK/EPA).
//    Only the fitted hands count (the thesis: "collisions between the hand and the object ... the
//    hand and the table"); a hand whose preshape is not given keeps q_start's finger angles.
//  - APPROXIMATION (push-out, the thesis's "second minimisation that tries to push the colliding
//    bodies 1/4 inch out of each other"): every colliding (shape, obstacle) pair asks to move the
//    shape push_distance (1/4 inch) out of the object primitive (along -normal) or the table
//    (along +z); the mean of these is added to the side's position targets (the palm point
//    target, and the elbow target if any), the orientation target is kept, and the IK is solved
//    again from the current angles (one start). The push is applied through the palm target, not
//    by a minimisation of the collision depths. So a hand slightly into the surface comes free
//    within the three attempts (1.9 cm in all) and a deep one does not, and a hand inside a
//    multi-primitive object gets pushes that cancel or toss it about, as the thesis observes.
//    (push_by_depth asks instead to clear each shape by push_distance: depth + push_distance.)
//  - Speed (named, ours): a push-out's IK runs at most push_ik_max_iterations (10) from the
//    current fit, and the attempts end after one that did not lower the score
//    (stop_pushing_when_no_better): a hand tossed back and forth inside an object gets no lower
//    score from more pushes. Both cut the cost of the unreachable, deeply colliding candidates
//    that are most of a multi-primitive object's list.
//  - The sides are independent (only hand-object and hand-table collisions count), so each side
//    keeps its own lowest of its four scores; the returned score is their sum (never more than
//    the thesis's joint minimum over both arms' attempts).
//
// Contacts are KeyframeContact (double: keyframes come from the simulator); they are cast to S.
//
// Cost: per fitted side 1 (+ up to arm_part_passes - 1 with arm-part contacts) + up to
// push_attempts IK solves (each O(starts * max_iterations * chain) plus two whole-robot forward
// kinematics), and 1 + push_attempts collision evaluations of O(hand shapes * primitives) distance
// queries (spheres in closed form, capsules by GJK/EPA), pruned by bounding boxes. Measured
// (benchmarks/adaptation/bench_arm_fit.cpp): about 20 us for the palm-top template's hand contact,
// 45 us when it is out of reach. Allocations: the hand link lists, the primitives' poses and a few
// configuration copies per call, and solve_arm_ik's own.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/convex_distance.hpp"
#include "wbgrasp/geometry/object_model.hpp"
#include "wbgrasp/geometry/posed_primitives.hpp"
#include "wbgrasp/geometry/table.hpp"
#include "wbgrasp/robot/robot_traits.hpp"  // the core's RobotModel as a GraspingRobot

namespace wbgrasp {

/// Settings of fit_initial_grasp. Defaults: the thesis's push of 1/4 inch and three attempts;
/// the weights are ours (the thesis gives none).
template <Scalar S>
struct ArmFitOptionsTpl {
  /// Converts a hand's palm angle error into metres in the awkwardness, m/rad (0.05: 1 rad of
  /// palm error counts like 5 cm of knuckle error).
  S orientation_weight = S(0.05);
  S object_weight = S(1);        ///< weight of the hand's summed penetration depth into the object
  S table_weight = S(0.25);      ///< weight of the hand's summed depth below the table top
  S push_distance = S(0.00635);  ///< how far each push-out moves the colliding shapes, m (1/4 inch)
  /// false (the default, the thesis's "push the colliding bodies 1/4 inch out of each other"):
  /// each push moves the colliding shapes push_distance along their normals, so slight
  /// collisions come free within the attempts and deep ones do not; true: each push asks to
  /// leave every colliding shape push_distance clear (depth + push_distance), which frees deep
  /// collisions too when their normals agree.
  bool push_by_depth = false;
  int push_attempts = 3;                    ///< push-out attempts after the first collision check
  int push_ik_max_iterations = 10;          ///< IK iterations of a push-out (a small shift from a warm start)
  bool stop_pushing_when_no_better = true;  ///< end the push-outs after one that did not lower the score
  bool use_capsules = false;                ///< also the hand's capsules in the collision score (see the file comment)
  int ik_starts = 2;                        ///< IK starts of the awkwardness fit: q_start's arm, then seeded restarts
  int ik_max_iterations = 40;               ///< IK iterations per start
  double ik_stall = 0.01;                   ///< IK: a start ends after 3 steps in a row each gaining < 1 % of the cost
  int arm_part_passes = 2;                  ///< IK solves for a side with lower or upper arm contacts
  S arm_part_elbow_weight = S(0.1);         ///< elbow target weight beside a hand contact (palm weight 1)
  S position_tolerance = S(1e-4);           ///< IK: a position target is met within this, m
  S orientation_tolerance = S(1e-3);        ///< IK: the orientation target is met within this, rad
  std::uint64_t seed = 1;                   ///< seeds the IK restarts (same inputs and seed, same result)
  TableTpl<S> table;                        ///< the table top's extent (only shapes over it meet it)
};
using ArmFitOptions = ArmFitOptionsTpl<double>;

/// The collisions of one hand with the object and the table top, and the push-out they ask for.
template <Scalar S>
struct HandCollisionTpl {
  S object_depth{};   ///< sum over the hand's shapes of their deepest penetration into an object primitive, m
  S table_depth{};    ///< sum over the hand's shapes over the table top of their depth below z = 0, m
  S score{};          ///< object_weight * object_depth + table_weight * table_depth, m
  int colliding = 0;  ///< colliding (shape, obstacle) pairs; a shape may collide with the object and the table
  /// The mean, over colliding pairs, of the push-out displacement of the shape out of its
  /// obstacle (push_distance along the normal, or depth + push_distance with push_by_depth; zero
  /// when nothing collides), m, world frame.
  Vec3<S> push = Vec3<S>::Zero();
};
using HandCollision = HandCollisionTpl<double>;

/// What fit_initial_grasp found for one arm.
template <Scalar S>
struct ArmSideFitTpl {
  bool fitted = false;                  ///< the side had a hand, lower arm or upper arm contact
  int hand_contacts = 0;                ///< contacts on the hand
  int arm_part_contacts = 0;            ///< contacts on the lower or upper arm
  IkStatus status = IkStatus::reached;  ///< of the (last pass of the) awkwardness fit
  S awkwardness{};                      ///< this side's share of the awkwardness, m
  S position_error{};                   ///< sum of the distances of the side's contact points from their targets, m
  S orientation_error{};                ///< sum of the hands' palm angle errors, rad
  S ik_palm_error{};                    ///< the IK's own palm point error (the converted target), m
  S ik_elbow_error{};                   ///< the IK's elbow error (arm-part contacts only), m
  HandCollisionTpl<S> initial;          ///< the hand's collisions at the fitted angles
  HandCollisionTpl<S> best;             ///< the hand's collisions at the attempt with the lowest score
  int best_attempt = 0;                 ///< 0: the fit itself; k: after k push-outs
  int attempts = 0;                     ///< push-outs made (fewer than push_attempts when the hand came free)
};
using ArmSideFit = ArmSideFitTpl<double>;

/// The two penalties of 6.4.3 and 6.4.4, and the angles they came from.
template <Scalar S>
struct ArmFitTpl {
  S awkwardness{};        ///< sum of both sides' awkwardness, m (6.4.3)
  S collision{};          ///< sum of both sides' lowest collision score, m (6.4.4)
  S collision_initial{};  ///< the same at the fitted angles, before any push-out, m (>= collision)
  /// q_start with each fitted arm at its awkwardness minimum and each fitted hand in its open
  /// preshape (when one is given).
  VectorX<S> q;
  /// q with each fitted arm at the angles of its lowest collision score.
  VectorX<S> q_collision;
  std::array<ArmSideFitTpl<S>, 2> sides;  ///< indexed by index_of(Side)
  int ik_calls = 0;                       ///< solve_arm_ik calls made
  int ignored_contacts = 0;               ///< contacts on parts the arms do not move
};
using ArmFit = ArmFitTpl<double>;

namespace detail {

/// Angle of the rotation Ra^T Rb, rad, well conditioned near 0 and pi.
template <Scalar S>
S rotation_angle(const Mat3<S>& Ra, const Mat3<S>& Rb) {
  const Mat3<S> D = Ra.transpose() * Rb;
  const S c = std::clamp((D.trace() - S(1)) / S(2), S(-1), S(1));
  const S s = Vec3<S>(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1)).norm() / S(2);
  return std::atan2(s, c);
}

/// Adds one shape's (sphere or capsule, world frame) collisions to `out`.
template <Scalar S>
void add_shape_collisions(const CollisionShapeTpl<S>& c, std::span<const PosedPrimitive<S>> primitives,
                          const ArmFitOptionsTpl<S>& opt, HandCollisionTpl<S>& out) {
  using Kind = typename CollisionShapeTpl<S>::Kind;
  // object: the deepest penetration into any one primitive
  S deepest = S(0);
  Vec3<S> normal = Vec3<S>::UnitZ();
  for (const PosedPrimitive<S>& p : primitives) {
    if (!may_overlap(p, c.p_a, c.p_b, c.radius)) continue;
    DistanceResult<S> r;
    const DistanceRequest<S> req{};
    if (c.kind == Kind::sphere) {
      const SphereTpl<S> s{c.radius};
      const RigidTransform<S> X = RigidTransform<S>::translation(c.p_a);
      std::visit([&](const auto& prim) { distance(s, X, prim, p.X_WP, req, r); }, p.shape);
    } else {
      const auto [cap, X] = as_posed_capsule(c);
      std::visit([&](const auto& prim) { distance(cap, X, prim, p.X_WP, req, r); }, p.shape);
    }
    if (r.signed_distance < -deepest) {
      deepest = -r.signed_distance;
      normal = r.normal;  // from the shape into the primitive
    }
  }
  if (deepest > S(0)) {
    out.object_depth += deepest;
    out.push -= (opt.push_by_depth ? deepest + opt.push_distance : opt.push_distance) * normal;
    ++out.colliding;
  }
  // table: the lowest point, if it is over the table top
  const Vec3<S>& low = c.p_a.z() <= c.p_b.z() ? c.p_a : c.p_b;
  const S depth = c.radius - low.z();
  if (depth > S(0) && std::abs(low.x()) <= opt.table.half_width && low.y() >= S(0) && low.y() <= opt.table.depth) {
    out.table_depth += depth;
    out.push.z() += opt.push_by_depth ? depth + opt.push_distance : opt.push_distance;
    ++out.colliding;
  }
}

/// Collisions of a side's hand (its part's collision shapes; data must hold forward kinematics).
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
HandCollisionTpl<S> hand_collisions(const R& robot, const robot_data_t<R>& data, Side side,
                                    std::span<const PosedPrimitive<S>> primitives, const ArmFitOptionsTpl<S>& opt) {
  using Kind = typename CollisionShapeTpl<S>::Kind;
  HandCollisionTpl<S> out;
  for (const PartShapeTpl<S>& ps : robot_traits<R>::part_collision_shapes(robot, data, hand_part(side)))
    if (ps.shape.kind == Kind::sphere || opt.use_capsules) add_shape_collisions(ps.shape, primitives, opt, out);
  out.score = opt.object_weight * out.object_depth + opt.table_weight * out.table_depth;
  if (out.colliding > 0) out.push /= static_cast<S>(out.colliding);
  return out;
}

/// A contact's part point target in the world: X_WO (p_O + distance n_O).
template <Scalar S>
Vec3<S> contact_target(const KeyframeContact& c, const RigidTransform<S>& X_WO) {
  const Vec3<S> p_O = c.p_O.template cast<S>(), n_O = c.n_O.template cast<S>();
  return X_WO * Vec3<S>(p_O + static_cast<S>(c.distance) * n_O);
}

/// Which arm moves a contact's part (hands, lower and upper arms), if one does.
constexpr std::optional<Side> arm_side_of(BodyPart p) {
  for (Side s : both_sides)
    if (p == hand_part(s) || p == lower_arm_part(s) || p == upper_arm_part(s)) return s;
  return std::nullopt;
}

/// Sum of the distances of a side's lower and upper arm contact points from their targets, at the
/// configuration in data.
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
S arm_part_error(const R& robot, const robot_data_t<R>& data, Side side, std::span<const KeyframeContact> contacts,
                 const RigidTransform<S>& X_WO) {
  S sum{};
  for (const KeyframeContact& c : contacts)
    if (c.part == lower_arm_part(side) || c.part == upper_arm_part(side))
      sum += (robot_traits<R>::body_part_pose(robot, data, c.part) * Vec3<S>(c.p_P.template cast<S>()) -
              contact_target(c, X_WO))
                 .norm();
  return sum;
}

/// Elbow and palm point targets for a side's lower and upper arm contacts, at the configuration
/// in data: lower-arm contacts ask for the least-squares translation of the forearm and hand (the
/// mean of t_i - p_i), applied to the elbow and palm points with the palm's orientation kept (a
/// rigid shift keeps the forearm's direction, so it carries the contact points exactly when it is
/// feasible); upper-arm contacts ask for the rotation of the whole arm about the shoulder (the
/// first arm joint's origin) turning the sum of their offsets from the shoulder onto the sum of
/// their targets' offsets. With both, each point's target is the contact-count-weighted mean of
/// the two (and the palm turns with the upper arm). The palm targets are used only on a side
/// without a hand contact.
template <Scalar S>
struct ArmPartTargets {
  Vec3<S> elbow = Vec3<S>::Zero();
  Vec3<S> palm = Vec3<S>::Zero();
  Mat3<S> palm_orientation = Mat3<S>::Identity();
};

template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
ArmPartTargets<S> arm_part_targets(const R& robot, const robot_data_t<R>& data, Side side,
                                   std::span<const KeyframeContact> contacts, const RigidTransform<S>& X_WO) {
  using T = robot_traits<R>;
  const Vec3<S> o = T::arm_point(robot, data, side, ArmPoint::shoulder);
  Vec3<S> shift = Vec3<S>::Zero(), from = Vec3<S>::Zero(), to = Vec3<S>::Zero();
  int lower = 0, upper = 0;
  for (const KeyframeContact& c : contacts) {
    const bool is_lower = c.part == lower_arm_part(side);
    if (!is_lower && c.part != upper_arm_part(side)) continue;
    const Vec3<S> p = T::body_part_pose(robot, data, c.part) * Vec3<S>(c.p_P.template cast<S>());
    const Vec3<S> t = contact_target(c, X_WO);
    if (is_lower) {
      shift += t - p;
      ++lower;
    } else {
      from += p - o;
      to += t - o;
      ++upper;
    }
  }
  const Vec3<S> e = T::arm_point(robot, data, side, ArmPoint::elbow);
  const Vec3<S> w = T::arm_point(robot, data, side, ArmPoint::palm);
  ArmPartTargets<S> out;
  out.palm_orientation = T::palm_frame(robot, data, side).R;
  if (lower > 0) {
    shift /= static_cast<S>(lower);
    out.elbow += static_cast<S>(lower) * (e + shift);
    out.palm += static_cast<S>(lower) * (w + shift);
  }
  if (upper > 0) {
    const Mat3<S> turn = from.norm() > S(0) && to.norm() > S(0)
                             ? Mat3<S>(Eigen::Quaternion<S>::FromTwoVectors(from, to).toRotationMatrix())
                             : Mat3<S>::Identity();
    out.elbow += static_cast<S>(upper) * (o + turn * (e - o));
    out.palm += static_cast<S>(upper) * (o + turn * (w - o));
    out.palm_orientation = turn * out.palm_orientation;
  }
  const S n = static_cast<S>(std::max(1, lower + upper));
  out.elbow /= n;
  out.palm /= n;
  return out;
}

}  // namespace detail

/// The collisions of one hand with the object (posed by X_WM) and the table top at the
/// configuration whose forward kinematics `data` holds (see the file comment for the measure).
/// Complexity: O(hand shapes * primitives) distance queries, pruned by bounding boxes; allocates
/// the hand's link list and the primitives' poses.
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
[[nodiscard]] HandCollisionTpl<S> hand_collisions(const R& robot, const robot_data_t<R>& data, Side side,
                                                  const ObjectModelTpl<S>& object, const RigidTransform<S>& X_WM,
                                                  const ArmFitOptionsTpl<S>& options = {}) {
  const auto primitives = posed_primitives(object, X_WM);
  return detail::hand_collisions(robot, data, side, std::span<const PosedPrimitive<S>>(primitives), options);
}

/// Fits the arms to the desired contacts of the first keyframe in which an arm touches the
/// object, and scores the fit's awkwardness (6.4.3) and collisions (6.4.4). See the file comment
/// for the method and its approximations.
///
/// @param robot, data   the robot and a workspace (on return it holds forward kinematics of some
///                      configuration the fit tried)
/// @param q_start       the configuration the fit starts from (warm start of every arm; arms without
///                      contacts keep their angles)
/// @param X_WO          the new object's frame in the world at its start pose (PlacedObject::X_WO())
/// @param object, X_WM  the new object and its model frame in the world (PlacedObject::X_WM), for collisions
/// @param contacts      the desired contacts (hands', lower and upper arms'; others are ignored),
///                      points in the object frame O, as KeyframeContact (double, cast to S)
/// @param hand_preshapes each hand's preshape at that keyframe: a fitted hand is set to its open
///                      joint vector; nullopt keeps q_start's hand angles
/// @param options       weights, push-out, IK effort
/// @return the two penalties (metres), the angles, per-side details and the IK calls made
///
/// Complexity: see the file comment; per fitted arm at most 1 (+ arm_part_passes - 1) +
/// push_attempts IK solves and 1 + push_attempts hand collision checks (about 20 us in all for one
/// reachable hand contact on the humanoid).
namespace detail {

/// The IK request of a side's fit: the options' weights, tolerances and effort.
template <Scalar S>
ArmIkRequestTpl<S> fit_request(Side s, const ArmFitOptionsTpl<S>& options) {
  ArmIkRequestTpl<S> req;
  req.side = s;
  req.orientation_weight = options.orientation_weight * options.orientation_weight;
  req.position_tolerance = options.position_tolerance;
  req.orientation_tolerance = options.orientation_tolerance;
  req.max_iterations = options.ik_max_iterations;
  req.stall_relative_decrease = S(options.ik_stall);
  req.starts = options.ik_starts;
  req.seed = options.seed + index_of(s);
  return req;
}

/// The palm targets of a side's hand contact (the file comment, "Targets"); one start only when
/// the contact lies beyond the arm's reach.
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
void aim_at_hand_contact(const R& robot, const robot_data_t<R>& data, Side s, const KeyframeContact& c,
                         const RigidTransform<S>& X_WO, ArmIkRequestTpl<S>& req) {
  using T = robot_traits<R>;
  const RigidTransform<S> X_WP = T::body_part_pose(robot, data, hand_part(s));
  // the palm point and the palm frame in the part frame (rigid on the palm)
  const Vec3<S> p_P_palm = X_WP.inverse() * T::arm_point(robot, data, s, ArmPoint::palm);
  const Mat3<S> R_PH = X_WP.R.transpose() * T::palm_frame(robot, data, s).R;
  const Mat3<S> R_target = X_WO.R * c.R_PO.template cast<S>().transpose();
  const Vec3<S> o_target = contact_target(c, X_WO) - R_target * Vec3<S>(c.p_P.template cast<S>());
  req.palm_position = Vec3<S>(o_target + R_target * p_P_palm);
  req.palm_orientation = Mat3<S>(R_target * R_PH);
  // beyond the arm's reach no restart can do better than the warm start's least squares
  if ((contact_target(c, X_WO) - T::arm_point(robot, data, s, ArmPoint::shoulder)).norm() >
      T::arm_reach(robot, data, s, hand_part(s), Vec3<S>(c.p_P.template cast<S>())))
    req.starts = 1;
}

/// 6.4.3 for one side: the IK passes toward its contacts, the angles into fit.q (data then holds
/// forward kinematics of fit.q); leaves req ready for the push-outs.
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
void fit_side(const R& robot, robot_data_t<R>& data, Side s, const RigidTransform<S>& X_WO,
              std::span<const KeyframeContact> contacts, const ArmFitOptionsTpl<S>& options, ArmIkRequestTpl<S>& req,
              ArmFitTpl<S>& fit) {
  using T = robot_traits<R>;
  ArmSideFitTpl<S>& sf = fit.sides[index_of(s)];
  req = fit_request(s, options);
  if (sf.hand_contacts > 0)
    aim_at_hand_contact(robot, data, s, *std::ranges::find(contacts, hand_part(s), &KeyframeContact::part), X_WO, req);
  const int passes = sf.arm_part_contacts > 0 ? std::max(1, options.arm_part_passes) : 1;
  if (sf.arm_part_contacts > 0) req.elbow_weight = sf.hand_contacts > 0 ? options.arm_part_elbow_weight : S(1);
  ArmIkResultTpl<S> ik;
  for (int pass = 0; pass < passes; ++pass) {
    if (sf.arm_part_contacts > 0) {
      const ArmPartTargets<S> t = arm_part_targets(robot, data, s, contacts, X_WO);
      req.elbow_position = t.elbow;
      if (sf.hand_contacts == 0) {
        req.palm_position = t.palm;
        req.palm_orientation = t.palm_orientation;
      }
    }
    if (pass > 0) req.starts = 1;
    ik = T::solve_arm_ik(robot, data, fit.q, req);  // data: FK of fit.q with the arm at ik.angles
    ++fit.ik_calls;
    set_arm_angles(robot, s, ik.angles, fit.q);
    if (sf.arm_part_contacts > 0 && arm_part_error(robot, data, s, contacts, X_WO) <= options.position_tolerance)
      break;  // the arm-part contacts are made: no further pass
  }
  req.starts = 1;  // push-outs start from the fit, and move it a little
  req.max_iterations = options.push_ik_max_iterations;
  sf.status = ik.status;
  sf.ik_palm_error = ik.palm_error;
  sf.ik_elbow_error = ik.elbow_error;
}

/// The objective at the minimum, evaluated at the contact points themselves (data holds forward
/// kinematics of fit.q).
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
void score_contacts(const R& robot, const robot_data_t<R>& data, const RigidTransform<S>& X_WO,
                    std::span<const KeyframeContact> contacts, const ArmFitOptionsTpl<S>& options, ArmFitTpl<S>& fit) {
  for (const KeyframeContact& c : contacts) {
    const auto side = arm_side_of(c.part);
    if (!side) continue;
    ArmSideFitTpl<S>& sf = fit.sides[index_of(*side)];
    const RigidTransform<S> X_WP = robot_traits<R>::body_part_pose(robot, data, c.part);
    const S e = (X_WP * Vec3<S>(c.p_P.template cast<S>()) - contact_target(c, X_WO)).norm();
    sf.position_error += e;
    sf.awkwardness += e;
    if (c.part == hand_part(*side)) {
      const S angle = rotation_angle<S>(X_WP.R, X_WO.R * c.R_PO.template cast<S>().transpose());
      sf.orientation_error += angle;
      sf.awkwardness += options.orientation_weight * angle;
    }
  }
}

/// 6.4.4 for one fitted side: the collisions at the fit (sf.initial, data holding FK of fit.q),
/// then up to push_attempts push-outs, the best kept (its angles into fit.q_collision).
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
void push_out(const R& robot, robot_data_t<R>& data, Side s, std::span<const PosedPrimitive<S>> primitives,
              const ArmFitOptionsTpl<S>& options, ArmIkRequestTpl<S>& req, ArmFitTpl<S>& fit) {
  ArmSideFitTpl<S>& sf = fit.sides[index_of(s)];
  HandCollisionTpl<S> current = sf.initial;
  VectorX<S> q_push = fit.q;
  for (int k = 1; k <= options.push_attempts && current.colliding > 0; ++k) {
    if (req.palm_position) *req.palm_position += current.push;
    if (req.elbow_position) *req.elbow_position += current.push;
    const ArmIkResultTpl<S> ik = robot_traits<R>::solve_arm_ik(robot, data, q_push, req);
    ++fit.ik_calls;
    ++sf.attempts;
    set_arm_angles(robot, s, ik.angles, q_push);
    current = hand_collisions(robot, data, s, primitives, options);
    if (current.score < sf.best.score) {
      sf.best = current;
      sf.best_attempt = k;
      set_arm_angles(robot, s, ik.angles, fit.q_collision);
    } else if (options.stop_pushing_when_no_better) {
      break;  // tossed back and forth (6.4.4): further pushes rarely help
    }
  }
}

}  // namespace detail

/// Fits the arms to the desired contacts of the first keyframe in which an arm touches the
/// object, and scores the fit's awkwardness (6.4.3) and collisions (6.4.4). See the file comment
/// for the method and its approximations.
///
/// @param robot, data   the robot (any GraspingRobot) and a workspace (on return it holds forward
///                      kinematics of some configuration the fit tried)
/// @param q_start       the configuration the fit starts from (warm start of every arm; arms without
///                      contacts keep their angles)
/// @param X_WO          the new object's frame in the world at its start pose (PlacedObject::X_WO())
/// @param object, X_WM  the new object and its model frame in the world (PlacedObject::X_WM), for collisions
/// @param contacts      the desired contacts (hands', lower and upper arms'; others are ignored),
///                      points in the object frame O, as KeyframeContact (double, cast to S)
/// @param hand_preshapes each hand's preshape at that keyframe: a fitted hand is set to its open
///                      joint vector; nullopt keeps q_start's hand angles
/// @param options       weights, push-out, IK effort
/// @return the two penalties (metres), the angles, per-side details and the IK calls made
///
/// Complexity: see the file comment; per fitted arm at most 1 (+ arm_part_passes - 1) +
/// push_attempts IK solves and 1 + push_attempts hand collision checks (about 20 us in all for one
/// reachable hand contact on the humanoid).
template <GraspingRobot R, Scalar S = robot_scalar_t<R>>
[[nodiscard]] ArmFitTpl<S> fit_initial_grasp(const R& robot, robot_data_t<R>& data, const VectorX<S>& q_start,
                                             const RigidTransform<S>& X_WO, const ObjectModelTpl<S>& object,
                                             const RigidTransform<S>& X_WM, std::span<const KeyframeContact> contacts,
                                             const std::array<std::optional<Preshape>, 2>& hand_preshapes,
                                             const ArmFitOptionsTpl<S>& options = {}) {
  using T = robot_traits<R>;
  ArmFitTpl<S> fit;
  fit.q = q_start;
  for (const KeyframeContact& c : contacts) {
    const auto side = detail::arm_side_of(c.part);
    if (!side) {
      ++fit.ignored_contacts;
      continue;
    }
    ArmSideFitTpl<S>& sf = fit.sides[index_of(*side)];
    sf.fitted = true;
    (c.part == hand_part(*side) ? sf.hand_contacts : sf.arm_part_contacts) += 1;
  }
  for (Side s : both_sides)
    if (fit.sides[index_of(s)].fitted && hand_preshapes[index_of(s)])
      set_hand_angles(robot, s, T::preshape(robot, s, *hand_preshapes[index_of(s)]).open, fit.q);

  // 6.4.3: the awkwardness fit, one IK per arm, and the objective at the minimum
  std::array<ArmIkRequestTpl<S>, 2> requests;
  T::forward_kinematics(robot, data, fit.q);
  for (Side s : both_sides)
    if (fit.sides[index_of(s)].fitted)
      detail::fit_side(robot, data, s, X_WO, contacts, options, requests[index_of(s)], fit);
  detail::score_contacts(robot, data, X_WO, contacts, options, fit);

  // 6.4.4: collisions of the fitted hands, and the push-outs
  const auto posed = posed_primitives(object, X_WM);
  const std::span<const PosedPrimitive<S>> primitives(posed);
  for (Side s : both_sides) {
    ArmSideFitTpl<S>& sf = fit.sides[index_of(s)];
    if (!sf.fitted) continue;
    sf.initial = detail::hand_collisions(robot, data, s, primitives, options);
    sf.best = sf.initial;
  }
  fit.q_collision = fit.q;
  for (Side s : both_sides)
    if (fit.sides[index_of(s)].fitted)
      detail::push_out(robot, data, s, primitives, options, requests[index_of(s)], fit);
  for (const ArmSideFitTpl<S>& sf : fit.sides) {
    fit.awkwardness += sf.awkwardness;
    fit.collision += sf.best.score;
    fit.collision_initial += sf.initial.score;
  }
  return fit;
}

}  // namespace wbgrasp
