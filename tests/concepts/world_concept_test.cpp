// The World concept: an archetype, a kinematic toy world, and what must not pass.
#include <doctest/doctest.h>

#include <vector>

#include "archetypes.hpp"
#include "wbgrasp/concepts/world.hpp"

using namespace wbgrasp;
using archetype::Contact;
using archetype::ToyWorld;

namespace {

struct NoContacts {  // everything but contacts()
  void reset(const Eigen::VectorXd&, const RigidTransform<double>&) {}
  void set_gravity(bool) {}
  void set_table(bool) {}
  void set_joint_targets(const Eigen::VectorXd&) {}
  void command_hand(Side, const HandCommand&) {}
  void step_to(double) {}
  double time() const { return 0; }
  Eigen::VectorXd q() const { return {}; }
  RigidTransform<double> object_pose() const { return {}; }
};
struct BadContact {
  int part;  // not a BodyPart
};
struct WrongContacts : NoContacts {
  std::vector<BadContact> contacts() const { return {}; }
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

TEST_CASE("World: code written against the concept runs on a toy world") {
  ToyWorld w(0);
  w.reset(Eigen::VectorXd::Zero(3), RigidTransform<double>::translation(Vec3<double>(0, 0.3, 0.05)));
  CHECK(w.contacts().size() == 1);
  CHECK(drop(w, 0.1) == doctest::Approx(0.5 * 9.81 * 0.01));
  CHECK(w.contacts().empty());
}
