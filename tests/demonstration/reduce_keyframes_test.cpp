// reduce_keyframes (thesis 4.2.1) on synthetic event sequences: each rule, the thresholds' edges,
// the rules' interactions, the visitor, a foreign event type, and the thesis's own sign example.
#include <doctest/doctest.h>

#include <string>
#include <vector>

#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/demonstration/reduce_keyframes.hpp"

namespace demonstration_reduce_keyframes_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

constexpr BodyPart hand = BodyPart::right_hand;
constexpr BodyPart other_hand = BodyPart::left_hand;
constexpr BodyPart table = BodyPart::table;
constexpr BodyPart torso = BodyPart::torso;

PartChange gain(BodyPart p, double t) { return {t, true, p}; }
PartChange loss(BodyPart p, double t) { return {t, false, p}; }

/// The groups as lists of the events' times, for compact comparisons.
std::vector<std::vector<double>> times(const std::vector<PartChange>& e, const std::vector<EventGroup>& groups) {
  std::vector<std::vector<double>> out;
  for (const EventGroup& g : groups) {
    out.emplace_back();
    for (std::size_t i : g.events) out.back().push_back(e[i].time);
  }
  return out;
}

struct Recorder {
  std::vector<std::pair<std::size_t, std::size_t>> bumps, losses;
  int groups = 0;
  void bump(std::size_t a, std::size_t b) { bumps.emplace_back(a, b); }
  void momentary_loss(std::size_t a, std::size_t b) { losses.emplace_back(a, b); }
  void group(const EventGroup&) { ++groups; }
};

}  // namespace

static_assert(ContactEventLike<PartChange>);
static_assert(!ContactEventLike<int>);

TEST_CASE("reduce_keyframes: no events give no keyframes") {
  CHECK(reduce_keyframes(std::vector<PartChange>{}).empty());
}

TEST_CASE("reduce_keyframes: events closer than the merge window become one keyframe") {
  // two hands touching a box at about the same time (4.2.1's example)
  const std::vector<PartChange> e{gain(hand, 1.0), gain(other_hand, 1.3)};
  const auto g = reduce_keyframes(e);
  REQUIRE(g.size() == 1);
  CHECK(g[0].events == std::vector<std::size_t>{0, 1});
  CHECK(g[0].first_time == 1.0);
  CHECK(g[0].last_time == 1.3);
}

TEST_CASE("reduce_keyframes: events farther apart than the merge window stay apart") {
  const std::vector<PartChange> e{gain(hand, 1.0), gain(torso, 2.2)};
  CHECK(times(e, reduce_keyframes(e)) == std::vector<std::vector<double>>{{1.0}, {2.2}});
}

TEST_CASE("reduce_keyframes: the merge window is measured from the group's first event") {
  // 0.6 s apart each: a chain, but the third is 1.2 s after the first
  const std::vector<PartChange> e{gain(hand, 1.0), gain(other_hand, 1.6), gain(torso, 2.2)};
  CHECK(times(e, reduce_keyframes(e)) == std::vector<std::vector<double>>{{1.0, 1.6}, {2.2}});
  // exactly at the window joins
  const std::vector<PartChange> edge{gain(hand, 1.0), gain(other_hand, 2.0)};
  CHECK(reduce_keyframes(edge).size() == 1);
}

TEST_CASE("reduce_keyframes: a gain and loss of one contact within the bump window is dropped") {
  const std::vector<PartChange> e{gain(hand, 1.0), gain(torso, 3.0), loss(torso, 3.2), loss(table, 5.0)};
  Recorder r;
  const auto g = reduce_keyframes(e, ReductionOptions{}, r);
  CHECK(times(e, g) == std::vector<std::vector<double>>{{1.0}, {5.0}});
  REQUIRE(r.bumps.size() == 1);
  CHECK(r.bumps[0] == std::pair<std::size_t, std::size_t>{1, 2});
  CHECK(r.losses.empty());
  CHECK(r.groups == 2);
}

TEST_CASE("reduce_keyframes: a bump needs nothing between the gain and the loss") {
  const std::vector<PartChange> e{gain(torso, 3.0), gain(hand, 3.1), loss(torso, 3.2)};
  const auto g = reduce_keyframes(e);
  REQUIRE(g.size() == 1);
  CHECK(g[0].events.size() == 3);
}

TEST_CASE("reduce_keyframes: a contact held longer than the bump window is not a bump") {
  const std::vector<PartChange> e{gain(torso, 3.0), loss(torso, 3.5)};  // dt == window: kept
  CHECK(reduce_keyframes(e).size() == 1);
  CHECK(reduce_keyframes(e)[0].events.size() == 2);
}

TEST_CASE("reduce_keyframes: a loss and regain of one contact within the loss window is dropped") {
  const std::vector<PartChange> e{gain(hand, 1.0), loss(table, 2.5), loss(hand, 4.0), gain(hand, 4.3)};
  Recorder r;
  const auto g = reduce_keyframes(e, ReductionOptions{}, r);
  CHECK(times(e, g) == std::vector<std::vector<double>>{{1.0}, {2.5}});
  REQUIRE(r.losses.size() == 1);
  CHECK(r.losses[0] == std::pair<std::size_t, std::size_t>{2, 3});
  CHECK(r.bumps.empty());
}

TEST_CASE("reduce_keyframes: a loss followed by the regain of a different contact is kept") {
  const std::vector<PartChange> e{loss(table, 2.0), gain(torso, 2.1)};
  CHECK(reduce_keyframes(e)[0].events.size() == 2);
}

TEST_CASE("reduce_keyframes: a gain and a loss in the wrong order are not a bump") {
  // a loss then a gain of one contact is a momentary loss only within the loss window
  ReductionOptions o;
  o.loss_window = 0.1;
  const std::vector<PartChange> e{loss(hand, 2.0), gain(hand, 2.3)};
  CHECK(reduce_keyframes(e, o)[0].events.size() == 2);
}

TEST_CASE("reduce_keyframes: dropping a pair can make its neighbours a pair") {
  // a torso bump inside a momentary loss of the hand: both pairs go
  const std::vector<PartChange> e{gain(hand, 1.0),  loss(hand, 2.0), gain(torso, 2.1),
                                  loss(torso, 2.2), gain(hand, 2.3), loss(table, 4.0)};
  Recorder r;
  const auto g = reduce_keyframes(e, ReductionOptions{}, r);
  CHECK(times(e, g) == std::vector<std::vector<double>>{{1.0}, {4.0}});
  CHECK(r.bumps.size() == 1);
  CHECK(r.losses.size() == 1);
}

TEST_CASE("reduce_keyframes: a bump beside a real event is dropped before merging") {
  // merging first would fold the bump into the grasp keyframe
  const std::vector<PartChange> e{gain(hand, 1.0), gain(other_hand, 1.2), loss(other_hand, 1.4), loss(table, 1.8)};
  const auto g = reduce_keyframes(e);
  CHECK(times(e, g) == std::vector<std::vector<double>>{{1.0, 1.8}});
}

TEST_CASE("reduce_keyframes: chattering contact reduces to its first gain") {
  // a finger touching and slipping: gain, loss, gain, loss, gain, each 50 ms apart
  const std::vector<PartChange> e{gain(hand, 1.0), loss(hand, 1.05), gain(hand, 1.1), loss(hand, 1.15),
                                  gain(hand, 1.2)};
  const auto g = reduce_keyframes(e);
  REQUIRE(g.size() == 1);
  CHECK(g[0].events.size() == 1);
}

TEST_CASE("reduce_keyframes: windows of zero switch the rules off") {
  ReductionOptions o{0, 0, 0};
  const std::vector<PartChange> e{gain(hand, 1.0), loss(hand, 1.0), gain(torso, 1.0)};
  // dt = 0 is not < 0: no bump; a zero merge window still merges simultaneous events
  const auto g = reduce_keyframes(e, o);
  REQUIRE(g.size() == 1);
  CHECK(g[0].events.size() == 3);
}

TEST_CASE("reduce_keyframes: the thesis's sign tucked under the arm (Figure 4.2)") {
  // 4.2: grasp the handle, lift (merged); torso; upper arm; lower arm and the hand lets go
  // (merged); with start and end states: six keyframes
  const std::vector<PartChange> e{gain(hand, 1.0),
                                  loss(table, 1.6),
                                  gain(torso, 3.5),
                                  gain(BodyPart::left_upper_arm, 5.0),
                                  gain(BodyPart::left_lower_arm, 6.5),
                                  loss(hand, 7.2)};
  const auto g = reduce_keyframes(e);
  CHECK(times(e, g) == std::vector<std::vector<double>>{{1.0, 1.6}, {3.5}, {5.0}, {6.5, 7.2}});
  CHECK(g.size() + 2 == 6);
}

namespace {
// A foreign event type: the part key is a string; time is a float.
struct NamedEvent {
  float time;
  bool gained;
  std::string part;
};
}  // namespace
static_assert(ContactEventLike<NamedEvent>);

TEST_CASE("reduce_keyframes: any event type with a time, a direction and a comparable part") {
  const std::vector<NamedEvent> e{
      {1.0F, true, "hand"}, {1.2F, true, "elbow"}, {1.3F, false, "elbow"}, {3.0F, false, "table"}};
  const auto g = reduce_keyframes(e);
  REQUIRE(g.size() == 2);
  CHECK(g[0].events == std::vector<std::size_t>{0});
  CHECK(g[1].events == std::vector<std::size_t>{3});
}

}  // namespace demonstration_reduce_keyframes_test
