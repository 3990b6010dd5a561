// C++17 translation unit (see ../bridge.hpp): the joint servo and the grasp controller of thesis 3.3.
#include "control.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace wbgrasp::simbody::bridge::detail {

double JointTarget::at(double t) const {
  if (kind == Kind::track) {
    const double tau = t - t0;
    if (tau <= 0) return base + slope0 * tau;  // before it (an integrator's interpolated past): its tangent
    if (tau < span) {                          // cubic Hermite on [t0, t0 + span]
      const double s = tau / span, s2 = s * s, s3 = s2 * s;
      return (2 * s3 - 3 * s2 + 1) * base + (s3 - 2 * s2 + s) * span * slope0 + (3 * s2 - 2 * s3) * goal +
             (s3 - s2) * span * slope1;
    }
    const double b = std::min(tau - span, span);  // braking: the slope falls linearly to 0
    return goal + slope1 * (b - b * b / (2 * span));
  }
  if (rate == 0) return base;
  const double v = base + rate * (t - t0);
  return (rate > 0 ? v >= goal : v <= goal) ? goal : v;
}

double JointTarget::slope(double t) const {
  if (kind == Kind::track) {
    const double tau = t - t0;
    if (tau <= 0) return slope0;
    if (tau < span) {
      const double s = tau / span, s2 = s * s;
      return (6 * s2 - 6 * s) * (base - goal) / span + (3 * s2 - 4 * s + 1) * slope0 + (3 * s2 - 2 * s) * slope1;
    }
    const double b = tau - span;
    return b < span ? slope1 * (1 - b / span) : 0.0;
  }
  if (rate == 0 || t < t0) return 0;
  const double v = base + rate * (t - t0);
  return (rate > 0 ? v >= goal : v <= goal) ? 0.0 : rate;
}

void JointTarget::hold(double value, double t) {
  kind = Kind::ramp;
  base = goal = value;
  t0 = t;
  rate = 0;
}

void JointTarget::ramp(double t, double to, double speed) {
  const double now = at(t);
  kind = Kind::ramp;
  base = now;
  t0 = t;
  goal = to;
  rate = to > now ? speed : to < now ? -speed : 0.0;
}

void JointTarget::track(double t, double to, double seconds) {
  const double now = at(t), now_slope = slope(t);
  kind = Kind::track;
  base = now;
  t0 = t;
  goal = to;
  span = seconds;
  slope0 = now_slope;
  slope1 = (to - now) / seconds;
}

double JointServo::target_at(double t) const {
  const double q_d = target.at(t);
  return limited ? std::clamp(q_d, q_min, q_max) : q_d;
}

double JointServo::drive_torque(double t, double q, double u) const {
  const double v_d = gains.k_p * (target_at(t) - q);
  const double demand = gains.k_v * (v_d - u);
  return smooth && effort > 0 ? effort * std::tanh(demand / effort) : std::clamp(demand, -effort, effort);
}

double JointServo::stop_torque(double q, double u) const {
  if (!limited) return 0;
  // one-sided Hunt-Crossley stop: it only ever pushes back into the range
  if (q > q_max) return -std::max(0.0, limit_stiffness * (q - q_max) * (1 + limit_dissipation * u));
  if (q < q_min) return std::max(0.0, limit_stiffness * (q_min - q) * (1 - limit_dissipation * u));
  return 0;
}

HandController::HandController(const HandSpec& spec, std::vector<int> joint_of_entry,
                               std::vector<std::vector<int>> distal_links)
    : spec_(spec), joint_of_entry_(std::move(joint_of_entry)), distal_links_(std::move(distal_links)) {
  const int n = static_cast<int>(spec_.links.size());
  if (static_cast<int>(distal_links_.size()) != n)
    throw std::invalid_argument("HandController: one list of distal links per hand link (" + std::to_string(n) + ")");
  if (spec_.open.size() != n || spec_.closed.size() != n)
    throw std::invalid_argument("HandSpec: open and closed need one angle per hand link (" + std::to_string(n) + ")");
  if (!(spec_.close_rate > 0)) throw std::invalid_argument("HandSpec: close_rate must be positive");
  finger_of_entry_.assign(n, -1);
  for (int f = 0; f < static_cast<int>(spec_.fingers.size()); ++f) {
    std::vector<int> entries;
    if (spec_.fingers[f].links.empty())
      throw std::invalid_argument("HandSpec: finger " + std::to_string(f) + " has no links");
    for (int link : spec_.fingers[f].links) {
      const auto it = std::find(spec_.links.begin(), spec_.links.end(), link);
      if (it == spec_.links.end())
        throw std::invalid_argument("HandSpec: finger " + std::to_string(f) + " link " + std::to_string(link) +
                                    " is not among the hand's links");
      const int e = static_cast<int>(it - spec_.links.begin());
      if (finger_of_entry_[e] >= 0)
        throw std::invalid_argument("HandSpec: link " + std::to_string(link) + " is in two fingers");
      finger_of_entry_[e] = f;
      entries.push_back(e);
    }
    finger_entries_.push_back(std::move(entries));
  }
  modes_.assign(n, JointMode::idle);
  goal_time_.assign(n, -1.0);
  phases_.assign(spec_.fingers.size(), FingerPhase::idle);
  finger_forces_.assign(spec_.fingers.size(), 0.0);
}

void HandController::stop() {
  grasping_ = false;
  std::fill(modes_.begin(), modes_.end(), JointMode::idle);
  std::fill(goal_time_.begin(), goal_time_.end(), -1.0);
  std::fill(phases_.begin(), phases_.end(), FingerPhase::idle);
  std::fill(finger_forces_.begin(), finger_forces_.end(), 0.0);
}

void HandController::set_shape(const Eigen::VectorXd& open, const Eigen::VectorXd& closed) {
  if (open.size() != spec_.open.size() || closed.size() != spec_.closed.size())
    throw std::invalid_argument("HandSpec: open and closed need one angle per hand link (" +
                                std::to_string(spec_.links.size()) + ")");
  spec_.open = open;
  spec_.closed = closed;
}

void HandController::set_force_level(GraspForce level) {
  force_target_ = level == GraspForce::high ? spec_.high_force : spec_.low_force;
}

void HandController::preshape(double t, std::vector<JointServo>& servos) {
  stop();
  for (std::size_t e = 0; e < spec_.links.size(); ++e) servos[joint_of_entry_[e]].target.hold(spec_.open[e], t);
}

void HandController::release(double t, std::vector<JointServo>& servos) {
  stop();
  for (std::size_t e = 0; e < spec_.links.size(); ++e)
    servos[joint_of_entry_[e]].target.ramp(t, spec_.open[e], spec_.close_rate);
}

void HandController::grasp(double t, GraspForce level, std::vector<JointServo>& servos) {
  stop();
  grasping_ = true;
  set_force_level(level);
  for (std::size_t e = 0; e < spec_.links.size(); ++e) {
    servos[joint_of_entry_[e]].target.ramp(t, spec_.closed[e], spec_.close_rate);
    modes_[e] = JointMode::curling;
  }
  std::fill(phases_.begin(), phases_.end(), FingerPhase::curling);
}

bool HandController::needs_forces() const {
  return std::find(phases_.begin(), phases_.end(), FingerPhase::pressing) != phases_.end();
}

void HandController::hold_here(int e, const HandInputs& in, std::vector<JointServo>& servos) {
  const int j = joint_of_entry_[e];  // the joint stops where it is
  servos[j].target.hold((*in.q)[j], in.t);
  modes_[e] = JointMode::held;
}

void HandController::mark_done(const HandInputs& in, const std::vector<JointServo>& servos) {
  // joints that reached the closed angles are done: the target there and the joint within
  // kDoneTolerance of it (a soft servo lags its target, and a joint still on its way may yet
  // touch), or the target there for kDoneWait (the joint is blocked short of it)
  constexpr double kDoneTolerance = 0.01, kDoneWait = 0.5;  // rad, s
  for (std::size_t e = 0; e < modes_.size(); ++e) {
    if (modes_[e] != JointMode::curling) continue;
    const int j = joint_of_entry_[e];
    const JointTarget& target = servos[j].target;
    if (target.at(in.t) != target.goal) continue;
    if (goal_time_[e] < 0) goal_time_[e] = in.t;
    if (std::abs((*in.q)[j] - servos[j].target_at(in.t)) < kDoneTolerance || in.t - goal_time_[e] >= kDoneWait)
      modes_[e] = JointMode::done;
  }
}

bool HandController::stop_joints_in_no_finger(const HandInputs& in, std::vector<JointServo>& servos) {
  // hand joints in no finger (the thumb's base joints, whose links have no spheres) stop when
  // their link or a link distal to them touches
  bool jumped = false;
  for (std::size_t e = 0; e < modes_.size(); ++e) {
    if (finger_of_entry_[e] >= 0 || modes_[e] != JointMode::curling) continue;
    const auto& distal = distal_links_[e];
    if (std::any_of(distal.begin(), distal.end(), [&](int link) { return (*in.link_touches)[link] != 0; })) {
      hold_here(static_cast<int>(e), in, servos);
      jumped = true;
    }
  }
  return jumped;
}

bool HandController::curl_finger(int f, const HandInputs& in, std::vector<JointServo>& servos) {
  const std::vector<int>& es = finger_entries_[f];
  const int n = static_cast<int>(es.size());
  auto touches = [&](int e) { return (*in.link_touches)[spec_.links[e]] != 0; };
  if (touches(es[n - 1])) {
    // the tip touched: the shape is set (every joint but the base fixed), the base presses
    for (int k = 0; k < n; ++k) hold_here(es[k], in, servos);
    modes_[es[0]] = JointMode::force;
    phases_[f] = FingerPhase::pressing;
    return true;
  }
  // a touching link stops, and so do the joints proximal to it; the rest curl on
  bool jumped = false;
  for (int k = n - 2; k >= 0; --k) {
    if (!touches(es[k])) continue;
    for (int k2 = 0; k2 <= k; ++k2)
      if (modes_[es[k2]] == JointMode::curling) {
        hold_here(es[k2], in, servos);
        jumped = true;
      }
    break;
  }
  const bool moving = std::any_of(es.begin(), es.end(), [&](int e) { return modes_[e] == JointMode::curling; });
  if (!moving) phases_[f] = FingerPhase::closed;
  return jumped;
}

void HandController::regulate_grip(int f, const HandInputs& in, std::vector<JointServo>& servos) const {
  // a proportional controller on the grip force sets the base joint's target speed; the target
  // stays continuous, so this needs no restart
  JointServo& base = servos[joint_of_entry_[finger_entries_[f][0]]];
  const double rate =
      std::clamp(spec_.force_gain * (force_target_ - finger_forces_[f]), -spec_.close_rate, spec_.close_rate);
  const double now = base.target.at(in.t_targets);
  base.target.kind = JointTarget::Kind::ramp;
  base.target.base = now;
  base.target.t0 = in.t_targets;
  base.target.rate = rate;
  base.target.goal = rate > 0 ? (base.limited ? base.q_max : now + 10) : (base.limited ? base.q_min : now - 10);
}

bool HandController::update(const HandInputs& in, std::vector<JointServo>& servos) {
  if (!grasping_) return false;
  mark_done(in, servos);
  bool jumped = stop_joints_in_no_finger(in, servos);
  for (int f = 0; f < static_cast<int>(finger_entries_.size()); ++f) {
    if (in.link_forces) {
      double force = 0;
      for (int e : finger_entries_[f]) force += (*in.link_forces)[spec_.links[e]];
      finger_forces_[f] = force;
    }
    if (phases_[f] == FingerPhase::curling && curl_finger(f, in, servos)) jumped = true;
    if (phases_[f] == FingerPhase::pressing && in.link_forces) regulate_grip(f, in, servos);
  }
  return jumped;
}

}  // namespace wbgrasp::simbody::bridge::detail
