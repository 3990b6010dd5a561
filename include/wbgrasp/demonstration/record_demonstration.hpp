// wbgrasp: replaying a demonstration stream in a world and recording its grasp sequence
// (thesis 4.1-4.3).
//
// record_demonstration drives any model of the World concept (concepts/world.hpp) holding any
// model of the GraspingRobot concept (concepts/robot.hpp) through a DemonstrationStream: every sample_period it
// interpolates the stream's targets (stream.hpp), turns each arm's palm and elbow targets into arm angles by the
// robot's inverse kinematics (3.3.1, started from the previous command so the arm moves continuously), moves the
// command toward them by at most RecordOptions::max_joint_step per joint (limit_joint_step: near the workspace edge a
// solution can jump) and gives it to the arm servos; hand commands go to the grasp controllers (3.3.2). The world
// takes each tick's command as one of a stream when it can (`track_joints_to(q, seconds)`: a smooth target path
// through the commands, as the Simbody adapter's), else as a ramp there within the tick (`move_joints_to(q,
// seconds)`), else as a step (the concept's `set_joint_targets`). The robot is
// placed once, at the start (reset); after that only the servos move it, and the object moves only by physics.
//
// At every tick it samples the world: configuration, object pose, contacts, and the parts the
// object touches. The start state is the first tick (or, if the world reports the object's
// resting table contact only after its first step, the first tick within start_window that has
// it). Keyframe candidates (4.2) are the start, the end and every change in the set of
// touching parts between two ticks (a gain is stamped at the first tick it is seen, a loss at the
// first tick it is gone; the state recorded for a loss is the last tick that still had the
// contact, so the keyframe carries the contact it is about). The candidates are reduced
// (reduce_keyframes.hpp, 4.2.1), and each group becomes a keyframe holding the state of its last
// event (4.3): for the grasp-and-lift group, the instant before the table lets go, the object
// still partly on the table, as 7.5 describes.
//
// Contacts with obstacle parts (head, buttocks, legs, feet: 3.2) are neither events nor recorded;
// the table's and the floor's are. A hand's contact is the knuckle contact of 4.3, averaged over
// the ticks within hand_window before the keyframe in which the hand grasps (the instant's value
// when it touches without grasping).
//
// The result says whether the object is held at the end: touched by the robot, touching neither
// the table nor the floor, and moving slower than held_speed.
//
// Complexity: one world step, two small inverse-kinematics solves and one contact read per tick;
// memory for one sample per tick (a few hundred bytes plus its contacts).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bitset>
#include <cmath>
#include <concepts>
#include <optional>
#include <string>
#include <vector>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/demonstration/reduce_keyframes.hpp"
#include "wbgrasp/demonstration/stream.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/robot_traits.hpp"  // the core's RobotModel as a GraspingRobot

namespace wbgrasp {

/// The recorder's settings.
struct RecordOptions {
  double sample_period = 0.01;  ///< s between control ticks (targets, inverse kinematics, samples)
  double hand_window = 0.25;    ///< s over which a grasping hand's knuckle contact is averaged (4.3)
  ReductionOptions reduction;   ///< 4.2.1
  double held_speed = 0.05;     ///< m/s: at the end, slower than this counts as held
  /// s: when the object does not touch the table at reset but does within this, the start state
  /// is that first tick (a world may report a resting contact only after its first step: Simbody
  /// does when no contact point lies exactly at the object's lowest point, a lying cylinder's rim
  /// polygon or a tilted box's corners), so that no spurious table gain becomes a keyframe.
  double start_window = 0.05;
  // inverse kinematics of the targets (3.3.1): weights of the squared errors
  double palm_weight = 1.0;
  double elbow_weight = 0.05;  ///< the elbow tracker guides the arm; the palm decides the grasp
  double orientation_weight = 0.01;
  /// rad per tick: the most any arm joint's command may move in one tick (limit_joint_step);
  /// 0 or less: no limit. Near the workspace edge the IK from the previous solution can jump
  /// about 50 degrees in one tick, a step the servos turn into a lurch. 0.05 rad per 10 ms tick
  /// is 5 rad/s: at the servos' k_p of 10 /s the arm follows it 0.5 rad behind (v / k_p) and
  /// catches up within about 0.3 s (3 / k_p), so a 50 degree jump becomes a 0.17 s sweep; and it
  /// is more than twice the fastest joint motion of the shipped template streams (0.02 rad per
  /// tick), which it leaves unchanged.
  double max_joint_step = 0.05;
};

/// What the recording found besides the sequence.
struct RecordReport {
  std::vector<PartChange> candidates;                       ///< every gain and loss before reduction, in time order
  std::vector<std::array<PartChange, 2>> bumps;             ///< pairs dropped as bumps
  std::vector<std::array<PartChange, 2>> momentary_losses;  ///< pairs dropped as momentary losses
  bool held = false;                                        ///< the object is held off the table at the end
  std::string why_not_held;                                 ///< when not held: what the end state showed
  double end_speed = 0;                                     ///< m/s, the object's speed at the end
  double end_lift = 0;                                      ///< m, the object's height gain from the start
  double worst_palm_error = 0;   ///< m, the largest inverse-kinematics palm error of any tick
  double worst_elbow_error = 0;  ///< m, the same for the elbow target
  int limited_steps = 0;         ///< arm solves the joint step limit cut (RecordOptions::max_joint_step)
  int ticks = 0;
};

/// A recorded demonstration: the reduced grasp sequence and the report.
struct Recording {
  GraspSequence sequence;
  RecordReport report;
};

/// The inverse-kinematics query that tracks one side's targets during a replay (and a live
/// teleoperation): the targets given, the options' weights, `starts` starts (1: from the previous
/// command only, so the arm moves continuously; the solution then goes through limit_joint_step).
[[nodiscard]] inline ArmIkRequest tracking_ik_request(Side side, const ArmTargets& targets,
                                                      const RecordOptions& options, int starts = 1) {
  ArmIkRequest req;
  req.side = side;
  req.palm_position = targets.palm;
  req.palm_orientation = targets.palm_orientation;
  req.elbow_position = targets.elbow;
  req.palm_weight = options.palm_weight;
  req.elbow_weight = options.elbow_weight;
  req.orientation_weight = options.orientation_weight;
  req.starts = starts;
  return req;
}

/// The arm command one tick moves to: from `previous` toward the inverse-kinematics `solution`,
/// the step scaled down uniformly so that no joint moves more than `max_step` (rad), which keeps
/// its direction and so the palm's path; `solution` itself when the step is within the limit or
/// `max_step` is not positive.
[[nodiscard]] inline ArmVectorTpl<double> limit_joint_step(const ArmVectorTpl<double>& previous,
                                                           const ArmVectorTpl<double>& solution, double max_step) {
  const ArmVectorTpl<double> step = solution - previous;
  const double largest = step.cwiseAbs().maxCoeff();
  if (!(max_step > 0) || !(largest > max_step)) return solution;
  return previous + step * (max_step / largest);
}

namespace detail {

using PartSet = std::bitset<body_part_count>;

/// One tick's sample of the world.
struct DemoSample {
  double time = 0;
  Eigen::VectorXd q;
  RigidTransform<double> X_WO;
  std::vector<KeyframeContact> contacts;  ///< all recorded and environment parts, hands included
  PartSet touching;
  std::array<HandCommand, 2> hands{};
  std::array<KeyframeContact, 2> knuckle{};  ///< each hand's knuckle contact at this tick
};

template <GraspingRobot R>
KeyframeContact knuckle_contact(const R& robot, const robot_data_t<R>& data, const ObjectModel& model,
                                const RigidTransform<double>& X_WM, const RigidTransform<double>& X_WO, Side side) {
  using T = robot_traits<R>;
  const Vec3<double> k_W = T::knuckle_point(robot, data, side);
  const NearestPoint<double> np = nearest_point(model, X_WM, k_W);
  const RigidTransform<double> X_WP = T::body_part_pose(robot, data, hand_part(side));
  KeyframeContact c;
  c.part = hand_part(side);
  c.p_O = X_WO.inverse() * np.point;
  c.p_P = X_WP.inverse() * k_W;
  c.n_O = X_WO.R.transpose() * np.normal;
  c.R_PO = X_WP.R.transpose() * X_WO.R;
  c.distance = np.signed_distance;
  c.force = 0;
  return c;
}

/// The mean of knuckle contacts: points, normals and distances averaged, rotations by the
/// normalised sum of sign-aligned quaternions (the chordal mean, exact for equal rotations).
inline KeyframeContact average(const std::vector<const KeyframeContact*>& cs) {
  KeyframeContact m = *cs.front();
  if (cs.size() == 1) return m;
  m.p_O.setZero();
  m.p_P.setZero();
  Vec3<double> n = Vec3<double>::Zero();
  m.distance = 0;
  const Eigen::Quaterniond q0(cs.front()->R_PO);
  Eigen::Vector4d qsum = Eigen::Vector4d::Zero();
  for (const KeyframeContact* c : cs) {
    m.p_O += c->p_O;
    m.p_P += c->p_P;
    n += c->n_O;
    m.distance += c->distance;
    Eigen::Quaterniond q(c->R_PO);
    if (q.coeffs().dot(q0.coeffs()) < 0) q.coeffs() = -q.coeffs();
    qsum += q.coeffs();
  }
  const double k = static_cast<double>(cs.size());
  m.p_O /= k;
  m.p_P /= k;
  m.distance /= k;
  if (n.norm() > 0) m.n_O = n.normalized();
  Eigen::Quaterniond q;
  q.coeffs() = qsum.normalized();
  m.R_PO = q.toRotationMatrix();
  return m;
}

inline std::vector<BodyPart> parts_of(const PartSet& s) {
  std::vector<BodyPart> out;
  for (BodyPart p : all_body_parts)
    if (s.test(index_of(p))) out.push_back(p);
  return out;
}

/// The replay's commands: the arms by inverse kinematics from the previous command, the hands'
/// commands as the stream gives them.
template <GraspingRobot R>
struct ReplayCommands {
  const R& robot;
  robot_data_t<R>& data;
  const RecordOptions& options;
  RecordReport& report;
  Eigen::VectorXd q;
  std::array<HandCommand, 2> hands{};

  /// starts > 1 places the arm (no step limit); 1 tracks from the previous command, the step limited.
  void solve(Side side, const ArmTargets& tg, int starts) {
    const ArmIkResult r = robot_traits<R>::solve_arm_ik(robot, data, q, tracking_ik_request(side, tg, options, starts));
    if (starts > 1) {
      set_arm_angles(robot, side, r.angles, q);
    } else {
      const ArmVectorTpl<double> previous = arm_angles_of(robot, side, q);
      const ArmVectorTpl<double> next = limit_joint_step(previous, r.angles, options.max_joint_step);
      if (next != r.angles) ++report.limited_steps;
      set_arm_angles(robot, side, next, q);
    }
    report.worst_palm_error = std::max(report.worst_palm_error, r.palm_error);
    report.worst_elbow_error = std::max(report.worst_elbow_error, r.elbow_error);
  }
};

/// The world's state now: configuration, object pose, contacts (obstacles left out) and each
/// hand's knuckle contact. X_OM: the object's model frame in its object frame.
template <GraspingRobot R, World W>
DemoSample sample_world(const R& robot, robot_data_t<R>& data, const W& world, const ObjectModel& model,
                        const RigidTransform<double>& X_OM, const std::array<HandCommand, 2>& hands) {
  using T = robot_traits<R>;
  DemoSample s;
  s.time = world.time();
  s.q = world.q();
  s.X_WO = world.object_pose();
  s.hands = hands;
  T::forward_kinematics(robot, data, s.q);
  for (const auto& c : world.contacts()) {
    const BodyPart part = c.part;
    if (role_of(part) == BodyPartRole::obstacle) continue;
    s.touching.set(index_of(part));
    KeyframeContact k;
    k.part = part;
    k.p_O = c.p_O;
    k.p_P = c.p_P;
    k.n_O = s.X_WO.R.transpose() * Vec3<double>(c.n_W);
    const RigidTransform<double> X_WP = T::body_part_pose(robot, data, part);
    k.R_PO = X_WP.R.transpose() * s.X_WO.R;
    k.distance = -static_cast<double>(c.depth);
    k.force = static_cast<double>(c.force);
    s.contacts.push_back(k);
  }
  const RigidTransform<double> X_WM = s.X_WO * X_OM;
  for (Side side : both_sides) s.knuckle[index_of(side)] = knuckle_contact(robot, data, model, X_WM, s.X_WO, side);
  return s;
}

/// Replays the stream tick by tick (see the file comment) and returns every tick's sample, the
/// reset state first.
template <GraspingRobot R, World W>
std::vector<DemoSample> replay_stream(const R& robot, W& world, const PlacedObject& object,
                                      const DemonstrationStream& stream, const RecordOptions& options,
                                      RecordReport& report) {
  using T = robot_traits<R>;
  robot_data_t<R> data = T::make_data(robot);
  const double dt = options.sample_period > 0 ? options.sample_period : 0.01;
  const double t_end = std::max(stream.end_time, stream.samples.empty() ? 0.0 : stream.samples.back().time);

  // the start: the arms at the first targets (a full search), the hands open in their preshapes
  ReplayCommands<R> cmd{robot, data, options, report, T::neutral_configuration(robot)};
  for (Side side : both_sides) {
    const ArmTargets tg = targets_at(stream, side, 0.0);
    if (tg.has_arm_target()) cmd.solve(side, tg, 16);
    cmd.hands[index_of(side)] = tg.hand;
    set_hand_angles(robot, side, T::preshape(robot, side, tg.hand.preshape).open, cmd.q);
  }
  world.reset(cmd.q, object.X_WO());
  for (Side side : both_sides) world.command_hand(side, cmd.hands[index_of(side)]);

  const RigidTransform<double> X_OM = object.X_WO().inverse() * object.X_WM;
  std::vector<DemoSample> samples;
  samples.push_back(sample_world(robot, data, world, object.model, X_OM, cmd.hands));
  for (int tick = 1;; ++tick) {
    const double t1 = std::min(t_end, tick * dt);
    if (t1 <= world.time() + 1e-12) break;
    for (Side side : both_sides) {
      const ArmTargets tg = targets_at(stream, side, t1);
      if (tg.has_arm_target()) cmd.solve(side, tg, 1);
      if (!(tg.hand == cmd.hands[index_of(side)])) {
        cmd.hands[index_of(side)] = tg.hand;
        world.command_hand(side, tg.hand);
      }
    }
    if constexpr (requires { world.track_joints_to(cmd.q, dt); })
      world.track_joints_to(cmd.q, t1 - world.time());
    else if constexpr (requires { world.move_joints_to(cmd.q, dt); })
      world.move_joints_to(cmd.q, t1 - world.time());
    else
      world.set_joint_targets(cmd.q);
    world.step_to(t1);
    samples.push_back(sample_world(robot, data, world, object.model, X_OM, cmd.hands));
  }
  return samples;
}

/// The start state (4.2): the reset sample, or the first within start_window that touches the
/// table when the reset sample does not.
inline std::size_t start_sample(const std::vector<DemoSample>& samples, const RecordOptions& options) {
  if (samples[0].touching.test(index_of(BodyPart::table))) return 0;
  for (std::size_t i = 1; i < samples.size() && samples[i].time <= options.start_window + 1e-12; ++i)
    if (samples[i].touching.test(index_of(BodyPart::table))) return i;
  return 0;
}

/// Keyframe candidates (4.2): every change of the touching set between ticks after `first`, and
/// the sample each one's keyframe would record (a loss: the last tick that still had it).
struct Candidates {
  std::vector<PartChange> events;
  std::vector<std::size_t> sample;
};
inline Candidates keyframe_candidates(const std::vector<DemoSample>& samples, std::size_t first) {
  Candidates out;
  for (std::size_t i = first + 1; i < samples.size(); ++i) {
    const PartSet gained = samples[i].touching & ~samples[i - 1].touching;
    const PartSet lost = samples[i - 1].touching & ~samples[i].touching;
    for (BodyPart p : all_body_parts) {
      if (lost.test(index_of(p))) {
        out.events.push_back({samples[i].time, false, p});
        out.sample.push_back(i - 1);
      }
      if (gained.test(index_of(p))) {
        out.events.push_back({samples[i].time, true, p});
        out.sample.push_back(i);
      }
    }
  }
  return out;
}

/// The keyframe of sample i (4.3): its state, its non-hand contacts, and each hand's knuckle
/// contact (averaged over hand_window while the hand grasps).
inline Keyframe keyframe_at(const std::vector<DemoSample>& samples, std::size_t i, KeyframeKind kind,
                            const RecordOptions& options) {
  const DemoSample& s = samples[i];
  Keyframe k;
  k.kind = kind;
  k.time = s.time;
  k.q = s.q;
  k.X_WO = s.X_WO;
  k.touching = parts_of(s.touching);
  for (const KeyframeContact& c : s.contacts)
    if (c.part != BodyPart::left_hand && c.part != BodyPart::right_hand) k.contacts.push_back(c);
  for (Side side : both_sides) {
    HandState& h = k.hands[index_of(side)];
    const HandCommand& cmd = s.hands[index_of(side)];
    h.grasping = cmd.grasp;
    h.preshape = cmd.preshape;
    h.force = cmd.force;
    const bool touching = s.touching.test(index_of(hand_part(side)));
    if (!touching && !cmd.grasp) continue;
    std::vector<const KeyframeContact*> window;
    if (cmd.grasp)
      for (std::size_t j = i + 1; j-- > 0;) {
        if (samples[j].time < s.time - options.hand_window) break;
        if (!samples[j].hands[index_of(side)].grasp) break;
        window.push_back(&samples[j].knuckle[index_of(side)]);
      }
    if (window.empty()) window.push_back(&s.knuckle[index_of(side)]);
    h.contact = average(window);
  }
  return k;
}

/// Whether the object is held at the end (the file comment), into the report.
inline void judge_held(const std::vector<DemoSample>& samples, std::size_t first, const RecordOptions& options,
                       RecordReport& report) {
  const DemoSample& last = samples.back();
  if (samples.size() >= 2) {
    const DemoSample& prev = samples[samples.size() - 2];
    const double span = last.time - prev.time;
    report.end_speed = span > 0 ? (last.X_WO.p - prev.X_WO.p).norm() / span : 0;
  }
  report.end_lift = last.X_WO.p.z() - samples[first].X_WO.p.z();
  bool robot_touch = false;
  for (BodyPart p : all_body_parts)
    if (role_of(p) == BodyPartRole::recorded && last.touching.test(index_of(p))) robot_touch = true;
  if (last.touching.test(index_of(BodyPart::table)))
    report.why_not_held = "the object still touches the table at the end";
  else if (last.touching.test(index_of(BodyPart::floor)))
    report.why_not_held = "the object is on the floor at the end";
  else if (!robot_touch)
    report.why_not_held = "no body part touches the object at the end";
  else if (report.end_speed >= options.held_speed)
    report.why_not_held = "the object is still moving at the end (" + std::to_string(report.end_speed) + " m/s)";
  report.held = report.why_not_held.empty();
}

}  // namespace detail

/// Replays `stream` in `world` with `object` placed at its table pose, and records the reduced
/// grasp sequence (see the file comment). `world` must hold `robot` and `object` (it is reset
/// here). Deterministic for a deterministic world.
template <GraspingRobot R, World W>
requires std::same_as < robot_scalar_t<R>,
double > [[nodiscard]] Recording record_demonstration(const R& robot, W& world, const PlacedObject& object,
                                                      const DemonstrationStream& stream,
                                                      const RecordOptions& options = {}) {
  Recording out;
  RecordReport& report = out.report;
  const std::vector<detail::DemoSample> samples = detail::replay_stream(robot, world, object, stream, options, report);
  report.ticks = static_cast<int>(samples.size()) - 1;
  const std::size_t first = detail::start_sample(samples, options);
  const detail::Candidates cand = detail::keyframe_candidates(samples, first);
  report.candidates = cand.events;

  // reduction (4.2.1), then one keyframe per group at its last event (4.3)
  struct Collect {
    const std::vector<PartChange>& e;
    RecordReport& r;
    void bump(std::size_t a, std::size_t b) { r.bumps.push_back({e[a], e[b]}); }
    void momentary_loss(std::size_t a, std::size_t b) { r.momentary_losses.push_back({e[a], e[b]}); }
  } collect{cand.events, report};
  const std::vector<EventGroup> groups = reduce_keyframes(cand.events, options.reduction, collect);

  GraspSequence& seq = out.sequence;
  seq.name = stream.name;
  seq.template_id = stream.template_id;
  seq.robot = robot_traits<R>::name(robot);
  seq.object = object.model;
  seq.keyframes.push_back(detail::keyframe_at(samples, first, KeyframeKind::start, options));
  for (const EventGroup& g : groups) {
    Keyframe k = detail::keyframe_at(samples, cand.sample[g.events.back()], KeyframeKind::contact, options);
    for (std::size_t e : g.events) k.events.push_back(cand.events[e]);
    seq.keyframes.push_back(std::move(k));
  }
  seq.keyframes.push_back(detail::keyframe_at(samples, samples.size() - 1, KeyframeKind::end, options));
  detail::judge_held(samples, first, options, report);
  return out;
}

}  // namespace wbgrasp
