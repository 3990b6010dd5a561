// Simulated annealing: the generic anneal on a state of its own (float and double), and
// SimulatedAnnealer as an Optimizer: bounds, fixed variables, determinism for a seed, and escaping
// a local minimum that a local method keeps.
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include "checked_cost.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"
#include "wbgrasp/optimization/simulated_annealing.hpp"

namespace optimization_simulated_annealing_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::box;
using wbgrasp::test::checked;

namespace {

// minimise without a name(): not an Optimizer
struct NoName {
  template <class F>
  MinimizationResult minimize(F&, const BoxBounds&, const Eigen::VectorXd&) const {
    return {};
  }
};
// name() but a minimize of the wrong shape
struct WrongMinimize {
  std::string_view name() const { return "wrong"; }
  double minimize(const Eigen::VectorXd&) const { return 0; }
};

// A double well with the deeper minimum on the left: f(-1.04) ~ -0.31, f(0.96) ~ 0.29, barrier at 0.
double double_well(const Eigen::VectorXd& x) {
  const double s = x[0] * x[0] - 1;
  return s * s + 0.3 * x[0];
}

}  // namespace

static_assert(Optimizer<SimulatedAnnealer>);
static_assert(Optimizer<NloptMinimizer>);
static_assert(!Optimizer<NoName>, "an optimiser must name itself");
static_assert(!Optimizer<WrongMinimize>);

TEST_CASE_TEMPLATE("anneal: a walk on the integers finds the lowest of a bumpy parabola", S, float, double) {
  // state: an int; cost (k - 37)^2 plus bumps of height 30 at every multiple of 5 but 35
  const auto cost = [](const int& k) {
    const S d = S(k - 37);
    return d * d + ((k % 5 == 0 && k != 35) ? S(30) : S(0));
  };
  const auto move = [](const int& k, detail::SplitMix& rng) { return k + (rng.uniform() < 0.5 ? -1 : 1); };
  AnnealScheduleTpl<S> schedule;
  schedule.iterations = 3000;
  detail::SplitMix rng{7};
  const AnnealOutcome<int, S> a = anneal(0, cost, move, schedule, rng);
  CHECK(a.best == 37);
  CHECK(a.best_cost == S(0));
  CHECK(a.initial_cost == cost(0));
  CHECK(a.iterations == 3000);
  CHECK(a.accepted > 0);
  CHECK(a.accepted <= 3000);
}

TEST_CASE("anneal: a NaN cost is never accepted over a finite one") {
  const auto cost = [](const double& x) { return x > 1 ? std::numeric_limits<double>::quiet_NaN() : x * x; };
  int nan_accepted = 0;  // moves made from a state of NaN cost: it must never become the current one
  const auto move = [&](const double& x, detail::SplitMix& rng) {
    nan_accepted += x > 1;
    return x + 0.5 * rng.normal();
  };
  AnnealSchedule schedule;
  schedule.iterations = 2000;
  detail::SplitMix rng{3};
  const AnnealOutcome<double, double> a = anneal(0.5, cost, move, schedule, rng);
  CHECK(a.best <= 1);
  CHECK(std::abs(a.best) < 0.1);
  CHECK(nan_accepted == 0);
}

TEST_CASE("SimulatedAnnealer: the same seed gives the same result bitwise, another seed another path") {
  const BoxBounds b = box(3, -2, 2);
  const auto f = [](const Eigen::VectorXd& x) { return wbgrasp::test::rosenbrock(x); };
  SimulatedAnnealerSettings s;
  s.max_evaluations = 3000;
  const MinimizationResult r1 = SimulatedAnnealer(s).minimize(f, b, Eigen::Vector3d(0, 0, 0));
  const MinimizationResult r2 = SimulatedAnnealer(s).minimize(f, b, Eigen::Vector3d(0, 0, 0));
  s.seed = 2;
  const MinimizationResult r3 = SimulatedAnnealer(s).minimize(f, b, Eigen::Vector3d(0, 0, 0));
  CHECK(r1.x == r2.x);
  CHECK(std::memcmp(&r1.cost, &r2.cost, sizeof(double)) == 0);
  CHECK(r1.evaluations == 3000);
  CHECK(r1.x != r3.x);
  CHECK(r1.stop == MinimizationStop::max_evaluations);
  CHECK(r1.method == "simulated_annealing");
}

TEST_CASE("SimulatedAnnealer: escapes the shallow well of a double well where a local method stays") {
  const BoxBounds b = box(1, -2, 2);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 1.0);
  auto fa = checked(double_well, b);
  SimulatedAnnealerSettings s;
  s.max_evaluations = 2000;
  const MinimizationResult ra = SimulatedAnnealer(s).minimize(fa, b, x0);
  CHECK(ra.x[0] < -0.9);
  CHECK(ra.cost < -0.3);
  CHECK(fa.outside == 0);
  CHECK(ra.cost == fa.lowest);
  for (const NloptAlgorithm a : {NloptAlgorithm::slsqp, NloptAlgorithm::nelder_mead}) {
    CAPTURE(name_of(a));
    const MinimizationResult rl = NloptMinimizer(a).minimize(double_well, b, x0);
    CHECK(rl.x[0] > 0.9);
    CHECK(rl.cost > 0.28);
  }
}

TEST_CASE("SimulatedAnnealer: stays in the bounds, keeps fixed variables, counts every evaluation") {
  BoxBounds b = box(4, -1, 1);
  b.lower[2] = b.upper[2] = 0.25;
  b.upper[3] = std::numeric_limits<double>::infinity();  // one side open: reflected at -1 only
  int moved = 0;
  auto f = checked(
      [&](const Eigen::VectorXd& x) {
        moved += x[2] != 0.25;
        return (x - Eigen::Vector4d(0.9, -2, 0, 3)).squaredNorm();
      },
      b);
  SimulatedAnnealerSettings s;
  s.max_evaluations = 4000;
  s.step = 0.3;  // big steps: many reflections
  const MinimizationResult r = SimulatedAnnealer(s).minimize(f, b, Eigen::Vector4d(5, 0, 0, 0));
  CHECK(f.outside == 0);
  CHECK(moved == 0);
  CHECK(r.evaluations == f.calls);
  CHECK(r.evaluations == 4000);
  CHECK(r.x[2] == 0.25);
  CHECK(r.cost == f.lowest);
  CHECK(std::abs(r.x[0] - 0.9) < 0.05);
  CHECK(std::abs(r.x[1] + 1) < 0.05);
  CHECK(std::abs(r.x[3] - 3) < 0.2);
}

TEST_CASE("reflect_into: mirror images at the bounds, as often as needed") {
  CHECK(detail::reflect_into(0.5, 0, 1, 9) == 0.5);
  CHECK(detail::reflect_into(1.25, 0, 1, 9) == 0.75);
  CHECK(detail::reflect_into(-0.25, 0, 1, 9) == 0.25);
  CHECK(detail::reflect_into(2.25, 0, 1, 9) == doctest::Approx(0.25));
  CHECK(detail::reflect_into(-3, -1, std::numeric_limits<double>::infinity(), 9) == 1);
  CHECK(detail::reflect_into(std::numeric_limits<double>::quiet_NaN(), 0, 1, 0.5) == 0.5);
}

}  // namespace optimization_simulated_annealing_test
