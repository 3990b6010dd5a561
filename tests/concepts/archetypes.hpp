// Archetypes of the core's customisation points, shared by the concept tests: a kinematic toy
// world (World) and a toy two-armed robot (GraspingRobot) that offer what the concepts ask and
// nothing else (no default constructors, no RobotModel anywhere), so that an algorithm that
// compiles against them uses only the concepts.
#pragma once

#include <string>
#include <vector>

#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/world.hpp"

namespace archetype {

using wbgrasp::BodyPart;
using wbgrasp::RigidTransform;
using wbgrasp::Side;
using wbgrasp::Vec3;

struct Contact {
  BodyPart part = BodyPart::table;
  Vec3<double> p_O = Vec3<double>::Zero(), p_P = Vec3<double>::Zero(), n_W = -Vec3<double>::UnitZ();
  double depth = 0, force = 0;
};

// A kinematic toy world: the object falls when the table is gone, nothing else moves but the
// joints, which jump to their targets (so no servo ever works: saturation 0). Enough to exercise
// code written against the concept.
class ToyWorld {
 public:
  /// Everything step_to reads and writes.
  struct Snapshot {
    Eigen::VectorXd q, target;
    RigidTransform<double> X_WO;
    double t = 0;
    bool gravity = true, table = true;
    wbgrasp::HandCommand hand;
  };

  explicit ToyWorld(int) {}
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) { q_ = q, X_WO_ = X_WO, t_ = 0; }
  void set_gravity(bool on) { gravity_ = on; }
  void set_table(bool on) { table_ = on; }
  void set_joint_targets(const Eigen::VectorXd& q) { target_ = q; }
  void command_hand(Side, const wbgrasp::HandCommand& c) { hand_ = c; }
  void step_to(double t) {
    if (gravity_ && !table_) X_WO_.p.z() -= 0.5 * 9.81 * (t * t - t_ * t_);
    if (target_.size() == q_.size()) q_ = target_;
    t_ = t;
  }
  double time() const { return t_; }
  Eigen::VectorXd q() const { return q_; }
  RigidTransform<double> object_pose() const { return X_WO_; }
  std::vector<Contact> contacts() const {
    if (!table_) return {};
    return {Contact{}};
  }
  Vec3<double> object_velocity() const {
    return gravity_ && !table_ ? Vec3<double>(0, 0, -9.81 * t_) : Vec3<double>::Zero();
  }
  Vec3<double> object_angular_velocity() const { return Vec3<double>::Zero(); }
  Eigen::VectorXd servo_saturation() const { return Eigen::VectorXd::Zero(q_.size()); }
  Snapshot snapshot() const { return {q_, target_, X_WO_, t_, gravity_, table_, hand_}; }
  void restore(const Snapshot& s) {
    q_ = s.q, target_ = s.target, X_WO_ = s.X_WO, t_ = s.t;
    gravity_ = s.gravity, table_ = s.table, hand_ = s.hand;
  }

 private:
  Eigen::VectorXd q_, target_;
  RigidTransform<double> X_WO_;
  double t_ = 0;
  bool gravity_ = true, table_ = true;
  wbgrasp::HandCommand hand_;
};

// A toy robot of 48 joints laid out as the humanoid's (arms 0-6 and 7-13, hands 14-30 and 31-47):
// every body part is a frame at a fixed place moved along x by the sum of its side's arm angles;
// its inverse kinematics answers "reached" at zero angles; each hand has one collision sphere.
struct ToyRobot {
  ToyRobot() = delete;
  explicit ToyRobot(int) {}
};
struct ToyData {
  explicit ToyData(int) {}
  wbgrasp::VectorX<double> q = wbgrasp::VectorX<double>::Zero(48);
};

}  // namespace archetype

template <>
struct wbgrasp::robot_traits<archetype::ToyRobot> {
  using R = archetype::ToyRobot;
  using scalar_type = double;
  using data_type = archetype::ToyData;
  static data_type make_data(const R&) { return data_type(0); }
  static Eigen::Index configuration_size(const R&) { return 48; }
  static VectorX<double> lower_limits(const R&) { return VectorX<double>::Constant(48, -3); }
  static VectorX<double> upper_limits(const R&) { return VectorX<double>::Constant(48, 3); }
  static std::array<Eigen::Index, 7> arm_q_indices(const R&, Side s) {
    std::array<Eigen::Index, 7> a{};
    for (int k = 0; k < 7; ++k) a[k] = (s == Side::left ? 0 : 7) + k;
    return a;
  }
  static std::array<Eigen::Index, 17> hand_q_indices(const R&, Side s) {
    std::array<Eigen::Index, 17> a{};
    for (int k = 0; k < 17; ++k) a[k] = (s == Side::left ? 14 : 31) + k;
    return a;
  }
  static void forward_kinematics(const R&, data_type& d, const VectorX<double>& q) { d.q = q; }
  static RigidTransform<double> body_part_pose(const R&, const data_type& d, BodyPart p) {
    const auto side = side_of(p);
    const double shift = side ? d.q.segment<7>(*side == Side::left ? 0 : 7).sum() * 0.01 : 0.0;
    const double x = side ? (*side == Side::left ? -0.3 : 0.3) : 0.0;
    return RigidTransform<double>::translation(Vec3<double>(x + shift, 0.1 * static_cast<double>(index_of(p)), 0.2));
  }
  static Vec3<double> knuckle_point(const R& r, const data_type& d, Side s) {
    return body_part_pose(r, d, hand_part(s)).p + Vec3<double>(0, 0.05, 0);
  }
  static std::vector<PartShapeTpl<double>> collision_shapes(const R& r, const data_type& d) {
    std::vector<PartShapeTpl<double>> out;
    for (Side s : both_sides) {
      auto shapes = part_collision_shapes(r, d, hand_part(s));
      out.insert(out.end(), shapes.begin(), shapes.end());
    }
    return out;
  }
  static std::string name(const R&) { return "toy"; }
  static VectorX<double> neutral_configuration(const R&) { return VectorX<double>::Zero(48); }
  static PreshapeTpl<double> preshape(const R&, Side, Preshape) { return {}; }
  static ArmIkResultTpl<double> solve_arm_ik(const R& r, data_type& d, const VectorX<double>& q,
                                             const ArmIkRequestTpl<double>&) {
    forward_kinematics(r, d, q);
    ArmIkResultTpl<double> out;
    out.status = IkStatus::reached;
    return out;
  }
  static Vec3<double> arm_point(const R& r, const data_type& d, Side s, ArmPoint p) {
    const Vec3<double> palm = body_part_pose(r, d, hand_part(s)).p;
    return p == ArmPoint::palm    ? palm
           : p == ArmPoint::elbow ? palm + Vec3<double>(0, 0, 0.25)
                                  : Vec3<double>(0, 0, 0.6);
  }
  static RigidTransform<double> palm_frame(const R& r, const data_type& d, Side s) {
    return body_part_pose(r, d, hand_part(s));
  }
  static double arm_reach(const R&, const data_type&, Side, BodyPart, const Vec3<double>&) { return 0.7; }
  static std::vector<PartShapeTpl<double>> part_collision_shapes(const R& r, const data_type& d, BodyPart p) {
    if (p != BodyPart::left_hand && p != BodyPart::right_hand) return {};
    const Vec3<double> c = body_part_pose(r, d, p).p;
    using Kind = CollisionShapeTpl<double>::Kind;
    return {PartShapeTpl<double>{p, 0, {Kind::sphere, c, c, 0.02}}};
  }
};

static_assert(wbgrasp::GraspingRobot<archetype::ToyRobot>);
static_assert(wbgrasp::World<archetype::ToyWorld>);
