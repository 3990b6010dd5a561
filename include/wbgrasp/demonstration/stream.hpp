// wbgrasp: the demonstration stream (thesis 4.1): what the teleoperator's trackers and hand
// switches report, as time-stamped targets.
//
// The thesis's demonstrator wore trackers on the palms and elbows and had a switch per hand for
// grasping and a preshape choice. A DemonstrationStream stands in for them: a list of samples,
// each giving, for either arm, any of the palm position, the palm orientation and the elbow
// position, and for either hand its preshape, whether it grasps and the force level. Replaying
// a stream (record_demonstration.hpp) turns the targets into arm angles by inverse kinematics
// (3.3.1) and drives the arm servos of a World; the hands follow their commands (3.3.2).
//
// Between samples the targets are interpolated, each field on its own track: positions linearly,
// orientations by spherical interpolation, each between the two samples around t that give that
// field; before the first sample that gives a field it takes that sample's value, after the last
// it holds. Hand fields are piecewise constant: the value of the last sample at or before t that
// gives it (before any: flat, not grasping, high force). A side no sample mentions keeps its arm
// where the replay started it. The file format is io/stream_json.hpp.
//
// Frames (the shipped humanoid's, examples/data/robot/humanoid.json): the right palm link frame
// has the palm facing -x, the fingers pointing -z and the thumb toward +y; the left palm faces +x.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/world.hpp"

namespace wbgrasp {

/// What one sample says about one arm and its hand; every field is optional.
struct StreamArm {
  std::optional<Vec3<double>> palm;              ///< palm point target, world, m
  std::optional<Mat3<double>> palm_orientation;  ///< palm link frame target R_WP
  /// The roll, pitch and yaw (deg) palm_orientation was read from, if it was read from a file:
  /// the writer writes them back while palm_orientation is still their rotation, so a stream file
  /// reads and writes back to the same text (rpy -> R -> rpy is not exact). Not a target itself.
  std::optional<Vec3<double>> palm_rpy_deg;
  std::optional<Vec3<double>> elbow;  ///< elbow point target, world, m
  std::optional<Preshape> preshape;
  std::optional<bool> grasp;
  std::optional<GraspForce> force;
  [[nodiscard]] bool empty() const { return !palm && !palm_orientation && !elbow && !preshape && !grasp && !force; }
};

/// One time-stamped sample of the trackers and switches.
struct StreamSample {
  double time = 0;               ///< s from the start of the demonstration, non-decreasing
  std::array<StreamArm, 2> arm;  ///< indexed by index_of(Side)
};

/// A whole demonstration: the samples and when it ends.
struct DemonstrationStream {
  std::string name;
  std::string description;
  std::optional<int> template_id;  ///< the template grasp (5.3) this demonstrates, if any
  std::vector<StreamSample> samples;
  /// s: the replay runs to this time (the end state is recorded here); at least the last sample's.
  double end_time = 0;
};

/// Every target of one side at one instant, after interpolation.
struct ArmTargets {
  std::optional<Vec3<double>> palm;
  std::optional<Mat3<double>> palm_orientation;
  std::optional<Vec3<double>> elbow;
  HandCommand hand{Preshape::flat, false, GraspForce::high};
  [[nodiscard]] bool has_arm_target() const { return palm || palm_orientation || elbow; }
};

namespace detail {

/// The two samples giving `field` around t (indices), for linear interpolation; nullopt if none gives it.
template <class Get>
std::optional<std::pair<std::size_t, std::size_t>> bracket(const DemonstrationStream& s, Side side, double t, Get get) {
  std::optional<std::size_t> before, after;
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    if (!get(s.samples[i].arm[index_of(side)])) continue;
    if (s.samples[i].time <= t)
      before = i;
    else if (!after)
      after = i;
  }
  if (!before && !after) return std::nullopt;
  if (!before) return std::pair{*after, *after};
  if (!after) return std::pair{*before, *before};
  return std::pair{*before, *after};
}

inline double fraction(const DemonstrationStream& s, std::size_t a, std::size_t b, double t) {
  const double t0 = s.samples[a].time, t1 = s.samples[b].time;
  if (a == b || t1 <= t0) return 0;
  return std::clamp((t - t0) / (t1 - t0), 0.0, 1.0);
}

}  // namespace detail

/// The targets of one side at time t (see the file comment for the interpolation).
[[nodiscard]] inline ArmTargets targets_at(const DemonstrationStream& s, Side side, double t) {
  ArmTargets out;
  const std::size_t k = index_of(side);
  auto lerp_field = [&](auto member) -> std::optional<Vec3<double>> {
    const auto br = detail::bracket(s, side, t, [&](const StreamArm& a) { return (a.*member).has_value(); });
    if (!br) return std::nullopt;
    const double f = detail::fraction(s, br->first, br->second, t);
    const Vec3<double>& a = *(s.samples[br->first].arm[k].*member);
    const Vec3<double>& b = *(s.samples[br->second].arm[k].*member);
    return Vec3<double>(a + f * (b - a));
  };
  out.palm = lerp_field(&StreamArm::palm);
  out.elbow = lerp_field(&StreamArm::elbow);
  if (const auto br = detail::bracket(s, side, t, [](const StreamArm& a) { return a.palm_orientation.has_value(); })) {
    const double f = detail::fraction(s, br->first, br->second, t);
    const Eigen::Quaterniond qa(*s.samples[br->first].arm[k].palm_orientation);
    const Eigen::Quaterniond qb(*s.samples[br->second].arm[k].palm_orientation);
    out.palm_orientation = qa.slerp(f, qb).normalized().toRotationMatrix();
  }
  for (const StreamSample& sample : s.samples) {
    if (sample.time > t) break;
    const StreamArm& a = sample.arm[k];
    if (a.preshape) out.hand.preshape = *a.preshape;
    if (a.grasp) out.hand.grasp = *a.grasp;
    if (a.force) out.hand.force = *a.force;
  }
  return out;
}

}  // namespace wbgrasp
