// Real-time factors of the simulated world (thesis ch. 3) with the shipped humanoid at its table:
// (a) an object at rest, (b) one hand closing on a cylinder, (c) two hands lifting a box, (d) each
// template's demonstration replayed, (e) building the world. The counter real_time_factor is
// simulated seconds per wall second (>= 1: faster than real time); `realizations` counts the
// integrator's evaluations, which do not depend on the machine's load. (b) and (c) time the phases
// of the physics tests' own scenarios (tests/simbody/scenario_*.hpp). The argument `contact` is 0
// for the analytic contact (the default world) and 1 for the mesh reference, side by side.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>

#include "fixtures.hpp"
#include "simbody/scenario_palm_grasp.hpp"
#include "simbody/scenario_two_hand_lift.hpp"
#include "wbgrasp/demonstration/record_demonstration.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/stream_json.hpp"
#include "wbgrasp/simbody/robot_world.hpp"

namespace {

using namespace wbgrasp;

using bench::humanoid;

simbody::WorldOptions world_options(std::int64_t contact) {
  simbody::WorldOptions o;
  o.contact = contact == 0 ? simbody::ContactModel::analytic : simbody::ContactModel::mesh;
  return o;
}
const char* contact_name(std::int64_t contact) { return contact == 0 ? "analytic" : "mesh"; }

std::filesystem::path data_dir() { return std::filesystem::path(__FILE__).parent_path() / "../../examples/data"; }

void report_statistics(benchmark::State& state, const simbody::SimulationStatistics& s) {
  state.counters["realizations"] = static_cast<double>(s.realizations);
  state.counters["steps"] = static_cast<double>(s.steps);
  state.counters["restarts"] = static_cast<double>(s.restarts);
  state.counters["jacobians"] = static_cast<double>(s.jacobians);
  state.counters["err_fails"] = static_cast<double>(s.error_test_failures);
  state.counters["conv_fails"] = static_cast<double>(s.convergence_failures);
}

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
  test::PalmGraspOptions options;
  options.world = world_options(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    test::PalmGraspScenario sc(humanoid(), options);
    sc.approach();
    state.ResumeTiming();
    const test::PhaseTiming c = sc.close();
    const test::PhaseTiming l = sc.lift();
    state.PauseTiming();
    close.add(c.simulated_seconds(), c.wall_seconds);
    lift.add(l.simulated_seconds(), l.wall_seconds);
    both.add(c.simulated_seconds() + l.simulated_seconds(), c.wall_seconds + l.wall_seconds);
    state.counters["lift_m"] = sc.object_height_gain();
    report_statistics(state, sc.world().simulation().statistics());
    state.ResumeTiming();
  }
  both.report(state);
  state.counters["close_real_time_factor"] = close.value();
  state.counters["lift_real_time_factor"] = lift.value();
  state.SetLabel(contact_name(state.range(0)));
}
BENCHMARK(BM_HandClosesOnCylinder)
    ->ArgName("contact")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// (c) Two hands lift a 1 kg box from its sides: the squeeze and the lift of the physics test's
/// scenario (tests/simbody/humanoid_arms_test.cpp). The approach is not timed.
void BM_TwoHandsLiftBox(benchmark::State& state) {
  RealTimeFactor squeeze, lift, both;
  test::TwoHandLiftOptions options;
  options.world = world_options(state.range(0));
  for (auto _ : state) {
    state.PauseTiming();
    test::TwoHandLiftScenario sc(humanoid(), options);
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
  state.SetLabel(contact_name(state.range(0)));
}
BENCHMARK(BM_TwoHandsLiftBox)
    ->ArgName("contact")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// (d) A template's demonstration stream replayed as `demo record` does (record_demonstration),
/// world built and placed outside the timing. Arguments: template 1-7, contact, newton (0: the
/// world's Newton iteration, 10 iterations with coefficient 0.003; 1: CPodes' default 3 with
/// Simbody's 0.01, for comparison). The mesh reference runs for the palm-top template only (its
/// seven replays would take most of an hour).
void BM_TemplateReplay(benchmark::State& state) {
  static const char* names[] = {"1-precision-top", "2-precision-side", "3-palm-top", "4-palm-side",
                                "5-two-hand",      "6-over-shoulder",  "7-under-arm"};
  const std::string name = names[state.range(0) - 1];
  const DemonstrationStream stream = io::read_stream(data_dir() / "templates" / (name + ".stream.json")).value();
  const PlacedObject object =
      place_on_table(io::read_object(data_dir() / "objects" / "templates" / (name + ".json")).value());
  RealTimeFactor rtf;
  bool held = true;
  for (auto _ : state) {
    state.PauseTiming();
    simbody::WorldOptions options = world_options(state.range(1));
    if (state.range(2) == 1) {
      options.newton_iterations = 3;
      options.newton_coefficient = 0.01;
    }
    simbody::RobotWorld world(humanoid(), object, options);
    state.ResumeTiming();
    const auto t0 = std::chrono::steady_clock::now();
    const Recording r = record_demonstration(humanoid(), world, object, stream);
    rtf.add(world.time(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    state.PauseTiming();
    held = held && r.report.held;
    report_statistics(state, world.simulation().statistics());
    state.counters["keyframes"] = static_cast<double>(r.sequence.keyframes.size());
    state.ResumeTiming();
  }
  rtf.report(state);
  state.counters["held"] = held ? 1 : 0;
  state.SetLabel(name + " " + contact_name(state.range(1)) + (state.range(2) == 1 ? " newton 3" : ""));
}
BENCHMARK(BM_TemplateReplay)
    ->ArgNames({"template", "contact", "newton"})
    ->ArgsProduct({{1, 2, 3, 4, 5, 6, 7}, {0}, {0, 1}})
    ->Args({3, 1, 0})
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

/// (e) Building the world (the Simbody system, its contact and integrator) for the largest example
/// object and the largest of the 100 random objects of seed 1, by bounding-box volume. Arguments:
/// which (0 example, 1 random), contact.
PlacedObject largest(int which) {
  std::vector<ObjectModel> models;
  if (which == 0) {
    for (const auto& e : std::filesystem::directory_iterator(data_dir() / "objects" / "examples"))
      models.push_back(io::read_object(e.path()).value());
  } else {
    models = random_objects(RandomObjectSettings{}, 1, 100);
  }
  PlacedObject best = place_on_table(models.front());
  for (const ObjectModel& m : models) {
    PlacedObject p = place_on_table(m);
    if (p.box_W.volume() > best.box_W.volume()) best = std::move(p);
  }
  return best;
}

void BM_WorldBuild(benchmark::State& state) {
  const PlacedObject object = largest(static_cast<int>(state.range(0)));
  const simbody::WorldOptions options = world_options(state.range(1));
  for (auto _ : state) {
    simbody::Simulation world = simbody::make_simulation(humanoid(), object, options);
    benchmark::DoNotOptimize(world);
  }
  state.SetLabel(object.model.name + " " + contact_name(state.range(1)));
}
BENCHMARK(BM_WorldBuild)
    ->ArgNames({"object", "contact"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
