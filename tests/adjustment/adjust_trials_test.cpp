// adjust_sequence's force trials and the contact loop's knocked-away rule, in the kinematic toy
// world of the concept tests (no robot part ever touches its object) with the humanoid's model.
#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <vector>

#include "../concepts/archetypes.hpp"
#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/adjustment/adjust_keyframes.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace adjustment_adjust_trials_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

const GraspSequence& palm_side() {
  static const GraspSequence s =
      io::read_sequence(std::string(WBGRASP_SOURCE_DIR) + "/examples/data/templates/4-palm-side.sequence.json").value();
  return s;
}

/// Small budgets: the toy world decides the outcome, not the minimum.
AdjustOptions quick_options() {
  AdjustOptions o;
  o.minimization.quick.max_evaluations = 60;
  o.minimization.gradient.max_evaluations = 60;
  o.minimization.simplex.max_evaluations = 60;
  o.minimization.annealer.max_evaluations = 60;
  o.contact_iterations = 1;
  o.settle_timeout = 0.5;
  return o;
}

/// The toy world whose object has slid `shift` m along x by the first step after a reset: a hand
/// that knocked it away.
class KnockingWorld : public archetype::ToyWorld {
 public:
  explicit KnockingWorld(double shift) : ToyWorld(0), shift_(shift) {}
  RigidTransform<double> object_pose() const {
    RigidTransform<double> X = ToyWorld::object_pose();
    if (time() > 0) X.p.x() += shift_;
    return X;
  }

 private:
  double shift_;
};

}  // namespace

TEST_CASE(
    "adjust_sequence: a grasp that fails in the simulation at low force is tried again at high and then at high "
    "without the wrap; with a level given just that level") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = place_on_table(palm_side().object);
  AdjustOptions o = quick_options();
  std::vector<GraspForce> traced;
  o.trace = [&](const AdjustTraceStep& t) {
    if (traced.empty() || traced.back() != t.force) traced.push_back(t.force);
  };
  archetype::ToyWorld world(0);
  const SequenceAdjustment a = adjust_sequence(world, robot, object, palm_side(), o);
  CHECK_FALSE(a.feasible());
  CHECK(a.failure == AdjustFailure::contacts_not_made);  // nothing in the toy world touches the object
  REQUIRE(a.trials.size() == 3);                         // low and high with the wrap, then high without it
  CHECK(a.trials[0].force == GraspForce::low);
  CHECK(a.trials[1].force == GraspForce::high);
  CHECK(a.trials[2].force == GraspForce::high);
  CHECK(a.trials[0].wrapped);
  CHECK(a.trials[1].wrapped);
  CHECK_FALSE(a.trials[2].wrapped);
  for (const AdjustTrial& t : a.trials) {
    CHECK(t.failure == AdjustFailure::contacts_not_made);
    CHECK(t.failed_keyframe == 0);
    CHECK(t.detail.find("right_hand") != std::string::npos);
    CHECK(t.simulated_seconds > 0);
  }
  CHECK(traced == std::vector<GraspForce>{GraspForce::low, GraspForce::high});

  o.force = GraspForce::high;
  traced.clear();
  const SequenceAdjustment h = adjust_sequence(world, robot, object, palm_side(), o);
  REQUIRE(h.trials.size() == 2);  // that level, with the wrap and without
  CHECK(h.trials[0].force == GraspForce::high);
  CHECK(h.trials[1].force == GraspForce::high);
  CHECK_FALSE(h.trials[1].wrapped);
  CHECK(traced == std::vector<GraspForce>{GraspForce::high});

  o.unwrapped_trial = false;
  const SequenceAdjustment w = adjust_sequence(world, robot, object, palm_side(), o);
  CHECK(w.trials.size() == 1);
}

TEST_CASE(
    "adjust_sequence: a sequence whose hands never grasp runs no high trial, only low with the wrap and without") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = place_on_table(palm_side().object);
  GraspSequence flat = palm_side();
  for (Keyframe& k : flat.keyframes)
    for (HandState& h : k.hands) h.grasping = false;
  AdjustOptions o = quick_options();
  archetype::ToyWorld world(0);
  const SequenceAdjustment a = adjust_sequence(world, robot, object, flat, o);
  CHECK(a.failure == AdjustFailure::contacts_not_made);
  REQUIRE(a.trials.size() == 2);
  CHECK(a.trials[0].force == GraspForce::low);
  CHECK(a.trials[0].wrapped);
  CHECK(a.trials[1].force == GraspForce::low);
  CHECK_FALSE(a.trials[1].wrapped);
}

TEST_CASE("adjust_sequence: a failure no force changes runs one trial") {
  CHECK_FALSE(detail::force_may_help(AdjustFailure::unreachable));
  CHECK_FALSE(detail::force_may_help(AdjustFailure::unresolved_penetration));
  CHECK_FALSE(detail::force_may_help(AdjustFailure::too_heavy));
  CHECK(detail::force_may_help(AdjustFailure::slipped));
  CHECK(detail::force_may_help(AdjustFailure::on_table));
  CHECK(detail::force_may_help(AdjustFailure::contacts_not_made));
  CHECK(detail::force_may_help(AdjustFailure::controller_did_not_settle));

  // the palm-side keyframes against an object 2 m away: unreachable before any simulation
  const RobotModel& robot = test::humanoid();
  PlacedObject far = place_on_table(palm_side().object);
  far.X_WM.p.x() += 2.0;
  archetype::ToyWorld world(0);
  AdjustOptions o = quick_options();
  o.reanchor_distance = 10;  // keep the recorded contacts: the hand cannot follow them 2 m
  const SequenceAdjustment a = adjust_sequence(world, robot, far, palm_side(), o);
  CHECK(a.failure == AdjustFailure::unreachable);
  CHECK(a.trials.size() == 1);
}

TEST_CASE("adjust_keyframe: an object knocked away from the hands ends the contact loop at once") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = place_on_table(palm_side().object);
  AdjustOptions o = quick_options();
  o.contact_iterations = 3;
  o.force = GraspForce::low;

  KnockingWorld near(0.02);  // within knocked_away_distance: the loop deepens 3 times
  const SequenceAdjustment n = adjust_sequence(near, robot, object, palm_side(), o);
  CHECK(n.failure == AdjustFailure::contacts_not_made);
  CHECK(n.keyframes.front().contact_iterations == 3);

  KnockingWorld away(0.10);
  const SequenceAdjustment a = adjust_sequence(away, robot, object, palm_side(), o);
  CHECK(a.failure == AdjustFailure::contacts_not_made);
  CHECK(a.keyframes.front().contact_iterations == 0);
  CHECK(a.keyframes.front().detail.find("knocked away") != std::string::npos);
}

TEST_CASE(
    "adjust_keyframe: after a reset the hands wrap with the arms held for wrap_seconds before the first control "
    "step") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = place_on_table(palm_side().object);
  for (const double wrap : {0.0, 0.4}) {
    AdjustOptions o = quick_options();
    o.force = GraspForce::low;
    o.wrap_seconds = wrap;
    std::optional<double> first;
    o.trace = [&](const AdjustTraceStep& t) {
      if (!first) first = t.step.time;
    };
    archetype::ToyWorld world(0);
    (void)adjust_sequence(world, robot, object, palm_side(), o);
    REQUIRE(first);
    CHECK(*first == doctest::Approx(wrap).epsilon(1e-6));
  }
}

TEST_CASE("adjust_keyframe: a wrap that pushed the object past wrap_max_push is taken back and the controller drives") {
  const RobotModel& robot = test::humanoid();
  const PlacedObject object = place_on_table(palm_side().object);
  for (const double push : {0.005, 0.02}) {
    CAPTURE(push);
    AdjustOptions o = quick_options();
    o.force = GraspForce::low;
    o.wrap_seconds = 0.4;
    o.unwrapped_trial = false;  // the keyframes reported are the last trial's: the wrapped one
    std::optional<double> first;
    o.trace = [&](const AdjustTraceStep& t) {
      if (!first) first = t.step.time;
    };
    KnockingWorld world(push);  // the object slides `push` along x once the world steps
    const SequenceAdjustment a = adjust_sequence(world, robot, object, palm_side(), o);
    REQUIRE(first);
    const KeyframeAdjustment& k = a.keyframes.front();
    CHECK(k.wrap_push == doctest::Approx(push));
    const bool undone = push > o.wrap_max_push;
    CHECK(k.wrap_undone == undone);
    // undone: the world reset again, the first control step at its start; else after the wrap
    CHECK(*first == doctest::Approx(undone ? 0.0 : 0.4).epsilon(1e-6));
    // the simulated time counts the wrap either way
    CHECK(k.simulated_seconds >= 0.4);
  }
}

}  // namespace adjustment_adjust_trials_test
