// wbgrasp: inverse kinematics of one arm (thesis 3.3.1, 4.1): the seven arm angles that place the
// palm (position and, optionally, orientation) and the elbow as near their targets as the joint
// limits allow, by weighted least squares.
//
// Method: projected Levenberg-Marquardt on the residual
//   r(a) = [ sqrt(w_p) (p_palm(a) - p*) ; sqrt(w_e) (p_elbow(a) - e*) ; sqrt(w_R / 2) vec(R_palm(a) - R*) ]
// (each block only if its target is given) with the analytic Jacobian of revolute chains
// (d p / d a_j = w_j x (p - o_j), d R / d a_j = [w_j]x R), joint limits by clamping each step into
// the box and removing from the step the joints held at a bound whose gradient points out of the
// box (an active set), and deterministic restarts: from the initial guess first, then from
// seeded uniform draws inside the limits, keeping the best. Chosen over NLopt's SLSQP or
// LBFGS-B because the problem is a small (7 unknowns, at most 15 residuals) nonlinear least
// squares with an exact cheap Jacobian: Gauss-Newton steps converge quadratically near a solution,
// the damping makes far starts safe, and it needs no allocation and no external state. The thesis
// minimised the summed palm and elbow distances numerically; squared distances give the same
// minimisers when the targets are reachable and smooth gradients when they are not.
//
// Complexity: per iteration O(chain) forward kinematics of the arm's links and a 7x7 solve; at most
// starts * max_iterations iterations.
#pragma once

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "wbgrasp/detail/splitmix.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"
#include "wbgrasp/robot/robot_data.hpp"
#include "wbgrasp/robot/robot_model.hpp"

namespace wbgrasp {

namespace detail {

template <Scalar S>
struct ArmIkProblem {
  static constexpr int max_rows = 15;
  using Residual = Eigen::Matrix<S, Eigen::Dynamic, 1, 0, max_rows, 1>;
  using Jacobian = Eigen::Matrix<S, Eigen::Dynamic, 7, 0, max_rows, 7>;

  const RobotModelTpl<S>& model;
  RobotDataTpl<S>& data;
  const ArmIkRequestTpl<S>& req;
  VectorX<S> q;                    // full configuration, arm entries overwritten
  std::array<Eigen::Index, 7> qi;  // arm q indices
  std::vector<int> path;           // links to update, ascending
  ArmVectorTpl<S> lo, hi;

  ArmIkProblem(const RobotModelTpl<S>& m, RobotDataTpl<S>& d, const VectorX<S>& q0, const ArmIkRequestTpl<S>& r)
      : model(m), data(d), req(r), q(q0), qi(m.arm_q_indices(r.side)) {
    const ArmTpl<S>& arm = m.arm(r.side);
    const int base = m.parent(arm.joints[0]);
    for (int l : {arm.palm.link, arm.elbow.link, m.hand(r.side).palm})
      for (; l != base && l >= 0; l = m.parent(l)) path.push_back(l);
    std::sort(path.begin(), path.end());
    path.erase(std::unique(path.begin(), path.end()), path.end());
    for (int k = 0; k < 7; ++k) {
      lo[k] = m.lower_limits()[qi[static_cast<std::size_t>(k)]];
      hi[k] = m.upper_limits()[qi[static_cast<std::size_t>(k)]];
    }
    forward_kinematics(m, d, q);  // everything outside the arm, once
  }

  struct Errors {
    S palm{}, elbow{}, orientation{};
  };

  /// Sets the arm to a, updates the chain, fills r (and J if wanted); returns the errors.
  Errors evaluate(const ArmVectorTpl<S>& a, Residual& r, Jacobian* J) {
    for (int k = 0; k < 7; ++k) q[qi[static_cast<std::size_t>(k)]] = a[k];
    for (int l : path) update_link_pose(model, data, q, l);
    const ArmTpl<S>& arm = model.arm(req.side);
    int rows = (req.palm_position ? 3 : 0) + (req.elbow_position ? 3 : 0) + (req.palm_orientation ? 9 : 0);
    r.resize(rows);
    if (J) J->setZero(rows, 7);
    std::array<Vec3<S>, 7> w, o;
    for (int k = 0; k < 7; ++k) {
      const int l = arm.joints[static_cast<std::size_t>(k)];
      w[static_cast<std::size_t>(k)] = joint_axis_in_world(model, data, l);
      o[static_cast<std::size_t>(k)] = link_pose(data, l).p;
    }
    Errors e;
    int row = 0;
    auto position_block = [&](const PointOnLinkTpl<S>& pt, const Vec3<S>& target, S weight, S& err) {
      const Vec3<S> p = point_in_world(data, pt);
      const S sw = std::sqrt(weight);
      r.template segment<3>(row) = sw * (p - target);
      err = (p - target).norm();
      if (J)
        for (int k = 0; k < 7; ++k)
          if (model.supports(arm.joints[static_cast<std::size_t>(k)], pt.link))
            J->template block<3, 1>(row, k) =
                sw * w[static_cast<std::size_t>(k)].cross(p - o[static_cast<std::size_t>(k)]);
      row += 3;
    };
    if (req.palm_position) position_block(arm.palm, *req.palm_position, req.palm_weight, e.palm);
    if (req.elbow_position) position_block(arm.elbow, *req.elbow_position, req.elbow_weight, e.elbow);
    if (req.palm_orientation) {
      const int palm = model.hand(req.side).palm;
      const Mat3<S>& R = link_pose(data, palm).R;
      const Mat3<S>& Rt = *req.palm_orientation;
      const S sw = std::sqrt(req.orientation_weight / S(2));
      for (int c = 0; c < 3; ++c) {
        r.template segment<3>(row + 3 * c) = sw * (R.col(c) - Rt.col(c));
        if (J)
          for (int k = 0; k < 7; ++k)
            if (model.supports(arm.joints[static_cast<std::size_t>(k)], palm))
              J->template block<3, 1>(row + 3 * c, k) = sw * w[static_cast<std::size_t>(k)].cross(R.col(c));
      }
      const S cos_angle = std::clamp(((Rt.transpose() * R).trace() - S(1)) / S(2), S(-1), S(1));
      // acos is ill-conditioned near 0: take the angle from the skew part there
      const Mat3<S> D = Rt.transpose() * R;
      const S sin_angle = Vec3<S>(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1)).norm() / S(2);
      e.orientation = std::atan2(sin_angle, cos_angle);
      row += 9;
    }
    return e;
  }

  bool met(const Errors& e) const {
    return (!req.palm_position || req.palm_weight <= 0 || e.palm <= req.position_tolerance) &&
           (!req.elbow_position || req.elbow_weight <= 0 || e.elbow <= req.position_tolerance) &&
           (!req.palm_orientation || req.orientation_weight <= 0 || e.orientation <= req.orientation_tolerance);
  }
};

}  // namespace detail

/// Inverse kinematics of one arm (see the file comment for the method).
/// @param model the robot
/// @param data workspace; on return it holds forward_kinematics of q with the arm set to result.angles
/// @param q the full configuration: the other joints stay as they are, the arm's angles are the
///   first start (clamped into the limits)
/// @param request targets, weights, tolerances, effort
/// @param result filled with the best angles found and their errors
/// @return result.reached()
template <Scalar S>
bool solve_arm_ik(const RobotModelTpl<S>& model, RobotDataTpl<S>& data, const VectorX<S>& q,
                  const ArmIkRequestTpl<S>& request, ArmIkResultTpl<S>& result) {
  using P = detail::ArmIkProblem<S>;
  P problem(model, data, q, request);
  detail::SplitMix rng{request.seed};
  typename P::Residual r, r_new;
  typename P::Jacobian J, J_new;
  result = ArmIkResultTpl<S>{};
  result.cost = std::numeric_limits<S>::infinity();
  bool have_best = false;
  const ArmVectorTpl<S> guess = model.arm_angles(request.side, q).cwiseMax(problem.lo).cwiseMin(problem.hi);

  for (int start = 0; start < std::max(1, request.starts); ++start) {
    ArmVectorTpl<S> a = guess;
    if (start > 0)
      for (int k = 0; k < 7; ++k)
        a[k] = problem.lo[k] + static_cast<S>(rng.uniform()) * (problem.hi[k] - problem.lo[k]);
    ++result.starts_used;
    auto e = problem.evaluate(a, r, &J);
    ++result.iterations;
    S cost = r.squaredNorm() / S(2);
    S lambda = S(1e-3);
    int stalled = 0;
    IkStatus status = IkStatus::iteration_limit;
    for (int it = 0; it < request.max_iterations; ++it) {
      if (problem.met(e)) {
        status = IkStatus::reached;
        break;
      }
      const ArmVectorTpl<S> g = J.transpose() * r;
      const S eps = S(1e-12);
      Eigen::Matrix<S, 7, 1> free_mask;
      for (int k = 0; k < 7; ++k) {
        const bool at_lo = a[k] <= problem.lo[k] + eps && g[k] > 0;
        const bool at_hi = a[k] >= problem.hi[k] - eps && g[k] < 0;
        free_mask[k] = (at_lo || at_hi) ? S(0) : S(1);
      }
      const ArmVectorTpl<S> g_free = g.cwiseProduct(free_mask);
      if (g_free.cwiseAbs().maxCoeff() <= std::numeric_limits<S>::epsilon() * S(16) * (S(1) + cost)) {
        status = IkStatus::local_minimum;
        break;
      }
      Eigen::Matrix<S, 7, 7> A = J.transpose() * J;
      for (int k = 0; k < 7; ++k)
        for (int m = 0; m < 7; ++m)
          if (free_mask[k] == 0 || free_mask[m] == 0) A(k, m) = k == m ? S(1) : S(0);
      A.diagonal() += lambda * (A.diagonal().cwiseAbs() + ArmVectorTpl<S>::Constant(S(1e-6)));
      const ArmVectorTpl<S> step = -A.ldlt().solve(g_free).cwiseProduct(free_mask);
      const ArmVectorTpl<S> a_new = (a + step).cwiseMax(problem.lo).cwiseMin(problem.hi);
      const auto e_new = problem.evaluate(a_new, r_new, &J_new);
      ++result.iterations;
      const S cost_new = r_new.squaredNorm() / S(2);
      if (cost_new < cost) {
        const bool tiny = (a_new - a).cwiseAbs().maxCoeff() <= std::numeric_limits<S>::epsilon() * S(4);
        a = a_new;
        e = e_new;
        std::swap(r, r_new);
        std::swap(J, J_new);
        stalled = request.stall_relative_decrease > S(0) && cost - cost_new < request.stall_relative_decrease * cost
                      ? stalled + 1
                      : 0;
        cost = cost_new;
        lambda = std::max(lambda * S(0.3), S(1e-12));
        if (tiny || stalled >= std::max(1, request.stall_steps)) {
          status = problem.met(e) ? IkStatus::reached : IkStatus::local_minimum;
          break;
        }
      } else {
        lambda *= S(10);
        if (lambda > S(1e12)) {
          status = IkStatus::local_minimum;
          break;
        }
      }
    }
    if (status == IkStatus::iteration_limit && problem.met(e)) status = IkStatus::reached;
    const bool better = !have_best || (status == IkStatus::reached && !result.reached()) ||
                        ((status == IkStatus::reached) == result.reached() && cost < result.cost);
    if (better) {
      have_best = true;
      result.angles = a;
      result.palm_error = e.palm;
      result.elbow_error = e.elbow;
      result.orientation_error = e.orientation;
      result.cost = cost;
      result.status = status;
    }
    if (result.reached()) break;
  }
  VectorX<S> q_out = q;
  model.set_arm(request.side, result.angles, q_out);
  forward_kinematics(model, data, q_out);
  return result.reached();
}

/// Convenience: solve_arm_ik returning the result.
template <Scalar S>
[[nodiscard]] ArmIkResultTpl<S> solve_arm_ik(const RobotModelTpl<S>& model, RobotDataTpl<S>& data, const VectorX<S>& q,
                                             const ArmIkRequestTpl<S>& request) {
  ArmIkResultTpl<S> result;
  solve_arm_ik(model, data, q, request, result);
  return result;
}

using ArmIkRequest = ArmIkRequestTpl<double>;
using ArmIkResult = ArmIkResultTpl<double>;

}  // namespace wbgrasp
