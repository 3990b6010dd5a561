// NloptMinimizer: every method against analytic minimisers (bounded quadratics, Rosenbrock), and
// the wrapper's guarantees: the cost only inside the bounds, fixed variables removed, NaN as
// +infinity, the evaluation budget, the best point seen, NLopt's failures as `stopped`.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "checked_cost.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"

namespace optimization_nlopt_minimizer_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::box;
using wbgrasp::test::checked;
using wbgrasp::test::rosenbrock;

namespace {

constexpr std::array<NloptAlgorithm, 4> all_methods{NloptAlgorithm::slsqp, NloptAlgorithm::lbfgs,
                                                    NloptAlgorithm::nelder_mead, NloptAlgorithm::bobyqa};

// The result is the lowest point the cost saw, inside the bounds, and every call was counted.
template <class C>
void check_bookkeeping(const MinimizationResult& r, const C& cost) {
  CHECK(cost.outside == 0);
  CHECK(r.evaluations == cost.calls);
  CHECK(r.cost == cost.lowest);
  CHECK(r.x == cost.lowest_x);
}

// sum a_i (x_i - c_i)^2 over a box: the minimiser is c clamped into the box.
struct Quadratic {
  Eigen::VectorXd a, c;
  double operator()(const Eigen::VectorXd& x) const { return (a.array() * (x - c).array().square()).sum(); }
};

// Tolerances on |x - x*| (max norm), per method: the gradient methods on central differences reach
// the minimiser to about the FD truncation error; the derivative-free ones to their xtol.
double quadratic_tolerance(NloptAlgorithm a) { return a == NloptAlgorithm::nelder_mead ? 1e-4 : 1e-5; }
double rosenbrock_tolerance(NloptAlgorithm a, int n) {
  if (a == NloptAlgorithm::nelder_mead) return n == 2 ? 1e-3 : 2e-2;
  return 1e-4;
}

void quadratic_interior(NloptAlgorithm a) {
  const BoxBounds b = box(3, -2, 3);
  auto f = checked(Quadratic{Eigen::Vector3d(1, 4, 0.5), Eigen::Vector3d(0.3, -1.2, 2.1)}, b);
  const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector3d(1, 1, 1));
  CHECK((r.x - Eigen::Vector3d(0.3, -1.2, 2.1)).lpNorm<Eigen::Infinity>() < quadratic_tolerance(a));
  CHECK(r.cost < 1e-8);
  CHECK(r.stop != MinimizationStop::max_evaluations);
  CHECK(r.method == name_of(a));
  check_bookkeeping(r, f);
}

// The unconstrained minimiser lies outside the box in two coordinates: the bounded one sits on the
// bound. The start is on the upper bound of the third coordinate, where FD probes must step back.
void quadratic_on_bound(NloptAlgorithm a) {
  const BoxBounds b = box(3, -1, 2);
  auto f = checked(Quadratic{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.3, -2, 5)}, b);
  const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector3d(0, 0, 2));
  CHECK((r.x - Eigen::Vector3d(0.3, -1, 2)).lpNorm<Eigen::Infinity>() < quadratic_tolerance(a));
  CHECK(r.cost == doctest::Approx(2 * 1 + 3 * 9).epsilon(1e-6));
  check_bookkeeping(r, f);
}

void rosenbrock_n(NloptAlgorithm a, int n) {
  const BoxBounds b = box(n, -2, 2);
  auto f = checked(rosenbrock, b);
  NloptSettings s;
  s.algorithm = a;
  s.max_evaluations = 20000;
  // 2-D from the classic (-1.2, 1); 5-D from the origin (from (-1.2, 0, ...) the derivative-free
  // methods find the local minimum near (-0.96, 0.94, 0.88, 0.78, 0.61) that n >= 4 has)
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n);
  if (n == 2) x0 << -1.2, 1;
  const MinimizationResult r = NloptMinimizer(s).minimize(f, b, x0);
  CAPTURE(r.x.transpose());
  CAPTURE(r.evaluations);
  CHECK((r.x - Eigen::VectorXd::Ones(n)).lpNorm<Eigen::Infinity>() < rosenbrock_tolerance(a, n));
  check_bookkeeping(r, f);
}

}  // namespace

static_assert(Optimizer<NloptMinimizer>);
static_assert(Optimizer<NloptMinimizer, double (*)(const Eigen::VectorXd&)>);

TEST_CASE("NloptMinimizer: slsqp finds the minimiser of a quadratic inside the box") {
  quadratic_interior(NloptAlgorithm::slsqp);
}
TEST_CASE("NloptMinimizer: lbfgs finds the minimiser of a quadratic inside the box") {
  quadratic_interior(NloptAlgorithm::lbfgs);
}
TEST_CASE("NloptMinimizer: nelder_mead finds the minimiser of a quadratic inside the box") {
  quadratic_interior(NloptAlgorithm::nelder_mead);
}
TEST_CASE("NloptMinimizer: bobyqa finds the minimiser of a quadratic inside the box") {
  quadratic_interior(NloptAlgorithm::bobyqa);
}

TEST_CASE("NloptMinimizer: slsqp finds the bounded minimiser of a quadratic on the bounds") {
  quadratic_on_bound(NloptAlgorithm::slsqp);
}
TEST_CASE("NloptMinimizer: lbfgs finds the bounded minimiser of a quadratic on the bounds") {
  quadratic_on_bound(NloptAlgorithm::lbfgs);
}
TEST_CASE("NloptMinimizer: nelder_mead finds the bounded minimiser of a quadratic on the bounds") {
  quadratic_on_bound(NloptAlgorithm::nelder_mead);
}
TEST_CASE("NloptMinimizer: bobyqa finds the bounded minimiser of a quadratic on the bounds") {
  quadratic_on_bound(NloptAlgorithm::bobyqa);
}

TEST_CASE("NloptMinimizer: slsqp finds the minimum of Rosenbrock in 2-D and 5-D") {
  rosenbrock_n(NloptAlgorithm::slsqp, 2);
  rosenbrock_n(NloptAlgorithm::slsqp, 5);
}
TEST_CASE("NloptMinimizer: lbfgs finds the minimum of Rosenbrock in 2-D and 5-D") {
  rosenbrock_n(NloptAlgorithm::lbfgs, 2);
  rosenbrock_n(NloptAlgorithm::lbfgs, 5);
}
TEST_CASE("NloptMinimizer: nelder_mead finds the minimum of Rosenbrock in 2-D and 5-D") {
  rosenbrock_n(NloptAlgorithm::nelder_mead, 2);
  rosenbrock_n(NloptAlgorithm::nelder_mead, 5);
}
TEST_CASE("NloptMinimizer: bobyqa finds the minimum of Rosenbrock in 2-D and 5-D") {
  rosenbrock_n(NloptAlgorithm::bobyqa, 2);
  rosenbrock_n(NloptAlgorithm::bobyqa, 5);
}

TEST_CASE("NloptMinimizer: forward differences find the bounded minimiser of a quadratic") {
  for (const NloptAlgorithm a : {NloptAlgorithm::slsqp, NloptAlgorithm::lbfgs}) {
    CAPTURE(name_of(a));
    const BoxBounds b = box(3, -1, 2);
    auto f = checked(Quadratic{Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.3, -2, 5)}, b);
    NloptSettings s;
    s.algorithm = a;
    s.difference = FiniteDifference::forward;
    s.fd_relative_step = s.fd_absolute_step = 1.5e-8;
    const MinimizationResult r = NloptMinimizer(s).minimize(f, b, Eigen::Vector3d(0, 0, 2));
    CHECK((r.x - Eigen::Vector3d(0.3, -1, 2)).lpNorm<Eigen::Infinity>() < 1e-5);
    check_bookkeeping(r, f);
  }
}

TEST_CASE("NloptMinimizer: fixed variables stay fixed and cost no evaluations") {
  // The 3-D problem with x_1 fixed at 0.7 must run exactly as the 2-D problem without it.
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    BoxBounds b3 = box(3, -2, 2);
    b3.lower[1] = b3.upper[1] = 0.7;
    int moved = 0;
    auto f3 = checked(
        [&](const Eigen::VectorXd& x) {
          moved += x[1] != 0.7;
          return rosenbrock(Eigen::Vector2d(x[0], x[2])) + x[1];
        },
        b3);
    const BoxBounds b2 = box(2, -2, 2);
    auto f2 = checked([](const Eigen::VectorXd& x) { return rosenbrock(x) + 0.7; }, b2);
    const MinimizationResult r3 = NloptMinimizer(a).minimize(f3, b3, Eigen::Vector3d(-1.2, 5, 1));
    const MinimizationResult r2 = NloptMinimizer(a).minimize(f2, b2, Eigen::Vector2d(-1.2, 1));
    CHECK(moved == 0);
    CHECK(r3.x[1] == 0.7);
    CHECK(r3.evaluations == r2.evaluations);
    CHECK(r3.cost == r2.cost);
    CHECK(r3.x[0] == r2.x[0]);
    CHECK(r3.x[2] == r2.x[1]);
    check_bookkeeping(r3, f3);
  }
  // every variable fixed: the start, evaluated once
  const BoxBounds b{Eigen::Vector2d(1, 2), Eigen::Vector2d(1, 2)};
  auto f = checked(rosenbrock, b);
  const MinimizationResult r = NloptMinimizer().minimize(f, b, Eigen::Vector2d(0, 0));
  CHECK(r.x == Eigen::Vector2d(1, 2));
  CHECK(r.evaluations == 1);
  CHECK(r.stop == MinimizationStop::converged);
}

TEST_CASE("NloptMinimizer: a gradient costs 1 + 2 n evaluations central and 1 + n forward") {
  // L-BFGS asks for the gradient with every value, so every request is one gradient's worth
  for (const FiniteDifference d : {FiniteDifference::central, FiniteDifference::forward}) {
    const int per = d == FiniteDifference::central ? 1 + 2 * 4 : 1 + 4;
    const BoxBounds b = box(4, -2, 2);
    auto f = checked(rosenbrock, b);
    NloptSettings s;
    s.algorithm = NloptAlgorithm::lbfgs;
    s.difference = d;
    const MinimizationResult r = NloptMinimizer(s).minimize(f, b, Eigen::Vector4d(0, 0, 0, 0));
    CHECK(r.evaluations % per == 0);
    check_bookkeeping(r, f);
  }
}

TEST_CASE("NloptMinimizer: x0 outside the bounds is clamped into them") {
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    const BoxBounds b = box(2, -1, 1);
    auto f = checked([](const Eigen::VectorXd& x) { return (x - Eigen::Vector2d(0.5, 0.5)).squaredNorm(); }, b);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector2d(10, nan));
    CHECK((r.x - Eigen::Vector2d(0.5, 0.5)).norm() < 1e-4);
    check_bookkeeping(r, f);
  }
}

TEST_CASE("NloptMinimizer: a NaN cost counts as +infinity") {
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    const BoxBounds b = box(2, -1, 2);
    // NaN left of x = -0.5; the minimiser (1, 1) is well inside the defined part
    auto f = checked(
        [](const Eigen::VectorXd& x) {
          return x[0] < -0.5 ? std::numeric_limits<double>::quiet_NaN() : (x - Eigen::Vector2d(1, 1)).squaredNorm();
        },
        b);
    const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector2d(0, 0));
    CHECK(std::isfinite(r.cost));
    CHECK(r.cost <= 2);  // never worse than the start
    check_bookkeeping(r, f);
    // NaN everywhere: +infinity, no exception
    auto g = checked([](const Eigen::VectorXd&) { return std::numeric_limits<double>::quiet_NaN(); }, b);
    const MinimizationResult rg = NloptMinimizer(a).minimize(g, b, Eigen::Vector2d(0, 0));
    CHECK(rg.cost == std::numeric_limits<double>::infinity());
    CHECK(g.outside == 0);
    CHECK(rg.evaluations == g.calls);
  }
}

TEST_CASE("NloptMinimizer: max_evaluations is respected up to one gradient") {
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    const int n = 5, budget = 60;
    const BoxBounds b = box(n, -2, 2);
    auto f = checked(rosenbrock, b);
    NloptSettings s;
    s.algorithm = a;
    s.max_evaluations = budget;
    const MinimizationResult r = NloptMinimizer(s).minimize(f, b, Eigen::VectorXd::Zero(n));
    CHECK(r.stop == MinimizationStop::max_evaluations);
    CHECK(r.evaluations <= budget + 2 * n);
    CHECK(r.evaluations >= budget);
    check_bookkeeping(r, f);
  }
}

TEST_CASE("NloptMinimizer: the best point seen is returned when NLopt stops elsewhere") {
  // A cost with a narrow pit that a method may step over, and noise below its tolerance that makes
  // SLSQP's line search give up: whatever NLopt returns, the result is the lowest value evaluated.
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    const BoxBounds b = box(2, -3, 3);
    auto f = checked(
        [](const Eigen::VectorXd& x) {
          const double noise = 1e-9 * std::sin(1e7 * x[0]) * std::cos(3e6 * x[1]);
          return rosenbrock(x) + noise - 0.5 * std::exp(-1e4 * (x - Eigen::Vector2d(-1, 1)).squaredNorm());
        },
        b);
    const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector2d(-1.2, 1));
    check_bookkeeping(r, f);
  }
}

TEST_CASE("NloptMinimizer: NLopt's failures stop with the best point kept, the cost's own exceptions propagate") {
  // An infinite cost around the start but for the start itself: gradient methods get an infinite
  // gradient, NLopt fails; the start is kept.
  for (const NloptAlgorithm a : all_methods) {
    CAPTURE(name_of(a));
    const BoxBounds b = box(2, -1, 1);
    auto f = checked(
        [](const Eigen::VectorXd& x) {
          return x == Eigen::Vector2d(0.25, 0.25) ? 1.0 : std::numeric_limits<double>::infinity();
        },
        b);
    const MinimizationResult r = NloptMinimizer(a).minimize(f, b, Eigen::Vector2d(0.25, 0.25));
    CHECK(r.x == Eigen::Vector2d(0.25, 0.25));
    CHECK(r.cost == 1.0);
    check_bookkeeping(r, f);
  }
  const BoxBounds b = box(2, -1, 1);
  int calls = 0;
  const auto throwing = [&](const Eigen::VectorXd& x) {
    if (++calls == 5) throw std::domain_error("cost gave up");
    return x.squaredNorm();
  };
  CHECK_THROWS_AS((void)NloptMinimizer().minimize(throwing, b, Eigen::Vector2d(0.5, 0.5)), std::domain_error);
  CHECK_THROWS_AS((void)NloptMinimizer().minimize(throwing, box(3, 1, 0), Eigen::Vector3d(0, 0, 0)),
                  std::invalid_argument);
}

TEST_CASE("NloptMinimizer: nelder_mead stops on a tied simplex unless ftol is off") {
  // NLopt's quirk (see the header): in 1-D on a symmetric cost the simplex ties at 0.4 and 0.6
  const BoxBounds b = box(1, -2, 2);
  const auto f = [](const Eigen::VectorXd& x) { return (x[0] - 0.5) * (x[0] - 0.5); };
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(1, 1.0);
  NloptSettings s;
  s.algorithm = NloptAlgorithm::nelder_mead;
  const MinimizationResult tied = NloptMinimizer(s).minimize(f, b, x0);
  CHECK(std::abs(tied.x[0] - 0.5) > 0.05);  // documents the quirk; a fixed NLopt would fail here
  s.ftol_rel = s.ftol_abs = 0;
  const MinimizationResult r = NloptMinimizer(s).minimize(f, b, x0);
  CHECK(r.x[0] == doctest::Approx(0.5).epsilon(1e-6));
}

}  // namespace optimization_nlopt_minimizer_test
