// wbgrasp: LevenbergMarquardt, a box-bounded least-squares minimiser (Levenberg 1944; Marquardt
// 1963; the scaled damping of Moré 1978) on a finite-difference Jacobian: a model of
// LeastSquaresOptimizer (concepts/optimizer.hpp).
//
// Why it exists: the grasp controller (7.4) minimises two costs every 20 ms control period, and
// both are sums of squares of smooth residuals of 14 arm angles (control/grasp_controller.hpp).
// L-BFGS on forward-difference gradients with a 300-evaluation budget never converged there (each
// period spent both budgets, and the unconverged targets jittered from period to period, so that
// scenes did not settle). Gauss-Newton's model of such a cost is its curvature, so a handful of
// Jacobians (15 evaluations each) converge.
//
// The method, per iteration at x with residuals r (cost f = |r|^2):
//   1. J by forward differences, h_i = max(fd_relative_step |x_i|, fd_absolute_step), backward at
//      the upper bound (n evaluations for n free variables);
//   2. the active set: a variable at a bound whose gradient g = J^T r pushes it out stays fixed;
//   3. the step: (J^T J + lambda D) d = -g over the free variables, D = diag(J^T J) floored at
//      1e-9 times its largest entry (scale invariance, Moré), then x' = clamp(x + d) (a projected
//      step);
//   4. accepted when f(x') < f(x): lambda shrinks by 3; rejected: lambda grows by 4 and step 3 is
//      solved again without a new Jacobian.
// It stops when a step changes the cost by less than ftol_rel relatively, or moves every x_i by
// less than xtol_rel relatively (x_i near 0: absolutely), when the projected gradient is below
// gtol, when lambda exceeds 1e12 (no step lowers the cost: converged to roundoff), or when the
// budget runs out (evaluations <= max_evaluations + one Jacobian's probes). The result is the best
// point evaluated.
//
// Complexity per iteration: n + 1 evaluations of the residuals, O(m n^2) for J^T J (m residuals)
// and O(n^3) for the Cholesky solve; for the controller's 14 variables and ~100 residuals the
// linear algebra is a few microseconds against the evaluations' forward kinematics.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string_view>
#include <vector>

#include "wbgrasp/concepts/optimizer.hpp"

namespace wbgrasp {

/// Settings of LevenbergMarquardt. A tolerance <= 0 is disabled.
struct LevenbergMarquardtSettings {
  int max_evaluations = 200;     ///< residual evaluations, FD probes included
  double ftol_rel = 1e-6;        ///< stop when an accepted step lowers the cost by less than this, relatively
  double xtol_rel = 1e-7;        ///< stop when a step moves every x_i by less than this relatively (absolutely near 0)
  double gtol = 1e-10;           ///< stop when the projected gradient's largest entry is below this
  double initial_lambda = 1e-3;  ///< the damping's start, relative to diag(J^T J)
  double fd_relative_step = 1e-7;  ///< h_i = max(fd_relative_step |x_i|, fd_absolute_step)
  double fd_absolute_step = 1e-7;
};

/// Levenberg-Marquardt on box bounds (file comment).
class LevenbergMarquardt {
 public:
  explicit LevenbergMarquardt(LevenbergMarquardtSettings s = {}) : s_(s) {}

  [[nodiscard]] static std::string_view name() { return "levenberg_marquardt"; }
  [[nodiscard]] const LevenbergMarquardtSettings& settings() const { return s_; }

  /// Minimises |f.residuals(x)|^2 from x0 (clamped into the bounds; a NaN entry becomes the
  /// lower bound, or 0 when unbounded) within the bounds. A NaN residual makes its point's cost
  /// +infinity (rejected as a step). An exception thrown by f propagates.
  template <ResidualFunction F>
  MinimizationResult minimize_residuals(F& f, const BoxBounds& b, const Eigen::VectorXd& x0) const {
    const Eigen::Index n = x0.size();
    const Eigen::Index m = f.residual_count();
    MinimizationResult out;
    out.method = std::string(name());
    Eigen::VectorXd x(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      double v = x0[i];
      if (std::isnan(v)) v = std::isfinite(b.lower[i]) ? b.lower[i] : 0.0;
      x[i] = std::clamp(v, b.lower[i], b.upper[i]);
    }
    Eigen::VectorXd r(m), r_try(m);
    auto cost_of = [&](const Eigen::VectorXd& at, Eigen::VectorXd& res) {
      res.resize(m);
      f.residuals(at, res);
      ++out.evaluations;
      const double c = res.squaredNorm();
      return std::isnan(c) ? std::numeric_limits<double>::infinity() : c;
    };
    double cost = cost_of(x, r);
    out.x = x;
    out.cost = cost;
    std::vector<Eigen::Index> free;
    for (Eigen::Index i = 0; i < n; ++i)
      if (b.lower[i] < b.upper[i]) free.push_back(i);
    if (free.empty() || !std::isfinite(cost)) {
      out.stop = free.empty() ? MinimizationStop::converged : MinimizationStop::stopped;
      return out;
    }
    Eigen::MatrixXd J(m, n);
    double lambda = s_.initial_lambda;
    while (true) {
      if (out.evaluations >= s_.max_evaluations) {
        out.stop = MinimizationStop::max_evaluations;
        break;
      }
      jacobian(cost_of, b, free, x, r, J, r_try);
      const Model model = gauss_newton_model(J, r, x, b, free);
      if (model.active.empty() || model.gmax < s_.gtol) {
        out.stop = MinimizationStop::converged;
        break;
      }
      if (const auto stop = damped_step(cost_of, model, b, x, r, cost, lambda, out.evaluations, r_try)) {
        out.stop = *stop;
        break;
      }
    }
    out.x = x;
    out.cost = cost;
    return out;
  }

 private:
  /// The Gauss-Newton model over the active variables (step 2 of the file comment).
  struct Model {
    std::vector<Eigen::Index> active;  ///< the free variables not pinned at a bound
    Eigen::MatrixXd A;                 ///< J^T J over them
    Eigen::VectorXd g;                 ///< J^T r over them
    Eigen::VectorXd D;                 ///< diag(A), floored (the damping's scale)
    double gmax = 0;                   ///< the largest |g|
  };

  /// Step 1: J by forward differences at x (residuals r), backward at the upper bound.
  template <class Eval>
  void jacobian(Eval& cost_of, const BoxBounds& b, const std::vector<Eigen::Index>& free, Eigen::VectorXd& x,
                const Eigen::VectorXd& r, Eigen::MatrixXd& J, Eigen::VectorXd& scratch) const {
    J.setZero();
    for (Eigen::Index i : free) {
      const double xi = x[i];
      double h = std::max(s_.fd_relative_step * std::abs(xi), s_.fd_absolute_step);
      h = std::min(h, (b.upper[i] - b.lower[i]) / 2);
      const double x1 = xi + h <= b.upper[i] ? xi + h : xi - h;
      x[i] = x1;
      cost_of(x, scratch);
      x[i] = xi;
      J.col(i) = (scratch - r) / (x1 - xi);
    }
  }

  /// Step 2: the active set and the normal equations over it.
  [[nodiscard]] static Model gauss_newton_model(const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                                                const Eigen::VectorXd& x, const BoxBounds& b,
                                                const std::vector<Eigen::Index>& free) {
    const Eigen::VectorXd g = J.transpose() * r;
    Model m;
    for (Eigen::Index i : free) {
      const bool pinned = (x[i] <= b.lower[i] && g[i] > 0) || (x[i] >= b.upper[i] && g[i] < 0);
      if (pinned) continue;
      m.active.push_back(i);
      m.gmax = std::max(m.gmax, std::abs(g[i]));
    }
    const auto k = static_cast<Eigen::Index>(m.active.size());
    m.A.resize(k, k);
    m.g.resize(k);
    for (Eigen::Index a = 0; a < k; ++a) {
      const Eigen::Index i = m.active[static_cast<std::size_t>(a)];
      m.g[a] = g[i];
      for (Eigen::Index c = 0; c < k; ++c) m.A(a, c) = J.col(i).dot(J.col(m.active[static_cast<std::size_t>(c)]));
    }
    m.D = m.A.diagonal();
    if (k > 0) m.D = m.D.cwiseMax(std::max(1e-9 * m.D.maxCoeff(), 1e-300));
    return m;
  }

  /// Steps 3-4: damped steps until one lowers the cost (x, r, cost and lambda updated); the stop
  /// when the minimisation ends here, nullopt to go on with a new Jacobian.
  template <class Eval>
  std::optional<MinimizationStop> damped_step(Eval& cost_of, const Model& m, const BoxBounds& b, Eigen::VectorXd& x,
                                              Eigen::VectorXd& r, double& cost, double& lambda, const int& evaluations,
                                              Eigen::VectorXd& r_try) const {
    while (true) {
      if (lambda > 1e12) return MinimizationStop::converged;
      if (evaluations >= s_.max_evaluations) return MinimizationStop::max_evaluations;
      Eigen::MatrixXd M = m.A;
      M.diagonal() += lambda * m.D;
      const Eigen::VectorXd d = M.ldlt().solve(-m.g);
      Eigen::VectorXd x_try = x;
      bool moved = false;
      for (std::size_t a = 0; a < m.active.size(); ++a) {
        const Eigen::Index i = m.active[a];
        x_try[i] = std::clamp(x[i] + d[static_cast<Eigen::Index>(a)], b.lower[i], b.upper[i]);
        if (std::abs(x_try[i] - x[i]) > s_.xtol_rel * std::max(std::abs(x[i]), 1.0)) moved = true;
      }
      if (!moved) return MinimizationStop::converged;
      const double c = cost_of(x_try, r_try);
      if (!(c < cost)) {
        lambda *= 4;
        continue;
      }
      const double drop = cost - c;
      x = x_try;
      r = r_try;
      cost = c;
      lambda = std::max(lambda / 3, 1e-12);
      if (drop < s_.ftol_rel * std::max(cost, 1e-300)) return MinimizationStop::converged;
      return std::nullopt;
    }
  }

  LevenbergMarquardtSettings s_;
};

}  // namespace wbgrasp
