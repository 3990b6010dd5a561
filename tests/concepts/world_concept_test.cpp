// The World concept: an archetype, a kinematic toy world, and what must not pass.
#include <doctest/doctest.h>

#include <vector>

#include "wbgrasp/concepts/world.hpp"

using namespace wbgrasp;

namespace {

struct Contact {
  BodyPart part = BodyPart::table;
  Vec3<double> p_O = Vec3<double>::Zero(), p_P = Vec3<double>::Zero(), n_W = -Vec3<double>::UnitZ();
  double depth = 0, force = 0;
};

// A kinematic toy world: the object falls when the table is gone, nothing else moves but the
// joints, which jump to their targets. Enough to exercise code written against the concept.
class ToyWorld {
 public:
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) { q_ = q, X_WO_ = X_WO, t_ = 0; }
  void set_gravity(bool on) { gravity_ = on; }
  void set_table(bool on) { table_ = on; }
  void set_joint_targets(const Eigen::VectorXd& q) { target_ = q; }
  void command_hand(Side, const HandCommand& c) { hand_ = c; }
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

 private:
  Eigen::VectorXd q_, target_;
  RigidTransform<double> X_WO_;
  double t_ = 0;
  bool gravity_ = true, table_ = true;
  HandCommand hand_;
};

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
  ToyWorld w;
  w.reset(Eigen::VectorXd::Zero(3), RigidTransform<double>::translation(Vec3<double>(0, 0.3, 0.05)));
  CHECK(w.contacts().size() == 1);
  CHECK(drop(w, 0.1) == doctest::Approx(0.5 * 9.81 * 0.01));
  CHECK(w.contacts().empty());
}
