// wbgrasp: keyframe adjustment (thesis ch. 7): every keyframe of a mapped grasp sequence turned
// into arm angles and an object pose that make its contacts without interpenetration and hold the
// object under gravity, or the grasp declared infeasible with a reason.
//
// Per keyframe (adjust_keyframe):
//   1. minimisation (7.1, minimize_keyframe): a quick pass of the keyframe cost without the
//      collision term, by Nelder-Mead, from the mapped keyframe's arm angles and object pose (the
//      hands at their preshape's open angles) gives the initial guess; then the full cost, measured
//      from that guess, by three methods from it (NLopt's SLSQP on finite differences, NLopt's
//      Nelder-Mead, our simulated annealer); the lowest value wins. The first keyframe with a robot
//      part touching keeps the object at its real resting pose (it has not moved yet): the sequence is
//      first taken with its object at rest at that keyframe when the recording's object had moved
//      already (at_rest_at_first_touch, demonstration/first_touch.hpp; AdjustOptions::reanchor_distance),
//      and its table contacts are the
//      object's own at rest (detail::resting_table_contacts).
//   2. making contact (7.2): the world reset there without gravity (ours: with gravity while the
//      keyframe wants the object on the table, whose friction then holds it, and when it starts from
//      the previous keyframe's held grasp, see adjust_sequence), the hands commanded to wrap with
//      the arms held there for wrap_seconds, the controlling parts' contacts re-recorded from that
//      grip and the cost minimised again with them, the object fixed where the wrap left it (ours:
//      a wrap that pushed the object farther than wrap_max_push is taken back, the world reset,
//      and the controller closes the hands as it drives), then the grasp controller (7.4) driving
//      to the keyframe until the scene settles; then the loop of 7.2.2: the
//      desired contacts that are not made (a part of the keyframe's contacts, the table included,
//      not touching the object; ours: the table counts as made when robot parts hold the object
//      at most grip_lift_tolerance above it) have their desired distance deepened by contact_deepen, the
//      controlling parts' contacts are re-recorded from the settled grip, the cost is minimised again
//      from the present state and the controller drives there (the hands keep their grip); at most
//      contact_iterations times, then `contacts_not_made`.
//   3. holding (7.3): a snapshot of the settled scene, the pose and the touching parts recorded,
//      gravity on, the controller holding the keyframe for hold_seconds; success when the object
//      moved at most hold_max_displacement and turned at most hold_max_rotation and every robot part
//      that touched still touches, and, for a keyframe that avoids the table (the end and
//      table-depart keyframes, 7.5), the object's lowest point is at least table_height_after_hold
//      above the table top and the table does not touch it. Otherwise the contacts of the parts that
//      let go (all controlling parts when the object moved) are deepened by hold_deepen, a grasping
//      hand's force raised to high, the snapshot restored, and the hold run again; at most
//      hold_iterations times.
// Failures (AdjustFailure), each an operational definition:
//   unreachable              after minimisation a desired contact's robot part point is farther than
//                            unreachable_distance from where the contact wants it (7.6.3: the contacts
//                            need angles beyond the joint limits) and has not slid along its face:
//                            it lies more than slide_gap from its desired distance to the object's
//                            surface, or the surface there turns more than slide_max_angle from the
//                            contact's normal (a slid contact goes on to the simulation);
//   unresolved_penetration   after minimisation a collision counted by the cost is deeper than
//                            unresolved_depth beyond its allowance;
//   controller_did_not_settle the first drive did not settle within settle_timeout, and the hold
//                            then found the object moving (every robot part still touching);
//   contacts_not_made        7.2.2 ran out of iterations, or the object was knocked away (no robot
//                            part touches it and it lies farther than knocked_away_distance from
//                            the keyframe's object pose);
//   slipped                  7.3 ran out of iterations;
//   on_table                 7.3 ran out with the object back on the table (or lower than the
//                            height) in a keyframe that avoids the table;
//   too_heavy                7.3 ran out, an arm servo saturated at its effort during the last hold
//                            (servo_saturation >= too_heavy_saturation) and the static gravity torques
//                            at the keyframe (the arms' own weight and the object's, shared by the
//                            controlling arms) exceed too_heavy_static_share of an arm joint's effort.
//
// The sequence (adjust_sequence): the start kept; each keyframe in turn, the controlling parts'
// contacts of the previous successful keyframe replacing its own for those parts (7.3.1), and,
// ours, its simulation starting from the previous keyframe's held grasp rather than a reset with
// open hands (a hand wrapping a floating object without gravity pushes it away and never settles;
// the thesis notes that with continuity "the grasp of the previous keyframe usually survives", and
// moving the arms while testing a keyframe is its own remedy for grasps that only hold statically,
// 9.2.3); after
// the keyframe where the object leaves the table, when the next keyframe is not the last, a copy
// of it as a table-depart keyframe that must hold the object off the table (7.5). The first
// failure ends the trial. Trials (ours, as execution's of 9.3): the whole sequence with the hands
// at low force, then, when that failed in the simulation, again at high (AdjustOptions::force); the
// grasp is infeasible with the last trial's failing keyframe and reason. Ours: when the wrapped
// trials failed in the simulation, one more at the last level without the wrap (unwrapped_trial).
//
// Every threshold is a field of AdjustOptions (the thesis gives none); the defaults were chosen on
// the templates and the training objects.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/control/controlling_parts.hpp"
#include "wbgrasp/control/grasp_controller.hpp"
#include "wbgrasp/control/keyframe_cost.hpp"
#include "wbgrasp/demonstration/first_touch.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/resting_pose.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"
#include "wbgrasp/optimization/simulated_annealing.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

/// Why a keyframe (and so its grasp) is infeasible; see the file comment for each definition.
enum class AdjustFailure : std::uint8_t {
  none,
  unreachable,
  unresolved_penetration,
  controller_did_not_settle,
  contacts_not_made,
  slipped,
  on_table,
  too_heavy,
};

[[nodiscard]] constexpr std::string_view name_of(AdjustFailure f) {
  switch (f) {
    case AdjustFailure::none:
      return "none";
    case AdjustFailure::unreachable:
      return "unreachable";
    case AdjustFailure::unresolved_penetration:
      return "unresolved_penetration";
    case AdjustFailure::controller_did_not_settle:
      return "controller_did_not_settle";
    case AdjustFailure::contacts_not_made:
      return "contacts_not_made";
    case AdjustFailure::slipped:
      return "slipped";
    case AdjustFailure::on_table:
      return "on_table";
    case AdjustFailure::too_heavy:
      return "too_heavy";
  }
  return "none";
}

/// Settings of the minimisation of 7.1.
struct KeyframeMinimizationOptions {
  KeyframeCostOptions cost{};
  NloptSettings quick{NloptAlgorithm::nelder_mead, 1500, 1e-6, 1e-8};
  NloptSettings gradient{NloptAlgorithm::slsqp, 1500, 1e-6, 1e-8, 0, 0.1, FiniteDifference::forward};
  NloptSettings simplex{NloptAlgorithm::nelder_mead, 2500, 1e-6, 1e-8};
  SimulatedAnnealerSettings annealer{2500, 0.05, 1e-4, 0.02, 1};
};

/// One method's outcome.
struct MethodOutcome {
  std::string method;
  double cost = 0;
  int evaluations = 0;
};

/// What minimize_keyframe found.
struct KeyframeMinimization {
  Eigen::VectorXd q;            ///< whole configuration (hands as given)
  RigidTransform<double> X_WO;  ///< object pose
  KeyframeCostTerms terms;      ///< of the full cost at the winner
  double quick_cost = 0;        ///< the quick pass's final cost (without collisions)
  std::vector<MethodOutcome> methods;
  std::string winner;
  int evaluations = 0;  ///< all methods, the quick pass included
};

/// 7.1: the quick pass without collisions from (q, X_WO), then the full cost from its result by
/// the three methods; the lowest wins. `q` carries the hand angles the collision terms see.
template <GraspingRobot R>
KeyframeMinimization minimize_keyframe(const R& robot, const PlacedObject& object, const Eigen::VectorXd& q,
                                       const RigidTransform<double>& X_WO, const KeyframeTargets& targets,
                                       bool fix_object, const KeyframeMinimizationOptions& opt = {}) {
  KeyframeMinimization out;
  KeyframeCostOptions quick_cost = opt.cost;
  quick_cost.collisions = false;
  KeyframeCost<R> quick(robot, object, q, X_WO, targets, fix_object, quick_cost);
  const MinimizationResult r0 = NloptMinimizer(opt.quick).minimize(quick, quick.bounds(), quick.start());
  out.quick_cost = r0.cost;
  out.evaluations += r0.evaluations;
  const auto [q1, X1] = quick.configuration(r0.x);
  KeyframeCost<R> full(robot, object, q1, X1, targets, fix_object, opt.cost);
  const BoxBounds b = full.bounds();
  const Eigen::VectorXd x1 = full.start();
  Eigen::VectorXd best = x1;
  double best_cost = full(x1);
  out.winner = "initial_guess";
  auto run = [&](const auto& optimizer) {
    const MinimizationResult r = optimizer.minimize(full, b, x1);
    out.methods.push_back({std::string(optimizer.name()), r.cost, r.evaluations});
    out.evaluations += r.evaluations;
    if (r.cost < best_cost) best_cost = r.cost, best = r.x, out.winner = std::string(optimizer.name());
  };
  run(NloptMinimizer(opt.gradient));
  run(NloptMinimizer(opt.simplex));
  run(SimulatedAnnealer(opt.annealer));
  std::tie(out.q, out.X_WO) = full.configuration(best);
  out.terms = full.terms(best);
  return out;
}

/// The static torques (N m) gravity puts on every arm joint of q: the links outboard of it (their
/// masses at their centres of mass) and `loads` (world points with a mass each and a force besides,
/// carried by the links given). For the too_heavy check.
struct GravityLoad {
  int link = -1;                              ///< the link that carries it
  Vec3<double> p_W = Vec3<double>::Zero();    ///< where, world
  double mass = 0;                            ///< kg
  Vec3<double> force = Vec3<double>::Zero();  ///< N, world, besides the mass's weight (a grip's squeeze)
};
[[nodiscard]] inline Eigen::VectorXd gravity_torques(const RobotModel& robot, const Eigen::VectorXd& q,
                                                     std::span<const GravityLoad> loads, double g = 9.81) {
  RobotData data(robot);
  forward_kinematics(robot, data, q);
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(q.size());
  const Vec3<double> down(0, 0, -g);
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const int j = robot.joint_of_q(k);
    const Vec3<double> axis = joint_axis_in_world(robot, data, j), o = link_pose(data, j).p;
    for (int l = 0; l < robot.link_count(); ++l) {
      if (!robot.supports(j, l)) continue;
      const Vec3<double> c = link_pose(data, l) * robot.link(l).inertial.p_LCm;
      tau[k] += axis.dot((c - o).cross(robot.link(l).inertial.mass * down));
    }
    for (const GravityLoad& L : loads)
      if (L.link >= 0 && robot.supports(j, L.link)) tau[k] += axis.dot((L.p_W - o).cross(L.mass * down + L.force));
  }
  return tau;
}

/// One control step of an adjustment, for a trace (AdjustOptions::trace).
struct AdjustTraceStep {
  int keyframe = 0;  ///< index in the sequence (the start is 0); 0 when adjust_keyframe runs alone
  /// "drive" (7.2's first drive; iteration 1.. its retries from the held grasp), "contact"
  /// (7.2.2's drives), "hold" (7.3)
  std::string_view stage;
  int iteration = 0;  ///< the loop's iteration (0 for the first drive)
  const ControlStep& step;
  GraspForce force = GraspForce::low;  ///< the trial's force level (adjust_sequence)
};

/// Settings of keyframe adjustment (ours; the thesis gives none).
struct AdjustOptions {
  KeyframeMinimizationOptions minimization{};
  GraspControllerOptions controller{};
  /// both phases of every control step; 200 evaluations is about 13 Jacobians (L-BFGS on forward
  /// differences with 300 never converged: see optimization/levenberg_marquardt.hpp)
  LevenbergMarquardtSettings controller_optimizer{};
  double settle_timeout = 8.0;  ///< s of simulated time a drive may take to settle
  /// A first drive that has not settled while robot parts touch the object drives on, at most this
  /// many times more, settle_timeout each (ours: the precision-top spool, knocked about by its
  /// lift, was caught and rising at 8 s and settled by 16 s)
  int settle_extensions = 1;
  int contact_iterations = 4;  ///< 7.2.2's loop
  /// drives from the previous keyframe's held grasp run again after the first loses the object
  /// (deepened, at high force; adjust_keyframe)
  int drive_retries = 1;
  double contact_deepen = 0.002;                           ///< m per iteration
  int hold_iterations = 3;                                 ///< 7.3's loop
  double hold_deepen = 0.002;                              ///< m per iteration
  double hold_seconds = 2.0;                               ///< s with gravity on
  double hold_max_displacement = 0.02;                     ///< m
  double hold_max_rotation = 10 * std::numbers::pi / 180;  ///< rad
  double table_height_after_hold = 0.01;  ///< m: the lowest point above the table after a table-avoiding hold
  double too_heavy_saturation = 0.98;     ///< servo saturation that reads as "at its effort"
  /// The static check agrees with a saturated hold when the object's and the arms' weight alone
  /// take more than this share of an arm joint's effort at the keyframe: the rest is left for the
  /// servo's tracking and the squeeze that friction needs (the two-hand carton at 6 kg needs 88 %
  /// of the shoulder flexion's effort against gravity alone, and saturates; at 1 kg, 42 %)
  double too_heavy_static_share = 0.85;
  /// The world's static friction coefficient, for the static check's squeeze (grip_static_torques;
  /// the Simbody world's, 3.2.1)
  double friction = 0.75;
  /// m: a robot part's contact farther than this from its target after minimisation is unreachable
  /// (ours: at 3 cm the drum's left hand, 4.1 cm off, and the cutting board's right hand, 3.2 cm
  /// off, were refused before the simulation, whose contact loop deepens and re-minimises, could try
  /// them)
  double unreachable_distance = 0.05;
  /// A robot part's contact farther than unreachable_distance from its target still goes on to the
  /// simulation when it has slid along its face: its point lies within slide_gap of its desired
  /// distance from the object's surface, where the surface's normal is within slide_max_angle of
  /// the contact's (ours: the two-hand carton's palms map to 90 % of a deep box's half-depth, past
  /// where the arms reach, and the minimisation brings them to the same faces nearer the robot;
  /// 7.2 then re-records the settled grip)
  double slide_gap = 0.03;                               ///< m
  double slide_max_angle = 30 * std::numbers::pi / 180;  ///< rad
  double unresolved_depth = 0.005;                       ///< m beyond a collision's allowance
  /// The sequence's first touch is taken with its object at rest (at_rest_at_first_touch,
  /// demonstration/first_touch.hpp) when its recorded pose is farther than this from the start
  /// (over-shoulder's club had moved 30 mm and turned 93 degrees, under-arm's sign 83 mm and 49
  /// degrees, palm-side's bottle 12 mm and 7 degrees; the others under 8 mm and 2 degrees); and a
  /// first touch whose pose is still farther than this from the object's real rest has its contacts
  /// moved onto the object there (reanchor_contacts)
  double reanchor_distance = 0.01;                        ///< m
  double reanchor_rotation = 5 * std::numbers::pi / 180;  ///< rad
  /// The grasping hands' force level from the first drive on (within a trial, a slip or a drop
  /// raises it to high). nullopt: adjust_sequence runs execution's two trials (9.3), the whole
  /// sequence at low and, when that fails in the simulation, again at high; a level: that trial
  /// alone. Ours: the thesis does not say which level adjustment uses. Neither level suits every
  /// grasp: at high (3 N per finger) the palm-side bottle is pushed over while the hand closes, and
  /// the grip on it forms only at low (1 N); the palm-top jar once lifted only at high.
  std::optional<GraspForce> force;
  /// s of simulated time the hands wrap, the arms held at the keyframe, after a reset and before
  /// the first drive (7.2: set up, wrap, settle, re-record, re-minimise); 0: the controller drives
  /// while the hands wrap
  double wrap_seconds = 1.0;
  /// m: a wrap that moved the object farther than this is taken back, and the controller drives
  /// while the hands close (ours: with the arms held, the palm-top grasp's fingers slid the tea
  /// tin 4.3 cm over the table toward the robot; the wraps of templates 1-6 on their own objects
  /// move them 0 to 7 mm)
  double wrap_max_push = 0.01;
  /// When the wrapped trials fail in the simulation, one more at the last trial's level without the
  /// wrap: the controller closes the hands as it drives (ours: held arms let a palm grasp's fingers
  /// close around a milk carton or a tuna can before the palm comes in, a fingertip grip that
  /// drops it in the lift; driving while they close brings the palm in)
  bool unwrapped_trial = true;
  /// m: a desired table contact counts as made when robot parts touch the object and its lowest
  /// point is at most this above the table top: the grip lifted it (ours: wrapping fingers lift a
  /// 30 g marker or an egg cup a few millimetres, and deepening the table contact cannot bring it
  /// back down; the hold of 7.3 then judges the grip)
  double grip_lift_tolerance = 0.02;
  /// m: the 7.2.2 loop gives up (contacts_not_made) when no robot part touches the object and it
  /// lies farther than this from the keyframe's object pose: it was knocked away (the palm-side
  /// bottle, pushed over at high force, rolled on for 30 s of contact drives)
  double knocked_away_distance = 0.05;
  std::function<void(const AdjustTraceStep&)> trace;  ///< called every control step when set
};

/// What adjusting one keyframe did.
struct KeyframeAdjustment {
  /// The adjusted keyframe: on success q and X_WO as held at the end of the hold (the settled
  /// configuration, the fingers' angles around the object included), the controlling parts'
  /// contacts as held, every contact's desired distance; on failure the last target
  Keyframe keyframe;
  AdjustFailure failure = AdjustFailure::none;
  std::string detail;  ///< a sentence on the failure (which part, how far), empty on success
  KeyframeMinimization minimization;
  std::vector<BodyPart> desired;  ///< parts the keyframe's contacts ask for (the table included)
  std::vector<BodyPart> made;     ///< of those, the ones touching after 7.2
  bool lifted_by_grip = false;    ///< the table among `made` without touching (AdjustOptions::grip_lift_tolerance)
  double wrap_push = 0;           ///< m the object moved during the wrap (0: no wrap)
  bool wrap_undone = false;       ///< the wrap moved it past AdjustOptions::wrap_max_push and was taken back
  int contact_iterations = 0;     ///< deepenings of 7.2.2
  int hold_iterations = 0;        ///< index of the last hold run (internal)
  int holds = 0;                  ///< hold runs of 7.3 (0: the keyframe failed before holding)
  double hold_displacement = 0, hold_rotation = 0;  ///< m, rad, of the last hold
  double hold_height = 0;                           ///< m, the object's lowest point after the last hold
  double max_saturation = 0;                        ///< largest arm servo saturation in the last hold
  /// The robot parts' contacts that slid along their faces (AdjustOptions::slide_gap), and how far
  /// (m) each lay from its target after the minimisation
  std::vector<std::pair<BodyPart, double>> slid;
  double simulated_seconds = 0, wall_seconds = 0;
  [[nodiscard]] bool feasible() const { return failure == AdjustFailure::none; }
};

/// The static torques (N m) on every arm joint of keyframe k that hold its object with the
/// controlling parts alone (gravity_torques). One part carries the object's weight at its centre of
/// mass (at k's object pose), as if rigidly attached; several share it equally, each its share at
/// its contacts' mean point (ours: two palms squeezing a box carry it by friction at the palms, and
/// the box's roll about either forearm is balanced by the other palm, not by that wrist). Ours
/// too, each part's squeeze: a part whose contacts' mean outward normal n (world; the normals
/// averaged, ignored below half a unit: a wrap from all sides squeezes nothing of its own) is not
/// under the load must press so hard that friction carries its share W: S = W (sqrt(1 - a^2) /
/// friction + a) with a = n . z (on a vertical face S = W / friction; under the object, a <=
/// -friction / sqrt(1 + friction^2), none), and the object pushes the part back with S n there.
[[nodiscard]] inline Eigen::VectorXd grip_static_torques(const RobotModel& robot, const PlacedObject& object,
                                                         const Keyframe& k, std::span<const BodyPart> controlling,
                                                         double friction, double g = 9.81) {
  std::vector<GravityLoad> loads;
  const double share = object.mass_M.mass / static_cast<double>(std::max<std::size_t>(1, controlling.size()));
  const Vec3<double> com = k.X_WO * (object.X_WO().inverse() * object.com_W());
  const std::vector<KeyframeContact> contacts = keyframe_targets(k).contacts;
  for (BodyPart p : controlling) {
    const std::optional<int> l = robot.part_link(p);
    if (!l) continue;
    Vec3<double> n = Vec3<double>::Zero(), at = Vec3<double>::Zero();
    int count = 0;
    for (const KeyframeContact& c : contacts)
      if (c.part == p) n += k.X_WO.R * c.n_O, at += k.X_WO * c.p_O, ++count;
    if (count > 0) at /= count;
    loads.push_back({*l, controlling.size() > 1 && count > 0 ? at : com, share, Vec3<double>::Zero()});
    if (count == 0 || n.norm() < 0.5 * count) continue;
    n.normalize();
    const double a = n.z(), W = share * g;
    const double S = std::max(0.0, W * (std::sqrt(std::max(0.0, 1 - a * a)) / friction + a));
    loads.push_back({*l, at, 0, S * n});
  }
  return gravity_torques(robot, k.q, loads, g);
}

/// Where a robot part's contact point p_P (world) lies against the object posed at X_WO, for
/// AdjustOptions::slide_gap: `gap` how far (m) its distance from the object's surface is from the
/// contact's desired distance, `angle` (rad) between the surface's outward normal at its nearest
/// point and the contact's normal.
struct FaceSlide {
  double gap = 0;
  double angle = 0;
};
[[nodiscard]] inline FaceSlide face_slide(const PlacedObject& object, const RigidTransform<double>& X_WO,
                                          const KeyframeContact& c, const Vec3<double>& p_P) {
  const NearestPoint<double> np = nearest_point(object.model, X_WO * object.X_MO.inverse(), p_P);
  return {std::abs(np.signed_distance - c.desired()), std::acos(std::clamp(np.normal.dot(X_WO.R * c.n_O), -1.0, 1.0))};
}

namespace detail {

inline std::vector<BodyPart> target_parts(const KeyframeTargets& t) {
  std::vector<BodyPart> out;
  for (BodyPart p : all_body_parts)
    if (std::ranges::any_of(t.contacts, [&](const KeyframeContact& c) { return c.part == p; })) out.push_back(p);
  return out;
}

inline bool contains(std::span<const BodyPart> parts, BodyPart p) { return std::ranges::find(parts, p) != parts.end(); }

/// Whether a robot part (not the table or another environment part) is among `parts`.
inline bool any_robot_part(std::span<const BodyPart> parts) {
  return std::ranges::any_of(parts, [](BodyPart p) { return role_of(p) != BodyPartRole::environment; });
}

/// The keyframe's contacts of `part` replaced by `now` (for a hand: its knuckle contact), each
/// keeping the deepest desired distance the keyframe had for the part.
inline void replace_part_contacts(Keyframe& k, BodyPart part, std::span<const KeyframeContact> now) {
  std::optional<double> desired;
  auto note = [&](const KeyframeContact& c) { desired = desired ? std::min(*desired, c.desired()) : c.desired(); };
  if (side_of(part) && part == hand_part(*side_of(part))) {
    HandState& h = k.hands[index_of(*side_of(part))];
    if (h.contact) note(*h.contact);
    for (const KeyframeContact& c : now)
      if (c.part == part) {
        h.contact = c;
        h.contact->desired_distance = desired.value_or(c.distance);
      }
    return;
  }
  for (const KeyframeContact& c : k.contacts)
    if (c.part == part) note(c);
  std::erase_if(k.contacts, [&](const KeyframeContact& c) { return c.part == part; });
  for (KeyframeContact c : now)
    if (c.part == part) {
      c.desired_distance = desired.value_or(c.distance);
      k.contacts.push_back(c);
    }
}

/// Deepens every contact of `part` in k by `by` (m).
inline void deepen(Keyframe& k, BodyPart part, double by) {
  auto d = [&](KeyframeContact& c) { c.desired_distance = c.desired() - by; };
  for (KeyframeContact& c : k.contacts)
    if (c.part == part) d(c);
  for (HandState& h : k.hands)
    if (h.contact && h.contact->part == part) d(*h.contact);
}

/// The current contacts of a sample as keyframe contacts, the knuckles' among them.
inline std::vector<KeyframeContact> sampled_contacts(const DemoSample& s) {
  std::vector<KeyframeContact> out = s.contacts;
  for (const KeyframeContact& k : s.knuckle) out.push_back(k);
  return out;
}

/// The object's contacts with the table at rest, posed at X_WO: one per corner of rest_on_table's
/// support polygon (the ends of a lying cylinder's line, a sphere's one point), each the object's
/// point that touches the table top at rest, its normal the downward one at rest, the table point
/// under it on the table top (the table's frame is the world's), the distance between the two (0
/// at rest). For the first keyframe with contact, whose object is fixed
/// at rest: a mapped keyframe's table contacts keep the template object's points on the template's
/// table (the new club's two sat 45 and 56 cm apart on table and object, 10-14 cm from where it
/// rests), which no pose of the object meets; phase 1 of the grasp controller, fitting them, aimed
/// the club 33 cm from where it lay and the hand dragged it away.
inline std::vector<KeyframeContact> resting_table_contacts(const PlacedObject& object,
                                                           const RigidTransform<double>& X_WO) {
  const RestResult rest = rest_on_table(object.model);
  const RigidTransform<double> X_OW_rest = (rest.X_WM * object.X_MO).inverse();
  std::vector<KeyframeContact> out;
  for (const Eigen::Vector2d& xy : rest.support_polygon) {
    KeyframeContact c;
    c.part = BodyPart::table;
    c.p_O = X_OW_rest * Vec3<double>(xy.x(), xy.y(), 0);
    c.n_O = X_OW_rest.R * Vec3<double>(0, 0, -1);
    const Vec3<double> p_W = X_WO * c.p_O;
    c.p_P = Vec3<double>(p_W.x(), p_W.y(), 0);
    c.distance = p_W.z();
    c.R_PO = X_WO.R;
    out.push_back(c);
  }
  return out;
}

/// k's table contacts replaced by the object's at rest, posed at X_WO (resting_table_contacts),
/// with the deepest desired distance of those they replace (7.2.2 deepens a table contact too); a
/// keyframe without table contacts keeps none.
inline void rest_on_table_contacts(Keyframe& k, const PlacedObject& object, const RigidTransform<double>& X_WO) {
  const auto on_table = [](const KeyframeContact& c) { return c.part == BodyPart::table; };
  std::optional<double> desired;
  for (const KeyframeContact& c : k.contacts)
    if (on_table(c)) desired = desired ? std::min(*desired, c.desired()) : c.desired();
  if (!desired) return;
  std::erase_if(k.contacts, on_table);
  for (KeyframeContact c : resting_table_contacts(object, X_WO)) {
    c.desired_distance = *desired;
    k.contacts.push_back(c);
  }
}

/// A keyframe's failure and its sentence.
struct Verdict {
  AdjustFailure failure = AdjustFailure::none;
  std::string detail;
};

/// 7.1's verdict on the minimised keyframe k (its q and X_WO the minimum, `terms` its cost's):
/// unreachable when a robot part's contact lies farther than unreachable_distance from its target
/// and has not slid along its face (face_slide; a slid one is appended to `slid`), or
/// unresolved_penetration when the deepest collision the cost counts exceeds its allowance by more
/// than unresolved_depth; nullopt when the keyframe goes on to the simulation.
[[nodiscard]] inline std::optional<Verdict> minimized_verdict(const RobotModel& robot, const PlacedObject& object,
                                                              const Keyframe& k, const KeyframeTargets& targets,
                                                              const KeyframeCostTerms& terms, const AdjustOptions& opt,
                                                              std::vector<std::pair<BodyPart, double>>& slid) {
  RobotData data(robot);
  forward_kinematics(robot, data, k.q);
  for (const KeyframeContact& c : targets.contacts) {
    // the robot's parts only: the table has nothing to reach (a mapped object's table contact
    // keeps the template's point on the table, 10-14 cm from where the new object rests)
    if (role_of(c.part) == BodyPartRole::environment) continue;
    const Vec3<double> p_P = body_part_pose(robot, data, c.part) * c.p_P;
    const Vec3<double> want = k.X_WO * Vec3<double>(c.p_O + c.desired() * c.n_O);
    const double off = (p_P - want).norm();
    if (off <= opt.unreachable_distance) continue;
    const FaceSlide f = face_slide(object, k.X_WO, c, p_P);
    if (f.gap > opt.slide_gap || f.angle > opt.slide_max_angle)
      return Verdict{AdjustFailure::unreachable,
                     std::string(name_of(c.part)) + "'s contact is " + std::to_string(off) + " m from its target, " +
                         std::to_string(f.gap) +
                         " m off its desired distance from the surface, whose normal there is " +
                         std::to_string(f.angle * 180 / std::numbers::pi) + " degrees from the contact's"};
    slid.push_back({c.part, off});
  }
  if (terms.deepest > opt.minimization.cost.penetration_limit + opt.unresolved_depth) {
    const bool allowed = terms.deepest_part != BodyPart::table && !terms.deepest_against &&
                         std::ranges::any_of(targets.contacts, [&](const KeyframeContact& c) {
                           return c.part == terms.deepest_part && -c.desired() + opt.unresolved_depth >= terms.deepest;
                         });
    if (!allowed)
      return Verdict{AdjustFailure::unresolved_penetration,
                     std::string(name_of(terms.deepest_part)) + " " + std::to_string(terms.deepest) + " m into " +
                         std::string(terms.deepest_against ? name_of(*terms.deepest_against) : "the object")};
  }
  return std::nullopt;
}

/// 7.3's verdict when its holds ran out (`a` the keyframe's adjustment so far, its hold's numbers
/// the last hold's): too_heavy when an arm servo saturated and the static check agrees
/// (grip_static_torques above too_heavy_static_share of a joint's effort); else on_table when a
/// table-avoiding keyframe's object stayed low; else controller_did_not_settle when the first drive
/// did not settle and no part let go; else slipped. A saturated hold the check does not call
/// too_heavy names the joint nearest its effort in the sentence.
[[nodiscard]] inline Verdict failed_hold_verdict(const RobotModel& robot, const PlacedObject& object, const Keyframe& k,
                                                 std::span<const BodyPart> controlling, const KeyframeAdjustment& a,
                                                 bool saturated, bool low, std::span<const BodyPart> lost,
                                                 bool unsettled, const AdjustOptions& opt) {
  std::string strain;
  if (saturated) {
    const Eigen::VectorXd tau = grip_static_torques(robot, object, k, controlling, opt.friction);
    Eigen::Index worst = -1;
    for (Side sd : both_sides)
      for (Eigen::Index i : robot.arm_q_indices(sd))
        if (worst < 0 || std::abs(tau[i]) / robot.efforts()[i] > std::abs(tau[worst]) / robot.efforts()[worst])
          worst = i;
    const std::string load = "joint " + robot.link(robot.joint_of_q(worst)).name + " needs " +
                             std::to_string(std::abs(tau[worst])) + " N m to hold the object, its effort is " +
                             std::to_string(robot.efforts()[worst]) + " N m";
    if (std::abs(tau[worst]) > opt.too_heavy_static_share * robot.efforts()[worst])
      return {AdjustFailure::too_heavy, load};
    strain = "the servos saturated, but " + load + "; ";
  }
  if (low)
    return {AdjustFailure::on_table, strain + "the object's lowest point is " + std::to_string(a.hold_height) +
                                         " m above the table after the hold"};
  std::string names;
  for (BodyPart p : lost) names += (names.empty() ? "" : ", ") + std::string(name_of(p));
  return {unsettled && lost.empty() ? AdjustFailure::controller_did_not_settle : AdjustFailure::slipped,
          strain + "after " + std::to_string(opt.hold_iterations) + " holds: moved " +
              std::to_string(a.hold_displacement) + " m, turned " + std::to_string(a.hold_rotation) + " rad" +
              (names.empty() ? std::string() : ", let go: " + names)};
}

}  // namespace detail

/// Adjusts one keyframe (file comment) in `world`, which it resets.
/// @param fix_object keep the object at X_fixed (the first keyframe with contact: its resting pose),
///                   not a variable; each re-minimisation after the wrap and in 7.2.2 keeps it
///                   fixed where it then is
/// @param start      when given, the world starts from this state (the previous keyframe's held
///                   grasp) instead of a reset at the minimised configuration
/// @param held       when given, receives the world's state after a successful hold
template <World W>
KeyframeAdjustment adjust_keyframe(W& world, const RobotModel& robot, const PlacedObject& object,
                                   const Keyframe& mapped, bool fix_object, const RigidTransform<double>& X_fixed,
                                   const AdjustOptions& opt = {}, const typename W::Snapshot* start = nullptr,
                                   typename W::Snapshot* held_state = nullptr) {
  const auto wall0 = std::chrono::steady_clock::now();
  KeyframeAdjustment out;
  Keyframe k = mapped;
  if (fix_object) {
    if (moved_from(mapped.X_WO, X_fixed, {opt.reanchor_distance, opt.reanchor_rotation}))
      reanchor_contacts(k, object, mapped.X_WO, X_fixed);
    detail::rest_on_table_contacts(k, object, X_fixed);
    k.X_WO = X_fixed;
  }
  k.avoid_table =
      mapped.avoid_table.value_or(mapped.kind == KeyframeKind::end || mapped.kind == KeyframeKind::table_depart);
  const Eigen::VectorXd q_open = with_open_hands(robot, mapped.q, mapped.hands);
  KeyframeTargets targets = keyframe_targets(k);
  out.desired = detail::target_parts(targets);
  auto finish = [&](AdjustFailure f, std::string why) {
    out.failure = f;
    out.detail = std::move(why);
    out.keyframe = k;
    out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    return out;
  };

  // 7.1
  out.minimization = minimize_keyframe(robot, object, q_open, fix_object ? X_fixed : mapped.X_WO, targets, fix_object,
                                       opt.minimization);
  k.q = out.minimization.q;
  k.X_WO = out.minimization.X_WO;
  if (std::optional<detail::Verdict> v =
          detail::minimized_verdict(robot, object, k, targets, out.minimization.terms, opt, out.slid))
    return finish(v->failure, std::move(v->detail));

  // 7.2
  GraspController controller(robot, object, LevenbergMarquardt(opt.controller_optimizer), opt.controller);
  std::string_view stage = "drive";
  int iteration = 0;
  if (opt.trace) controller.observe([&](const ControlStep& c) { opt.trace(AdjustTraceStep{0, stage, iteration, c}); });
  const auto reset_at_keyframe = [&] { world.reset(with_open_hands(robot, k.q, k.hands), k.X_WO); };
  if (start)
    world.restore(*start);
  else
    reset_at_keyframe();
  // ours: gravity stays on while the keyframe wants the object on the table (without it the table
  // gives no friction and the fingers turn the object for ever), and when the drive starts from the
  // previous keyframe's held grasp: the drive is then a move of a held object, as in execution
  // (9.1); switched off, the grip that balanced gravity and the table pushes the object out (the
  // palm-top jar left the hand 0.12 s into its lift). Off otherwise, as 7.2 says: the world reset
  // at the keyframe with the object floating in the hands.
  const bool on_table = detail::contains(out.desired, BodyPart::table);
  world.set_gravity(on_table || start != nullptr);
  const double t0 = world.time();
  double retried = 0;  // simulated time of drives a restore took back
  const auto elapsed = [&] { return retried + world.time() - t0; };
  std::optional<GraspForce> force = opt.force;
  // the contacts of `parts` re-recorded from the sample and the cost minimised again from it (7.2);
  // a fixed object stays fixed where it is now: the contacts were recorded there, and the drive
  // would otherwise put the hand where the object was before the fingers nudged it, dragging it
  // along under a palm pressing (the palm-top tea tin, pushed 4 cm by its wrap: 50 N)
  const auto rerecord_and_minimize = [&](const detail::DemoSample& s, std::span<const BodyPart> parts) {
    const std::vector<KeyframeContact> now = detail::sampled_contacts(s);
    for (BodyPart p : parts) detail::replace_part_contacts(k, p, now);
    if (fix_object) detail::rest_on_table_contacts(k, object, s.X_WO);
    targets = keyframe_targets(k);
    const KeyframeMinimization m = minimize_keyframe(robot, object, with_open_hands(robot, s.q, k.hands), s.X_WO,
                                                     targets, fix_object, opt.minimization);
    k.q = m.q;
    k.X_WO = m.X_WO;
  };
  // 7.2: after a reset the hands wrap with the arms held at the keyframe, for wrap_seconds; the
  // controlling parts' contacts are re-recorded from that grip and the cost minimised again with
  // them, and only then does the controller drive (a drive from the previous keyframe's held grasp
  // finds the hands wrapped already)
  // (ours: a wrap that pushed the object farther than wrap_max_push, fingers closing on a short
  // object and sliding it over the table, is taken back: the world is reset and the controller
  // drives while the hands close, keeping the object where the keyframe wants it)
  if (!start && opt.wrap_seconds > 0) {
    controller.command_hands(world, k, force);
    world.set_joint_targets(with_open_hands(robot, k.q, k.hands));
    const double tw = world.time();
    while (world.time() - tw < opt.wrap_seconds - 1e-9) world.step_to(world.time() + opt.controller.period);
    const detail::DemoSample s = controller.sample(world);
    out.wrap_push = (s.X_WO.p - k.X_WO.p).norm();
    if (out.wrap_push > opt.wrap_max_push) {
      retried += world.time() - t0;
      reset_at_keyframe();
      world.set_gravity(on_table);
      controller.restart();
      out.wrap_undone = true;
    } else {
      const std::vector<BodyPart> wrapped = controlling_parts(detail::parts_of(s.touching));
      if (!wrapped.empty()) rerecord_and_minimize(s, wrapped);
    }
  }
  DriveResult first = controller.drive(world, k, opt.settle_timeout, force);
  // ours: a drive from the previous keyframe's held grasp moves a held object, and 7.3's remedy
  // for a grip that lets go applies to it too: when the object was dropped, or left on the table
  // by a drive to a table-avoiding keyframe, the contacts of the controlling parts at the start
  // are deepened by hold_deepen, the hands' force raised to high, the start restored and the drive
  // run again, drive_retries times (3-apple and 3-tuna-can of the example objects lifted at the
  // second drive)
  const auto lost_grip = [&](const DriveResult& d) {
    return d.dropped ||
           (*k.avoid_table && detail::contains(detail::parts_of(controller.sample(world).touching), BodyPart::table));
  };
  for (int retry = 1; start && retry <= opt.drive_retries && lost_grip(first); ++retry) {
    retried += world.time() - t0;
    world.restore(*start);
    controller.restart();
    const std::vector<BodyPart> held = controlling_parts(detail::parts_of(controller.sample(world).touching));
    if (held.empty()) break;
    for (BodyPart p : held) detail::deepen(k, p, opt.hold_deepen);
    force = GraspForce::high;
    world.set_gravity(true);
    iteration = retry;
    first = controller.drive(world, k, opt.settle_timeout, force);
  }
  int drives = 1;
  for (; drives <= opt.settle_extensions && !first.settled && !first.dropped &&
         detail::any_robot_part(first.last.touching);
       ++drives)
    first = controller.drive(world, k, opt.settle_timeout, force);
  if (first.dropped) {
    out.simulated_seconds = elapsed();
    return finish(AdjustFailure::slipped, "the first drive let go of the object: no robot part touched it for " +
                                              std::to_string(opt.controller.drop_time) + " s");
  }
  // ours: a first drive that does not settle in time is judged by the hold (the thesis waits as
  // long as it takes); the keyframe fails as controller_did_not_settle only when the hold then
  // finds the object moving, and a more specific failure otherwise says so in its detail
  std::string unsettled;
  if (!first.settled)
    unsettled = "the first drive did not settle in " + std::to_string(drives * opt.settle_timeout) +
                " s (watched value " + std::to_string(first.unsettled_index) + " at " +
                std::to_string(first.unsettled_ratio) + " x its tolerance)";
  const auto noting = [&](std::string why) { return unsettled.empty() ? why : unsettled + "; " + why; };
  for (;; ++out.contact_iterations) {
    const detail::DemoSample s = controller.sample(world);
    const std::vector<BodyPart> touching = detail::parts_of(s.touching);
    const bool robot_touches = detail::any_robot_part(touching);
    // ours: a grip that lifted the object off the table has made the table contact's purpose
    const auto lifted_by_grip = [&] {
      if (!robot_touches) return false;
      const RigidTransform<double> X_WM = s.X_WO * (object.X_WO().inverse() * object.X_WM);
      return detail::lowest_point_z<double>(posed_primitives(object.model, X_WM)) <= opt.grip_lift_tolerance;
    };
    out.made.clear();
    out.lifted_by_grip = false;
    std::vector<BodyPart> missing;
    for (BodyPart p : out.desired) {
      if (p == BodyPart::table && !detail::contains(touching, p) && lifted_by_grip()) {
        out.lifted_by_grip = true;
        out.made.push_back(p);
        continue;
      }
      (detail::contains(touching, p) ? out.made : missing).push_back(p);
    }
    if (missing.empty()) break;
    if (!robot_touches && (s.X_WO.p - k.X_WO.p).norm() > opt.knocked_away_distance) {
      out.simulated_seconds = elapsed();
      return finish(AdjustFailure::contacts_not_made,
                    noting("the object was knocked away: no robot part touches it, " +
                           std::to_string((s.X_WO.p - k.X_WO.p).norm()) + " m from the keyframe's pose after " +
                           std::to_string(out.contact_iterations) + " deepenings"));
    }
    if (out.contact_iterations >= opt.contact_iterations) {
      out.simulated_seconds = elapsed();
      std::string names;
      for (BodyPart p : missing) names += (names.empty() ? "" : ", ") + std::string(name_of(p));
      return finish(AdjustFailure::contacts_not_made,
                    "not touching after " + std::to_string(opt.contact_iterations) + " deepenings: " + names);
    }
    for (BodyPart p : missing) detail::deepen(k, p, opt.contact_deepen);
    rerecord_and_minimize(s, controlling_parts(touching));
    stage = "contact";
    iteration = out.contact_iterations + 1;
    controller.drive(world, k, opt.settle_timeout, force);
  }

  // 7.3
  const auto snapshot = world.snapshot();
  const detail::DemoSample before = controller.sample(world);
  std::vector<BodyPart> held;
  for (BodyPart p : detail::parts_of(before.touching))
    if (role_of(p) != BodyPartRole::environment) held.push_back(p);
  const std::vector<BodyPart> controlling = controlling_parts(held);
  k.controlling = controlling;
  bool saturated = false;
  std::vector<BodyPart> lost;
  bool moved = false, low = false;
  for (;; ++out.hold_iterations) {
    if (out.hold_iterations > 0) {
      world.restore(snapshot);
      controller.restart();
    }
    world.set_gravity(true);
    stage = "hold";
    iteration = out.hold_iterations;
    controller.command_hands(world, k, force);
    out.max_saturation = 0;
    const double th = world.time();
    while (world.time() - th < opt.hold_seconds - 1e-9) {
      controller.step(world, k);
      world.step_to(world.time() + opt.controller.period);
      const Eigen::VectorXd sat = world.servo_saturation();
      for (Side sd : both_sides)
        for (Eigen::Index i : robot.arm_q_indices(sd)) out.max_saturation = std::max(out.max_saturation, sat[i]);
    }
    out.holds = out.hold_iterations + 1;
    const detail::DemoSample after = controller.sample(world);
    const std::vector<BodyPart> touching = detail::parts_of(after.touching);
    out.hold_displacement = (after.X_WO.p - before.X_WO.p).norm();
    out.hold_rotation = Eigen::AngleAxisd(Mat3<double>(before.X_WO.R.transpose() * after.X_WO.R)).angle();
    const RigidTransform<double> X_WM = after.X_WO * (object.X_WO().inverse() * object.X_WM);
    out.hold_height = detail::lowest_point_z<double>(posed_primitives(object.model, X_WM));
    lost.clear();
    for (BodyPart p : held)
      if (!detail::contains(touching, p)) lost.push_back(p);
    moved = out.hold_displacement > opt.hold_max_displacement || out.hold_rotation > opt.hold_max_rotation;
    low = *k.avoid_table &&
          (out.hold_height < opt.table_height_after_hold || detail::contains(touching, BodyPart::table));
    saturated = out.max_saturation >= opt.too_heavy_saturation;
    if (!moved && !low && lost.empty()) {
      // success: the controlling parts' contacts as held (7.3.1 passes them on)
      const std::vector<KeyframeContact> now = detail::sampled_contacts(after);
      for (BodyPart p : controlling) detail::replace_part_contacts(k, p, now);
      for (Side sd : both_sides)
        if (k.hands[index_of(sd)].grasping && force) k.hands[index_of(sd)].force = *force;
      out.simulated_seconds = elapsed();
      out.keyframe = k;
      out.keyframe.q = after.q;
      out.keyframe.X_WO = after.X_WO;
      out.keyframe.touching = touching;
      out.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (held_state) *held_state = world.snapshot();
      return out;
    }
    if (out.hold_iterations + 1 >= opt.hold_iterations) break;
    const std::vector<BodyPart> slipped = lost.empty() ? controlling : lost;
    for (BodyPart p : slipped) detail::deepen(k, p, opt.hold_deepen);
    force = GraspForce::high;
  }
  out.simulated_seconds = elapsed();
  detail::Verdict v =
      detail::failed_hold_verdict(robot, object, k, controlling, out, saturated, low, lost, !unsettled.empty(), opt);
  return finish(v.failure, noting(std::move(v.detail)));
}

/// One trial of a sequence's adjustment at one force level (AdjustOptions::force).
struct AdjustTrial {
  GraspForce force = GraspForce::low;
  bool wrapped = true;  ///< the hands wrapped with the arms held after each reset (AdjustOptions::wrap_seconds)
  AdjustFailure failure = AdjustFailure::none;
  int failed_keyframe = -1;  ///< index among the trial's adjusted keyframes (the start not included)
  std::string detail;        ///< the failing keyframe's
  double simulated_seconds = 0, wall_seconds = 0;
};

/// The adjustment of a whole sequence.
struct SequenceAdjustment {
  GraspSequence sequence;                     ///< the adjusted sequence (up to the failing keyframe)
  std::vector<KeyframeAdjustment> keyframes;  ///< per adjusted keyframe (the start not included)
  AdjustFailure failure = AdjustFailure::none;
  int failed_keyframe = -1;  ///< index in `keyframes` of the failure
  /// every trial run, in order; the last is the one reported above
  std::vector<AdjustTrial> trials;
  [[nodiscard]] bool feasible() const { return failure == AdjustFailure::none; }
};

/// Whether keyframe k is where the object leaves the table: it records the loss of the table.
[[nodiscard]] inline bool leaves_table(const Keyframe& k) {
  return std::ranges::any_of(k.events, [](const PartChange& e) { return e.part == BodyPart::table && !e.gained; });
}

namespace detail {

/// One trial of adjust_sequence: every keyframe in turn at opt.force's level.
template <World W>
SequenceAdjustment adjust_sequence_trial(W& world, const RobotModel& robot, const PlacedObject& object,
                                         const GraspSequence& mapped, const AdjustOptions& opt) {
  SequenceAdjustment out;
  out.sequence = mapped;
  out.sequence.keyframes.clear();
  out.sequence.keyframes.push_back(mapped.keyframes.front());
  std::optional<Keyframe> previous;
  std::optional<typename W::Snapshot> held;  // the previous keyframe's held grasp
  bool first_contact = true;
  std::vector<Keyframe> queue(mapped.keyframes.begin() + 1, mapped.keyframes.end());
  for (std::size_t i = 0; i < queue.size(); ++i) {
    Keyframe k = queue[i];
    if (previous) {  // 7.3.1
      const std::vector<KeyframeContact> held = [&] {
        std::vector<KeyframeContact> c = previous->contacts;
        for (const HandState& h : previous->hands)
          if (h.contact) c.push_back(*h.contact);
        return c;
      }();
      for (BodyPart p : previous->controlling)
        if (k.touches(p)) detail::replace_part_contacts(k, p, held);
    }
    const bool robot_touches = detail::any_robot_part(k.touching);
    const bool fix = first_contact && robot_touches;
    typename W::Snapshot next{};
    AdjustOptions o = opt;
    if (opt.trace)
      o.trace = [&, index = static_cast<int>(i) + 1](const AdjustTraceStep& t) {
        opt.trace(AdjustTraceStep{index, t.stage, t.iteration, t.step, opt.force.value_or(GraspForce::high)});
      };
    KeyframeAdjustment a =
        adjust_keyframe(world, robot, object, k, fix, object.X_WO(), o, held ? &*held : nullptr, &next);
    held = next;
    if (robot_touches) first_contact = false;
    out.keyframes.push_back(a);
    if (!a.feasible()) {
      out.failure = a.failure;
      out.failed_keyframe = static_cast<int>(out.keyframes.size()) - 1;
      return out;
    }
    out.sequence.keyframes.push_back(a.keyframe);
    previous = a.keyframe;
    // 7.5: a table-depart copy after the keyframe that leaves the table, unless the last is next
    if (k.kind != KeyframeKind::table_depart && leaves_table(k) && i + 2 < queue.size()) {
      Keyframe depart = a.keyframe;
      depart.kind = KeyframeKind::table_depart;
      depart.events.clear();
      depart.avoid_table = true;
      std::erase_if(depart.contacts, [](const KeyframeContact& c) { return c.part == BodyPart::table; });
      std::erase(depart.touching, BodyPart::table);
      queue.insert(queue.begin() + static_cast<std::ptrdiff_t>(i) + 1, depart);
    }
  }
  return out;
}

/// Whether a failure came from the simulation, where the hands' force level can change it (not
/// the minimisation's unreachable and unresolved_penetration, nor too_heavy: the arm's effort)
[[nodiscard]] constexpr bool force_may_help(AdjustFailure f) {
  return f == AdjustFailure::controller_did_not_settle || f == AdjustFailure::contacts_not_made ||
         f == AdjustFailure::slipped || f == AdjustFailure::on_table;
}

}  // namespace detail

/// Adjusts every keyframe of a mapped sequence in turn (file comment), in the trials of
/// AdjustOptions::force: by default the whole sequence at low force and, when that failed in the
/// simulation (detail::force_may_help), again at high, as execution's two trials (9.3), unless no
/// hand of the sequence ever grasps (the force level then changes nothing); then, when
/// AdjustOptions::unwrapped_trial, at the last level without the wrap.
template <World W>
SequenceAdjustment adjust_sequence(W& world, const RobotModel& robot, const PlacedObject& object,
                                   const GraspSequence& mapped, const AdjustOptions& opt = {}) {
  struct Level {
    GraspForce force;
    bool wrap;
  };
  std::vector<Level> levels{{GraspForce::low, true}, {GraspForce::high, true}};
  if (opt.force) levels = {{*opt.force, true}};
  // a sequence whose hands never grasp (the two-hand carton's flat palms) has no force to raise:
  // its high trial would repeat the low one step for step
  const bool grasps = std::ranges::any_of(mapped.keyframes, [](const Keyframe& k) {
    return std::ranges::any_of(k.hands, [](const HandState& h) { return h.grasping; });
  });
  if (!grasps) levels.resize(1);
  if (opt.wrap_seconds <= 0)
    for (Level& l : levels) l.wrap = false;
  else if (opt.unwrapped_trial)
    levels.push_back({levels.back().force, false});
  // the recording's first touch with its object at rest, as adaptation maps it (a mapped sequence
  // has it so already)
  const GraspSequence seq = at_rest_at_first_touch(mapped, {opt.reanchor_distance, opt.reanchor_rotation});
  SequenceAdjustment out;
  std::vector<AdjustTrial> trials;
  for (const Level level : levels) {
    const auto wall0 = std::chrono::steady_clock::now();
    AdjustOptions o = opt;
    o.force = level.force;
    if (!level.wrap) o.wrap_seconds = 0;
    out = detail::adjust_sequence_trial(world, robot, object, seq, o);
    AdjustTrial t{level.force, level.wrap, out.failure, out.failed_keyframe, {}, 0, 0};
    if (!out.feasible()) t.detail = out.keyframes[static_cast<std::size_t>(out.failed_keyframe)].detail;
    for (const KeyframeAdjustment& k : out.keyframes) t.simulated_seconds += k.simulated_seconds;
    t.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    trials.push_back(std::move(t));
    if (out.feasible() || !detail::force_may_help(out.failure)) break;
  }
  out.trials = std::move(trials);
  return out;
}

}  // namespace wbgrasp
