// Quality (6.4) and coefficient learning (6.6): the quality function's values, the rank-order
// objective against its O(n^2) definition, and annealing recovering a known ordering.
#include <doctest/doctest.h>

#include <random>

#include "wbgrasp/adaptation/quality.hpp"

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
