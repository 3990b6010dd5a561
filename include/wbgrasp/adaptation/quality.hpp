// wbgrasp: the ten penalties of a candidate alignment, its quality, and learning the coefficients
// from labelled candidates (thesis 6.4, 6.6).
//
// Quality is 2 (1 - logsig(w . p)) with logsig(x) = 1 / (1 + e^-x): the penalties p and the
// coefficients w are >= 0, so quality lies in (0, 1], 1 only for a perfect match (6.4). Large
// weighted sums squash to near 0; differences among small ones are exaggerated, which is what the
// rank-order objective of 6.6 wants.
//
// Learning (6.6): every candidate of every labelled object carries a label, 0 unacceptable,
// 1 acceptable, 2 optimal. The objective sums, over the candidates of each object, a penalty for
// every out-of-order pair (a lower label with a higher quality than a higher label) in proportion
// to the quality difference, with a heavier constant when an unacceptable candidate outranks an
// optimal one; plus a penalty when an object's best quality is below a floor (0.1), which keeps the
// coefficients from all going to zero. Simulated annealing (optimization/simulated_annealing.hpp's
// anneal) minimises it over w >= 0.
// The objective is evaluated in O(n log n) per object (per-label sorted qualities with prefix
// sums), not over all O(n^2) pairs. Two choices of ours: a margin (a pair closer than 0.02 in
// quality counts as out of order), without which all-zero coefficients tie every candidate at
// quality 1 and score a perfect 0; and the constants (the thesis gives none): 10 for unacceptable
// over optimal, 1 for the other two kinds of pair, 100 per unit of best quality below 0.1.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numeric>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/detail/splitmix.hpp"
#include "wbgrasp/optimization/simulated_annealing.hpp"

namespace wbgrasp {

/// The ten penalty parameters of 6.4, in the thesis's order.
enum class Penalty : std::uint8_t {
  unscaled_template,     ///< 1) mismatched volume ratio, unscaled template
  unscaled_object,       ///< 2) mismatched volume ratio, unscaled new object
  scaled_template,       ///< 3) mismatched volume ratio, scaled template
  scaled_object,         ///< 4) mismatched volume ratio, scaled new object
  part_scaled_template,  ///< 5) mismatched volume ratio, part-scaled template
  part_scaled_object,    ///< 6) mismatched volume ratio, part-scaled new object
  contact_distance,      ///< 7) sum of distances between original and mapped contacts, lined-up frames, m
  awkwardness,           ///< 8) awkwardness of the initial grasp arm position, m
  collision,             ///< 9) collisions in the initial grasp arm position, m (weighted depths)
  left_out_contacts,     ///< 10) number of contacts on primitives in no functional group
};
inline constexpr std::size_t penalty_count = 10;

[[nodiscard]] constexpr std::string_view name_of(Penalty p) {
  constexpr std::array<std::string_view, penalty_count> names{
      "unscaled_template",  "unscaled_object",  "scaled_template", "scaled_object", "part_scaled_template",
      "part_scaled_object", "contact_distance", "awkwardness",     "collision",     "left_out_contacts"};
  return names[static_cast<std::size_t>(p)];
}
[[nodiscard]] constexpr std::optional<Penalty> penalty_from_name(std::string_view n) {
  for (std::size_t i = 0; i < penalty_count; ++i)
    if (name_of(static_cast<Penalty>(i)) == n) return static_cast<Penalty>(i);
  return std::nullopt;
}

/// The ten penalties of one candidate, each >= 0.
template <Scalar S>
struct PenaltiesTpl {
  std::array<S, penalty_count> values{};
  [[nodiscard]] S& operator[](Penalty p) { return values[static_cast<std::size_t>(p)]; }
  [[nodiscard]] S operator[](Penalty p) const { return values[static_cast<std::size_t>(p)]; }
};
using Penalties = PenaltiesTpl<double>;

/// The coefficients w of the weighted penalty sum, each >= 0.
template <Scalar S>
struct QualityCoefficientsTpl {
  std::array<S, penalty_count> w{};
  [[nodiscard]] S& operator[](Penalty p) { return w[static_cast<std::size_t>(p)]; }
  [[nodiscard]] S operator[](Penalty p) const { return w[static_cast<std::size_t>(p)]; }
};
using QualityCoefficients = QualityCoefficientsTpl<double>;

/// w . p
template <Scalar S>
[[nodiscard]] S weighted_penalty(const PenaltiesTpl<S>& p, const QualityCoefficientsTpl<S>& c) {
  S s{};
  for (std::size_t i = 0; i < penalty_count; ++i) s += c.w[i] * p.values[i];
  return s;
}

/// 2 (1 - logsig(x)) for x >= 0: 1 at 0, toward 0 as x grows. Written as 2 e^-x / (1 + e^-x),
/// which keeps its precision for large x.
template <Scalar S>
[[nodiscard]] S quality_of_sum(S x) {
  const S e = std::exp(-std::max(x, S(0)));
  return S(2) * e / (S(1) + e);
}

/// The quality of a candidate (6.4).
template <Scalar S>
[[nodiscard]] S quality(const PenaltiesTpl<S>& p, const QualityCoefficientsTpl<S>& c) {
  return quality_of_sum(weighted_penalty(p, c));
}

// ---- learning (6.6) ----------------------------------------------------------------------------

/// The hand labels of 6.6.
enum class CandidateLabel : std::uint8_t { unacceptable = 0, acceptable = 1, optimal = 2 };

/// The candidates of one labelled object: their penalties and labels, index for index.
template <Scalar S>
struct LabelledObjectTpl {
  std::vector<PenaltiesTpl<S>> penalties;
  std::vector<CandidateLabel> labels;
};
using LabelledObject = LabelledObjectTpl<double>;

/// The constants of the rank-order objective (6.6; the thesis gives no values).
template <Scalar S>
struct RankObjectiveTpl {
  S unacceptable_over_optimal = S(10);  ///< per unit of quality difference
  S unacceptable_over_acceptable = S(1);
  S acceptable_over_optimal = S(1);
  S best_quality_floor = S(0.1);  ///< an object's best quality below this is penalised
  S below_floor = S(100);         ///< per unit below the floor
  S margin = S(0.02);             ///< a pair closer than this counts as out of order (see rank_penalty)
};
using RankObjective = RankObjectiveTpl<double>;

/// The rank-order objective of one object's qualities q (index for index with labels): for every
/// pair of a lower label i and a higher label j with q_i > q_j - margin, K(l_i, l_j) (q_i - q_j +
/// margin); plus the floor penalty. The margin is ours: with the thesis's plain differences, all
/// coefficients zero give every candidate quality 1, no pair out of order and a zero objective, so
/// ties must cost something. Complexity O(n log n).
template <Scalar S>
[[nodiscard]] S rank_penalty(std::span<const S> q, std::span<const CandidateLabel> labels,
                             const RankObjectiveTpl<S>& k = {}) {
  const std::size_t n = q.size();
  if (n == 0) return S(0);
  // K[lower][higher]: the constant for a lower label ranked above (or within the margin of) a higher one
  const S K[3][3] = {{S(0), k.unacceptable_over_acceptable, k.unacceptable_over_optimal},
                     {S(0), S(0), k.acceptable_over_optimal},
                     {S(0), S(0), S(0)}};
  // per label: qualities in descending order and their prefix sums
  std::array<std::vector<S>, 3> by_label;
  for (std::size_t i = 0; i < n; ++i) by_label[static_cast<std::size_t>(labels[i])].push_back(q[i]);
  std::array<std::vector<S>, 3> prefix;
  for (std::size_t l = 0; l < 3; ++l) {
    std::sort(by_label[l].begin(), by_label[l].end(), std::greater<S>());
    prefix[l].assign(by_label[l].size() + 1, S(0));
    for (std::size_t i = 0; i < by_label[l].size(); ++i) prefix[l][i + 1] = prefix[l][i] + by_label[l][i];
  }
  S total{};
  for (std::size_t j = 0; j < n; ++j) {
    const auto lj = static_cast<std::size_t>(labels[j]);
    const S threshold = q[j] - k.margin;
    for (std::size_t li = 0; li < lj; ++li) {
      const auto& v = by_label[li];
      // count of v (descending) with v > threshold
      const std::size_t cnt =
          static_cast<std::size_t>(std::upper_bound(v.begin(), v.end(), threshold, std::greater<S>()) - v.begin());
      total += K[li][lj] * (prefix[li][cnt] - S(cnt) * threshold);
    }
  }
  const S best = *std::max_element(q.begin(), q.end());
  if (best < k.best_quality_floor) total += k.below_floor * (k.best_quality_floor - best);
  return total;
}

/// The objective summed over every labelled object, for coefficients c.
template <Scalar S>
[[nodiscard]] S rank_objective(std::span<const LabelledObjectTpl<S>> objects, const QualityCoefficientsTpl<S>& c,
                               const RankObjectiveTpl<S>& k = {}) {
  S total{};
  std::vector<S> q;
  for (const auto& o : objects) {
    q.resize(o.penalties.size());
    for (std::size_t i = 0; i < q.size(); ++i) q[i] = quality(o.penalties[i], c);
    total += rank_penalty<S>(q, o.labels, k);
  }
  return total;
}

/// How many objects have a best-quality candidate labelled at least `at_least` (ties in the best
/// quality count against: every tied best must qualify).
template <Scalar S>
[[nodiscard]] std::size_t objects_with_best_at_least(std::span<const LabelledObjectTpl<S>> objects,
                                                     const QualityCoefficientsTpl<S>& c, CandidateLabel at_least) {
  std::size_t n = 0;
  for (const auto& o : objects) {
    if (o.penalties.empty()) continue;
    S best = -S(1);
    for (const auto& p : o.penalties) best = std::max(best, quality(p, c));
    bool ok = true;
    for (std::size_t i = 0; i < o.penalties.size(); ++i)
      if (quality(o.penalties[i], c) == best && o.labels[i] < at_least) ok = false;
    n += ok;
  }
  return n;
}

/// Settings of the annealing (6.6). Moves perturb one coefficient at a time multiplicatively
/// (log-normal steps, so coefficients of very different scales move in proportion), with a small
/// chance of setting it to zero (the thesis found one penalty useless).
template <Scalar S>
struct AnnealingOptionsTpl {
  int iterations = 20000;
  S initial_temperature = S(1);  ///< relative to the starting objective (scaled by it)
  S final_temperature = S(1e-4);
  S step = S(0.5);  ///< standard deviation of a log step
  S zero_probability = S(0.02);
  S revive_value = S(0.1);  ///< a zero coefficient a move revives starts here
  /// Upper bound of a coefficient: the walk is multiplicative, and a penalty that only ever helps
  /// (one that few objects incur) would otherwise drift without bound (to 2e7 in one run); at 100
  /// any penalty of 0.05 or more already saturates the logistic.
  S max_value = S(100);
  std::uint64_t seed = 1;
  RankObjectiveTpl<S> objective{};
};
using AnnealingOptions = AnnealingOptionsTpl<double>;

/// What annealing found: the best coefficients seen, their objective, and the run's counts.
template <Scalar S>
struct AnnealingResultTpl {
  QualityCoefficientsTpl<S> coefficients;
  S objective{};
  S initial_objective{};
  int accepted = 0;
  int iterations = 0;
};
using AnnealingResult = AnnealingResultTpl<double>;

/// Simulated annealing of the coefficients on the rank-order objective, from `start`: the generic
/// `anneal` (optimization/simulated_annealing.hpp, its schedule with a temperature scale floor of
/// 1e-6) with the multiplicative move of AnnealingOptions. Deterministic for a seed.
/// Complexity O(iterations x candidates x log candidates).
template <Scalar S>
[[nodiscard]] AnnealingResultTpl<S> learn_coefficients(std::span<const LabelledObjectTpl<S>> objects,
                                                       const QualityCoefficientsTpl<S>& start,
                                                       const AnnealingOptionsTpl<S>& opt = {}) {
  using Coefficients = QualityCoefficientsTpl<S>;
  const auto cost = [&](const Coefficients& c) { return rank_objective(objects, c, opt.objective); };
  // one coefficient at a time: set to zero, revived, or scaled by a log-normal factor
  const auto move = [&](const Coefficients& cur, detail::SplitMix& rng) {
    Coefficients next = cur;
    const std::size_t i = rng.next() % penalty_count;
    if (rng.uniform() < opt.zero_probability)
      next.w[i] = S(0);
    else if (next.w[i] <= S(0))
      next.w[i] = opt.revive_value;
    else
      next.w[i] = std::min(opt.max_value, next.w[i] * std::exp(opt.step * S(rng.normal())));
    return next;
  };
  AnnealScheduleTpl<S> schedule;
  schedule.iterations = opt.iterations;
  schedule.initial_temperature = opt.initial_temperature;
  schedule.final_temperature = opt.final_temperature;
  schedule.scale_floor = S(1e-6);
  detail::SplitMix rng{opt.seed};
  const AnnealOutcome<Coefficients, S> a = anneal(start, cost, move, schedule, rng);
  AnnealingResultTpl<S> r;
  r.coefficients = a.best;
  r.objective = a.best_cost;
  r.initial_objective = a.initial_cost;
  r.accepted = a.accepted;
  r.iterations = a.iterations;
  return r;
}

/// The learning judged out of sample (leave-one-out): for each object, coefficients learned on all
/// the others and the label of that object's best candidate under them.
template <Scalar S>
struct LeaveOneOutTpl {
  std::vector<CandidateLabel> best;  ///< per object: the worst label among its tied best candidates
  std::size_t acceptable = 0;        ///< objects whose best is acceptable or optimal
  std::size_t optimal = 0;           ///< objects whose best is optimal
};
using LeaveOneOut = LeaveOneOutTpl<double>;

/// Leave-one-out learning: objects.size() runs of learn_coefficients, each on the other objects
/// from `start` with `opt`, the left-out object ranked by the result.
/// Complexity: objects.size() times learn_coefficients on objects.size() - 1 objects.
template <Scalar S>
[[nodiscard]] LeaveOneOutTpl<S> leave_one_out(std::span<const LabelledObjectTpl<S>> objects,
                                              const QualityCoefficientsTpl<S>& start,
                                              const AnnealingOptionsTpl<S>& opt = {}) {
  LeaveOneOutTpl<S> out;
  std::vector<LabelledObjectTpl<S>> rest;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    rest.clear();
    for (std::size_t j = 0; j < objects.size(); ++j)
      if (j != k) rest.push_back(objects[j]);
    const AnnealingResultTpl<S> r = learn_coefficients(std::span<const LabelledObjectTpl<S>>(rest), start, opt);
    const std::span<const LabelledObjectTpl<S>> one(&objects[k], 1);
    const CandidateLabel label = objects_with_best_at_least(one, r.coefficients, CandidateLabel::optimal) == 1
                                     ? CandidateLabel::optimal
                                 : objects_with_best_at_least(one, r.coefficients, CandidateLabel::acceptable) == 1
                                     ? CandidateLabel::acceptable
                                     : CandidateLabel::unacceptable;
    out.best.push_back(label);
    out.acceptable += label >= CandidateLabel::acceptable;
    out.optimal += label == CandidateLabel::optimal;
  }
  return out;
}

}  // namespace wbgrasp
