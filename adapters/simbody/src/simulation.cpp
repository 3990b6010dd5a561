#include "wbgrasp/simbody/simulation.hpp"

#include "bridge.hpp"

namespace wbgrasp::simbody {
namespace {
RigidTransform<double> to_core(const bridge::Pose& X) { return {X.R, X.p}; }
bridge::Pose to_bridge(const RigidTransform<double>& X) { return {X.R, X.p}; }

ContactKind to_core(bridge::ContactKind k) {
  switch (k) {
    case bridge::ContactKind::object_table:
      return ContactKind::object_table;
    case bridge::ContactKind::object_link:
      return ContactKind::object_link;
    case bridge::ContactKind::object_fixture:
      return ContactKind::object_fixture;
    case bridge::ContactKind::link_link:
      return ContactKind::link_link;
    case bridge::ContactKind::link_fixture:
      return ContactKind::link_fixture;
    case bridge::ContactKind::other:
      break;
  }
  return ContactKind::other;
}

PartId to_core(const bridge::PartId& p) { return {to_core(p.kind), p.id}; }
ContactEvent to_core(const bridge::ContactEvent& e) { return {e.time, e.gained, to_core(e.part)}; }

FingerPhase to_core(bridge::FingerPhase p) {
  switch (p) {
    case bridge::FingerPhase::curling:
      return FingerPhase::curling;
    case bridge::FingerPhase::pressing:
      return FingerPhase::pressing;
    case bridge::FingerPhase::closed:
      return FingerPhase::closed;
    case bridge::FingerPhase::idle:
      break;
  }
  return FingerPhase::idle;
}
}  // namespace

Simulation::Simulation(const bridge::RobotSpec& robot, const bridge::ObjectSpec& object,
                       const bridge::WorldSettings& settings)
    : world_(std::make_unique<bridge::SimulationBackend>(robot, object, settings)) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

int Simulation::num_links() const { return world_->num_links(); }
int Simulation::num_q() const { return world_->num_q(); }
bool Simulation::has_object() const { return world_->has_object(); }

void Simulation::reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) {
  world_->reset(q, to_bridge(X_WO));
}
void Simulation::set_gravity(bool on) { world_->set_gravity(on); }
void Simulation::set_table(bool on) { world_->set_table(on); }
bool Simulation::gravity() const { return world_->gravity(); }
bool Simulation::table() const { return world_->table(); }

SimulationFailure::SimulationFailure(double t, const std::string& why)
    : std::runtime_error("the simulation failed at t = " + std::to_string(t) + " s: " + why), t_(t), why_(why) {}

int Simulation::step_to(double t_end) {
  int steps = 0;
  try {
    steps = world_->step_to(t_end);
  } catch (const std::exception& e) {  // CPodes gave up, no progress, a Simbody exception
    throw SimulationFailure(world_->time(), e.what());
  }
  const bridge::Pose X_WO = world_->object_pose();
  if (!world_->q().allFinite() || !X_WO.p.allFinite() || !X_WO.R.allFinite())
    throw SimulationFailure(world_->time(), "the state is no longer finite");
  return steps;
}
double Simulation::time() const { return world_->time(); }

Eigen::VectorXd Simulation::q() const { return world_->q(); }
RigidTransform<double> Simulation::link_pose(int link) const { return to_core(world_->link_pose(link)); }
RigidTransform<double> Simulation::object_pose() const { return to_core(world_->object_pose()); }
Vec3<double> Simulation::object_velocity() const { return world_->object_velocity(); }
Vec3<double> Simulation::object_angular_velocity() const { return world_->object_angular_velocity(); }

std::vector<ContactRecord> Simulation::contacts() const {
  std::vector<ContactRecord> out;
  for (const bridge::ContactRecord& c : world_->contacts())
    out.push_back({to_core(c.kind), c.link, c.link2, c.body_part, c.fixture, c.primitive, c.sphere, c.p_O, c.p_P, c.p_W,
                   c.n_W, c.depth, c.f_W, c.force});
  return out;
}

void Simulation::set_joint_targets(const Eigen::VectorXd& q_d) { world_->set_joint_targets(q_d); }
void Simulation::set_joint_target(int joint, double q_d) { world_->set_joint_target(joint, q_d); }
void Simulation::set_joint_targets(const std::vector<int>& joints, const Eigen::VectorXd& values) {
  world_->set_joint_targets(joints, values);
}
void Simulation::move_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds) {
  world_->move_joints_to(joints, values, seconds);
}
void Simulation::track_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds) {
  world_->track_joints_to(joints, values, seconds);
}
void Simulation::move_joints_to(const Eigen::VectorXd& q_d, double seconds) { world_->move_joints_to(q_d, seconds); }
Eigen::VectorXd Simulation::joint_targets() const { return world_->joint_targets(); }
void Simulation::set_servo_gains(double k_p, double saturation_speed) {
  world_->set_servo_gains(k_p, saturation_speed);
}
void Simulation::set_servo_gains(int joint, const ServoGains& gains) {
  world_->set_servo_gains(joint, {gains.k_p, gains.k_v});
}
ServoGains Simulation::servo_gains(int joint) const {
  const bridge::ServoGains g = world_->servo_gains(joint);
  return {g.k_p, g.k_v};
}
Eigen::VectorXd Simulation::servo_torques() const { return world_->servo_torques(); }
Eigen::VectorXd Simulation::stop_torques() const { return world_->stop_torques(); }
Eigen::VectorXd Simulation::servo_saturation() const { return world_->servo_saturation(); }

Simulation::Snapshot Simulation::snapshot() const {
  Snapshot s;
  s.state_ = world_->snapshot();
  s.time_ = bridge::SimulationBackend::time_of(*s.state_);
  return s;
}

void Simulation::restore(const Snapshot& snapshot) {
  if (snapshot.empty()) throw std::invalid_argument("Simulation::restore: an empty snapshot");
  world_->restore(*snapshot.state_);
}

int Simulation::add_hand(const bridge::HandSpec& hand) { return world_->add_hand(hand); }
void Simulation::preshape(int hand) { world_->preshape(hand); }
void Simulation::grasp(int hand, GraspForce level) {
  world_->grasp(hand, level == GraspForce::high ? bridge::GraspForce::high : bridge::GraspForce::low);
}
void Simulation::release(int hand) { world_->release(hand); }
void Simulation::set_hand_shape(int hand, const Eigen::VectorXd& open, const Eigen::VectorXd& closed) {
  world_->set_hand_shape(hand, open, closed);
}
void Simulation::set_grasp_force(int hand, GraspForce level) {
  world_->set_grasp_force(hand, level == GraspForce::high ? bridge::GraspForce::high : bridge::GraspForce::low);
}
bool Simulation::grasping(int hand) const { return world_->grasping(hand); }
std::vector<FingerPhase> Simulation::finger_phases(int hand) const {
  std::vector<FingerPhase> out;
  for (bridge::FingerPhase p : world_->finger_phases(hand)) out.push_back(to_core(p));
  return out;
}
std::vector<double> Simulation::finger_forces(int hand) const { return world_->finger_forces(hand); }

std::vector<ContactEvent> Simulation::contact_events() const {
  std::vector<ContactEvent> out;
  for (const bridge::ContactEvent& e : world_->contact_events()) out.push_back(to_core(e));
  return out;
}
std::vector<ContactEvent> Simulation::drain_contact_events() {
  std::vector<ContactEvent> out;
  for (const bridge::ContactEvent& e : world_->drain_contact_events()) out.push_back(to_core(e));
  return out;
}
std::vector<PartTouch> Simulation::touching_parts() const {
  std::vector<PartTouch> out;
  for (const bridge::PartTouch& p : world_->touching_parts()) out.push_back({to_core(p.part), p.contacts, p.force});
  return out;
}

int Simulation::object_mesh_faces() const { return world_->object_mesh_faces(); }
double Simulation::object_mesh_max_edge() const { return world_->object_mesh_max_edge(); }
int Simulation::object_support_spheres() const { return world_->object_support_spheres(); }
SimulationStatistics Simulation::statistics() const { return world_->statistics(); }

}  // namespace wbgrasp::simbody
