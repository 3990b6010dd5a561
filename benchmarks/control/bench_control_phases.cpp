// The grasp controller's phase 2 (7.4.2) on the palm-top template's end keyframe, its object a
// 5 mm and 2 degree step on: time per minimisation for Levenberg-Marquardt on the residuals (the
// controller's default, 200 evaluations at most) and for L-BFGS on forward differences with the
// 300-evaluation budget the controller used before; counters: the evaluations and the final cost.
// Every control period (20 ms simulated) runs two such minimisations.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "fixtures.hpp"
#include "wbgrasp/control/grasp_controller.hpp"
#include "wbgrasp/io/sequence_json.hpp"
#include "wbgrasp/optimization/levenberg_marquardt.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"

namespace {

using namespace wbgrasp;

struct PhaseTwo {
  const RobotModel& robot = bench::humanoid();
  GraspSequence s = io::read_sequence(std::filesystem::path(__FILE__).parent_path() /
                                      "../../examples/data/templates/3-palm-top.sequence.json")
                        .value();
  KeyframeTargets targets = keyframe_targets(s.keyframes.back());
  BoxBounds bounds{Eigen::VectorXd(14), Eigen::VectorXd(14)};
  Eigen::VectorXd x0 = Eigen::VectorXd(14);
  RigidTransform<double> X_step;
  PhaseTwo() {
    const Keyframe& k = s.keyframes.back();
    X_step = k.X_WO;
    X_step.p.z() += 0.005;
    X_step.R = Eigen::AngleAxisd(0.035, Vec3<double>::UnitX()).toRotationMatrix() * X_step.R;
    Eigen::Index j = 0;
    for (Side sd : KeyframeCost<RobotModel>::arm_sides)
      for (Eigen::Index i : robot.arm_q_indices(sd)) {
        bounds.lower[j] = robot.lower_limits()[i];
        bounds.upper[j] = robot.upper_limits()[i];
        x0[j++] = k.q[i];
      }
  }
  [[nodiscard]] detail::ControlCost<RobotModel> cost() const {
    KeyframeCostWeights w;
    w.object_position = w.object_orientation = 0;
    return {robot, s.keyframes.back().q, s.keyframes.back(), targets, {}, {}, X_step, w, 0.001};
  }
};

template <class O>
void run(benchmark::State& state, O optimizer) {
  static const PhaseTwo p;
  auto cost = p.cost();
  MinimizationResult r;
  for (auto _ : state) {
    r = detail::minimize_control_cost(optimizer, cost, p.bounds, p.x0);
    benchmark::DoNotOptimize(r.x.data());
  }
  state.counters["evaluations"] = r.evaluations;
  state.counters["cost"] = r.cost;
}

void levenberg_marquardt(benchmark::State& state) { run(state, LevenbergMarquardt()); }
void lbfgs_300(benchmark::State& state) {
  run(state, NloptMinimizer(NloptSettings{NloptAlgorithm::lbfgs, 300, 1e-6, 1e-10, 0, 0.1, FiniteDifference::forward}));
}

}  // namespace

BENCHMARK(levenberg_marquardt)->Unit(benchmark::kMicrosecond);
BENCHMARK(lbfgs_300)->Unit(benchmark::kMicrosecond);
