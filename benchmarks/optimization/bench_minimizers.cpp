// The optimisers on 20-D Rosenbrock over [-2, 2]^20 from the origin: time per minimisation and, as
// counters, the cost evaluations it took (FD probes included), the error max_i |x_i - 1| and the
// final cost's log10 (the minimum is 0). The keyframe cost of 7.1 has about as many variables (a 20-odd joint
// arm-and-hand configuration), so this is the scale the adjustment works at; a real cost (forward kinematics and
// collision queries) is far dearer than Rosenbrock, so the evaluations are what matter there.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "wbgrasp/optimization/nlopt_minimizer.hpp"
#include "wbgrasp/optimization/simulated_annealing.hpp"

namespace {

using namespace wbgrasp;

constexpr int dimension = 20;

double rosenbrock(const Eigen::VectorXd& x) {
  double s = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    s += 100 * a * a + b * b;
  }
  return s;
}

template <class O>
void run(benchmark::State& state, const O& optimizer) {
  const BoxBounds b{Eigen::VectorXd::Constant(dimension, -2), Eigen::VectorXd::Constant(dimension, 2)};
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(dimension);
  MinimizationResult r;
  for (auto _ : state) {
    r = optimizer.minimize(rosenbrock, b, x0);
    // the pointer, not r.cost: GCC's "+r" constraint in DoNotOptimize corrupted the double here
    benchmark::DoNotOptimize(r.x.data());
  }
  state.counters["evaluations"] = r.evaluations;
  state.counters["error"] = (r.x - Eigen::VectorXd::Ones(dimension)).lpNorm<Eigen::Infinity>();
  state.counters["log10_cost"] = std::log10(std::max(r.cost, 1e-300));
}

NloptMinimizer nlopt(NloptAlgorithm a) {
  NloptSettings s;
  s.algorithm = a;
  s.max_evaluations = 200000;
  return NloptMinimizer(s);
}

void BM_Slsqp(benchmark::State& state) { run(state, nlopt(NloptAlgorithm::slsqp)); }
void BM_Lbfgs(benchmark::State& state) { run(state, nlopt(NloptAlgorithm::lbfgs)); }
void BM_NelderMead(benchmark::State& state) { run(state, nlopt(NloptAlgorithm::nelder_mead)); }
void BM_Bobyqa(benchmark::State& state) { run(state, nlopt(NloptAlgorithm::bobyqa)); }
void BM_SimulatedAnnealing(benchmark::State& state) {
  SimulatedAnnealerSettings s;
  s.max_evaluations = 100000;
  s.step = 0.02;
  run(state, SimulatedAnnealer(s));
}

}  // namespace

BENCHMARK(BM_Slsqp)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Lbfgs)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NelderMead)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Bobyqa)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulatedAnnealing)->Unit(benchmark::kMillisecond);
