// The cost of template selection's nearest-neighbour search (thesis 5.2: "we want our system to be
// expandable to much larger databases"): k = 10 nearest of a query among n synthetic feature
// vectors with the k-d tree (nanoflann) and with brute force, ranking 7 labels (templates) with
// one tree per label and by brute force, and building the trees. n = 84 (the shipped database), 4096 (the default
// brute_force_limit) and 10^6. The vectors are seeded: seven clusters like the templates'
// objects, spread like log-standardised features, the eighth a 0/1 flag.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "wbgrasp/selection/nearest_features.hpp"

namespace {

using namespace wbgrasp;
using Vectors = std::vector<FeatureVector>;
using Tree = FeatureKdTreeTpl<double, Vectors>;

constexpr std::size_t k_nearest = 10;
constexpr std::size_t query_count = 1000;
constexpr int label_count = 7;

struct Fixture {
  Vectors vectors;
  std::vector<int> labels;
  std::unique_ptr<Tree> tree;
  LabelledFeatureIndexTpl<double> per_label;
};

/// n seeded vectors in seven clusters (label = cluster + 1), made once per n.
const Fixture& fixture(std::size_t n) {
  static std::map<std::size_t, std::unique_ptr<Fixture>> made;
  auto& f = made[n];
  if (f) return *f;
  f = std::make_unique<Fixture>();
  std::mt19937_64 rng(2005);
  std::normal_distribution<double> g;
  std::vector<FeatureVector> centres(label_count);
  for (auto& c : centres)
    for (int i = 0; i < 7; ++i) c[i] = 1.2 * g(rng);
  f->vectors.reserve(n);
  for (std::size_t j = 0; j < n; ++j) {
    const int c = static_cast<int>(rng() % label_count);
    FeatureVector v;
    for (int i = 0; i < 7; ++i) v[i] = centres[static_cast<std::size_t>(c)][i] + 0.6 * g(rng);
    v[7] = (rng() % 3 == 0) ? 1.0 : 0.0;
    f->vectors.push_back(v);
    f->labels.push_back(c + 1);
  }
  f->tree = std::make_unique<Tree>(f->vectors);
  f->per_label = LabelledFeatureIndexTpl<double>(f->vectors, [&](std::size_t v) { return f->labels[v]; });
  return *f;
}

/// Seeded queries from the same distribution's spread (not database vectors).
const std::vector<FeatureVector>& queries() {
  static const std::vector<FeatureVector> q = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> g;
    std::vector<FeatureVector> out(query_count);
    for (auto& v : out) {
      for (int i = 0; i < 7; ++i) v[i] = 1.4 * g(rng);
      v[7] = (rng() % 2 == 0) ? 1.0 : 0.0;
    }
    return out;
  }();
  return q;
}

void BM_build_kd_tree(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    Tree t(f.vectors);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_nearest_kd_tree(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    auto nb = f.tree->nearest(queries()[i++ % query_count], k_nearest);
    benchmark::DoNotOptimize(nb);
  }
}

void BM_nearest_brute_force(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    auto nb = nearest_brute_force<double>(f.vectors, queries()[i++ % query_count], k_nearest);
    benchmark::DoNotOptimize(nb);
  }
}

/// The whole ranking of the 7 labels (every label at its nearest vector), as TemplateDatabase::rank
/// ranks templates: one tree per label, a nearest-vector query each.
void BM_rank_kd_tree(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = f.per_label.rank(queries()[i++ % query_count]);
    benchmark::DoNotOptimize(r);
  }
}

/// The same by brute force: one pass over the vectors.
void BM_rank_brute_force(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  auto label_of = [&](std::size_t v) { return f.labels[v]; };
  std::size_t i = 0;
  for (auto _ : state) {
    auto r = rank_labels_brute_force<double>(f.vectors, label_of, queries()[i++ % query_count]);
    benchmark::DoNotOptimize(r);
  }
}

/// Building the per-label trees (what a large database builds besides the tree over all).
void BM_build_per_label_trees(benchmark::State& state) {
  const Fixture& f = fixture(static_cast<std::size_t>(state.range(0)));
  auto label_of = [&](std::size_t v) { return f.labels[v]; };
  for (auto _ : state) {
    LabelledFeatureIndexTpl<double> t(f.vectors, label_of);
    benchmark::DoNotOptimize(t);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (std::int64_t n : {84, 4096, 1000000}) b->Arg(n);
}

}  // namespace

BENCHMARK(BM_build_kd_tree)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_build_per_label_trees)->Apply(sizes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_nearest_kd_tree)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_nearest_brute_force)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rank_kd_tree)->Apply(sizes)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_rank_brute_force)->Apply(sizes)->Unit(benchmark::kMicrosecond);
