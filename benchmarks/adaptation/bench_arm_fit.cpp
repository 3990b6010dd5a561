// The cost of the initial grasp arm fit (thesis 6.4.3 awkwardness and 6.4.4 collisions), which runs
// once per candidate match (about 150 per object): the palm-top template's first hand contact
// (keyframe 1, the right hand in its C preshape) on its own jar at its start pose, the fit started
// from the template's start configuration (arg 0, a cold start: arm at rest) or from the keyframe's
// own configuration (arg 1, the warm start adaptation would use). A second pair moves the jar
// 1.5 m away (unreachable: every IK start runs to its iteration limit), the worst case.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "fixtures.hpp"
#include "wbgrasp/adaptation/arm_fit.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace {

using namespace wbgrasp;

const GraspSequence& palm_top() {
  static const GraspSequence s = io::read_sequence(std::filesystem::path(__FILE__).parent_path() /
                                                   "../../examples/data/templates/3-palm-top.sequence.json")
                                     .value();
  return s;
}

/// arg 0: q_start from keyframe 0 (rest) or 1 (the grasp); arg 1: jar in place (0) or 1.5 m away (1).
void BM_fit_initial_grasp(benchmark::State& state) {
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  const GraspSequence& s = palm_top();
  PlacedObject jar = place_on_table(s.object);
  if (state.range(1) == 1) jar.X_WM.p.y() += 1.5;
  const HandState& hand = s.keyframes.at(1).hands[index_of(Side::right)];
  const KeyframeContact contact = *hand.contact;
  const std::array<std::optional<Preshape>, 2> preshapes{std::nullopt, hand.preshape};
  const VectorX<double>& q_start = s.keyframes.at(static_cast<std::size_t>(state.range(0))).q;
  const RigidTransform<double> X_WO = jar.X_WO();
  const ArmFitOptions options;
  ArmFit fit;
  for (auto _ : state) {
    fit = fit_initial_grasp(robot, data, q_start, X_WO, jar.model, jar.X_WM,
                            std::span<const KeyframeContact>(&contact, 1), preshapes, options);
    benchmark::DoNotOptimize(fit.awkwardness);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["awkwardness_mm"] = fit.awkwardness * 1000;
  state.counters["collision_mm"] = fit.collision * 1000;
  state.counters["ik_calls"] = fit.ik_calls;
}
BENCHMARK(BM_fit_initial_grasp)->Args({0, 0})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMicrosecond);

/// The collision check alone: the right hand (54 spheres and capsules) against the jar and the table.
void BM_hand_collisions(benchmark::State& state) {
  const RobotModel& robot = bench::humanoid();
  RobotData data(robot);
  const GraspSequence& s = palm_top();
  const PlacedObject jar = place_on_table(s.object);
  forward_kinematics(robot, data, s.keyframes.at(1).q);
  const ArmFitOptions options;
  for (auto _ : state) {
    const HandCollision c = hand_collisions(robot, data, Side::right, jar.model, jar.X_WM, options);
    benchmark::DoNotOptimize(c.score);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_hand_collisions)->Unit(benchmark::kMicrosecond);

}  // namespace
