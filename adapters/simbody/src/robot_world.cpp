#include "wbgrasp/simbody/robot_world.hpp"

#include <algorithm>

#include "bridge.hpp"
#include "convert.hpp"

namespace wbgrasp::simbody {

RobotWorld::RobotWorld(const RobotModel& robot, const PlacedObject& object, const WorldOptions& options,
                       const HandOptions& hands)
    : robot_(robot), world_(make_simulation(robot, object, options)) {
  for (Side s : both_sides) {
    bridge::HandSpec spec = detail::to_hand_spec(robot_, s, Preshape::flat);
    spec.close_rate = hands.close_rate;
    spec.low_force = hands.low_force;
    spec.high_force = hands.high_force;
    spec.force_gain = hands.force_gain;
    hands_[index_of(s)] = world_.add_hand(spec);
  }
  std::vector<char> in_hand(static_cast<std::size_t>(robot_.configuration_size()), 0);
  for (Side s : both_sides)
    for (Eigen::Index k : robot_.hand_q_indices(s)) in_hand[static_cast<std::size_t>(k)] = 1;
  for (Eigen::Index k = 0; k < robot_.configuration_size(); ++k)
    if (!in_hand[static_cast<std::size_t>(k)]) non_hand_joints_.push_back(static_cast<int>(k));
  reset(robot_.neutral_configuration(), object.X_WO());
}

void RobotWorld::reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) {
  world_.reset(q, X_WO);
  for (Side s : both_sides) {
    commands_[index_of(s)] = HandCommand{};
    const auto& shape = robot_.preshape(s, Preshape::flat);
    world_.set_hand_shape(hands_[index_of(s)], shape.open, shape.closed);
  }
}

void RobotWorld::set_joint_targets(const Eigen::VectorXd& q_d) { move_joints_to(q_d, 0); }

Eigen::VectorXd RobotWorld::non_hand_values(const Eigen::VectorXd& q_d, const char* what) const {
  if (q_d.size() != robot_.configuration_size())
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(q_d.size()) + " targets for " +
                                std::to_string(robot_.configuration_size()) + " joints");
  Eigen::VectorXd values(static_cast<Eigen::Index>(non_hand_joints_.size()));
  for (std::size_t k = 0; k < non_hand_joints_.size(); ++k)
    values[static_cast<Eigen::Index>(k)] = q_d[non_hand_joints_[k]];
  return values;
}

void RobotWorld::move_joints_to(const Eigen::VectorXd& q_d, double seconds) {
  world_.move_joints_to(non_hand_joints_, non_hand_values(q_d, "RobotWorld::move_joints_to"), seconds);
}

void RobotWorld::track_joints_to(const Eigen::VectorXd& q_d, double seconds) {
  world_.track_joints_to(non_hand_joints_, non_hand_values(q_d, "RobotWorld::track_joints_to"), seconds);
}

void RobotWorld::command_hand(Side side, const HandCommand& command) {
  const int h = hands_[index_of(side)];
  HandCommand& now = commands_[index_of(side)];
  const bool new_shape = command.preshape != now.preshape;
  if (new_shape) {
    const auto& shape = robot_.preshape(side, command.preshape);
    world_.set_hand_shape(h, shape.open, shape.closed);
  }
  if (command.grasp) {
    if (!world_.grasping(h) || new_shape)
      world_.grasp(h, command.force);
    else if (command.force != now.force)
      world_.set_grasp_force(h, command.force);
  } else {
    world_.release(h);  // opens toward the preshape's open angles at the close rate
  }
  now = command;
}

std::vector<PartContact> RobotWorld::contacts() const {
  std::vector<PartContact> out;
  for (const ContactRecord& c : world_.contacts()) {
    if (c.kind != ContactKind::object_table && c.kind != ContactKind::object_link) continue;
    PartContact p;
    p.primitive = c.primitive;
    p.p_O = c.p_O;
    p.p_W = c.p_W;
    p.n_W = c.n_W;
    p.depth = c.depth;
    p.f_W = c.f_W;
    p.force = c.force;
    if (c.kind == ContactKind::object_table) {
      p.part = BodyPart::table;
      p.p_P = c.p_P;
    } else {
      p.part = static_cast<BodyPart>(c.body_part);
      p.link = c.link;
      // from the touching link's frame to the body part's frame
      const RigidTransform<double> X_WL = world_.link_pose(c.link);
      p.p_P = part_pose(p.part).inverse() * (X_WL * c.p_P);
    }
    out.push_back(p);
  }
  return out;
}

std::vector<FingerPhase> RobotWorld::finger_phases(Side side) const {
  return world_.finger_phases(hands_[index_of(side)]);
}

std::vector<double> RobotWorld::finger_forces(Side side) const { return world_.finger_forces(hands_[index_of(side)]); }

RigidTransform<double> RobotWorld::part_pose(BodyPart part) const {
  const std::optional<int> link = robot_.part_link(part);
  return link ? world_.link_pose(*link) : RigidTransform<double>{};
}

namespace {
/// The body part (or table) of a part the object touches; nullopt for fixtures.
std::optional<BodyPart> body_part_of(const PartId& p) {
  if (p.kind == ContactKind::object_table) return BodyPart::table;
  if (p.kind == ContactKind::object_link && p.id >= 0) return static_cast<BodyPart>(p.id);
  return std::nullopt;
}
}  // namespace

std::vector<PartEvent> RobotWorld::contact_events() const {
  std::vector<PartEvent> out;
  for (const ContactEvent& e : world_.contact_events())
    if (const auto part = body_part_of(e.part)) out.push_back({e.time, e.gained, *part});
  return out;
}

std::vector<BodyPart> RobotWorld::touching_parts() const {
  std::vector<BodyPart> out;
  for (const PartTouch& t : world_.touching_parts())
    if (const auto part = body_part_of(t.part)) out.push_back(*part);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace wbgrasp::simbody
