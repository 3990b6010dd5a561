// Compile-fail pair: record_demonstration takes any World; a simulator type without contacts()
// is none, and the call is refused naming the unmet concept.
// expect: required expression .*cw\.contacts\(\).* is invalid
#include "wbgrasp/demonstration/record_demonstration.hpp"

namespace user {
struct Contact {
  wbgrasp::BodyPart part = wbgrasp::BodyPart::table;
  wbgrasp::Vec3<double> p_O, p_P, n_W;
  double depth = 0, force = 0;
};
struct Sim {
  struct Snapshot {};
  void reset(const Eigen::VectorXd&, const wbgrasp::RigidTransform<double>&) {}
  void set_gravity(bool) {}
  void set_table(bool) {}
  void set_joint_targets(const Eigen::VectorXd&) {}
  void command_hand(wbgrasp::Side, const wbgrasp::HandCommand&) {}
  void step_to(double) {}
  double time() const { return 0; }
  Eigen::VectorXd q() const { return {}; }
  wbgrasp::RigidTransform<double> object_pose() const { return {}; }
  wbgrasp::Vec3<double> object_velocity() const { return wbgrasp::Vec3<double>::Zero(); }
  wbgrasp::Vec3<double> object_angular_velocity() const { return wbgrasp::Vec3<double>::Zero(); }
  Eigen::VectorXd servo_saturation() const { return {}; }
  Snapshot snapshot() const { return {}; }
  void restore(const Snapshot&) {}
#ifndef WBGRASP_FAILTEST_KO
  std::vector<Contact> contacts() const { return {}; }
#endif
};
}  // namespace user

wbgrasp::Recording use(const wbgrasp::RobotModel& robot, user::Sim& sim, const wbgrasp::PlacedObject& object,
                       const wbgrasp::DemonstrationStream& stream) {
  return wbgrasp::record_demonstration(robot, sim, object, stream);
}
