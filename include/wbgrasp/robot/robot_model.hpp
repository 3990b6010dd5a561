// wbgrasp: the robot as an immutable value (thesis 3.2): a kinematic tree of links with revolute
// and fixed joints, masses, collision spheres and capsules, named body parts, two arms of seven
// joints and two hands of seventeen with their knuckle points and preshapes.
//
// The kinematic contract (the Simbody adapter builds the same tree and must agree to 1e-9 m):
//
//   link 0 is the root, fixed in the world at X_W0 = joint(0).X_PJ (the torso, seated at the table);
//   every other link i has parent(i) < i and one joint, revolute or fixed, and its frame is
//     X_WL(i) = X_WL(parent(i)) * joint(i).X_PJ * Rot(joint(i).axis, q_i)
//   with X_PJ the joint frame in the parent link's frame, axis a unit vector in the joint frame and
//   q_i the joint angle (0 for a fixed joint). The link frame is the joint frame turned by q_i.
//
// The configuration vector q holds one angle per revolute joint, in link order; q_index(link)
// and joint_of_q(k) map between the two. The arms' 7 joints are (shoulder flexion, shoulder
// abduction, humeral rotation, elbow flexion, forearm pronation, wrist flexion, wrist deviation);
// the hands' 17 joints are laid out as hand_joint_layout says (thumb 3 base + 2 bend, then
// index, middle, ring, little with 3 bend each).
//
// Pinocchio-style: the model is a value that never changes once built; the per-query poses live
// in a RobotDataTpl (robot/robot_data.hpp) filled by forward_kinematics.
//
// Build one from a RobotDescriptionTpl (a plain aggregate, what a file reader fills in): the
// constructor checks every invariant above and throws std::invalid_argument naming the first
// broken one ("links[3].parent: must be < 3, got 5"); io/robot_json.hpp reports the same
// problems as values, located in the file.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "wbgrasp/concepts/body_part.hpp"
#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/concepts/robot.hpp"  // VectorX, ArmVectorTpl, HandVectorTpl, PreshapeTpl

namespace wbgrasp {

/// The fingers of a hand, in the order of the hand's joints.
enum class Finger : std::uint8_t { thumb, index, middle, ring, little };
inline constexpr std::array<Finger, 5> all_fingers{Finger::thumb, Finger::index, Finger::middle, Finger::ring,
                                                   Finger::little};

/// Where a finger's joints sit among the 17 hand joints: thumb 0-4 (0 abduction, 1 flexion,
/// 2 rotation at the base, 3 and 4 bend), index 5-7, middle 8-10, ring 11-13, little 14-16 (each
/// from the knuckle out). `bend_first` is the first of the joints that curl the finger: the last
/// two of a finger are its distal bend joints (fixed when its tip touches, 3.3.2).
struct FingerJoints {
  std::size_t first;       ///< first hand-joint index of the finger
  std::size_t count;       ///< 5 for the thumb, 3 for the others
  std::size_t bend_first;  ///< first bend joint (the base bend joint the grasp controller keeps pushing)
};
[[nodiscard]] constexpr FingerJoints hand_joint_layout(Finger f) {
  if (f == Finger::thumb) return {0, 5, 3};
  const std::size_t first = 5 + 3 * (static_cast<std::size_t>(f) - 1);
  return {first, 3, first};
}

enum class JointType : std::uint8_t { fixed, revolute };

/// Mass properties of a link: mass, centre of mass in the link frame, inertia about the centre of
/// mass in link axes (symmetric, positive definite), SI units.
template <Scalar S>
struct InertialTpl {
  S mass{};                                      ///< kg, > 0
  Vec3<S> p_LCm = Vec3<S>::Zero();               ///< m
  Mat3<S> I_Cm = Mat3<S>::Identity() * S(1e-6);  ///< kg m^2
};

/// A collision sphere of a link: the robot's contact surfaces (the simulator) and collision shapes (the core).
template <Scalar S>
struct LinkSphereTpl {
  Vec3<S> p_LC = Vec3<S>::Zero();  ///< centre in the link frame, m
  S radius{};                      ///< m, > 0
};

/// A collision capsule of a link: the points within radius of the segment p_LA p_LB. The core's
/// collision checks only; the simulator uses the spheres.
template <Scalar S>
struct LinkCapsuleTpl {
  Vec3<S> p_LA = Vec3<S>::Zero();  ///< m, link frame
  Vec3<S> p_LB = Vec3<S>::Zero();  ///< m, link frame
  S radius{};                      ///< m, > 0
};

/// One link (URDF's <link>): name, body-part tag, inertial, collision.
template <Scalar S>
struct LinkTpl {
  std::string name;
  BodyPart part = BodyPart::torso;  ///< never table or floor
  InertialTpl<S> inertial;
  std::vector<LinkSphereTpl<S>> spheres;
  std::vector<LinkCapsuleTpl<S>> capsules;
};

/// The joint of link i (URDF's <joint> whose child is link i). Joint 0 places the root: fixed,
/// parent -1, X_PJ = X_W0.
template <Scalar S>
struct JointTpl {
  std::string name;
  JointType type = JointType::fixed;
  int parent = -1;                  ///< link index, < the child's; -1 only for joint 0
  RigidTransform<S> X_PJ;           ///< joint frame J in the parent link frame P
  Vec3<S> axis = Vec3<S>::UnitZ();  ///< unit, joint frame (revolute only)
  S lower{}, upper{};               ///< rad, lower <= upper (revolute only)
  S effort{};                       ///< N m, >= 0: the largest torque the joint's motor applies
  S damping{};                      ///< N m s/rad, >= 0
};

/// A point fixed on a link.
template <Scalar S>
struct PointOnLinkTpl {
  int link = 0;
  Vec3<S> p_L = Vec3<S>::Zero();  ///< m, link frame
};

/// One arm: its seven joints (link indices) from the shoulder out, and the two points inverse
/// kinematics places (3.3.1): the elbow (on the lower arm link, at the elbow axis) and the palm.
template <Scalar S>
struct ArmTpl {
  std::array<int, arm_joint_count> joints{};
  PointOnLinkTpl<S> elbow;
  PointOnLinkTpl<S> palm;
};

/// One hand: its 17 joints (link indices) in hand_joint_layout order, the palm link, the knuckle
/// point of the middle finger (on the palm, so the fingers do not move it) and the three preshapes.
template <Scalar S>
struct HandTpl {
  std::array<int, hand_joint_count> joints{};
  int palm = 0;
  PointOnLinkTpl<S> knuckle;
  std::array<PreshapeTpl<S>, 3> preshapes;  ///< indexed by index_of(Preshape)
};

/// What a robot file says, as a plain aggregate. RobotModelTpl checks and keeps it.
template <Scalar S>
struct RobotDescriptionTpl {
  std::string name;
  std::string description;          ///< free text (what the robot models, where its numbers come from)
  std::vector<LinkTpl<S>> links;    ///< root first, parents before children
  std::vector<JointTpl<S>> joints;  ///< joints[i] is link i's joint; joints[0] places the root
  std::array<ArmTpl<S>, 2> arms;    ///< indexed by index_of(Side)
  std::array<HandTpl<S>, 2> hands;  ///< indexed by index_of(Side)
  /// The link whose frame is each robot body part's frame (hand: palm; lower arm: forearm; ...),
  /// indexed by index_of(BodyPart) for the 13 robot parts.
  std::array<int, robot_body_part_count> part_links{};
  S floor_z = S(-0.65);  ///< height of the floor, m (the table top is z = 0)
};

namespace detail {

template <Scalar S>
std::string num(S v) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.17g", static_cast<double>(v));
  return buf;
}

inline std::string at(std::string_view array, std::size_t i) {
  return std::string(array) + "[" + std::to_string(i) + "]";
}

template <Scalar S>
std::string positive_problem(const std::string& path, S v) {
  if (!std::isfinite(v) || !(v > 0)) return path + ": must be a finite number > 0, got " + num(v);
  return {};
}
template <Scalar S>
std::string nonnegative_problem(const std::string& path, S v) {
  if (!std::isfinite(v) || v < 0) return path + ": must be a finite number >= 0, got " + num(v);
  return {};
}
template <Scalar S>
std::string finite_problem(const std::string& path, const Vec3<S>& v) {
  if (!v.allFinite()) return path + ": must be finite";
  return {};
}
inline std::string link_index_problem(const std::string& path, int l, int n) {
  if (l < 0 || l >= n)
    return path + ": must be a link index from 0 to " + std::to_string(n - 1) + ", got " + std::to_string(l);
  return {};
}
/// a is l or an ancestor of l.
template <Scalar S>
bool is_ancestor(const RobotDescriptionTpl<S>& d, int a, int l) {
  for (; l >= 0; l = d.joints[static_cast<std::size_t>(l)].parent)
    if (l == a) return true;
  return false;
}

/// Link i: its name (non-empty, unique), part, inertial and collision shapes.
template <Scalar S>
std::string link_problem(const RobotDescriptionTpl<S>& d, int i) {
  const auto& L = d.links[static_cast<std::size_t>(i)];
  const std::string p = at("links", static_cast<std::size_t>(i));
  if (L.name.empty()) return p + ".name: must not be empty";
  for (int k = 0; k < i; ++k)
    if (d.links[static_cast<std::size_t>(k)].name == L.name) return p + ".name: link name given twice, got " + L.name;
  if (role_of(L.part) == BodyPartRole::environment)
    return p + ".part: must be a robot body part, got " + std::string(name_of(L.part));
  if (auto e = positive_problem(p + ".inertial.mass", L.inertial.mass); !e.empty()) return e;
  if (auto e = finite_problem(p + ".inertial.com", L.inertial.p_LCm); !e.empty()) return e;
  const Mat3<S>& I = L.inertial.I_Cm;
  if (!I.allFinite() || (I - I.transpose()).cwiseAbs().maxCoeff() > S(1e-12) * (S(1) + I.cwiseAbs().maxCoeff()))
    return p + ".inertial.inertia: must be a finite symmetric matrix";
  if (!(I(0, 0) > 0 && I(1, 1) > 0 && I(2, 2) > 0 && I(0, 0) + I(1, 1) >= I(2, 2) && I(0, 0) + I(2, 2) >= I(1, 1) &&
        I(1, 1) + I(2, 2) >= I(0, 0)))
    return p + ".inertial.inertia: must have positive moments obeying the triangle inequality";
  for (std::size_t s = 0; s < L.spheres.size(); ++s) {
    const std::string q = at(p + ".collision.spheres", s);
    if (auto e = finite_problem(q + ".centre", L.spheres[s].p_LC); !e.empty()) return e;
    if (auto e = positive_problem(q + ".radius", L.spheres[s].radius); !e.empty()) return e;
  }
  for (std::size_t s = 0; s < L.capsules.size(); ++s) {
    const std::string q = at(p + ".collision.capsules", s);
    if (auto e = finite_problem(q + ".a", L.capsules[s].p_LA); !e.empty()) return e;
    if (auto e = finite_problem(q + ".b", L.capsules[s].p_LB); !e.empty()) return e;
    if (auto e = positive_problem(q + ".radius", L.capsules[s].radius); !e.empty()) return e;
  }
  return {};
}

/// Joint i: its name (non-empty, unique), parent, origin, and a revolute joint's axis and limits.
template <Scalar S>
std::string joint_problem(const RobotDescriptionTpl<S>& d, int i) {
  const auto& J = d.joints[static_cast<std::size_t>(i)];
  const std::string p = at("joints", static_cast<std::size_t>(i));
  if (J.name.empty()) return p + ".name: must not be empty";
  for (int k = 0; k < i; ++k)
    if (d.joints[static_cast<std::size_t>(k)].name == J.name) return p + ".name: joint name given twice, got " + J.name;
  if (i == 0) {
    if (J.parent != -1) return p + ".parent: the root's joint must have parent -1, got " + std::to_string(J.parent);
    if (J.type != JointType::fixed) return p + ".type: the root is fixed in the world";
  } else if (J.parent < 0 || J.parent >= i) {
    return p + ".parent: must be a link index from 0 to " + std::to_string(i - 1) + ", got " + std::to_string(J.parent);
  }
  if (!J.X_PJ.R.allFinite() || !J.X_PJ.p.allFinite() ||
      (J.X_PJ.R.transpose() * J.X_PJ.R - Mat3<S>::Identity()).cwiseAbs().maxCoeff() > S(1e-5) ||
      J.X_PJ.R.determinant() < 0)
    return p + ".origin: must be a finite rigid transform";
  if (J.type != JointType::revolute) return {};
  if (!J.axis.allFinite() || std::abs(J.axis.norm() - S(1)) > S(1e-5))
    return p + ".axis: must be a unit vector, got norm " + num(J.axis.norm());
  if (!std::isfinite(J.lower) || !std::isfinite(J.upper) || !(J.lower <= J.upper))
    return p + ".limit: must have finite lower <= upper, got " + num(J.lower) + " > " + num(J.upper);
  if (auto e = nonnegative_problem(p + ".limit.effort", J.effort); !e.empty()) return e;
  return nonnegative_problem(p + ".damping", J.damping);
}

/// An arm or hand joint: a revolute joint's link, not used by another arm or hand joint (`used`
/// collects them).
template <Scalar S>
std::string chain_joint_problem(const RobotDescriptionTpl<S>& d, const std::string& path, int l,
                                std::vector<int>& used) {
  if (auto e = link_index_problem(path, l, static_cast<int>(d.links.size())); !e.empty()) return e;
  if (d.joints[static_cast<std::size_t>(l)].type != JointType::revolute)
    return path + ": must be a revolute joint, got fixed joint " + d.joints[static_cast<std::size_t>(l)].name;
  if (std::find(used.begin(), used.end(), l) != used.end())
    return path + ": joint used twice by arms and hands, got " + d.joints[static_cast<std::size_t>(l)].name;
  used.push_back(l);
  return {};
}

/// A side's arm: seven joints outboard of each other, the elbow and palm points on the right links.
template <Scalar S>
std::string arm_problem(const RobotDescriptionTpl<S>& d, Side s, std::vector<int>& used) {
  const int n = static_cast<int>(d.links.size());
  const auto& A = d.arms[index_of(s)];
  const std::string p = "arms." + std::string(name_of(s));
  for (std::size_t k = 0; k < arm_joint_count; ++k) {
    const std::string q = at(p + ".joints", k);
    if (auto e = chain_joint_problem(d, q, A.joints[k], used); !e.empty()) return e;
    if (k > 0 && !is_ancestor(d, A.joints[k - 1], A.joints[k]))
      return q + ": must be outboard of the joint before it, got " +
             d.joints[static_cast<std::size_t>(A.joints[k])].name;
  }
  if (auto e = link_index_problem(p + ".elbow.link", A.elbow.link, n); !e.empty()) return e;
  if (!is_ancestor(d, A.joints[3], A.elbow.link) || is_ancestor(d, A.joints[4], A.elbow.link))
    return p + ".elbow.link: must move with the elbow and not with the wrist";
  if (auto e = link_index_problem(p + ".palm.link", A.palm.link, n); !e.empty()) return e;
  if (!is_ancestor(d, A.joints[6], A.palm.link)) return p + ".palm.link: must move with the last wrist joint";
  if (!A.elbow.p_L.allFinite() || !A.palm.p_L.allFinite()) return p + ": points must be finite";
  return {};
}

/// A side's hand: its palm on the arm, seventeen joints outboard of the palm, the knuckle point,
/// and preshapes within the joint limits.
template <Scalar S>
std::string hand_problem(const RobotDescriptionTpl<S>& d, Side s, std::vector<int>& used) {
  const int n = static_cast<int>(d.links.size());
  const auto& A = d.arms[index_of(s)];
  const auto& H = d.hands[index_of(s)];
  const std::string h = "hands." + std::string(name_of(s));
  if (auto e = link_index_problem(h + ".palm", H.palm, n); !e.empty()) return e;
  if (!is_ancestor(d, A.joints[6], H.palm)) return h + ".palm: must move with the last wrist joint of its arm";
  for (std::size_t k = 0; k < hand_joint_count; ++k) {
    const std::string q = at(h + ".joints", k);
    if (auto e = chain_joint_problem(d, q, H.joints[k], used); !e.empty()) return e;
    if (!is_ancestor(d, H.palm, H.joints[k])) return q + ": must be outboard of the palm";
  }
  if (auto e = link_index_problem(h + ".knuckle.link", H.knuckle.link, n); !e.empty()) return e;
  if (!H.knuckle.p_L.allFinite()) return h + ".knuckle.point: must be finite";
  for (Preshape ps : all_preshapes)
    for (int c = 0; c < 2; ++c) {
      const HandVectorTpl<S>& v = c == 0 ? H.preshapes[index_of(ps)].open : H.preshapes[index_of(ps)].closed;
      for (std::size_t k = 0; k < hand_joint_count; ++k) {
        const auto& J = d.joints[static_cast<std::size_t>(H.joints[k])];
        const S x = v[static_cast<Eigen::Index>(k)];
        if (!std::isfinite(x) || x < J.lower - S(1e-9) || x > J.upper + S(1e-9))
          return at(h + ".preshapes." + std::string(name_of(ps)) + (c == 0 ? ".open" : ".closed"), k) +
                 ": must be within the limits of " + J.name + ", got " + num(x) + " rad";
      }
    }
  return {};
}

/// The first broken invariant of d, as "<path>: <problem>, got <value>"; empty if none.
template <Scalar S>
std::string first_robot_problem(const RobotDescriptionTpl<S>& d) {
  const int n = static_cast<int>(d.links.size());
  if (n == 0) return "links: must not be empty";
  if (d.joints.size() != d.links.size())
    return "joints: must have one joint per link, got " + std::to_string(d.joints.size()) + " for " +
           std::to_string(n) + " links";
  for (int i = 0; i < n; ++i)
    if (auto e = link_problem(d, i); !e.empty()) return e;
  for (int i = 0; i < n; ++i)
    if (auto e = joint_problem(d, i); !e.empty()) return e;
  std::vector<int> used;
  for (Side s : both_sides) {
    if (auto e = arm_problem(d, s, used); !e.empty()) return e;
    if (auto e = hand_problem(d, s, used); !e.empty()) return e;
  }
  for (std::size_t k = 0; k < robot_body_part_count; ++k) {
    const BodyPart part = all_body_parts[k];
    const std::string p = "part_links." + std::string(name_of(part));
    if (auto e = link_index_problem(p, d.part_links[k], n); !e.empty()) return e;
    if (d.links[static_cast<std::size_t>(d.part_links[k])].part != part)
      return p + ": must be a link tagged " + std::string(name_of(part)) + ", got " +
             d.links[static_cast<std::size_t>(d.part_links[k])].name;
  }
  if (!std::isfinite(d.floor_z) || d.floor_z >= 0) return "floor_z: must be a finite number < 0, got " + num(d.floor_z);
  return {};
}

}  // namespace detail

/// The first broken invariant of a description as "<path>: <problem>", or empty if it makes a valid model.
template <Scalar S>
[[nodiscard]] std::string check_robot_description(const RobotDescriptionTpl<S>& d) {
  return detail::first_robot_problem(d);
}

/// The robot as an immutable value. See the file comment for the kinematic contract.
/// @tparam S the scalar (double, float)
template <Scalar S>
class RobotModelTpl {
 public:
  using scalar_type = S;
  using Configuration = VectorX<S>;

  /// Checks d (check_robot_description) and keeps it.
  /// @throws std::invalid_argument with the first broken invariant.
  explicit RobotModelTpl(RobotDescriptionTpl<S> d) : d_(std::move(d)) {
    if (std::string e = check_robot_description(d_); !e.empty()) throw std::invalid_argument("robot model: " + e);
    const int n = link_count();
    q_index_.assign(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
      if (d_.joints[static_cast<std::size_t>(i)].type == JointType::revolute) {
        q_index_[static_cast<std::size_t>(i)] = static_cast<int>(joint_of_q_.size());
        joint_of_q_.push_back(i);
      }
    const auto nq = static_cast<Eigen::Index>(joint_of_q_.size());
    lower_.resize(nq);
    upper_.resize(nq);
    effort_.resize(nq);
    for (Eigen::Index k = 0; k < nq; ++k) {
      const auto& J = d_.joints[static_cast<std::size_t>(joint_of_q_[static_cast<std::size_t>(k)])];
      lower_[k] = J.lower;
      upper_[k] = J.upper;
      effort_[k] = J.effort;
    }
  }

  /// The description the model was built from (a copy is how to make a changed model).
  [[nodiscard]] const RobotDescriptionTpl<S>& description() const { return d_; }
  [[nodiscard]] const std::string& name() const { return d_.name; }

  [[nodiscard]] int link_count() const { return static_cast<int>(d_.links.size()); }
  [[nodiscard]] const LinkTpl<S>& link(int i) const { return d_.links[static_cast<std::size_t>(i)]; }
  /// The joint of link i (joint 0 places the root in the world).
  [[nodiscard]] const JointTpl<S>& joint(int i) const { return d_.joints[static_cast<std::size_t>(i)]; }
  [[nodiscard]] std::span<const LinkTpl<S>> links() const { return d_.links; }
  [[nodiscard]] std::span<const JointTpl<S>> joints() const { return d_.joints; }
  /// Parent link of link i, -1 for the root.
  [[nodiscard]] int parent(int i) const { return joint(i).parent; }
  /// Whether link a is link l or one of its ancestors. O(depth).
  [[nodiscard]] bool supports(int a, int l) const {
    for (; l >= 0; l = parent(l))
      if (l == a) return true;
    return false;
  }

  /// Link (or joint) index by name.
  [[nodiscard]] std::optional<int> find_link(std::string_view name) const {
    for (int i = 0; i < link_count(); ++i)
      if (link(i).name == name) return i;
    return std::nullopt;
  }
  [[nodiscard]] std::optional<int> find_joint(std::string_view name) const {
    for (int i = 0; i < link_count(); ++i)
      if (joint(i).name == name) return i;
    return std::nullopt;
  }

  /// Number of revolute joints: the size of a configuration vector.
  [[nodiscard]] Eigen::Index configuration_size() const { return static_cast<Eigen::Index>(joint_of_q_.size()); }
  /// Index in q of the angle of link i's joint, -1 for a fixed joint.
  [[nodiscard]] int q_index(int link) const { return q_index_[static_cast<std::size_t>(link)]; }
  /// The link whose joint angle is q[k].
  [[nodiscard]] int joint_of_q(Eigen::Index k) const { return joint_of_q_[static_cast<std::size_t>(k)]; }

  [[nodiscard]] const Configuration& lower_limits() const { return lower_; }  ///< rad, per q entry
  [[nodiscard]] const Configuration& upper_limits() const { return upper_; }  ///< rad, per q entry
  [[nodiscard]] const Configuration& efforts() const { return effort_; }      ///< N m, per q entry
  /// Whether q has the right size and lies within the limits (with a tolerance in rad).
  [[nodiscard]] bool within_limits(const Configuration& q, S tolerance = S(0)) const {
    return q.size() == configuration_size() && (q.array() >= lower_.array() - tolerance).all() &&
           (q.array() <= upper_.array() + tolerance).all();
  }
  /// q clamped into the limits.
  [[nodiscard]] Configuration clamped(const Configuration& q) const { return q.cwiseMax(lower_).cwiseMin(upper_); }
  /// All angles zero, clamped into the limits; the hands in their flat open preshape.
  [[nodiscard]] Configuration neutral_configuration() const {
    Configuration q = clamped(Configuration::Zero(configuration_size()));
    for (Side s : both_sides) set_hand(s, preshape(s, Preshape::flat).open, q);
    return q;
  }

  [[nodiscard]] const ArmTpl<S>& arm(Side s) const { return d_.arms[index_of(s)]; }
  [[nodiscard]] const HandTpl<S>& hand(Side s) const { return d_.hands[index_of(s)]; }
  [[nodiscard]] const PreshapeTpl<S>& preshape(Side s, Preshape p) const { return hand(s).preshapes[index_of(p)]; }
  /// Indices in q of an arm's seven angles, shoulder first.
  [[nodiscard]] std::array<Eigen::Index, arm_joint_count> arm_q_indices(Side s) const {
    std::array<Eigen::Index, arm_joint_count> k{};
    for (std::size_t j = 0; j < arm_joint_count; ++j) k[j] = q_index(arm(s).joints[j]);
    return k;
  }
  /// Indices in q of a hand's seventeen angles (hand_joint_layout order).
  [[nodiscard]] std::array<Eigen::Index, hand_joint_count> hand_q_indices(Side s) const {
    std::array<Eigen::Index, hand_joint_count> k{};
    for (std::size_t j = 0; j < hand_joint_count; ++j) k[j] = q_index(hand(s).joints[j]);
    return k;
  }
  [[nodiscard]] ArmVectorTpl<S> arm_angles(Side s, const Configuration& q) const {
    ArmVectorTpl<S> a;
    const auto k = arm_q_indices(s);
    for (std::size_t j = 0; j < arm_joint_count; ++j) a[static_cast<Eigen::Index>(j)] = q[k[j]];
    return a;
  }
  void set_arm(Side s, const ArmVectorTpl<S>& a, Configuration& q) const {
    const auto k = arm_q_indices(s);
    for (std::size_t j = 0; j < arm_joint_count; ++j) q[k[j]] = a[static_cast<Eigen::Index>(j)];
  }
  [[nodiscard]] HandVectorTpl<S> hand_angles(Side s, const Configuration& q) const {
    HandVectorTpl<S> a;
    const auto k = hand_q_indices(s);
    for (std::size_t j = 0; j < hand_joint_count; ++j) a[static_cast<Eigen::Index>(j)] = q[k[j]];
    return a;
  }
  void set_hand(Side s, const HandVectorTpl<S>& a, Configuration& q) const {
    const auto k = hand_q_indices(s);
    for (std::size_t j = 0; j < hand_joint_count; ++j) q[k[j]] = a[static_cast<Eigen::Index>(j)];
  }
  /// The hand's angles a fraction `closure` (0 open, 1 closed) of the way through a preshape.
  [[nodiscard]] HandVectorTpl<S> preshape_angles(Side s, Preshape p, S closure) const {
    const auto& P = preshape(s, p);
    return P.open + closure * (P.closed - P.open);
  }

  /// The link whose frame is the frame of a robot body part; nullopt for table and floor.
  [[nodiscard]] std::optional<int> part_link(BodyPart p) const {
    if (role_of(p) == BodyPartRole::environment) return std::nullopt;
    return d_.part_links[index_of(p)];
  }
  [[nodiscard]] S floor_z() const { return d_.floor_z; }

 private:
  RobotDescriptionTpl<S> d_;
  std::vector<int> q_index_;
  std::vector<int> joint_of_q_;
  Configuration lower_, upper_, effort_;
};

using RobotModel = RobotModelTpl<double>;
using RobotDescription = RobotDescriptionTpl<double>;

/// The same description in another scalar (for float tests of the algorithms).
template <Scalar T, Scalar S>
[[nodiscard]] RobotDescriptionTpl<T> cast_description(const RobotDescriptionTpl<S>& d) {
  RobotDescriptionTpl<T> o;
  o.name = d.name;
  o.description = d.description;
  o.floor_z = static_cast<T>(d.floor_z);
  o.part_links = d.part_links;
  for (const auto& L : d.links) {
    LinkTpl<T> l{
        L.name,
        L.part,
        {static_cast<T>(L.inertial.mass), L.inertial.p_LCm.template cast<T>(), L.inertial.I_Cm.template cast<T>()},
        {},
        {}};
    for (const auto& s : L.spheres) l.spheres.push_back({s.p_LC.template cast<T>(), static_cast<T>(s.radius)});
    for (const auto& c : L.capsules)
      l.capsules.push_back({c.p_LA.template cast<T>(), c.p_LB.template cast<T>(), static_cast<T>(c.radius)});
    o.links.push_back(std::move(l));
  }
  for (const auto& J : d.joints)
    o.joints.push_back({J.name,
                        J.type,
                        J.parent,
                        {J.X_PJ.R.template cast<T>(), J.X_PJ.p.template cast<T>()},
                        J.axis.template cast<T>(),
                        static_cast<T>(J.lower),
                        static_cast<T>(J.upper),
                        static_cast<T>(J.effort),
                        static_cast<T>(J.damping)});
  for (std::size_t s = 0; s < 2; ++s) {
    o.arms[s].joints = d.arms[s].joints;
    o.arms[s].elbow = {d.arms[s].elbow.link, d.arms[s].elbow.p_L.template cast<T>()};
    o.arms[s].palm = {d.arms[s].palm.link, d.arms[s].palm.p_L.template cast<T>()};
    o.hands[s].joints = d.hands[s].joints;
    o.hands[s].palm = d.hands[s].palm;
    o.hands[s].knuckle = {d.hands[s].knuckle.link, d.hands[s].knuckle.p_L.template cast<T>()};
    for (std::size_t p = 0; p < 3; ++p)
      o.hands[s].preshapes[p] = {d.hands[s].preshapes[p].open.template cast<T>(),
                                 d.hands[s].preshapes[p].closed.template cast<T>()};
  }
  return o;
}

}  // namespace wbgrasp
