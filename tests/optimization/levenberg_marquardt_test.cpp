// LevenbergMarquardt: Rosenbrock's valley as residuals, bounded linear least squares against their
// closed-form and NLopt solutions, and the guarantees: residuals only inside the bounds, every
// evaluation counted, the budget, fixed variables, a NaN start, a NaN residual.
#include "wbgrasp/optimization/levenberg_marquardt.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "checked_cost.hpp"
#include "wbgrasp/optimization/nlopt_minimizer.hpp"

namespace optimization_levenberg_marquardt_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::box;

namespace {

static_assert(LeastSquaresOptimizer<LevenbergMarquardt>);

// Residuals r = A x - b, counting calls and calls outside the bounds.
struct Linear {
  Eigen::MatrixXd A;
  Eigen::VectorXd b;
  BoxBounds bounds;
  int calls = 0, outside = 0;
  [[nodiscard]] Eigen::Index residual_count() const { return A.rows(); }
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    ++calls;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!(x[i] >= bounds.lower[i] && x[i] <= bounds.upper[i])) ++outside;
    r = A * x - b;
  }
  double operator()(const Eigen::VectorXd& x) { return (A * x - b).squaredNorm(); }
};

// Rosenbrock's valley 100 (y - x^2)^2 + (1 - x)^2 as residuals (10 (y - x^2), 1 - x).
struct Rosenbrock {
  int calls = 0;
  [[nodiscard]] static Eigen::Index residual_count() { return 2; }
  void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
    ++calls;
    r[0] = 10 * (x[1] - x[0] * x[0]);
    r[1] = 1 - x[0];
  }
};

}  // namespace

TEST_CASE("LevenbergMarquardt: Rosenbrock's valley from (-1.2, 1) to (1, 1), every evaluation counted") {
  Rosenbrock f;
  const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, box(2, -5, 5), Eigen::Vector2d(-1.2, 1));
  MESSAGE("evaluations " << r.evaluations << ", cost " << r.cost);
  CHECK(r.stop == MinimizationStop::converged);
  CHECK(r.x[0] == doctest::Approx(1).epsilon(1e-5));
  CHECK(r.x[1] == doctest::Approx(1).epsilon(1e-5));
  CHECK(r.cost < 1e-10);
  CHECK(r.evaluations == f.calls);
  CHECK(r.evaluations < 200);
  CHECK(r.method == "levenberg_marquardt");
}

TEST_CASE("LevenbergMarquardt: a diagonal least squares in a box converges to the clamped solution") {
  // r_i = a_i x_i - b_i: the minimiser is b_i / a_i clamped into [-1, 1]
  Linear f{Eigen::Vector4d(1, 2, 3, 4).asDiagonal(), Eigen::Vector4d(0.5, 6, -9, 2), box(4, -1, 1)};
  const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, f.bounds, Eigen::Vector4d::Zero());
  CHECK(f.outside == 0);
  CHECK(r.evaluations == f.calls);
  CHECK(r.x[0] == doctest::Approx(0.5).epsilon(1e-6));
  CHECK(r.x[1] == doctest::Approx(1.0));
  CHECK(r.x[2] == doctest::Approx(-1.0));
  CHECK(r.x[3] == doctest::Approx(0.5).epsilon(1e-6));
}

TEST_CASE("LevenbergMarquardt: a coupled bounded least squares agrees with NLopt's SLSQP on the same cost") {
  Eigen::MatrixXd A(6, 3);
  A << 1, 2, 0, 0, 1, 1, 3, -1, 2, 1, 1, 1, -2, 0, 1, 0.5, 0.5, -1;
  Eigen::VectorXd b(6);
  b << 1, -2, 4, 0.5, 3, -1;
  // the box: 2 on either side of the unconstrained solution, but x_0's upper bound 0.3 short of it
  const Eigen::Vector3d free = (A.transpose() * A).ldlt().solve(A.transpose() * b);
  BoxBounds bounds{free.array() - 2.0, free.array() + 2.0};
  bounds.upper[0] = free[0] - 0.3;
  Linear f{A, b, bounds};
  const MinimizationResult lm = LevenbergMarquardt().minimize_residuals(f, bounds, Eigen::Vector3d(0, 0, 1));
  NloptSettings ns;
  ns.algorithm = NloptAlgorithm::slsqp;
  ns.xtol_rel = 1e-12;
  const MinimizationResult sq = NloptMinimizer(ns).minimize(f, bounds, Eigen::Vector3d(0, 0, 1));
  MESSAGE("LM " << lm.cost << " in " << lm.evaluations << ", SLSQP " << sq.cost << " in " << sq.evaluations);
  CHECK(f.outside == 0);
  CHECK(lm.cost == doctest::Approx(sq.cost).epsilon(1e-6));
  CHECK((lm.x - sq.x).norm() < 1e-4);
  // the bound binds: x_0 at it, the cost above the unconstrained minimum
  CHECK(lm.x[0] == doctest::Approx(bounds.upper[0]).epsilon(1e-9));
  CHECK(lm.cost > (A * free - b).squaredNorm() + 1e-6);
}

TEST_CASE("LevenbergMarquardt: the budget, fixed variables, a NaN start and NaN residuals") {
  SUBCASE("the budget is kept to within one Jacobian") {
    Rosenbrock f;
    LevenbergMarquardtSettings s;
    s.max_evaluations = 7;
    const MinimizationResult r = LevenbergMarquardt(s).minimize_residuals(f, box(2, -5, 5), Eigen::Vector2d(-1.2, 1));
    CHECK(r.stop == MinimizationStop::max_evaluations);
    CHECK(r.evaluations <= 7 + 2);
    CHECK(r.cost <= 24.2 + 1e-12);  // never worse than the start's (4.4^2 + 2.2^2)
  }
  SUBCASE("a variable with equal bounds stays there and costs no probes") {
    Linear f{Eigen::Matrix2d::Identity(), Eigen::Vector2d(3, 4),
             BoxBounds{Eigen::Vector2d(-5, 1), Eigen::Vector2d(5, 1)}};
    const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, f.bounds, Eigen::Vector2d(0, 1));
    CHECK(r.x[1] == 1.0);
    CHECK(r.x[0] == doctest::Approx(3).epsilon(1e-6));
  }
  SUBCASE("all variables fixed: the start, evaluated once") {
    Linear f{Eigen::Matrix2d::Identity(), Eigen::Vector2d(3, 4), box(2, 1, 1)};
    const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, f.bounds, Eigen::Vector2d(1, 1));
    CHECK(r.evaluations == 1);
    CHECK(r.cost == doctest::Approx(13));
  }
  SUBCASE("a NaN start entry is taken at its lower bound") {
    Linear f{Eigen::Matrix2d::Identity(), Eigen::Vector2d(0.5, 0.5), box(2, 0, 1)};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, f.bounds, Eigen::Vector2d(nan, 0.2));
    CHECK(f.outside == 0);
    CHECK(r.x[0] == doctest::Approx(0.5).epsilon(1e-6));
  }
  SUBCASE("a NaN residual beyond x = 1 is a wall the steps retreat from") {
    struct Walled {
      [[nodiscard]] static Eigen::Index residual_count() { return 1; }
      void residuals(const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        r[0] = x[0] > 1 ? std::numeric_limits<double>::quiet_NaN() : x[0] - 3;
      }
    } f;
    const MinimizationResult r = LevenbergMarquardt().minimize_residuals(f, box(1, -5, 5), Eigen::VectorXd::Zero(1));
    CHECK(std::isfinite(r.cost));
    CHECK(r.x[0] <= 1.0);
    CHECK(r.x[0] > 0.5);
  }
}

}  // namespace optimization_levenberg_marquardt_test
