// Nearest feature vectors: the k-d tree against the brute-force oracle, and the ranking of labels.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "wbgrasp/selection/nearest_features.hpp"

namespace selection_nearest_features_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

/// Seeded vectors shaped like scaled features: a few clusters, a 0/1 flag, and some exact copies
/// and grid values so that many distances tie.
template <class S>
std::vector<FeatureVectorTpl<S>> random_vectors(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::uniform_int_distribution<int> cluster(0, 6), grid(-3, 3);
  std::vector<FeatureVectorTpl<S>> centres(7);
  for (auto& c : centres)
    for (int i = 0; i < 8; ++i) c[i] = S(2 * g(rng));
  std::vector<FeatureVectorTpl<S>> v;
  for (std::size_t j = 0; j < n; ++j) {
    FeatureVectorTpl<S> f;
    if (j % 10 == 9 && !v.empty()) {
      f = v[j / 2];  // an exact copy of an earlier vector
    } else if (j % 10 == 8) {
      for (int i = 0; i < 8; ++i) f[i] = S(grid(rng));  // on an integer grid: ties galore
    } else {
      const auto& c = centres[static_cast<std::size_t>(cluster(rng))];
      for (int i = 0; i < 7; ++i) f[i] = c[i] + S(0.5 * g(rng));
      f[7] = S(j % 3 == 0 ? 1 : 0);
    }
    v.push_back(f);
  }
  return v;
}

}  // namespace

TEST_CASE_TEMPLATE("FeatureKdTree: the same k nearest as brute force, ties and all", S, float, double) {
  const auto vectors = random_vectors<S>(3000, 17);
  const FeatureKdTreeTpl<S, std::vector<FeatureVectorTpl<S>>> tree(vectors);
  const BruteForceSearchTpl<S, std::vector<FeatureVectorTpl<S>>> brute(vectors);
  static_assert(NearestFeatureSearch<decltype(tree), S>);
  static_assert(NearestFeatureSearch<decltype(brute), S>);
  CHECK(tree.size() == 3000);
  const auto queries = random_vectors<S>(200, 99);
  std::mt19937_64 rng(3);
  int compared = 0;
  for (std::size_t q = 0; q < queries.size(); ++q) {
    // some queries are database vectors themselves (distance 0, exact duplicates)
    const FeatureVectorTpl<S> query = q % 4 == 0 ? vectors[rng() % vectors.size()] : queries[q];
    for (std::size_t k : {std::size_t{1}, std::size_t{10}, std::size_t{57}, std::size_t{3000}, std::size_t{5000}}) {
      if (k >= 3000 && q % 20 != 0) continue;  // the whole range now and then
      const auto a = tree.nearest(query, k);
      const auto b = brute.nearest(query, k);
      CAPTURE(q);
      CAPTURE(k);
      REQUIRE(a.size() == std::min<std::size_t>(k, 3000));
      CHECK(a == b);  // same indices, same order, bit-equal distances
      ++compared;
    }
  }
  CHECK(compared > 600);
}

TEST_CASE("FeatureKdTree: works on other ranges, empty ranges and bad queries") {
  std::vector<std::array<double, 8>> v{{0, 0, 0, 0, 0, 0, 0, 0}, {1, 0, 0, 0, 0, 0, 0, 0}, {0, 2, 0, 0, 0, 0, 0, 1}};
  FeatureKdTreeTpl<double, std::vector<std::array<double, 8>>> tree(v, 1);  // leaf size 1: a real tree
  FeatureVector q = FeatureVector::Zero();
  q[0] = 0.9;
  const auto nb = tree.nearest(q, 2);
  REQUIRE(nb.size() == 2);
  CHECK(nb[0].index == 1);
  CHECK(nb[0].squared_distance == doctest::Approx(0.01));
  CHECK(nb[1].index == 0);
  CHECK(tree.nearest(q, 0).empty());
  q[3] = std::numeric_limits<double>::quiet_NaN();
  CHECK(tree.nearest(q, 2).empty());
  const std::vector<FeatureVector> none;
  const FeatureKdTreeTpl<double, std::vector<FeatureVector>> empty(none);
  CHECK(empty.nearest(FeatureVector::Zero(), 3).empty());
  CHECK(nearest_brute_force<double>(none, FeatureVector::Zero(), 3).empty());
  // brute force orders a NaN distance last instead of breaking the sort
  std::vector<FeatureVector> with_nan(3, FeatureVector::Zero());
  with_nan[0][2] = std::numeric_limits<double>::quiet_NaN();
  with_nan[2][2] = 1;
  const auto b = nearest_brute_force<double>(with_nan, FeatureVector::Zero(), 3);
  REQUIRE(b.size() == 3);
  CHECK(b[0].index == 1);
  CHECK(b[1].index == 2);
  CHECK(b[2].index == 0);
  // a moved tree still answers (its index refers to nothing that moved)
  const FeatureKdTreeTpl<double, std::vector<std::array<double, 8>>> moved = std::move(tree);
  CHECK(moved.nearest(FeatureVector::Zero(), 1).front().index == 0);
}

TEST_CASE("rank_labels: every label once at its nearest vector, the same from the per-label trees") {
  const auto vectors = random_vectors<double>(4000, 5);
  std::vector<int> labels(vectors.size());
  for (std::size_t i = 0; i < labels.size(); ++i) labels[i] = static_cast<int>(i % 7) + 1;
  labels[3999] = 9;  // a label with one vector only, far from most queries: ranked all the same
  auto label_of = [&](std::size_t i) { return labels[i]; };
  const LabelledFeatureIndexTpl<double> forest(vectors, label_of);
  CHECK(forest.size() == 4000);
  CHECK(forest.label_count() == 8);
  const auto queries = random_vectors<double>(60, 8);
  for (std::size_t k = 0; k < queries.size(); ++k) {
    const FeatureVector q = k % 3 == 0 ? vectors[k * 61] : queries[k];  // some queries tie at distance 0
    const auto a = forest.rank(q);
    const auto b = rank_labels_brute_force<double>(vectors, label_of, q);
    REQUIRE(a.size() == 8);
    CHECK(a == b);
    for (std::size_t i = 1; i < b.size(); ++i) CHECK(b[i - 1].squared_distance <= b[i].squared_distance);
    // each label's distance is its nearest vector's, found at the lowest index among ties
    for (const auto& l : b) {
      double best = std::numeric_limits<double>::infinity();
      std::size_t at = 0;
      for (std::size_t j = 0; j < vectors.size(); ++j)
        if (labels[j] == l.label && detail::squared_distance<double>(q.data(), vectors[j]) < best) {
          best = detail::squared_distance<double>(q.data(), vectors[j]);
          at = j;
        }
      CHECK(l.squared_distance == best);
      CHECK(best == doctest::Approx((vectors[at] - q).squaredNorm()));
      CHECK(l.index == at);
    }
  }
  FeatureVector nan = FeatureVector::Zero();
  nan[0] = std::numeric_limits<double>::quiet_NaN();
  CHECK(forest.rank(nan).empty());
  CHECK(LabelledFeatureIndexTpl<double>().rank(FeatureVector::Zero()).empty());
}

}  // namespace selection_nearest_features_test
