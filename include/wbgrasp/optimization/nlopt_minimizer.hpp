// wbgrasp: NloptMinimizer, a model of Optimizer on NLopt's local methods (Johnson, The NLopt
// nonlinear-optimization package): SLSQP (Kraft 1988) and L-BFGS (Nocedal 1980; Liu, Nocedal 1989)
// on finite-difference gradients, Nelder-Mead's downhill simplex (Nelder, Mead 1965) and BOBYQA
// (Powell 2009) without gradients. The only header of the core that includes <nlopt.hpp>.
//
// Thesis use: keyframe adjustment (7.1) minimises each keyframe's cost with "CFSQP, downhill
// simplex and simulated annealing, keeping the lowest"; CFSQP is not free software, SLSQP is the
// sequential quadratic programming method in its place, Nelder-Mead is the downhill simplex
// (optimization/simulated_annealing.hpp has the annealer). The grasp controller (7.4) minimises
// twice per control period.
//
// What the wrapper adds to NLopt, and why:
// - The cost is only ever called inside the bounds. x0 is clamped into them (a NaN entry becomes 0,
//   clamped); NLopt's points are clamped too (against roundoff); finite-difference probes are
//   placed inside them (below).
// - Fixed variables (lower == upper) are removed from the vector NLopt sees: they stay exactly at
//   their bound and cost no gradient probes (NLopt 2.7.1 itself keeps lb == ub variables fixed in
//   all four methods, but would probe them). With no free variable the start is evaluated once and
//   returned (converged).
// - The result is the best point ever evaluated (FD probes included), tracked here: NLopt's own x
//   is not always that when it stops with roundoff_limited or forced_stop.
// - NLopt's exceptions (roundoff_limited, forced_stop, std::invalid_argument for a start it
//   rejects, std::runtime_error for a generic failure, std::bad_alloc) become
//   MinimizationStop::stopped with the best point kept; none propagates. An exception thrown by the
//   cost itself does propagate, unchanged, after NLopt has been stopped cleanly.
// - A NaN cost is treated as +infinity (NLopt's methods then retreat from it or stop; the best
//   point is still kept).
// - evaluations counts every call of the cost, FD probes included. The budget max_evaluations is
//   checked before each of NLopt's requests: a gradient request that starts under budget runs to
//   its end, so evaluations <= max_evaluations + one gradient's probes. Our budget stops NLopt with
//   a forced stop, which L-BFGS reports as a generic failure: the stop is read from our own count.
//
// An NLopt quirk worth knowing: Nelder-Mead's ftol test compares the simplex's vertex values, so a
// simplex whose vertices tie (in 1-D on a cost symmetric about the minimiser: (x - 0.5)^2 from
// x0 = 1 stops at 0.4 after 6 evaluations) "converges" where it is; ftol_rel = ftol_abs = 0 leaves
// the stop to xtol_rel and the budget.
//
// Finite differences (slsqp, lbfgs): per free variable i a step h_i = max(fd_relative_step |x_i|,
// fd_absolute_step), shrunk to a quarter (central) or half (forward) of the variable's range.
// Central: (f(x + h) - f(x - h)) / 2h, second order, 2 evaluations per free variable; where x - h or
// x + h would leave the box, the one-sided second-order stencil (-3 f(x) + 4 f(x +- h) - f(x +- 2h)) /
// +-2h, inward (backward at the upper bound), also 2 evaluations. Forward: (f(x + h) - f(x)) / h,
// first order, 1 evaluation per free variable, backward at the upper bound. So a gradient costs
// 1 + 2 n_free evaluations (central) or 1 + n_free (forward), n_free the number of free variables.
// The default steps (6e-6, about the cube root of machine epsilon) suit central differences; for
// forward ones about 1.5e-8 (the square root) is the usual choice.
//
// Complexity: per evaluation the cost plus NLopt's own work (SLSQP O(n^3) per iteration for its
// quadratic subproblem, L-BFGS O(m n), Nelder-Mead O(n), BOBYQA O(n^2) to O(n^4) per iteration).
#pragma once

#include <nlopt.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "wbgrasp/concepts/optimizer.hpp"

namespace wbgrasp {

/// The NLopt methods NloptMinimizer offers.
enum class NloptAlgorithm : std::uint8_t {
  slsqp,        ///< NLOPT_LD_SLSQP, finite-difference gradients
  lbfgs,        ///< NLOPT_LD_LBFGS, finite-difference gradients
  nelder_mead,  ///< NLOPT_LN_NELDERMEAD, derivative-free
  bobyqa,       ///< NLOPT_LN_BOBYQA, derivative-free (quadratic models)
};

[[nodiscard]] constexpr std::string_view name_of(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::slsqp:
      return "nlopt_slsqp";
    case NloptAlgorithm::lbfgs:
      return "nlopt_lbfgs";
    case NloptAlgorithm::nelder_mead:
      return "nlopt_nelder_mead";
    case NloptAlgorithm::bobyqa:
      return "nlopt_bobyqa";
  }
  return "nlopt";
}

/// How finite-difference gradients are taken (see the header).
enum class FiniteDifference : std::uint8_t {
  central,  ///< second order, 2 evaluations per free variable
  forward,  ///< first order, 1 evaluation per free variable
};

/// Settings of NloptMinimizer. A tolerance <= 0 is disabled.
struct NloptSettings {
  NloptAlgorithm algorithm = NloptAlgorithm::slsqp;
  int max_evaluations = 2000;  ///< cost evaluations, FD probes included (see the header)
  double xtol_rel = 1e-8;      ///< stop when a step changes every free x_i by less than this, relatively
  double ftol_rel = 1e-12;     ///< stop when a step changes the cost by less than this, relatively
  double ftol_abs = 0;         ///< ... or absolutely
  /// Nelder-Mead's and BOBYQA's initial step: this fraction of each free variable's bound range
  /// (a variable with an infinite range: this fraction of max(|x0_i|, 1)).
  double initial_step = 0.1;
  FiniteDifference difference = FiniteDifference::central;
  double fd_relative_step = 6e-6;  ///< h_i = max(fd_relative_step |x_i|, fd_absolute_step)
  double fd_absolute_step = 6e-6;
};

namespace detail {

/// The problem NLopt sees: the free variables of the full vector, the cost, the best point, the count.
template <class F>
struct NloptProblem {
  F& f;
  const BoxBounds& bounds;
  const NloptSettings& settings;
  const std::vector<Eigen::Index>& free;
  Eigen::VectorXd x;  ///< the full vector of the point being evaluated (fixed entries stay put)
  Eigen::VectorXd best_x;
  double best_f = std::numeric_limits<double>::infinity();
  int evaluations = 0;
  bool budget_hit = false;
  std::exception_ptr cost_error;

  NloptProblem(F& cost, const BoxBounds& b, const NloptSettings& s, const std::vector<Eigen::Index>& fr,
               const Eigen::VectorXd& start)
      : f(cost), bounds(b), settings(s), free(fr), x(start) {}

  /// The cost at the current x (NaN as +infinity), counted, best point tracked.
  double evaluate() {
    ++evaluations;
    double v = static_cast<double>(f(std::as_const(x)));
    if (std::isnan(v)) v = std::numeric_limits<double>::infinity();
    if (v < best_f || best_x.size() == 0) best_f = v, best_x = x;
    return v;
  }

  /// The partial derivative along free variable k at the current x, whose cost is f0.
  double derivative(std::size_t k, double f0) {
    const Eigen::Index i = free[k];
    const double lo = bounds.lower[i], hi = bounds.upper[i], xi = x[i];
    const double range = hi - lo;
    double h = std::max(settings.fd_relative_step * std::abs(xi), settings.fd_absolute_step);
    const auto at = [&](double v) {
      x[i] = v;
      const double r = evaluate();
      x[i] = xi;
      return r;
    };
    double g = 0;
    if (settings.difference == FiniteDifference::central) {
      h = std::min(h, range / 4);
      const double xm = xi - h, xp = xi + h;
      if (xm >= lo && xp <= hi) {
        const double fp = at(xp), fm = at(xm);
        g = (fp - fm) / (xp - xm);
      } else {
        // one-sided second order, inward: x + 2h fits on one side since h <= range / 4
        const double s = xi + 2 * h <= hi ? 1.0 : -1.0;
        const double x1 = xi + s * h, x2 = xi + 2 * s * h;
        const double f1 = at(x1), f2 = at(x2);
        g = (-3 * f0 + 4 * f1 - f2) / (x2 - xi);
      }
    } else {
      h = std::min(h, range / 2);
      const double x1 = xi + h <= hi ? xi + h : xi - h;
      g = (at(x1) - f0) / (x1 - xi);
    }
    return g;
  }

  /// NLopt's objective: z the free variables, grad (may be null) their gradient.
  double operator()(unsigned n, const double* z, double* grad) {
    if (evaluations >= settings.max_evaluations) {
      budget_hit = true;
      throw nlopt::forced_stop();
    }
    for (unsigned k = 0; k < n; ++k) {
      const Eigen::Index i = free[k];
      if (std::isnan(z[k])) throw nlopt::roundoff_limited();
      x[i] = std::clamp(z[k], bounds.lower[i], bounds.upper[i]);
    }
    try {
      const double f0 = evaluate();
      if (grad != nullptr)
        for (unsigned k = 0; k < n; ++k) grad[k] = derivative(k, f0);
      return f0;
    } catch (...) {
      cost_error = std::current_exception();
      throw nlopt::forced_stop();
    }
  }

  static double call(unsigned n, const double* z, double* grad, void* self) {
    return (*static_cast<NloptProblem*>(self))(n, z, grad);
  }
};

inline nlopt::algorithm to_nlopt(NloptAlgorithm a) {
  switch (a) {
    case NloptAlgorithm::slsqp:
      return nlopt::LD_SLSQP;
    case NloptAlgorithm::lbfgs:
      return nlopt::LD_LBFGS;
    case NloptAlgorithm::nelder_mead:
      return nlopt::LN_NELDERMEAD;
    case NloptAlgorithm::bobyqa:
      return nlopt::LN_BOBYQA;
  }
  return nlopt::LN_NELDERMEAD;
}

}  // namespace detail

/// A model of Optimizer on one of NLopt's local methods (settings.algorithm); see the header for
/// what it guarantees beyond NLopt. Stops: converged for NLopt's success codes (ftol, xtol,
/// stopval), max_evaluations for its budget (NLopt's maxeval or ours), stopped for everything else.
class NloptMinimizer {
 public:
  NloptSettings settings;

  NloptMinimizer() = default;
  explicit NloptMinimizer(const NloptSettings& s) : settings(s) {}
  explicit NloptMinimizer(NloptAlgorithm a) { settings.algorithm = a; }

  [[nodiscard]] std::string_view name() const { return name_of(settings.algorithm); }

  /// Minimise f over the box b from x0. Throws std::invalid_argument when the sizes of b and x0
  /// differ or a bound is NaN or lower > upper (no point to evaluate); a cost's exceptions propagate.
  template <CostFunction F>
  [[nodiscard]] MinimizationResult minimize(F&& f, const BoxBounds& b, const Eigen::VectorXd& x0) const {
    const Eigen::Index n = x0.size();
    if (b.lower.size() != n || b.upper.size() != n)
      throw std::invalid_argument("NloptMinimizer: bounds and x0 differ in size");
    std::vector<Eigen::Index> free;
    Eigen::VectorXd start(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double lo = b.lower[i], hi = b.upper[i];
      if (std::isnan(lo) || std::isnan(hi) || lo > hi)
        throw std::invalid_argument("NloptMinimizer: bound " + std::to_string(i) + " is NaN or lower > upper");
      start[i] = std::clamp(std::isnan(x0[i]) ? 0.0 : x0[i], lo, hi);
      if (lo < hi) free.push_back(i);
    }
    detail::NloptProblem<std::remove_reference_t<F>> p(f, b, settings, free, start);
    MinimizationResult r;
    r.method = std::string(name());
    r.stop = MinimizationStop::converged;
    if (!free.empty()) {
      const auto m = static_cast<unsigned>(free.size());
      std::vector<double> z(m), lo(m), hi(m), dx(m);
      for (unsigned k = 0; k < m; ++k) {
        const Eigen::Index i = free[k];
        z[k] = start[i], lo[k] = b.lower[i], hi[k] = b.upper[i];
        const double range = hi[k] - lo[k];
        dx[k] = std::isfinite(range) ? settings.initial_step * range
                                     : settings.initial_step * std::max(std::abs(z[k]), 1.0);
      }
      try {
        nlopt::opt opt(detail::to_nlopt(settings.algorithm), m);
        opt.set_lower_bounds(lo);
        opt.set_upper_bounds(hi);
        opt.set_min_objective(&detail::NloptProblem<std::remove_reference_t<F>>::call, &p);
        opt.set_maxeval(std::max(settings.max_evaluations, 1));
        opt.set_xtol_rel(settings.xtol_rel);
        opt.set_ftol_rel(settings.ftol_rel);
        opt.set_ftol_abs(settings.ftol_abs);
        if (settings.algorithm == NloptAlgorithm::nelder_mead || settings.algorithm == NloptAlgorithm::bobyqa)
          opt.set_initial_step(dx);
        double fz = 0;
        const nlopt::result res = opt.optimize(z, fz);
        r.stop = res == nlopt::MAXEVAL_REACHED || res == nlopt::MAXTIME_REACHED ? MinimizationStop::max_evaluations
                                                                                : MinimizationStop::converged;
      } catch (const std::exception&) {  // forced_stop, roundoff_limited, invalid_argument, runtime_error, bad_alloc
        // our budget stops NLopt by a forced stop, which some methods (L-BFGS) report as another failure
        r.stop = p.budget_hit ? MinimizationStop::max_evaluations : MinimizationStop::stopped;
      }
      if (p.cost_error) std::rethrow_exception(p.cost_error);
    }
    if (p.evaluations == 0) {  // no free variable, or NLopt gave up before its first request
      p.x = start;
      p.evaluate();
    }
    r.x = p.best_x;
    r.cost = p.best_f;
    r.evaluations = p.evaluations;
    return r;
  }
};

}  // namespace wbgrasp
