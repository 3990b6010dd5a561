// A cost wrapper for the optimiser tests: counts its calls, remembers the lowest value it
// returned, and records any call outside the bounds (the optimisers must never make one).
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <utility>

#include "wbgrasp/concepts/optimizer.hpp"

namespace wbgrasp::test {

template <class F>
struct CheckedCost {
  CheckedCost(F fn, BoxBounds b) : f(std::move(fn)), bounds(std::move(b)) {}
  F f;
  BoxBounds bounds;
  int calls = 0;
  int outside = 0;  ///< calls with some x_i outside [lower_i, upper_i]
  double lowest = std::numeric_limits<double>::infinity();
  Eigen::VectorXd lowest_x;

  double operator()(const Eigen::VectorXd& x) {
    ++calls;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!(x[i] >= bounds.lower[i] && x[i] <= bounds.upper[i])) ++outside;
    const double v = f(x);
    const double as_min = std::isnan(v) ? std::numeric_limits<double>::infinity() : v;
    if (as_min < lowest || lowest_x.size() == 0) lowest = as_min, lowest_x = x;
    return v;
  }
};

template <class F>
CheckedCost<F> checked(F f, BoxBounds b) {
  CheckedCost<F> c{std::move(f), std::move(b)};
  return c;
}

inline BoxBounds box(int n, double lo, double hi) {
  return {Eigen::VectorXd::Constant(n, lo), Eigen::VectorXd::Constant(n, hi)};
}

/// Rosenbrock's valley in n dimensions: sum 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2, minimum 0 at 1.
inline double rosenbrock(const Eigen::VectorXd& x) {
  double s = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i) {
    const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
    s += 100 * a * a + b * b;
  }
  return s;
}

}  // namespace wbgrasp::test
