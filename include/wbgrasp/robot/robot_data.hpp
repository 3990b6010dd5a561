// wbgrasp: the mutable workspace of the kinematics algorithms (Pinocchio's Data beside its Model).
#pragma once

#include <vector>

#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

/// What forward_kinematics computes for one configuration: every link's pose in the world. Sized
/// for one model; reuse it across calls to avoid allocations.
template <Scalar S>
struct RobotDataTpl {
  explicit RobotDataTpl(const RobotModelTpl<S>& model)
      : X_WL(static_cast<std::size_t>(model.link_count())), q(VectorX<S>::Zero(model.configuration_size())) {}

  std::vector<RigidTransform<S>> X_WL;  ///< pose of each link frame in the world, by link index
  VectorX<S> q;                         ///< the configuration X_WL was computed for
};

using RobotData = RobotDataTpl<double>;

}  // namespace wbgrasp
