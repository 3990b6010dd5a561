// The shipped humanoid, loaded once per test executable, in double and float.
#pragma once

#include <doctest/doctest.h>

#include <random>
#include <string>

#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp::test {

inline std::string humanoid_path() { return std::string(WBGRASP_SOURCE_DIR) + "/examples/data/robot/humanoid.json"; }

inline const RobotModel& humanoid() {
  static const RobotModel model = [] {
    io::Result<RobotModel> r = io::read_robot(humanoid_path());
    if (!r) FAIL(r.error().message);
    return std::move(r).value();
  }();
  return model;
}

template <Scalar S>
const RobotModelTpl<S>& humanoid_as() {
  if constexpr (std::is_same_v<S, double>) {
    return humanoid();
  } else {
    static const RobotModelTpl<S> model(cast_description<S>(humanoid().description()));
    return model;
  }
}

/// A uniformly random configuration within the limits.
template <Scalar S>
VectorX<S> random_configuration(const RobotModelTpl<S>& m, std::mt19937_64& rng) {
  VectorX<S> q(m.configuration_size());
  for (Eigen::Index k = 0; k < q.size(); ++k) {
    const double u = std::uniform_real_distribution<double>(0, 1)(rng);
    q[k] = static_cast<S>(m.lower_limits()[k] + u * (m.upper_limits()[k] - m.lower_limits()[k]));
  }
  return m.clamped(q);
}

}  // namespace wbgrasp::test
