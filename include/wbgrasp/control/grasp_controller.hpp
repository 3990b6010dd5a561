// wbgrasp: the grasp controller of thesis 7.4 and 9.1, generic over the World concept.
//
// It moves the arms so that the object goes where a target keyframe wants it and every contact
// gets its force, coping with grasps that shift. Every control period (a fixed period of simulated
// time, GraspControllerOptions::period) it
//   1. samples the world: configuration, object pose, contacts, each hand's knuckle contact;
//   2. finds the controlling parts among the touching ones (7.4.1, control/controlling_parts.hpp);
//   3. copies the target keyframe and updates the controlling parts' contacts to the current ones
//      (9.1), keeping the target's desired distance of each part (the depth adjustment chose);
//   4. phase 1 (7.4.1): minimises terms 1-4 of the keyframe cost (no collision term) over the 14
//      arm angles, the object pose following the controlling parts (their current relative poses;
//      with no controlling part the object stays where it is): the pose that best fits the target;
//      ours: for a table-avoiding target also the table term, squared (table_weight);
//   5. phase 2 (7.4.2): fixes the object a small step toward that pose (at most step_translation
//      and step_rotation per period: the thesis's "slightly") and minimises
//      terms 1 and 4 over the arm angles with the contacts at their desired distances: a desired
//      distance inside the object makes the servo press (3.3.1), which is where the force comes from;
//   6. sets the arm servos' targets to the result; the hands follow the target's hand commands.
// Both minimisations start from the current arm angles and ignore collisions (9.1); ours: phase 1
// from its own last solution when that is better (step()). Both costs are sums of squares
// (detail::ControlCost, term 4c smoothed within GraspControllerOptions::distance_smoothing), so a
// LeastSquaresOptimizer (Levenberg-Marquardt) solves them through their residuals; any other
// Optimizer minimises the same value as a scalar.
// Ours, beyond the thesis: the step of 5 is taken from a reference pose, not from the object's
// current pose: each period the reference moves by the remaining error (phase 1's pose relative to
// the object's), at most one step, and stays within max_lead of the object. A servo holding a load
// lags its target by the load over its stiffness (3.3.1), so steps taken from the current pose
// stall where the sag equals one step (the palm-top jar stopped 6 cm short of its lift; a reference
// that stops at phase 1's pose still left it 1.7 cm short); integrating the error carries the
// reference past the pose by the sag, and the lead bound keeps it from winding up when the object
// cannot follow (slipping). While the object touches the table the reference restarts at the
// object's pose every period (the table holds it: integrating would press it into the table).
//
// Settling (9.1): the 21 running averages of control/settle_detector.hpp, and ours of the hand
// joint angles (a hand still wrapping has not settled), sampled every period;
// drive() moves to the next target when they settle, or gives up at a time-out (the thesis has
// none: an object lying still on the floor settles too).
//
// Cost per period: two minimisations of at most max_evaluations cost evaluations each, every
// evaluation one forward kinematics and O(contacts) work; plus the world's step over the period.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <span>
#include <tuple>
#include <vector>

#include "wbgrasp/concepts/optimizer.hpp"
#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/world.hpp"
#include "wbgrasp/control/controlling_parts.hpp"
#include "wbgrasp/control/keyframe_cost.hpp"
#include "wbgrasp/control/settle_detector.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/geometry/placed_object.hpp"

namespace wbgrasp {

/// Settings of the grasp controller (ours; the thesis gives no numbers).
struct GraspControllerOptions {
  double period = 0.02;             ///< s of simulated time between control steps
  double step_translation = 0.005;  ///< m per period the object's target moves toward phase 1's pose
  double step_rotation = 0.05;      ///< rad per period, likewise
  double max_lead = 0.03;           ///< m: how far phase 2's object pose may run ahead of the object
  double max_lead_rotation = 0.3;   ///< rad, likewise
  KeyframeCostWeights weights{};    ///< terms 1-4 of both phases (their collision and table terms are not used)
  /// Phase 1's table term for a table-avoiding target (the end and table-depart keyframes, 7.5),
  /// ours: the squared shortfall of the object's lowest point below table_clearance, per m^2 (a
  /// least-squares residual; 1 cm short costs 5, as the keyframe cost's linear term 6 does). Without
  /// it phase 1 fits the object to the hand's current contacts alone: when the grasp has shifted, the
  /// fitted pose tilts a long object, and the over-shoulder club, held at its table-depart target,
  /// hung with its far end 4.6 mm above the table. 0: off
  double table_weight = 5e4;
  double table_clearance = 0.03;  ///< m: d_target of 7.5, as KeyframeCostOptions::table_clearance
  /// m: term 4c's smoothing in both phases (smoothed_contact_distance_cost; ours: the thesis's
  /// linear term has no curvature for a least-squares method to model)
  double distance_smoothing = 0.001;
  /// m: on the table, phase 2's reference integrates upward while phase 1's object pose is more
  /// than this above the object (step())
  double lift_threshold = 0.001;
  /// s: drive() gives up as `dropped` when robot parts touched the object and then none has for
  /// this long (the object has left the hands; waiting for the time-out would not bring it back)
  double drop_time = 1.0;
  SettleTolerances settle{};  ///< when drive() calls the scene settled
};

/// What one control step did.
struct ControlStep {
  double time = 0;                     ///< s, the world's time when it sampled
  std::vector<BodyPart> touching;      ///< robot parts and the table touching the object
  std::vector<BodyPart> controlling;   ///< the controlling parts (7.4.1)
  RigidTransform<double> X_WO;         ///< the object's pose when sampled
  RigidTransform<double> X_WO_target;  ///< phase 1's object pose
  RigidTransform<double> X_WO_step;    ///< phase 2's fixed object pose
  Eigen::VectorXd q_servo;             ///< the servo targets set (whole configuration; hands as sampled)
  Eigen::VectorXd saturation;          ///< each joint's servo saturation when sampled (World::servo_saturation)
  double phase1_cost = 0, phase2_cost = 0;
  int evaluations = 0;  ///< cost evaluations of both phases
};

/// How a drive to a target ended.
struct DriveResult {
  bool settled = false;       ///< the 21 averages settled before the time-out
  bool dropped = false;       ///< robot parts had touched the object, then none for drop_time
  double time = 0;            ///< s of simulated time it ran
  int steps = 0;              ///< control steps
  long evaluations = 0;       ///< cost evaluations
  double max_saturation = 0;  ///< the largest arm servo saturation sampled (0..1)
  /// What kept it from settling at the end: the watched value farthest from its average (arm
  /// angles 0-13, hand angles, then the object's position and quaternion; SettleDetector::worst)
  /// and its error over its tolerance.
  Eigen::Index unsettled_index = 0;
  double unsettled_ratio = 0;
  ControlStep last;  ///< the last control step
};

namespace detail {

/// Both phases' cost (7.4.1, 7.4.2): terms 1-4 of the keyframe cost over the 14 arm angles as a
/// sum of squared residuals (a ResidualFunction, and a CostFunction of the same value). Phase 1
/// (where the object should go): the object pose follows the controlling parts, their current
/// relative poses `attached` (with no controlling part it stays at X_WO_now). Phase 2 (the arms
/// that press the contacts at their desired depths): no controlling parts, the object fixed at
/// X_WO_now = phase 2's step pose, and the object-pose weights 0.
/// Term 4c is smoothed (smoothed_contact_distance_cost, GraspControllerOptions::distance_smoothing)
/// so that both phases are smooth least-squares problems. Residuals: 14 arm angles, 3 object
/// position, 9 object orientation, per contact 3 position, 9 orientation and 1 distance, and last
/// the table's (TableResidual; 0 unless given one and the targets avoid the table).
/// Phase 1's table term (GraspControllerOptions::table_weight): the object model, its model frame
/// in the object frame, the clearance and the weight per m^2.
struct TableResidual {
  const ObjectModel* model = nullptr;
  RigidTransform<double> X_OM;
  double clearance = 0.03;
  double weight = 0;
};

template <GraspingRobot R>
class ControlCost {
  using traits = robot_traits<R>;

 public:
  ControlCost(const R& robot, const Eigen::VectorXd& q_now, const Keyframe& target, const KeyframeTargets& targets,
              std::span<const KeyframeContact> attached, std::span<const BodyPart> controlling,
              const RigidTransform<double>& X_WO_now, const KeyframeCostWeights& w, double distance_smoothing,
              const TableResidual& table = {})
      : table_(table),
        robot_(&robot),
        q_(q_now),
        q_target_(target.q),
        X_target_(target.X_WO),
        targets_(&targets),
        attached_(attached),
        controlling_(controlling),
        X_now_(X_WO_now),
        w_(w),
        delta_(distance_smoothing),
        data_(traits::make_data(robot)) {
    std::size_t k = 0;
    for (Side s : KeyframeCost<R>::arm_sides)
      for (Eigen::Index i : traits::arm_q_indices(robot, s)) arm_[k++] = i;
  }
  [[nodiscard]] Eigen::VectorXd configuration(const Eigen::VectorXd& x) const {
    Eigen::VectorXd q = q_;
    for (std::size_t k = 0; k < arm_.size(); ++k) q[arm_[k]] = x[static_cast<Eigen::Index>(k)];
    return q;
  }
  /// The object pose the controlling parts put it at for arm angles x (X_WO_now if none).
  RigidTransform<double> object_pose(const Eigen::VectorXd& x) {
    traits::forward_kinematics(*robot_, data_, configuration(x));
    return object_pose_now();
  }
  [[nodiscard]] Eigen::Index residual_count() const {
    return static_cast<Eigen::Index>(arm_.size()) + 12 + 13 * static_cast<Eigen::Index>(targets_->contacts.size()) + 1;
  }
  /// The residuals at arm angles x (the class comment's order); r must have residual_count() rows.
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    const RigidTransform<double> X = object_pose(x);  // forward kinematics done
    Eigen::Index i = 0;
    const double s_arm = std::sqrt(w_.arm), s_p = std::sqrt(w_.object_position), s_o = std::sqrt(w_.object_orientation),
                 s_cp = std::sqrt(w_.contact_position), s_co = std::sqrt(w_.contact_orientation);
    for (std::size_t k = 0; k < arm_.size(); ++k)
      r[i++] = s_arm * (x[static_cast<Eigen::Index>(k)] - q_target_[arm_[k]]);
    r.segment<3>(i) = s_p * (X.p - X_target_.p);
    i += 3;
    const Mat3<double> dR = X.R - X_target_.R;
    r.segment<9>(i) = s_o * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dR.data());
    i += 9;
    for (const KeyframeContact& c : targets_->contacts) {
      const RigidTransform<double> X_WP = traits::body_part_pose(*robot_, data_, c.part);
      const Vec3<double> p_O = X * c.p_O, n = X.R * c.n_O, p_P = X_WP * c.p_P;
      const Vec3<double> v = p_P - p_O;
      r.segment<3>(i) = s_cp * (v - n.dot(v) * n);  // contact_position_cost's vector
      i += 3;
      const Mat3<double> dC = Mat3<double>(X_WP.R.transpose() * X.R) - c.R_PO;
      r.segment<9>(i) = s_co * Eigen::Map<const Eigen::Matrix<double, 9, 1>>(dC.data());
      i += 9;
      const double e = c.desired() - contact_normal_distance(p_O, n, p_P);
      const double h = w_.contact_distance * smoothed_contact_distance_cost(c.desired(), c.desired() - e, delta_);
      r[i++] = std::copysign(std::sqrt(std::max(h, 0.0)), e);
    }
    r[i++] = table_residual(X);
  }
  /// |residuals(x)|^2.
  double operator()(const Eigen::VectorXd& x) {
    r_.resize(residual_count());
    residuals(x, r_);
    return r_.squaredNorm();
  }

 private:
  /// sqrt(weight) times the lowest point's shortfall below the clearance, 0 above it or when off.
  [[nodiscard]] double table_residual(const RigidTransform<double>& X) const {
    if (!table_.model || !(table_.weight > 0) || !targets_->avoid_table) return 0;
    const std::vector<PosedPrimitive<double>> prims = posed_primitives(*table_.model, X * table_.X_OM);
    return std::sqrt(table_.weight) * std::max(0.0, table_.clearance - lowest_point_z<double>(prims));
  }
  RigidTransform<double> object_pose_now() {
    const auto X = object_pose_from_parts(attached_, controlling_,
                                          [&](BodyPart p) { return traits::body_part_pose(*robot_, data_, p); });
    return X ? *X : X_now_;
  }

  TableResidual table_;
  const R* robot_;
  Eigen::VectorXd q_, q_target_;
  RigidTransform<double> X_target_;
  const KeyframeTargets* targets_;
  std::span<const KeyframeContact> attached_;
  std::span<const BodyPart> controlling_;
  RigidTransform<double> X_now_;
  KeyframeCostWeights w_;
  double delta_;
  robot_data_t<R> data_;
  Eigen::VectorXd r_;
  std::array<Eigen::Index, 2 * arm_joint_count> arm_{};
};

/// Minimises a control cost with `o`: through its residuals when `o` is a LeastSquaresOptimizer,
/// else as a scalar cost.
template <class O, class C>
MinimizationResult minimize_control_cost(O& o, C& cost, const BoxBounds& b, const Eigen::VectorXd& x0) {
  if constexpr (LeastSquaresOptimizer<O, C>)
    return o.minimize_residuals(cost, b, x0);
  else
    return o.minimize(cost, b, x0);
}

/// The pose a bounded step from X toward X_goal.
inline RigidTransform<double> step_toward(const RigidTransform<double>& X, const RigidTransform<double>& X_goal,
                                          double max_translation, double max_rotation) {
  RigidTransform<double> out;
  const Vec3<double> d = X_goal.p - X.p;
  out.p = d.norm() > max_translation ? Vec3<double>(X.p + d * (max_translation / d.norm())) : X_goal.p;
  const Eigen::AngleAxisd aa(Mat3<double>(X_goal.R * X.R.transpose()));
  const double a = std::min(aa.angle(), max_rotation);
  out.R = Eigen::AngleAxisd(a, aa.axis()).toRotationMatrix() * X.R;
  return out;
}

}  // namespace detail

/// The grasp controller (file comment), for one robot and one object.
/// @tparam R a GraspingRobot in double
/// @tparam O a LeastSquaresOptimizer or an Optimizer (concepts/optimizer.hpp) for both phases:
///           LevenbergMarquardt with a small evaluation budget, or NloptMinimizer
template <GraspingRobot R, class O>
class GraspController {
  using traits = robot_traits<R>;

 public:
  GraspController(const R& robot, const PlacedObject& object, O optimizer, GraspControllerOptions options = {})
      : robot_(&robot),
        object_(&object),
        optimizer_(std::move(optimizer)),
        options_(options),
        data_(traits::make_data(robot)),
        X_OM_(object.X_WO().inverse() * object.X_WM) {
    std::size_t k = 0;
    for (Side s : KeyframeCost<R>::arm_sides)
      for (Eigen::Index i : traits::arm_q_indices(robot, s)) arm_[k++] = i;
    for (Side s : both_sides)
      for (Eigen::Index i : traits::hand_q_indices(robot, s)) hand_.push_back(i);
  }

  [[nodiscard]] const GraspControllerOptions& options() const { return options_; }
  /// Forgets phase 2's reference pose (the next step starts it at the object's pose) and phase 1's
  /// last solution: after a reset or restore of the world, or a new target. drive() does it itself.
  void restart() {
    reference_.reset();
    phase1_.reset();
  }

  /// Calls `f` with every control step once its servo targets are set (a trace, for tools and
  /// debugging); an empty function turns it off.
  void observe(std::function<void(const ControlStep&)> f) { observer_ = std::move(f); }

  /// The target's hand commands: each hand's preshape and grasp, at `force` when given, else the
  /// target's own level.
  template <World W>
  void command_hands(W& world, const Keyframe& target, std::optional<GraspForce> force = std::nullopt) const {
    for (Side s : both_sides) {
      const HandState& h = target.hands[index_of(s)];
      world.command_hand(s, HandCommand{h.preshape, h.grasping, force.value_or(h.force)});
    }
  }

  /// The world now, as a keyframe would record it (4.3): configuration, object pose, contacts
  /// (obstacles left out), each hand's knuckle contact, the touching parts.
  template <World W>
  [[nodiscard]] detail::DemoSample sample(const W& world) {
    return detail::sample_world(*robot_, data_, world, object_->model, X_OM_, std::array<HandCommand, 2>{});
  }

  /// One control step toward `target` (steps 1-6 of the file comment); does not advance time.
  template <World W>
  ControlStep step(W& world, const Keyframe& target) {
    const detail::DemoSample now = sample(world);
    ControlStep out;
    out.time = now.time;
    out.X_WO = now.X_WO;
    out.saturation = world.servo_saturation();
    out.touching = detail::parts_of(now.touching);
    std::vector<BodyPart> robot_touching;
    for (BodyPart p : out.touching)
      if (side_of(p) || p == BodyPart::torso || p == BodyPart::head) robot_touching.push_back(p);
    out.controlling = controlling_parts(robot_touching);

    // the target's contacts, the controlling parts' replaced by the current ones (their desired
    // distances kept), and the current contacts the object follows in phase 1
    KeyframeTargets targets = keyframe_targets(target);
    std::vector<KeyframeContact> attached;
    for (BodyPart p : out.controlling) {
      std::optional<double> desired;
      for (const KeyframeContact& c : targets.contacts)
        if (c.part == p) desired = desired ? std::min(*desired, c.desired()) : c.desired();
      std::erase_if(targets.contacts, [&](const KeyframeContact& c) { return c.part == p; });
      auto add = [&](KeyframeContact c) {
        attached.push_back(c);
        c.desired_distance = desired.value_or(c.distance);
        targets.contacts.push_back(c);
      };
      if (side_of(p) && p == hand_part(*side_of(p)))
        add(now.knuckle[index_of(*side_of(p))]);
      else
        for (const KeyframeContact& c : now.contacts)
          if (c.part == p) add(c);
    }

    // phase 1: where the object should go
    detail::ControlCost<R> p1(*robot_, now.q, target, targets, attached, out.controlling, now.X_WO, options_.weights,
                              options_.distance_smoothing,
                              {&object_->model, X_OM_, options_.table_clearance, options_.table_weight});
    const BoxBounds bounds = arm_bounds();
    const Eigen::VectorXd x0 = arm_vector(now.q);
    // ours: phase 1 starts from the better of the current arm angles (9.1) and its own last
    // solution, so that a budget too small to converge in one period carries on converging over
    // the next ones instead of returning a differently unconverged target every period (the
    // two-hand carton's target jumped 3 cm between periods and the scene never settled)
    Eigen::VectorXd start1 = x0;
    if (phase1_ && p1(*phase1_) < p1(x0)) start1 = *phase1_;
    const MinimizationResult r1 = detail::minimize_control_cost(optimizer_, p1, bounds, start1);
    phase1_ = r1.x;
    out.X_WO_target = p1.object_pose(r1.x);
    out.phase1_cost = r1.cost;

    // phase 2: the arms that press the contacts at their desired depths, the object a step on.
    // On the table the table holds the object: no integral action along or into it (it would
    // press the object into the table to correct a pose the table decides), steps from the
    // object's pose; except upward toward a target above, where the reference keeps integrating
    // (ours): a lift's load makes the servos sag by more than one step, and a reference restarted
    // at the object every period never lifted it (the under-arm sign, the template-1 examples)
    if (!reference_) {
      reference_ = now.X_WO;
    } else if (now.touching.test(index_of(BodyPart::table))) {
      const double z = reference_->p.z();
      reference_ = now.X_WO;
      if (out.X_WO_target.p.z() > now.X_WO.p.z() + options_.lift_threshold)
        reference_->p.z() = std::max(reference_->p.z(), z);
    }
    // integral action: the reference moves by the remaining error (target relative to the object),
    // a bounded step per period, so it stops only when the object is where phase 1 wants it
    const RigidTransform<double> error = out.X_WO_target * now.X_WO.inverse();
    RigidTransform<double> X_ref =
        detail::step_toward(*reference_, error * *reference_, options_.step_translation, options_.step_rotation);
    X_ref = detail::step_toward(now.X_WO, X_ref, options_.max_lead, options_.max_lead_rotation);
    reference_ = X_ref;
    // ours: on the table no step goes down into it (phase 1 knows no table: with the object turned
    // in the hand its pose fits the hand's contacts best a centimetre into the table top, and the
    // arms pressed the over-shoulder club into it until it rolled)
    if (now.touching.test(index_of(BodyPart::table))) X_ref.p.z() = std::max(X_ref.p.z(), now.X_WO.p.z());
    out.X_WO_step = X_ref;
    KeyframeCostWeights w2 = options_.weights;
    w2.object_position = w2.object_orientation = 0;
    detail::ControlCost<R> p2(*robot_, now.q, target, targets, {}, {}, out.X_WO_step, w2, options_.distance_smoothing);
    const MinimizationResult r2 = detail::minimize_control_cost(optimizer_, p2, bounds, x0);
    out.phase2_cost = r2.cost;
    out.q_servo = p2.configuration(r2.x);
    out.evaluations = r1.evaluations + r2.evaluations;
    world.set_joint_targets(out.q_servo);
    if (observer_) observer_(out);
    return out;
  }

  /// Drives the world toward `target` until the scene settles or `timeout` seconds of simulated
  /// time pass: commands the hands, then control steps every period.
  template <World W>
  DriveResult drive(W& world, const Keyframe& target, double timeout, std::optional<GraspForce> force = std::nullopt) {
    command_hands(world, target, force);
    restart();
    SettleDetector settle(options_.settle);
    DriveResult out;
    const double t0 = world.time();
    std::optional<double> last_held;  // when a robot part last touched the object
    while (true) {
      out.last = step(world, target);
      ++out.steps;
      out.evaluations += out.last.evaluations;
      if (std::ranges::any_of(out.last.touching, [](BodyPart p) { return role_of(p) != BodyPartRole::environment; }))
        last_held = out.last.time;
      else if (last_held && out.last.time - *last_held >= options_.drop_time) {
        out.dropped = true;
        break;
      }
      world.step_to(world.time() + options_.period);
      const Eigen::VectorXd sat = world.servo_saturation();
      for (Eigen::Index i : arm_indices_()) out.max_saturation = std::max(out.max_saturation, sat[i]);
      const Eigen::VectorXd q = world.q();
      const bool settled = settle.update(arm_vector(q), world.object_pose(), hand_vector(q));
      std::tie(out.unsettled_index, out.unsettled_ratio) = settle.worst();
      if (settled) {
        out.settled = true;
        break;
      }
      if (world.time() - t0 >= timeout) break;
    }
    out.time = world.time() - t0;
    return out;
  }

 private:
  [[nodiscard]] const std::array<Eigen::Index, 2 * arm_joint_count>& arm_indices_() const { return arm_; }
  [[nodiscard]] const std::vector<Eigen::Index>& hand_indices_() const { return hand_; }
  [[nodiscard]] Eigen::VectorXd arm_vector(const Eigen::VectorXd& q) const {
    Eigen::VectorXd x(2 * static_cast<Eigen::Index>(arm_joint_count));
    for (std::size_t k = 0; k < arm_.size(); ++k) x[static_cast<Eigen::Index>(k)] = q[arm_[k]];
    return x;
  }
  [[nodiscard]] Eigen::VectorXd hand_vector(const Eigen::VectorXd& q) const {
    Eigen::VectorXd x(static_cast<Eigen::Index>(hand_.size()));
    for (std::size_t k = 0; k < hand_.size(); ++k) x[static_cast<Eigen::Index>(k)] = q[hand_[k]];
    return x;
  }
  [[nodiscard]] BoxBounds arm_bounds() const {
    BoxBounds b{Eigen::VectorXd(2 * static_cast<Eigen::Index>(arm_joint_count)),
                Eigen::VectorXd(2 * static_cast<Eigen::Index>(arm_joint_count))};
    for (std::size_t k = 0; k < arm_.size(); ++k) {
      b.lower[static_cast<Eigen::Index>(k)] = traits::lower_limits(*robot_)[arm_[k]];
      b.upper[static_cast<Eigen::Index>(k)] = traits::upper_limits(*robot_)[arm_[k]];
    }
    return b;
  }

  const R* robot_;
  const PlacedObject* object_;
  O optimizer_;
  GraspControllerOptions options_;
  robot_data_t<R> data_;
  RigidTransform<double> X_OM_;
  std::optional<RigidTransform<double>> reference_;      ///< phase 2's object pose of the last step
  std::optional<Eigen::VectorXd> phase1_;                ///< phase 1's arm angles of the last step
  std::function<void(const ControlStep&)> observer_;     ///< observe()
  std::array<Eigen::Index, 2 * arm_joint_count> arm_{};  ///< q indices of the arm angles, right arm first
  std::vector<Eigen::Index> hand_;                       ///< q indices of the hand angles, left hand first
};

}  // namespace wbgrasp
