// wbgrasp: the controlling parts of a grasp and the object pose they imply (thesis 7.4.1).
//
// The grasp controller (7.4) and the planner (8.2) assume the object moves with its controlling
// parts. The hierarchy of 7.4.1: a hand touching the object is a controlling part (both hands when
// both touch); if no hand touches, every touching upper or lower arm is one; the torso, the
// shoulders (fixed to the torso, 3.2), the head, the legs, the table and the floor never are. With
// one controlling part the object is rigidly attached to it; with several, the object poses each
// implies are averaged (positions by their mean, rotations by the chordal mean: the rotation
// nearest the sum of the matrices). A part with several contacts (one per contact patch, as the
// world reports them) implies the mean of its contacts' poses. "Touching", not "grasping": the
// hierarchy looks at contacts (7.4.1 names the failure this brings: an object sandwiched under an
// arm whose hand merely brushes it).
#pragma once

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <optional>
#include <span>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"

namespace wbgrasp {

/// Whether a part may control the object when no hand touches it: the upper and lower arms.
[[nodiscard]] constexpr bool is_arm_part(BodyPart p) {
  return p == BodyPart::left_upper_arm || p == BodyPart::right_upper_arm || p == BodyPart::left_lower_arm ||
         p == BodyPart::right_lower_arm;
}
[[nodiscard]] constexpr bool is_hand_part(BodyPart p) { return p == BodyPart::left_hand || p == BodyPart::right_hand; }

/// The controlling parts among those touching the object (7.4.1), each once, in BodyPart order:
/// the touching hands; else the touching upper and lower arms; else none.
[[nodiscard]] inline std::vector<BodyPart> controlling_parts(std::span<const BodyPart> touching) {
  std::vector<BodyPart> out;
  for (BodyPart p : all_body_parts)
    if (is_hand_part(p) && std::ranges::find(touching, p) != touching.end()) out.push_back(p);
  if (!out.empty()) return out;
  for (BodyPart p : all_body_parts)
    if (is_arm_part(p) && std::ranges::find(touching, p) != touching.end()) out.push_back(p);
  return out;
}

/// X_PO, the object frame in the part's frame, that a contact records: the rotation R_PO and the
/// position that puts the object's point p_O, moved `distance` along its normal, on the part's
/// point p_P (p_P = R_PO (p_O + distance n_O) + p_PO).
[[nodiscard]] inline RigidTransform<double> part_object_pose(const KeyframeContact& c) {
  RigidTransform<double> X;
  X.R = c.R_PO;
  X.p = c.p_P - c.R_PO * (c.p_O + c.distance * c.n_O);
  return X;
}

/// The rotation nearest (in the Frobenius norm) to a sum of rotation matrices: their chordal mean.
[[nodiscard]] inline Mat3<double> nearest_rotation(const Mat3<double>& M) {
  const Eigen::JacobiSVD<Mat3<double>> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3<double> D = Mat3<double>::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

/// The mean of poses: the mean position and the chordal mean rotation. nullopt for none.
[[nodiscard]] inline std::optional<RigidTransform<double>> mean_pose(std::span<const RigidTransform<double>> poses) {
  if (poses.empty()) return std::nullopt;
  Vec3<double> p = Vec3<double>::Zero();
  Mat3<double> M = Mat3<double>::Zero();
  for (const RigidTransform<double>& X : poses) p += X.p, M += X.R;
  RigidTransform<double> out;
  out.p = p / static_cast<double>(poses.size());
  out.R = poses.size() == 1 ? poses.front().R : nearest_rotation(M);
  return out;
}

/// The object pose the controlling parts imply at their present poses (7.4.1): each part's
/// contacts (hands: the knuckle contact; others: one per patch) give X_WP X_PO, averaged per part,
/// then over the parts. `part_pose(BodyPart)` returns X_WP. nullopt when no contact belongs to a
/// controlling part.
template <class PartPose>
[[nodiscard]] std::optional<RigidTransform<double>> object_pose_from_parts(std::span<const KeyframeContact> contacts,
                                                                           std::span<const BodyPart> controlling,
                                                                           PartPose&& part_pose) {
  std::vector<RigidTransform<double>> per_part, mine;
  for (BodyPart p : controlling) {
    mine.clear();
    for (const KeyframeContact& c : contacts)
      if (c.part == p) mine.push_back(part_pose(p) * part_object_pose(c));
    if (auto m = mean_pose(mine)) per_part.push_back(*m);
  }
  return mean_pose(per_part);
}

}  // namespace wbgrasp
