// Real-time factors of the simulated world (thesis ch. 3) with the shipped humanoid at its table:
// (a) an object at rest, (b) one hand closing on a cylinder, (c) two hands lifting a box. The
// counter real_time_factor is simulated seconds per wall second (>= 1: faster than real time).
// (b) and (c) time the phases of the physics tests' own scenarios (tests/simbody/scenario_*.hpp).
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "fixtures.hpp"
#include "simbody/scenario_palm_grasp.hpp"
#include "simbody/scenario_two_hand_lift.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace {

using namespace wbgrasp;

using bench::humanoid;

PlacedObject resting_object(int which) {
  ObjectModel m;
  m.placement.position_xy = Eigen::Vector2d(0.05, 0.35);
  if (which == 0) {
    m.name = "box";
    m.primitives = {Box{Vec3<double>(0.06, 0.04, 0.05)}};
  } else {
    m.name = "lying cylinder";
    m.primitives = {Cylinder{0.04, 0.08}};
    m.placement.rpy = Vec3<double>(std::numbers::pi / 2, 0, 0);
  }
  return place_on_table(m);
}

/// Simulated seconds per wall second over the timed part of a benchmark's iterations.
class RealTimeFactor {
 public:
  void add(double simulated_s, double wall_s) {
    simulated_ += simulated_s;
    wall_ += wall_s;
  }
  [[nodiscard]] double value() const { return wall_ > 0 ? simulated_ / wall_ : 0; }
  void report(benchmark::State& state) const {
    state.counters["real_time_factor"] = wall_ > 0 ? simulated_ / wall_ : 0;
    state.counters["simulated_s"] = simulated_ / static_cast<double>(state.iterations());
  }

 private:
  double simulated_ = 0, wall_ = 0;
};

template <class F>
void timed(RealTimeFactor& rtf, double simulated_s, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  f();
  rtf.add(simulated_s, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
}

/// (a) The robot at rest beside an object resting on the table, from placement (reset, contact
/// forming) through 2 s: the `world settle` workload.
void BM_WorldSettle(benchmark::State& state) {
  simbody::RobotWorld world(humanoid(), resting_object(static_cast<int>(state.range(0))));
  const RigidTransform<double> X_WO = world.object_pose();
  const Eigen::VectorXd q = world.q();
  RealTimeFactor rtf;
  for (auto _ : state) {
    world.reset(q, X_WO);
    timed(rtf, 2.0, [&] { world.step_to(2.0); });
  }
  rtf.report(state);
  state.SetLabel(state.range(0) == 0 ? "box" : "lying cylinder");
}
BENCHMARK(BM_WorldSettle)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// (a) Once settled, one more simulated second per iteration.
void BM_WorldAtRest(benchmark::State& state) {
  simbody::RobotWorld world(humanoid(), resting_object(static_cast<int>(state.range(0))));
  world.step_to(1.0);
  RealTimeFactor rtf;
  for (auto _ : state) timed(rtf, 1.0, [&] { world.step_to(world.time() + 1.0); });
  rtf.report(state);
  state.SetLabel(state.range(0) == 0 ? "box" : "lying cylinder");
}
BENCHMARK(BM_WorldAtRest)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// (b) One hand closes on a cylinder: the right hand's palm grasp from the top of an upright 5 cm
/// cylinder, the closing (fingers curling until they press or close) and the lift of the physics
/// test's scenario (tests/simbody/humanoid_palm_grasp_test.cpp). The approach is not timed.
void BM_HandClosesOnCylinder(benchmark::State& state) {
  RealTimeFactor close, lift, both;
  for (auto _ : state) {
    state.PauseTiming();
    test::PalmGraspScenario sc(humanoid());
    sc.approach();
    state.ResumeTiming();
    const test::PhaseTiming c = sc.close();
    const test::PhaseTiming l = sc.lift();
    state.PauseTiming();
    close.add(c.simulated_seconds(), c.wall_seconds);
    lift.add(l.simulated_seconds(), l.wall_seconds);
    both.add(c.simulated_seconds() + l.simulated_seconds(), c.wall_seconds + l.wall_seconds);
    state.counters["lift_m"] = sc.object_height_gain();
    state.ResumeTiming();
  }
  both.report(state);
  state.counters["close_real_time_factor"] = close.value();
  state.counters["lift_real_time_factor"] = lift.value();
}
BENCHMARK(BM_HandClosesOnCylinder)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

/// (c) Two hands lift a 1 kg box from its sides: the squeeze and the lift of the physics test's
/// scenario (tests/simbody/humanoid_arms_test.cpp), the library's default 2 mm meshes. The approach
/// is not timed.
void BM_TwoHandsLiftBox(benchmark::State& state) {
  RealTimeFactor squeeze, lift, both;
  for (auto _ : state) {
    state.PauseTiming();
    test::TwoHandLiftScenario sc(humanoid());
    sc.approach();
    state.ResumeTiming();
    sc.squeeze();
    sc.lift();
    state.PauseTiming();
    for (RealTimeFactor* rtf : {&squeeze, &lift}) {
      const test::ScenarioPhase& p = *sc.phase(rtf == &squeeze ? "squeeze" : "lift");
      rtf->add(p.t_end - p.t_begin, p.wall_seconds);
      both.add(p.t_end - p.t_begin, p.wall_seconds);
    }
    state.counters["lift_m"] = sc.height_gained();
    state.ResumeTiming();
  }
  both.report(state);
  state.counters["squeeze_real_time_factor"] = squeeze.value();
  state.counters["lift_real_time_factor"] = lift.value();
}
BENCHMARK(BM_TwoHandsLiftBox)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
