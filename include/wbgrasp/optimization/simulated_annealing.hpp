// wbgrasp: simulated annealing: a generic `anneal` over any state with a caller's move, and
// SimulatedAnnealer, a model of Optimizer over box-bounded vectors (Kirkpatrick, Gelatt, Vecchi
// 1983, with the Metropolis accept test).
//
// Thesis use: keyframe adjustment (7.1) minimises each keyframe's cost with "CFSQP, downhill
// simplex and simulated annealing, keeping the lowest"; SimulatedAnnealer is the third of those
// (NloptMinimizer's SLSQP and Nelder-Mead are the other two). Coefficient learning (6.6,
// adaptation/quality.hpp's learn_coefficients) runs `anneal` with a multiplicative move of its own.
//
// The schedule: `iterations` moves; move k (0-based) runs at the temperature
//   T_k = scale * T0 * (T1 / T0)^(k / (iterations - 1)),  scale = max(|f(start)|, scale_floor),
// geometric cooling from T0 to T1, both relative to the starting cost so that one schedule suits
// costs of any magnitude (a start whose cost is not finite uses scale 1). A neighbour of cost f is
// accepted when f <= f_cur, or else when u < exp(-(f - f_cur) / T_k) for u uniform in [0, 1) (that
// draw is made only when f > f_cur). The best state ever accepted is returned; since a state
// cheaper than the best is always accepted, that is the best state ever evaluated. A NaN cost
// counts as +infinity (never accepted over a finite one). Deterministic for the random stream's
// seed: every draw comes from it, in a fixed order (the move's draws, then the accept test's).
// Complexity: iterations + 1 cost evaluations and moves; memory O(1) states.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "wbgrasp/concepts/optimizer.hpp"
#include "wbgrasp/detail/splitmix.hpp"

namespace wbgrasp {

/// The cooling schedule of `anneal` (temperatures relative to the starting cost, see the header).
template <std::floating_point S>
struct AnnealScheduleTpl {
  int iterations = 10000;         ///< moves, one cost evaluation each (the start is one more)
  S initial_temperature = S(1);   ///< T0, a fraction of max(|f(start)|, scale_floor)
  S final_temperature = S(1e-4);  ///< T1, the same fraction, at the last move
  S scale_floor = S(1e-6);        ///< the temperature scale never drops below this
};
using AnnealSchedule = AnnealScheduleTpl<double>;

/// What `anneal` found: the best state seen and its cost, the start's cost, and the run's counts.
template <class State, std::floating_point S>
struct AnnealOutcome {
  State best;
  S best_cost{};
  S initial_cost{};
  int accepted = 0;    ///< moves accepted
  int iterations = 0;  ///< moves made (each one cost evaluation)
};

/// A random stream `anneal` can draw from: uniform() in [0, 1). detail::SplitMix is one.
template <class R>
concept AnnealRandom = requires(R& r) {
  { r.uniform() } -> std::convertible_to<double>;
};

/// Simulated annealing from `start`: `cost(state)` returns a value convertible to S;
/// `move(state, rng)` returns a neighbour of a state (a State), drawing what it needs from `rng`.
/// Template parameters: State any copyable type; S the cost's floating-point type.
/// Complexity: schedule.iterations + 1 evaluations of cost, schedule.iterations of move.
template <class State, class Cost, class Move, std::floating_point S, AnnealRandom Rng>
requires std::invocable<Cost&, const State&> && std::convertible_to<std::invoke_result_t<Cost&, const State&>, S> &&
    std::invocable<Move&, const State&, Rng&> &&
    std::convertible_to<std::invoke_result_t<Move&, const State&, Rng&>, State>
[[nodiscard]] AnnealOutcome<State, S> anneal(const State& start, Cost&& cost, Move&& move,
                                             const AnnealScheduleTpl<S>& schedule, Rng& rng) {
  const auto evaluate = [&](const State& s) {
    const S f = static_cast<S>(cost(s));
    return std::isnan(f) ? std::numeric_limits<S>::infinity() : f;
  };
  AnnealOutcome<State, S> out{start, S(0), S(0), 0, 0};
  State cur = start;
  S f_cur = evaluate(cur);
  out.initial_cost = f_cur;
  out.best_cost = f_cur;
  const S scale = std::isfinite(f_cur) ? std::max(std::abs(f_cur), schedule.scale_floor) : S(1);
  const int n = schedule.iterations;
  for (int it = 0; it < n; ++it) {
    const double frac = n > 1 ? double(it) / double(n - 1) : 1.0;
    const S T = scale * schedule.initial_temperature *
                std::pow(schedule.final_temperature / schedule.initial_temperature, S(frac));
    State next = move(std::as_const(cur), rng);
    const S f = evaluate(next);
    if (f <= f_cur || rng.uniform() < std::exp(-(f - f_cur) / std::max(T, S(1e-300)))) {
      cur = std::move(next);
      f_cur = f;
      ++out.accepted;
      if (f < out.best_cost) out.best_cost = f, out.best = cur;
    }
    ++out.iterations;
  }
  return out;
}

/// Settings of SimulatedAnnealer.
struct SimulatedAnnealerSettings {
  int max_evaluations = 5000;        ///< the start and the moves: max_evaluations - 1 moves
  double initial_temperature = 1.0;  ///< relative to |f(x0)| (see AnnealSchedule)
  double final_temperature = 1e-4;
  /// The standard deviation of a move, as a fraction of the variable's bound range; a variable
  /// with an infinite range moves by step * max(|x0_i|, 1).
  double step = 0.1;
  std::uint64_t seed = 1;
};

namespace detail {
/// x reflected into [lo, hi] (mirror images at the bounds, as often as needed; an infinite side
/// reflects nothing). A non-finite x returns `fallback`.
inline double reflect_into(double x, double lo, double hi, double fallback) {
  if (!std::isfinite(x)) return fallback;
  if (x >= lo && x <= hi) return x;
  if (!std::isfinite(lo)) return std::min(2 * hi - x, hi);
  if (!std::isfinite(hi)) return std::max(2 * lo - x, lo);
  const double w = hi - lo;
  double y = std::fmod(x - lo, 2 * w);
  if (y < 0) y += 2 * w;
  if (y > w) y = 2 * w - y;
  return std::clamp(lo + y, lo, hi);
}
}  // namespace detail

/// A model of Optimizer: simulated annealing over a box-bounded vector. A move changes one free
/// coordinate (chosen uniformly among those with lower < upper; fixed ones never move) by a
/// Gaussian step of sigma = step x (upper - lower), reflected into the bounds; the schedule is
/// `anneal`'s with max_evaluations - 1 moves. x0 is clamped into the bounds. The result's stop is
/// always max_evaluations (the schedule is the budget). Deterministic for settings.seed (one
/// detail::SplitMix stream: per move one draw for the coordinate, two for the step, at most one
/// for the accept test). Complexity: max_evaluations cost evaluations, O(n) work per move.
class SimulatedAnnealer {
 public:
  SimulatedAnnealerSettings settings;

  SimulatedAnnealer() = default;
  explicit SimulatedAnnealer(const SimulatedAnnealerSettings& s) : settings(s) {}

  [[nodiscard]] std::string_view name() const { return "simulated_annealing"; }

  /// Minimise f over the box b from x0. Throws std::invalid_argument when the sizes of b and x0
  /// differ or a bound is NaN or lower > upper (no point to evaluate); a cost's exceptions propagate.
  template <CostFunction F>
  [[nodiscard]] MinimizationResult minimize(F&& f, const BoxBounds& b, const Eigen::VectorXd& x0) const {
    const Eigen::Index n = x0.size();
    if (b.lower.size() != n || b.upper.size() != n)
      throw std::invalid_argument("SimulatedAnnealer: bounds and x0 differ in size");
    std::vector<Eigen::Index> free;
    Eigen::VectorXd sigma(n), start(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      const double lo = b.lower[i], hi = b.upper[i];
      if (std::isnan(lo) || std::isnan(hi) || lo > hi)
        throw std::invalid_argument("SimulatedAnnealer: bound " + std::to_string(i) + " is NaN or lower > upper");
      start[i] = std::clamp(std::isnan(x0[i]) ? 0.0 : x0[i], lo, hi);
      const double range = hi - lo;
      sigma[i] = std::isfinite(range) ? settings.step * range : settings.step * std::max(std::abs(start[i]), 1.0);
      if (lo < hi) free.push_back(i);
    }
    int evaluations = 0;
    const auto cost = [&](const Eigen::VectorXd& x) {
      ++evaluations;
      return static_cast<double>(f(x));
    };
    const auto move = [&](const Eigen::VectorXd& x, detail::SplitMix& rng) {
      Eigen::VectorXd next = x;
      if (free.empty()) return next;
      const Eigen::Index i = free[static_cast<std::size_t>(rng.next() % free.size())];
      next[i] = detail::reflect_into(x[i] + sigma[i] * rng.normal(), b.lower[i], b.upper[i], x[i]);
      return next;
    };
    const AnnealSchedule schedule{std::max(settings.max_evaluations - 1, 0), settings.initial_temperature,
                                  settings.final_temperature, 1e-6};
    detail::SplitMix rng{settings.seed};
    const auto a = anneal(start, cost, move, schedule, rng);
    return {a.best, a.best_cost, evaluations, MinimizationStop::max_evaluations, std::string(name())};
  }
};

}  // namespace wbgrasp
