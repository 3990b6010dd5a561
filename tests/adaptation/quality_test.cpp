// Quality (6.4) and coefficient learning (6.6): the quality function's values, the rank-order
// objective against its O(n^2) definition, and annealing recovering a known ordering.
#include <doctest/doctest.h>

#include <random>

#include "wbgrasp/adaptation/quality.hpp"

namespace adaptation_quality_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

double brute_rank_penalty(const std::vector<double>& q, const std::vector<CandidateLabel>& l, const RankObjective& k) {
  auto K = [&](int lo, int hi) {
    if (lo == 0 && hi == 2) return k.unacceptable_over_optimal;
    if (lo == 0 && hi == 1) return k.unacceptable_over_acceptable;
    if (lo == 1 && hi == 2) return k.acceptable_over_optimal;
    return 0.0;
  };
  double t = 0;
  for (std::size_t i = 0; i < q.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j)
      if (l[i] < l[j] && q[i] > q[j] - k.margin) t += K(int(l[i]), int(l[j])) * (q[i] - q[j] + k.margin);
  const double best = *std::max_element(q.begin(), q.end());
  if (best < k.best_quality_floor) t += k.below_floor * (k.best_quality_floor - best);
  return t;
}

}  // namespace

TEST_CASE("quality: 2 (1 - logsig(w.p)) is 1 for no penalty and falls toward 0") {
  Penalties p;
  QualityCoefficients c;
  c.w.fill(1);
  CHECK(quality(p, c) == doctest::Approx(1));
  p[Penalty::awkwardness] = 1;
  CHECK(quality(p, c) == doctest::Approx(2 * (1 - 1 / (1 + std::exp(-1.0)))));
  p[Penalty::collision] = 1000;
  CHECK(quality(p, c) >= 0);  // underflows to 0 for huge sums, never negative or NaN
  CHECK(quality(p, c) < 1e-100);
  CHECK(quality_of_sum(2.0) < quality_of_sum(1.0));
  CHECK(penalty_from_name("left_out_contacts") == Penalty::left_out_contacts);
  CHECK(name_of(Penalty::scaled_object) == "scaled_object");
}

TEST_CASE("quality: the rank objective equals its pairwise definition, ties included") {
  std::mt19937_64 g(7);
  RankObjective k;
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + g() % 40;
    std::vector<double> q(n);
    std::vector<CandidateLabel> l(n);
    for (std::size_t i = 0; i < n; ++i) {
      q[i] = double(g() % 20) / 25.0;  // coarse, so that ties happen
      l[i] = static_cast<CandidateLabel>(g() % 3);
    }
    CHECK(rank_penalty<double>(q, l, k) == doctest::Approx(brute_rank_penalty(q, l, k)).epsilon(1e-12));
  }
}

TEST_CASE("quality: annealing finds coefficients that put every optimal candidate first") {
  // Synthetic objects: penalty 0 is what tells good from bad, penalty 1 is noise that misleads
  // at the start (equal weights rank some bad candidates first).
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<LabelledObject> objects(12);
  for (auto& o : objects)
    for (int c = 0; c < 30; ++c) {
      Penalties p;
      const int label = c == 0 ? 2 : (c < 5 ? 1 : 0);
      p.values[0] = label == 2 ? 0.05 : label == 1 ? 0.3 + 0.2 * u(g) : 0.8 + u(g);
      p.values[1] = label == 2 ? 1.5 : 2.0 * u(g);
      o.penalties.push_back(p);
      o.labels.push_back(static_cast<CandidateLabel>(label));
    }
  QualityCoefficients start;
  start.w.fill(1);
  const std::span<const LabelledObject> all(objects);
  const std::size_t before = objects_with_best_at_least(all, start, CandidateLabel::optimal);
  AnnealingOptions opt;
  opt.iterations = 3000;
  const AnnealingResult r = learn_coefficients(all, start, opt);
  CHECK(r.objective < r.initial_objective);
  CHECK(before < objects.size());
  CHECK(objects_with_best_at_least(all, r.coefficients, CandidateLabel::optimal) == objects.size());
  // deterministic for a seed
  const AnnealingResult again = learn_coefficients(all, start, opt);
  CHECK(again.coefficients.w == r.coefficients.w);
}

namespace {

// learn_coefficients as it was written before it ran on optimization/'s anneal: its own loop.
template <Scalar S>
AnnealingResultTpl<S> reference_learn(std::span<const LabelledObjectTpl<S>> objects,
                                      const QualityCoefficientsTpl<S>& start, const AnnealingOptionsTpl<S>& opt) {
  detail::SplitMix rng{opt.seed};
  AnnealingResultTpl<S> r;
  QualityCoefficientsTpl<S> cur = start;
  S f_cur = rank_objective(objects, cur, opt.objective);
  r.initial_objective = f_cur;
  r.coefficients = cur;
  r.objective = f_cur;
  const S scale = std::max(f_cur, S(1e-6));
  for (int it = 0; it < opt.iterations; ++it) {
    const double frac = opt.iterations > 1 ? double(it) / double(opt.iterations - 1) : 1.0;
    const S T = scale * opt.initial_temperature * std::pow(opt.final_temperature / opt.initial_temperature, S(frac));
    QualityCoefficientsTpl<S> next = cur;
    const std::size_t i = rng.next() % penalty_count;
    if (rng.uniform() < opt.zero_probability)
      next.w[i] = S(0);
    else if (next.w[i] <= S(0))
      next.w[i] = opt.revive_value;
    else
      next.w[i] = std::min(opt.max_value, next.w[i] * std::exp(opt.step * S(rng.normal())));
    const S f = rank_objective(objects, next, opt.objective);
    if (f <= f_cur || rng.uniform() < std::exp(-(f - f_cur) / std::max(T, S(1e-300)))) {
      cur = next;
      f_cur = f;
      ++r.accepted;
      if (f < r.objective) r.objective = f, r.coefficients = cur;
    }
    ++r.iterations;
  }
  return r;
}

}  // namespace

TEST_CASE_TEMPLATE("learn_coefficients: bitwise the annealing loop it was written as", S, float, double) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<LabelledObjectTpl<S>> objects(6);
  for (auto& o : objects)
    for (int c = 0; c < 20; ++c) {
      PenaltiesTpl<S> p;
      for (auto& v : p.values) v = S(u(g) * 0.5);
      o.penalties.push_back(p);
      o.labels.push_back(static_cast<CandidateLabel>(g() % 3));
    }
  QualityCoefficientsTpl<S> start;
  start.w.fill(S(1));
  const std::span<const LabelledObjectTpl<S>> all(objects);
  for (const std::uint64_t seed : {1u, 2u, 99u}) {
    AnnealingOptionsTpl<S> opt;
    opt.iterations = 1500;
    opt.seed = seed;
    const AnnealingResultTpl<S> r = learn_coefficients(all, start, opt);
    const AnnealingResultTpl<S> ref = reference_learn(all, start, opt);
    CHECK(r.coefficients.w == ref.coefficients.w);
    CHECK(r.objective == ref.objective);
    CHECK(r.initial_objective == ref.initial_objective);
    CHECK(r.accepted == ref.accepted);
    CHECK(r.iterations == ref.iterations);
  }
}

}  // namespace adaptation_quality_test
