// The cost of what `wbgrasp object info` computes per object (place_on_table: mass properties,
// object frame, world bounding box; then the frame, inertia and rpy it prints), over 10,000
// random objects of thesis 5.6.2; and of generating one random object (draw, eliminate, settle).
#include <benchmark/benchmark.h>

#include <vector>

#include "wbgrasp/geometry.hpp"
#include "wbgrasp/geometry/random_objects.hpp"

namespace {

using namespace wbgrasp;

constexpr int object_count = 10000;

/// The shared fixture: 10,000 random objects, seed 1, made once.
const std::vector<ObjectModel>& random_set() {
  static const std::vector<ObjectModel> set = random_objects(RandomObjectSettings{}, 1, object_count);
  return set;
}

/// Everything `object info` derives from a model, without the printing.
void BM_object_info(benchmark::State& state) {
  const std::vector<ObjectModel>& set = random_set();
  for (auto _ : state) {
    for (const ObjectModel& m : set) {
      const PlacedObject o = place_on_table(m);
      const RigidTransform<double> X_WO = o.X_WO();
      const Mat3<double> I_W = o.inertia_W();
      const Vec3<double> rpy = rpy_from_rotation(o.X_WM.R);
      benchmark::DoNotOptimize(X_WO);
      benchmark::DoNotOptimize(I_W);
      benchmark::DoNotOptimize(rpy);
      benchmark::DoNotOptimize(o.box_W);
    }
  }
  state.SetItemsProcessed(state.iterations() * object_count);
}
BENCHMARK(BM_object_info)->Unit(benchmark::kMillisecond);

/// One random object per iteration: draws, elimination redraws, rest_on_table, name and description.
void BM_random_object(benchmark::State& state) {
  const RandomObjectSettings settings;
  int index = 0;
  for (auto _ : state) {
    RandomObjectDraw d = random_object(settings, 1, index);
    benchmark::DoNotOptimize(d);
    index = (index + 1) % object_count;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_random_object)->Unit(benchmark::kMicrosecond);

/// rest_on_table alone on objects already at rest: the stand-in sample and one stability check.
void BM_rest_on_table_at_rest(benchmark::State& state) {
  const std::vector<ObjectModel>& set = random_set();
  std::size_t i = 0;
  for (auto _ : state) {
    RestResult r = rest_on_table(set[i]);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % set.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_rest_on_table_at_rest)->Unit(benchmark::kMicrosecond);

/// rest_on_table on a dumbbell laid flat, which rolls on its ball until the rod's end lands.
void BM_rest_on_table_tipping(benchmark::State& state) {
  ObjectModel m;
  m.primitives = {Sphere{0.06}, Cylinder{0.01, 0.10}};
  m.placement.rpy = {0.0, std::numbers::pi / 2, 0.0};
  for (auto _ : state) {
    RestResult r = rest_on_table(m);
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_rest_on_table_tipping)->Unit(benchmark::kMicrosecond);

}  // namespace
