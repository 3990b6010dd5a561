// The cost of the mismatched volume ratios (thesis 6.4.1): making an object's volume samples
// (once per object) and one mismatched_volume_ratios call (once per candidate match: ~150 per
// template and new object, so a call should stay near 20-30 us). The objects: the paddle of
// examples/data/objects (sphere, cylinder, box) as the new object and a three-primitive template
// (cylinder handle, box, sphere knob), three group pairs, one primitive each, placed on the table
// with their 3.4.2 object frames, default sample options.
#include <benchmark/benchmark.h>

#include <span>
#include <utility>
#include <vector>

#include "wbgrasp/adaptation/volume_ratios.hpp"
#include "wbgrasp/geometry/placed_object.hpp"

namespace {

using namespace wbgrasp;

ObjectModel paddle() {
  ObjectModel m;
  m.name = "paddle";
  m.primitives = {Sphere{0.02}, Cylinder{0.015, 0.06}, Box{Vec3<double>(0.1, 0.01, 0.125)}};
  m.placement.rpy = Vec3<double>(deg_to_rad(90.0), 0, deg_to_rad(30.0));
  return m;
}

ObjectModel three_part_template() {
  ObjectModel m;
  m.name = "handle-board-knob";
  m.primitives = {Cylinder{0.0135, 0.05}, Box{Vec3<double>(0.11, 0.0075, 0.1)}, Sphere{0.025}};
  m.placement.rpy = Vec3<double>(deg_to_rad(90.0), 0, deg_to_rad(-90.0));
  return m;
}

struct Fixture {
  PlacedObject T = place_on_table(three_part_template());
  PlacedObject N = place_on_table(paddle());
  VolumeSamples samples_T = make_volume_samples(T.model, T.X_MO);
  VolumeSamples samples_N = make_volume_samples(N.model, N.X_MO);
  std::vector<std::pair<PrimitiveRun, PrimitiveRun>> pairs{{{0, 0}, {0, 0}}, {{1, 1}, {1, 1}}, {{2, 2}, {2, 2}}};
  std::vector<GroupShape> groups_T, groups_N;
  Mat3<double> R_NT = Mat3<double>::Identity();
  Fixture() {
    for (const auto& [a, b] : pairs) {
      groups_T.push_back(group_shape(T.model, T.X_MO, a));
      groups_N.push_back(group_shape(N.model, N.X_MO, b));
    }
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// make_volume_samples for the three-primitive paddle (spacing search and sampling).
void BM_make_volume_samples(benchmark::State& state) {
  const Fixture& f = fixture();
  std::size_t n = 0;
  for (auto _ : state) {
    VolumeSamples s = make_volume_samples(f.N.model, f.N.X_MO);
    n = s.points.size();
    benchmark::DoNotOptimize(s);
  }
  state.counters["points"] = double(n);
  state.counters["spacing_mm"] = 1000 * f.samples_N.spacing;
}
BENCHMARK(BM_make_volume_samples)->Unit(benchmark::kMicrosecond);

/// One call of the model overload (builds the six group shapes, then the three overlays).
void BM_mismatched_volume_ratios(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    VolumeRatios r =
        mismatched_volume_ratios(f.T.model, f.T.X_MO, f.samples_T, f.N.model, f.N.X_MO, f.samples_N,
                                 std::span<const std::pair<PrimitiveRun, PrimitiveRun>>(f.pairs), f.R_NT, 1);
    benchmark::DoNotOptimize(r);
  }
  state.counters["points_T"] = double(f.samples_T.points.size());
  state.counters["points_N"] = double(f.samples_N.points.size());
}
BENCHMARK(BM_mismatched_volume_ratios)->Unit(benchmark::kMicrosecond);

/// The same with the group shapes made beforehand (one pairing scored under many rotations).
void BM_mismatched_volume_ratios_precomputed_groups(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    VolumeRatios r = mismatched_volume_ratios<double>(f.samples_T, f.groups_T, f.samples_N, f.groups_N, f.R_NT, 1);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_mismatched_volume_ratios_precomputed_groups)->Unit(benchmark::kMicrosecond);

}  // namespace
