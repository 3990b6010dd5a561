// wbgrasp: the optimiser customisation point: minimise a cost over a box-bounded vector.
//
// Keyframe adjustment (7.1) runs several methods on the same cost and keeps the lowest value; the
// grasp controller (7.4) minimises twice per control period; coefficient learning (6.6) anneals.
// Each is written against this concept, so a user may bring their own method (CMA-ES, a
// problem-specific Gauss-Newton) as a model of it. The project's models are in optimization/:
// NLopt's gradient-based and derivative-free local methods and a simulated annealer. Costs that are
// sums of squares (the grasp controller's two phases) may also offer their residuals
// (ResidualFunction) to a LeastSquaresOptimizer: Levenberg-Marquardt in optimization/.
//
// Optimisers work in double: the costs they minimise come from forward kinematics and collision
// queries evaluated in double, and NLopt is double only.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>

namespace wbgrasp {

/// Box bounds of a minimisation: lower[i] <= x[i] <= upper[i] (equal bounds fix a variable;
/// +-infinity leaves one side open where the method allows it).
struct BoxBounds {
  Eigen::VectorXd lower;
  Eigen::VectorXd upper;
};

/// Why a minimisation stopped.
enum class MinimizationStop : std::uint8_t {
  converged,        ///< the method's own tolerance was met
  max_evaluations,  ///< the evaluation budget ran out
  stopped,          ///< the cost asked to stop, or the method could not go on (the best point is kept)
};

/// What a minimisation found: the best point seen (within the bounds), its cost, the cost
/// evaluations it took (finite-difference gradients included) and why it stopped.
struct MinimizationResult {
  Eigen::VectorXd x;
  double cost = 0;
  int evaluations = 0;
  MinimizationStop stop = MinimizationStop::converged;
  std::string method;  ///< the optimiser's name(), for reports
};

/// A cost: double f(const Eigen::VectorXd& x), called only with x inside the bounds.
template <class F>
concept CostFunction = std::invocable<F&, const Eigen::VectorXd&> &&
                       std::convertible_to < std::invoke_result_t<F&, const Eigen::VectorXd&>,
double > ;

namespace detail {
/// The least a cost offers, for checking optimisers against the concept.
struct CostArchetype {
  double operator()(const Eigen::VectorXd&) const { return 0; }
};
}  // namespace detail

/// An optimiser: `o.minimize(f, bounds, x0)` returns the best point it found from x0 (x0 inside
/// the bounds), never a point outside them; `o.name()` names the method for reports. Models take
/// any CostFunction; the concept checks them with the archetype cost F.
template <class O, class F = detail::CostArchetype>
concept Optimizer = CostFunction<F> &&
    requires(O& o, const O& co, F& f, const BoxBounds& b, const Eigen::VectorXd& x0) {
  { o.minimize(f, b, x0) } -> std::convertible_to<MinimizationResult>;
  { co.name() } -> std::convertible_to<std::string_view>;
};

/// A least-squares cost: `f.residual_count()` residuals, filled by `f.residuals(x, r)` (r sized
/// residual_count() by the caller); its cost is |r|^2. Called only with x inside the bounds.
template <class F>
concept ResidualFunction = requires(F& f, const Eigen::VectorXd& x, Eigen::VectorXd& r) {
  { f.residual_count() } -> std::convertible_to<Eigen::Index>;
  f.residuals(x, r);
};

namespace detail {
/// The least a least-squares cost offers, for checking optimisers against the concept.
struct ResidualArchetype {
  [[nodiscard]] Eigen::Index residual_count() const { return 0; }
  void residuals(const Eigen::VectorXd&, Eigen::VectorXd&) const {}
};
}  // namespace detail

/// A least-squares optimiser: `o.minimize_residuals(f, bounds, x0)` returns the best point it
/// found from x0 for the cost |r|^2, never a point outside the bounds (the grasp controller's
/// phases are sums of squares, control/grasp_controller.hpp; optimization/levenberg_marquardt.hpp
/// is the project's model).
template <class O, class F = detail::ResidualArchetype>
concept LeastSquaresOptimizer = ResidualFunction<F> &&
    requires(O& o, const O& co, F& f, const BoxBounds& b, const Eigen::VectorXd& x0) {
  { o.minimize_residuals(f, b, x0) } -> std::convertible_to<MinimizationResult>;
  { co.name() } -> std::convertible_to<std::string_view>;
};

}  // namespace wbgrasp
