// wbgrasp: when a scene has settled (thesis 9.1): 21 running averages, updated at every control
// step as x <- 0.9 x + 0.1 v, of the 14 arm angles, the object's position (3) and its orientation
// as a quaternion (4, each sample's sign chosen nearest the previous one, since q and -q are the
// same rotation); settled when every average is within its tolerance of the current value.
//
// Ours, beyond 9.1: the caller may add more values to average (the grasp controller adds the hand
// joint angles, so that a hand still wrapping is not settled: the thesis's averages see the arms
// and the object only, and a hand closing around an object held still reads as settled).
// The thesis gives no tolerances and no time-out; ours are fields of SettleTolerances, the time-out
// is the caller's (the grasp controller's). An exponential average lags a ramp of slope s per
// sample by 9 s (0.9 s / 0.1), so a joint turning faster than tolerance / 9 per step never reads
// as settled; on a constant the lag decays as 0.9^n. The averages start at the first sample, where
// every one equals its value: a detector reports settled only after min_samples updates.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <stdexcept>
#include <utility>

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// How close each running average must be to its current value, and after how many samples.
struct SettleTolerances {
  double angle = 2e-3;  ///< rad, each arm angle
  /// rad, each extra angle (the grasp controller's hand angles: a closing hand moves about 0.03 rad
  /// per 20 ms period, 0.27 rad of lag, while a finger's force control may hunt by a few hundredths)
  double extra_angle = 0.1;
  double position = 5e-4;    ///< m, each coordinate of the object's position
  double quaternion = 1e-3;  ///< each quaternion component (about 2e-3 rad of rotation)
  int min_samples = 10;      ///< updates before the detector may say settled
  double decay = 0.9;        ///< x <- decay x + (1 - decay) v (9.1: 0.9)
};

/// The 21 running averages of 9.1 and the settled test.
class SettleDetector {
 public:
  explicit SettleDetector(SettleTolerances tol = {}) : tol_(tol) {}

  /// Starts again: the next sample initialises the averages.
  void reset() { samples_ = 0; }

  /// Adds a sample (the 14 arm angles, right arm first as the caller chooses, any other joint
  /// angles to watch, and the object pose) and returns whether the scene is settled now. Every
  /// sample must have the same number of angles (a new count starts again).
  bool update(const Eigen::Ref<const Eigen::VectorXd>& arm_angles, const RigidTransform<double>& X_WO,
              const Eigen::Ref<const Eigen::VectorXd>& extra_angles = Eigen::VectorXd()) {
    Eigen::Quaterniond q(X_WO.R);
    if (samples_ > 0 && q.coeffs().dot(last_q_.coeffs()) < 0) q.coeffs() = -q.coeffs();
    last_q_ = q;
    const Eigen::Index n = arm_angles.size(), m = extra_angles.size();
    Eigen::VectorXd v(n + m + 7);
    v << arm_angles, extra_angles, X_WO.p, q.coeffs();
    if (samples_ == 0 || v.size() != average_.size()) {
      average_ = v;
      samples_ = 1;
      settled_ = false;
      return false;
    }
    average_ = tol_.decay * average_ + (1 - tol_.decay) * v;
    ++samples_;
    const Eigen::VectorXd e = (average_ - v).cwiseAbs();
    Eigen::VectorXd ratio(e.size());
    ratio << e.head(n) / tol_.angle, e.segment(n, m) / tol_.extra_angle, e.segment<3>(n + m) / tol_.position,
        e.tail<4>() / tol_.quaternion;
    worst_.second = ratio.maxCoeff(&worst_.first);
    settled_ = samples_ >= tol_.min_samples && worst_.second <= 1;
    return settled_;
  }

  [[nodiscard]] bool settled() const { return settled_; }
  /// The value farthest from its average relative to its tolerance at the last update: its index
  /// (arm angles, extra angles, position x, y, z, quaternion x, y, z, w) and that ratio (> 1: not settled).
  [[nodiscard]] std::pair<Eigen::Index, double> worst() const { return worst_; }
  [[nodiscard]] int samples() const { return samples_; }
  /// The averages: arm angles, position, quaternion (x, y, z, w).
  [[nodiscard]] const Eigen::VectorXd& averages() const { return average_; }

 private:
  SettleTolerances tol_;
  Eigen::VectorXd average_;
  Eigen::Quaterniond last_q_ = Eigen::Quaterniond::Identity();
  int samples_ = 0;
  bool settled_ = false;
  std::pair<Eigen::Index, double> worst_{0, 0.0};
};

}  // namespace wbgrasp
