// The servo's target paths (the backend's JointTarget, a white-box test of adapters/simbody's
// internals): a stream of tracks is C1 through every command and arrives at each on time; its
// brake comes to rest half an interval's motion on; a ramp runs at its speed and stops at its goal.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "../../adapters/simbody/src/backend/control.hpp"

namespace simbody_joint_target_test {  // each test file's own: unity batches

using wbgrasp::simbody::bridge::detail::JointTarget;

namespace {
double numeric_slope(const JointTarget& x, double t) { return (x.at(t + 1e-7) - x.at(t - 1e-7)) / 2e-7; }
}  // namespace

TEST_CASE("JointTarget: a stream of tracks passes through every command with a continuous slope") {
  JointTarget x;
  x.hold(0.2, 0);
  const double dt = 0.01;
  const auto command = [](double t) { return 0.2 + 0.5 * std::sin(std::numbers::pi * t); };
  double worst_value_jump = 0, worst_slope_jump = 0, worst_arrival = 0, worst_derivative = 0;
  for (int k = 1; k <= 100; ++k) {
    const double t = (k - 1) * dt;
    const double before = x.at(t), slope_before = x.slope(t);
    x.track(t, command(k * dt), dt);
    worst_value_jump = std::max(worst_value_jump, std::abs(x.at(t) - before));
    worst_slope_jump = std::max(worst_slope_jump, std::abs(x.slope(t) - slope_before));
    worst_arrival = std::max(worst_arrival, std::abs(x.at(t + dt) - command(k * dt)));
    for (double f : {0.25, 0.5, 0.75})
      worst_derivative = std::max(worst_derivative, std::abs(x.slope(t + f * dt) - numeric_slope(x, t + f * dt)));
  }
  CHECK(worst_value_jump < 1e-15);
  CHECK(worst_slope_jump < 1e-12);
  CHECK(worst_arrival < 1e-12);
  CHECK(worst_derivative < 1e-6);
  // it arrives at the last command with the secant slope, then brakes to rest over one interval
  const double t_end = 1.0, s1 = (command(1.0) - command(0.99)) / dt;
  CHECK(x.slope(t_end) == doctest::Approx(s1));
  CHECK(x.at(t_end + dt) == doctest::Approx(command(1.0) + s1 * dt / 2));
  CHECK(x.slope(t_end + dt) == 0);
  CHECK(x.at(t_end + 5 * dt) == x.at(t_end + dt));
  CHECK(std::abs(x.slope(t_end + 0.5 * dt) - numeric_slope(x, t_end + 0.5 * dt)) < 1e-6);
  // before its start (an integrator's interpolated past) a track follows its tangent
  CHECK(x.at(0.99 - 0.001) == doctest::Approx(x.at(0.99) - 0.001 * x.slope(0.99)));
}

TEST_CASE("JointTarget: a ramp runs at its speed from where the target is and stops at its goal; hold is a step") {
  JointTarget x;
  x.hold(1.0, 0);
  CHECK(x.at(5) == 1.0);
  CHECK(x.slope(5) == 0);
  x.ramp(1.0, 0.5, 0.25);  // 2 s to go
  CHECK(x.at(2.0) == doctest::Approx(0.75));
  CHECK(x.slope(2.0) == doctest::Approx(-0.25));
  CHECK(x.at(3.0) == doctest::Approx(0.5));
  CHECK(x.at(4.0) == 0.5);
  CHECK(x.slope(4.0) == 0);
  // a track started on a ramp takes the ramp's value and slope
  x.ramp(4.0, 1.5, 1.0);
  x.track(4.5, 2.0, 0.1);
  CHECK(x.at(4.5) == doctest::Approx(1.0));
  CHECK(x.slope(4.5) == doctest::Approx(1.0));
  CHECK(x.at(4.6) == doctest::Approx(2.0));
  // and a ramp started on a track takes its value
  x.ramp(4.55, 0.0, 2.0);
  CHECK(x.kind == JointTarget::Kind::ramp);
  CHECK(x.slope(4.56) == doctest::Approx(-2.0));
}

}  // namespace simbody_joint_target_test
