// wbgrasp: reduction of keyframe candidates (thesis 4.2.1): the contact events of a demonstration
// are pared down to the ones that carry its gist, and the rest are grouped into keyframes.
//
// Three rules, applied in this order:
//  1. Bump: a gain of a contact followed by the loss of the same contact within `bump_window`,
//     with no other event between them, is an accidental bump: both events are dropped.
//  2. Momentary loss: a loss of a contact followed by its regain within `loss_window`, with no
//     other event between them, is an accidental momentary loss: both events are dropped.
//     Rules 1 and 2 are applied together until neither applies any more, so dropping a pair can
//     make two outer events adjacent and drop them too (a bump inside a momentary loss, say).
//  3. Merge: the surviving events are grouped in time order; an event joins the current group
//     when it comes at most `merge_window` after the group's first event, else it starts a new
//     group. Each group is one keyframe carrying the contact information of all its events (both
//     hands touching a box at about the same time; the grasp and the lift that follows it).
//
// Why bumps and losses first: a bump beside a real event would otherwise be merged into it and
// then could not be recognised; with the rules in this order, a demonstration with a deliberate
// bump or momentary loss reduces to the same keyframes as the one without (tested). Why the
// group's span, not the gap between neighbours, bounds a merge: a chain of close events (a hand
// gaining contact finger by finger over a second) must not swallow a whole demonstration.
//
// The thesis gives the rules, not the thresholds. The defaults are what the grasp controller of
// 3.3.2 needs on the shipped humanoid: its fingers close in 0.3 to 0.7 s, so a grasp and the lift
// just after it fall within a second, while the distinct contacts of a whole-body grasp (torso,
// upper arm, lower arm: Figure 4.2) come more than a second apart.
//
// Template parameters: any event type E modelling ContactEventLike (a time, gained or lost, and a
// part key that compares with ==). A visitor sees each decision through named hooks; the null
// visitor ignores them. Complexity: O(n^2) in the worst case for n events (each drop rescans
// from the pair's left neighbour), O(n) when nothing is dropped.
#pragma once

#include <concepts>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace wbgrasp {

/// An event reduction can read: when (s), whether the contact was gained or lost, and which
/// contact (its part key; equal keys are the same contact).
template <class E>
concept ContactEventLike = requires(const E& e) {
  { e.time } -> std::convertible_to<double>;
  { e.gained } -> std::convertible_to<bool>;
  { e.part == e.part } -> std::convertible_to<bool>;
};

/// The thresholds of the three rules, s.
struct ReductionOptions {
  double bump_window = 0.5;   ///< a gain and loss of the same contact closer than this: a bump
  double loss_window = 0.5;   ///< a loss and regain of the same contact closer than this: a momentary loss
  double merge_window = 1.0;  ///< events at most this long after a group's first event join the group
};

/// One keyframe's worth of events after reduction: indices into the input, in time order.
struct EventGroup {
  std::vector<std::size_t> events;
  double first_time = 0;  ///< s, the time of the group's first event
  double last_time = 0;   ///< s, the time of its last event (the keyframe's instant)
};

/// The reduction's hooks, all optional. `index_*` are indices into the input events.
struct NullReductionVisitor {
  void bump(std::size_t /*gain*/, std::size_t /*loss*/) {}
  void momentary_loss(std::size_t /*loss*/, std::size_t /*regain*/) {}
  void group(const EventGroup& /*g*/) {}
};

namespace detail {

template <class V>
void call_bump(V& v, std::size_t a, std::size_t b) {
  if constexpr (requires { v.bump(a, b); }) v.bump(a, b);
}
template <class V>
void call_momentary_loss(V& v, std::size_t a, std::size_t b) {
  if constexpr (requires { v.momentary_loss(a, b); }) v.momentary_loss(a, b);
}
template <class V>
void call_group(V& v, const EventGroup& g) {
  if constexpr (requires { v.group(g); }) v.group(g);
}

}  // namespace detail

/// The events surviving rules 1 and 2 (indices into `events`, in order). `events` must be sorted
/// by time (ties keep their order).
template <ContactEventLike E, class Visitor = NullReductionVisitor>
[[nodiscard]] std::vector<std::size_t> drop_accidental_events(std::span<const E> events,
                                                              const ReductionOptions& options, Visitor&& visitor = {}) {
  std::vector<std::size_t> alive(events.size());
  for (std::size_t i = 0; i < alive.size(); ++i) alive[i] = i;
  std::size_t k = 0;  // compare alive[k] with alive[k + 1]
  while (k + 1 < alive.size()) {
    const E& a = events[alive[k]];
    const E& b = events[alive[k + 1]];
    const double dt = static_cast<double>(b.time) - static_cast<double>(a.time);
    const bool same = static_cast<bool>(a.part == b.part);
    const bool bump = same && a.gained && !b.gained && dt < options.bump_window;
    const bool loss = same && !a.gained && b.gained && dt < options.loss_window;
    if (bump || loss) {
      if (bump)
        detail::call_bump(visitor, alive[k], alive[k + 1]);
      else
        detail::call_momentary_loss(visitor, alive[k], alive[k + 1]);
      alive.erase(alive.begin() + static_cast<std::ptrdiff_t>(k), alive.begin() + static_cast<std::ptrdiff_t>(k + 2));
      if (k > 0) --k;  // the left neighbour now meets a new right neighbour
      continue;
    }
    ++k;
  }
  return alive;
}

/// Reduces time-sorted contact events (4.2.1) to keyframe groups: drops bumps and momentary
/// losses, then merges what is left (see the file comment). Events must be sorted by time.
template <ContactEventLike E, class Visitor = NullReductionVisitor>
[[nodiscard]] std::vector<EventGroup> reduce_keyframes(std::span<const E> events, const ReductionOptions& options = {},
                                                       Visitor&& visitor = {}) {
  const std::vector<std::size_t> alive = drop_accidental_events(events, options, visitor);
  std::vector<EventGroup> groups;
  for (std::size_t i : alive) {
    const double t = static_cast<double>(events[i].time);
    if (groups.empty() || t - groups.back().first_time > options.merge_window) {
      if (!groups.empty()) detail::call_group(visitor, groups.back());
      groups.push_back(EventGroup{{}, t, t});
    }
    groups.back().events.push_back(i);
    groups.back().last_time = t;
  }
  if (!groups.empty()) detail::call_group(visitor, groups.back());
  return groups;
}

/// The same, for any contiguous range of events (a std::vector, an array).
template <class Range, class Visitor = NullReductionVisitor>
requires ContactEventLike<typename Range::value_type>
[[nodiscard]] std::vector<EventGroup> reduce_keyframes(const Range& events, const ReductionOptions& options = {},
                                                       Visitor&& visitor = {}) {
  return reduce_keyframes(std::span<const typename Range::value_type>(events), options, std::forward<Visitor>(visitor));
}

}  // namespace wbgrasp
