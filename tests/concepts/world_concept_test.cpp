// The World concept: an archetype, a kinematic toy world, and what must not pass.
#include <doctest/doctest.h>

#include <vector>

#include "archetypes.hpp"
#include "wbgrasp/concepts/world.hpp"

namespace concepts_world_concept_test {  // each test file's own: unity batches

using namespace wbgrasp;
using archetype::Contact;
using archetype::ToyWorld;

namespace {

struct NoContacts {  // everything but contacts()
  struct Snapshot {};
  void reset(const Eigen::VectorXd&, const RigidTransform<double>&) {}
  void set_gravity(bool) {}
  void set_table(bool) {}
  void set_joint_targets(const Eigen::VectorXd&) {}
  void command_hand(Side, const HandCommand&) {}
  void step_to(double) {}
  double time() const { return 0; }
  Eigen::VectorXd q() const { return {}; }
  RigidTransform<double> object_pose() const { return {}; }
  Vec3<double> object_velocity() const { return Vec3<double>::Zero(); }
  Vec3<double> object_angular_velocity() const { return Vec3<double>::Zero(); }
  Eigen::VectorXd servo_saturation() const { return {}; }
  Snapshot snapshot() const { return {}; }
  void restore(const Snapshot&) {}
};
struct BadContact {
  int part;  // not a BodyPart
};
struct WrongContacts : NoContacts {
  std::vector<BadContact> contacts() const { return {}; }
};

// A world with every member but those a flag leaves out (the other members as NoContacts').
struct NotCopyable {
  NotCopyable() = default;
  NotCopyable(const NotCopyable&) = delete;
};
template <bool kSnapshot, bool kRestore, bool kSaturation, bool kVelocity, class Snap = NoContacts::Snapshot>
struct Partial {
  using Snapshot = Snap;
  void reset(const Eigen::VectorXd&, const RigidTransform<double>&) {}
  void set_gravity(bool) {}
  void set_table(bool) {}
  void set_joint_targets(const Eigen::VectorXd&) {}
  void command_hand(Side, const HandCommand&) {}
  void step_to(double) {}
  double time() const { return 0; }
  Eigen::VectorXd q() const { return {}; }
  RigidTransform<double> object_pose() const { return {}; }
  std::vector<Contact> contacts() const { return {}; }
  Vec3<double> object_velocity() const requires kVelocity { return Vec3<double>::Zero(); }
  Vec3<double> object_angular_velocity() const requires kVelocity { return Vec3<double>::Zero(); }
  Eigen::VectorXd servo_saturation() const requires kSaturation { return {}; }
  Snap snapshot() const requires kSnapshot { return {}; }
  void restore(const Snap&) requires kRestore {}
};
struct ByReference : Partial<false, true, true, true> {  // snapshot() by reference: not a value
  const Snapshot& snapshot() const { return s_; }
  Snapshot s_;
};

// Code written against the concept: drop the object with the table gone.
template <World W>
double drop(W& world, double seconds) {
  world.set_table(false);
  const double z0 = world.object_pose().p.z();
  world.step_to(world.time() + seconds);
  return z0 - world.object_pose().p.z();
}

}  // namespace

static_assert(World<ToyWorld>);
static_assert(WorldContact<Contact>);
static_assert(!World<NoContacts>);
static_assert(!World<WrongContacts>);
static_assert(!World<int>);
static_assert(World<Partial<true, true, true, true>>);
static_assert(!World<Partial<false, true, true, true>>);  // no snapshot()
static_assert(!World<Partial<true, false, true, true>>);  // no restore()
static_assert(!World<Partial<true, true, false, true>>);  // no servo_saturation()
static_assert(!World<Partial<true, true, true, false>>);  // no object velocities
static_assert(!World<Partial<true, true, true, true, NotCopyable>>);
static_assert(!World<ByReference>);

TEST_CASE("World: a retry from a snapshot starts where the snapshot was taken") {
  ToyWorld w(0);
  w.reset(Eigen::VectorXd::Zero(3), RigidTransform<double>::translation(Vec3<double>(0, 0.3, 0.05)));
  w.step_to(0.2);
  w.command_hand(Side::right, {Preshape::c_shape, true, GraspForce::low});
  const ToyWorld::Snapshot s = w.snapshot();
  // the first trial: the table goes, the object drops
  CHECK(drop(w, 0.1) > 0);
  CHECK(w.object_velocity().z() < 0);
  // the retry: back to the snapshot, where the table and the object were
  w.restore(s);
  CHECK(w.time() == 0.2);
  CHECK(w.contacts().size() == 1);
  CHECK(w.object_pose().p.z() == 0.05);
  CHECK(w.object_velocity().isZero());
  CHECK(w.servo_saturation().size() == 3);
}

TEST_CASE("World: code written against the concept runs on a toy world") {
  ToyWorld w(0);
  w.reset(Eigen::VectorXd::Zero(3), RigidTransform<double>::translation(Vec3<double>(0, 0.3, 0.05)));
  CHECK(w.contacts().size() == 1);
  CHECK(drop(w, 0.1) == doctest::Approx(0.5 * 9.81 * 0.01));
  CHECK(w.contacts().empty());
}

}  // namespace concepts_world_concept_test
