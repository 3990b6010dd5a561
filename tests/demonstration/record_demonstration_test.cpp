// record_demonstration on a scripted kinematic world: contact events come from a script, so the
// keyframes the recorder must produce are known exactly. (The Simbody recordings of the seven
// templates are tested in tests/tool/demo_templates_test.cpp.)
#include <doctest/doctest.h>

#include <algorithm>
#include <vector>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"

namespace demonstration_record_demonstration_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

struct ScriptContact {
  BodyPart part = BodyPart::table;
  Vec3<double> p_O = Vec3<double>::Zero(), p_P = Vec3<double>::Zero(), n_W = -Vec3<double>::UnitZ();
  double depth = 1e-4, force = 1;
};

/// Who touches the object when: [on, off) intervals. The joints jump to their targets; the object
/// rises at 0.1 m/s for 0.5 s once `lift_from` is passed.
struct Touch {
  BodyPart part;
  double on, off;
};

class ScriptedWorld {
 public:
  struct Snapshot {
    Eigen::VectorXd q;
    RigidTransform<double> X0;
    double t = 0;
  };
  explicit ScriptedWorld(std::vector<Touch> script, double lift_from = 1e9)
      : script_(std::move(script)), lift_from_(lift_from) {}
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) {
    q_ = q, X0_ = X_WO, t_ = 0;
    ++resets;
    targets = {q};
  }
  void set_gravity(bool) {}
  void set_table(bool) {}
  void set_joint_targets(const Eigen::VectorXd& q) {
    q_ = q;
    targets.push_back(q);
  }
  void command_hand(Side s, const HandCommand& c) { commands.emplace_back(s, c); }
  void step_to(double t) { t_ = t; }
  double time() const { return t_; }
  Eigen::VectorXd q() const { return q_; }
  RigidTransform<double> object_pose() const {
    RigidTransform<double> X = X0_;
    X.p.z() += std::clamp(t_ - lift_from_, 0.0, 0.5) * 0.1;
    return X;
  }
  std::vector<ScriptContact> contacts() const {
    std::vector<ScriptContact> out;
    for (const Touch& s : script_)
      if (t_ >= s.on - 1e-9 && t_ < s.off - 1e-9) out.push_back({s.part});
    return out;
  }
  Vec3<double> object_velocity() const {
    return Vec3<double>(0, 0, t_ > lift_from_ && t_ < lift_from_ + 0.5 ? 0.1 : 0.0);
  }
  Vec3<double> object_angular_velocity() const { return Vec3<double>::Zero(); }
  Eigen::VectorXd servo_saturation() const { return Eigen::VectorXd::Zero(q_.size()); }
  Snapshot snapshot() const { return {q_, X0_, t_}; }
  void restore(const Snapshot& s) { q_ = s.q, X0_ = s.X0, t_ = s.t; }
  std::vector<std::pair<Side, HandCommand>> commands;
  std::vector<Eigen::VectorXd> targets;  ///< the reset configuration, then every tick's joint targets
  int resets = 0;

 private:
  std::vector<Touch> script_;
  double lift_from_;
  Eigen::VectorXd q_;
  RigidTransform<double> X0_;
  double t_ = 0;
};
static_assert(World<ScriptedWorld>);

PlacedObject jar() {
  ObjectModel m;
  m.name = "jar";
  m.primitives = {Cylinder{0.03, 0.04}};
  m.placement.position_xy = {0.12, 0.30};
  return place_on_table(m);
}

/// The right palm over the jar, grasping at 1 s.
DemonstrationStream grasp_stream(double end) {
  DemonstrationStream s;
  s.name = "scripted";
  s.template_id = 3;
  StreamSample a, b;
  a.time = 0;
  a.arm[index_of(Side::right)].palm = Vec3<double>(0.14, 0.30, 0.20);
  a.arm[index_of(Side::right)].preshape = Preshape::c_shape;
  b.time = 1.0;
  b.arm[index_of(Side::right)].palm = Vec3<double>(0.14, 0.30, 0.10);
  b.arm[index_of(Side::right)].grasp = true;
  s.samples = {a, b};
  s.end_time = end;
  return s;
}

std::vector<BodyPart> touching(const Keyframe& k) { return k.touching; }

}  // namespace

TEST_CASE("record_demonstration: start, the merged grasp and lift, and the end") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = jar();
  // the hand touches at 1.0 s; the table lets go at 1.5 s (lift); held to the end at 3 s
  ScriptedWorld world({{BodyPart::table, 0, 1.5}, {BodyPart::right_hand, 1.0, 100}}, 1.5);
  const Recording r = record_demonstration(robot, world, object, grasp_stream(3.0));
  CHECK(world.resets == 1);
  const auto& k = r.sequence.keyframes;
  REQUIRE(k.size() == 3);
  CHECK(k[0].kind == KeyframeKind::start);
  CHECK(k[0].time == 0);
  CHECK(touching(k[0]) == std::vector<BodyPart>{BodyPart::table});
  // the group's last event is the table loss: its state is the last tick that had the table
  CHECK(k[1].kind == KeyframeKind::contact);
  CHECK(k[1].time == doctest::Approx(1.49));
  CHECK(touching(k[1]) == std::vector<BodyPart>{BodyPart::right_hand, BodyPart::table});
  REQUIRE(k[1].events.size() == 2);
  CHECK(k[1].events[0] == PartChange{1.0, true, BodyPart::right_hand});
  CHECK(k[1].events[1].part == BodyPart::table);
  CHECK_FALSE(k[1].events[1].gained);
  CHECK(k[1].events[1].time == doctest::Approx(1.5));
  CHECK(k[2].kind == KeyframeKind::end);
  CHECK(k[2].time == doctest::Approx(3.0));
  CHECK(r.report.held);
  CHECK(r.report.end_lift == doctest::Approx(0.05));
  CHECK(r.report.end_speed == 0);
  CHECK(r.report.candidates.size() == 2);
  CHECK(r.sequence.template_id == 3);
  CHECK(r.sequence.robot == robot.name());
}

TEST_CASE("record_demonstration: the hands are recorded by their knuckle contact") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = jar();
  ScriptedWorld world({{BodyPart::table, 0, 1.5}, {BodyPart::right_hand, 1.0, 100}}, 1.5);
  const Recording r = record_demonstration(robot, world, object, grasp_stream(3.0));
  const Keyframe& grasp = r.sequence.keyframes[1];
  const HandState& right = grasp.hands[index_of(Side::right)];
  CHECK(right.grasping);
  CHECK(right.preshape == Preshape::c_shape);
  REQUIRE(right.contact);
  CHECK(right.contact->part == BodyPart::right_hand);
  // hands are not listed among the other contacts, the table is
  CHECK(std::ranges::none_of(grasp.contacts, [](const KeyframeContact& c) { return c.part == BodyPart::right_hand; }));
  CHECK(std::ranges::any_of(grasp.contacts, [](const KeyframeContact& c) { return c.part == BodyPart::table; }));
  // the knuckle contact is the object point nearest the knuckle: check it against the
  // configuration of the keyframe (the arm is still, so the average equals each sample)
  RobotData data(robot);
  forward_kinematics(robot, data, grasp.q);
  const Vec3<double> knuckle_W = knuckle_point(robot, data, Side::right);
  const Vec3<double> p_W = grasp.X_WO * right.contact->p_O;
  const RigidTransform<double> X_WP = body_part_pose(robot, data, BodyPart::right_hand);
  CHECK((X_WP * right.contact->p_P - knuckle_W).norm() < 1e-9);
  CHECK((p_W - knuckle_W).norm() == doctest::Approx(right.contact->distance).epsilon(1e-6));
  CHECK(std::abs(signed_distance(std::get<Cylinder>(object.model.primitives[0]), (object.X_WM.inverse() * p_W))) <
        1e-9);
  // the left hand neither grasps nor touches: no contact
  CHECK_FALSE(grasp.hands[index_of(Side::left)].contact);
}

TEST_CASE("record_demonstration: the replay drives the arm to the palm target") {
  const RobotModel& robot = test::humanoid();
  ScriptedWorld world({{BodyPart::table, 0, 100}});
  const Recording r = record_demonstration(robot, world, jar(), grasp_stream(2.0));
  RobotData data(robot);
  forward_kinematics(robot, data, world.q());
  CHECK((palm_point(robot, data, Side::right) - Vec3<double>(0.14, 0.30, 0.10)).norm() < 1e-3);
  CHECK(r.report.worst_palm_error < 1e-3);
  // the hand commands: both sides at the start, the right again when it grasps
  REQUIRE(world.commands.size() == 3);
  CHECK(world.commands[2].first == Side::right);
  CHECK(world.commands[2].second.grasp);
}

TEST_CASE("record_demonstration: a bump and a momentary loss leave the same keyframes") {
  const RobotModel& robot = test::humanoid();
  const std::vector<Touch> plain{{BodyPart::table, 0, 1.5}, {BodyPart::right_hand, 1.0, 100}};
  std::vector<Touch> noisy = plain;
  noisy.push_back({BodyPart::left_hand, 2.0, 2.2});   // a bump
  noisy[1] = {BodyPart::right_hand, 1.0, 2.6};        // a momentary loss ...
  noisy.push_back({BodyPart::right_hand, 2.8, 100});  // ... of 0.2 s
  ScriptedWorld w1(plain, 1.5), w2(noisy, 1.5);
  const Recording a = record_demonstration(robot, w1, jar(), grasp_stream(3.5));
  const Recording b = record_demonstration(robot, w2, jar(), grasp_stream(3.5));
  REQUIRE(a.sequence.keyframes.size() == b.sequence.keyframes.size());
  for (std::size_t i = 0; i < a.sequence.keyframes.size(); ++i) {
    CHECK(a.sequence.keyframes[i].time == b.sequence.keyframes[i].time);
    CHECK(a.sequence.keyframes[i].events == b.sequence.keyframes[i].events);
  }
  CHECK(b.report.bumps.size() == 1);
  CHECK(b.report.momentary_losses.size() == 1);
  CHECK(b.report.candidates.size() == a.report.candidates.size() + 4);
}

TEST_CASE("record_demonstration: obstacle parts are neither events nor contacts") {
  const RobotModel& robot = test::humanoid();
  ScriptedWorld world({{BodyPart::table, 0, 100}, {BodyPart::head, 1.0, 2.0}});
  const Recording r = record_demonstration(robot, world, jar(), grasp_stream(3.0));
  CHECK(r.report.candidates.empty());
  CHECK(r.sequence.keyframes.size() == 2);
  for (const Keyframe& k : r.sequence.keyframes) CHECK_FALSE(k.touches(BodyPart::head));
}

TEST_CASE("record_demonstration: an object still on the table at the end is not held") {
  const RobotModel& robot = test::humanoid();
  ScriptedWorld on_table({{BodyPart::table, 0, 100}, {BodyPart::right_hand, 1.0, 100}});
  const Recording r = record_demonstration(robot, on_table, jar(), grasp_stream(2.0));
  CHECK_FALSE(r.report.held);
  CHECK(r.report.why_not_held.find("table") != std::string::npos);
  ScriptedWorld dropped({{BodyPart::table, 0, 1.5}, {BodyPart::right_hand, 1.0, 1.8}}, 1.5);
  const Recording d = record_demonstration(robot, dropped, jar(), grasp_stream(3.0));
  CHECK_FALSE(d.report.held);
  CHECK(d.report.why_not_held.find("no body part") != std::string::npos);
}

TEST_CASE("record_demonstration: a table contact reported only after the first step is part of the start") {
  // a world that reports the resting contact from its first step on, as Simbody does when no
  // contact point of the object lies exactly at its lowest point
  const RobotModel& robot = test::humanoid();
  ScriptedWorld late({{BodyPart::table, 0.01, 1.5}, {BodyPart::right_hand, 1.0, 100}}, 1.5);
  const Recording r = record_demonstration(robot, late, jar(), grasp_stream(3.0));
  REQUIRE(r.sequence.keyframes.size() == 3);
  CHECK(r.sequence.keyframes[0].time == doctest::Approx(0.01));
  CHECK(r.sequence.keyframes[0].on_table());
  CHECK(r.report.candidates.size() == 2);  // no table gain
  // later than the window it is an event like any other
  RecordOptions o;
  o.start_window = 0.005;
  ScriptedWorld late2({{BodyPart::table, 0.01, 1.5}, {BodyPart::right_hand, 1.0, 100}}, 1.5);
  const Recording r2 = record_demonstration(robot, late2, jar(), grasp_stream(3.0), o);
  CHECK(r2.report.candidates.size() == 3);
  CHECK(r2.sequence.keyframes[0].time == 0);
}

TEST_CASE("limit_joint_step: a step beyond the limit is scaled to it on its largest joint, direction kept") {
  ArmVectorTpl<double> previous, solution;
  previous << 0.1, -0.2, 0.3, 0.0, 0.5, -0.6, 0.7;
  ArmVectorTpl<double> step;
  step << 0.2, -0.8, 0.1, 0.0, 0.4, 0.05, -0.3;  // the largest joint change 0.8 rad
  solution = previous + step;
  const ArmVectorTpl<double> limited = limit_joint_step(previous, solution, 0.05);
  const ArmVectorTpl<double> taken = limited - previous;
  CHECK(taken.cwiseAbs().maxCoeff() == doctest::Approx(0.05).epsilon(1e-12));
  CHECK(taken[1] == doctest::Approx(-0.05).epsilon(1e-12));
  CHECK((taken - step * (0.05 / 0.8)).cwiseAbs().maxCoeff() < 1e-15);  // the same direction
  // within the limit, or no limit: the solution itself
  const ArmVectorTpl<double> small = previous + step * (0.04 / 0.8);
  CHECK(limit_joint_step(previous, small, 0.05) == small);
  CHECK(limit_joint_step(previous, solution, 0) == solution);
  CHECK(limit_joint_step(previous, previous, 0.05) == previous);
}

namespace {

/// The right palm held, then its target jumping 0.3 m within one 10 ms tick, then held there.
DemonstrationStream jump_stream() {
  DemonstrationStream s = grasp_stream(1.5);
  StreamSample hold, jump;
  hold.time = 0.5;
  hold.arm[index_of(Side::right)].palm = Vec3<double>(0.14, 0.30, 0.20);
  jump.time = 0.51;
  jump.arm[index_of(Side::right)].palm = Vec3<double>(0.14, 0.30, 0.50);
  s.samples = {s.samples[0], hold, jump};
  return s;
}

double largest_tick_change(const std::vector<Eigen::VectorXd>& targets) {
  double m = 0;
  for (std::size_t k = 1; k < targets.size(); ++k) m = std::max(m, (targets[k] - targets[k - 1]).cwiseAbs().maxCoeff());
  return m;
}

}  // namespace

TEST_CASE("record_demonstration: a jumping palm target moves the joint targets by at most the limit per tick") {
  const RobotModel& robot = test::humanoid();
  const RecordOptions limited;
  REQUIRE(limited.max_joint_step == 0.05);
  ScriptedWorld world({{BodyPart::table, 0, 100}});
  const Recording r = record_demonstration(robot, world, jar(), jump_stream(), limited);
  REQUIRE(world.targets.size() == 151);  // the reset and 150 ticks
  CHECK(largest_tick_change(world.targets) <= limited.max_joint_step + 1e-12);
  CHECK(r.report.limited_steps > 0);
  // the arm still gets there: the palm at its new target at the end
  RobotData data(robot);
  forward_kinematics(robot, data, world.q());
  CHECK((palm_point(robot, data, Side::right) - Vec3<double>(0.14, 0.30, 0.50)).norm() < 1e-3);

  // without the limit the same replay jumps (so the check above can fail)
  RecordOptions unlimited;
  unlimited.max_joint_step = 0;
  ScriptedWorld free_world({{BodyPart::table, 0, 100}});
  const Recording f = record_demonstration(robot, free_world, jar(), jump_stream(), unlimited);
  CHECK(largest_tick_change(free_world.targets) > 4 * limited.max_joint_step);
  CHECK(f.report.limited_steps == 0);
}

TEST_CASE("record_demonstration: the joint step limit leaves an ordinary replay unchanged") {
  const RobotModel& robot = test::humanoid();
  RecordOptions unlimited;
  unlimited.max_joint_step = 0;
  ScriptedWorld a({{BodyPart::table, 0, 100}}), b({{BodyPart::table, 0, 100}});
  const Recording ra = record_demonstration(robot, a, jar(), grasp_stream(2.0));
  (void)record_demonstration(robot, b, jar(), grasp_stream(2.0), unlimited);
  CHECK(ra.report.limited_steps == 0);
  REQUIRE(a.targets.size() == b.targets.size());
  for (std::size_t k = 0; k < a.targets.size(); ++k) CHECK(a.targets[k] == b.targets[k]);
}

}  // namespace demonstration_record_demonstration_test
