// The settle detector of 9.1: settles on a constant, not on a ramp, not before min_samples, and
// not fooled by a quaternion's sign.
#include "wbgrasp/control/settle_detector.hpp"

#include <doctest/doctest.h>

namespace control_settle_detector_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {
RigidTransform<double> at(double x, double angle = 0) {
  return {Eigen::AngleAxisd(angle, Vec3<double>::UnitZ()).toRotationMatrix(), Vec3<double>(x, 0.3, 0.1)};
}
}  // namespace

TEST_CASE("SettleDetector: settles on a constant after min_samples, not before") {
  SettleDetector d;
  const Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(14, -1, 1);
  int first = -1;
  for (int i = 1; i <= 30; ++i)
    if (d.update(q, at(0.1, 0.5)) && first < 0) first = i;
  CHECK(first == SettleTolerances{}.min_samples);
}

TEST_CASE("SettleDetector: a ramp faster than tolerance / 9 per step never settles; a slower one does") {
  const SettleTolerances tol;
  for (double factor : {2.0, 0.5}) {
    SettleDetector d(tol);
    const double slope = factor * tol.angle / 9;  // rad per step on one joint
    Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
    bool ever = false;
    for (int i = 0; i < 500; ++i) {
      q[3] = slope * i;
      ever = d.update(q, at(0.1)) || ever;
    }
    CHECK(ever == (factor < 1));
  }
  // the object's position ramping, the arms still
  SettleDetector d(tol);
  bool ever = false;
  for (int i = 0; i < 500; ++i) ever = d.update(Eigen::VectorXd::Zero(14), at(0.1 + 2 * tol.position / 9 * i)) || ever;
  CHECK_FALSE(ever);
}

TEST_CASE("SettleDetector: a step disturbs it, and it settles again; q and -q are one rotation") {
  SettleDetector d;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  for (int i = 0; i < 20; ++i) d.update(q, at(0.1, 3.14159));
  CHECK(d.settled());
  // a turn across pi: Eigen's quaternion may flip sign between samples; the detector aligns it
  CHECK(d.update(q, at(0.1, 3.14159 + 1e-6)));
  CHECK(d.update(q, at(0.1, -3.14159)));
  CHECK_FALSE(d.update(q, at(0.12, -3.14159)));  // 2 cm jump
  int steps = 0;
  while (!d.update(q, at(0.12, -3.14159)) && steps < 200) ++steps;
  CHECK(steps > 5);
  CHECK(steps < 100);
}

}  // namespace control_settle_detector_test
