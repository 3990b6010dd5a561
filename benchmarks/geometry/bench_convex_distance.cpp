// Distance queries per second (geometry/convex_distance.hpp) for every pair of the four shapes,
// separated and penetrating: 256 seeded random configurations per case, one query per iteration,
// cycling through them. Sphere and capsule pairs take the closed form; the others GJK, plus EPA
// when the cores overlap (a penetrating box or cylinder).
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "fixtures.hpp"
#include "wbgrasp/geometry/convex_distance.hpp"

namespace {

using namespace wbgrasp;

constexpr int config_count = 256;

template <class A, class B>
void BM_distance(benchmark::State& state, bool penetrating) {
  const auto pairs = bench::random_pairs<A, B>(penetrating ? 2 : 1, config_count, [&](const auto& p) {
    return (distance(p.a, p.X_WA, p.b, p.X_WB).signed_distance < 0) == penetrating;
  });
  const DistanceRequest<double> request;
  DistanceResult<double> result;
  std::size_t i = 0;
  std::int64_t iterations = 0;
  for (auto _ : state) {
    const auto& p = pairs[i];
    distance(p.a, p.X_WA, p.b, p.X_WB, request, result);
    benchmark::DoNotOptimize(result);
    iterations += result.iterations;
    i = (i + 1) % pairs.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["solver_iterations"] =
      benchmark::Counter(static_cast<double>(iterations) / static_cast<double>(state.iterations()));
}

template <class A, class B>
void register_pair() {
  for (bool penetrating : {false, true}) {
    const std::string name = std::string("distance/") + std::string(shape_name(A{})) + "-" +
                             std::string(shape_name(B{})) + (penetrating ? "/penetrating" : "/separated");
    benchmark::RegisterBenchmark(name.c_str(),
                                 [penetrating](benchmark::State& s) { BM_distance<A, B>(s, penetrating); });
  }
}

template <class A>
void register_row() {
  register_pair<A, Sphere>();
  register_pair<A, Capsule>();
  register_pair<A, Box>();
  register_pair<A, Cylinder>();
}

// Registered before benchmark_main runs, as BENCHMARK() would.
const bool registered = [] {
  register_row<Sphere>();
  register_row<Capsule>();
  register_row<Box>();
  register_row<Cylinder>();
  return true;
}();

}  // namespace
