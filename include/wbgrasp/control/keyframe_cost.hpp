// wbgrasp: the keyframe cost of thesis 7.1, term by term, and the cost of one keyframe over arm
// angles and object pose that keyframe adjustment minimises (adjustment/) and whose terms 1-4 the
// grasp controller's two phases minimise (7.4, control/grasp_controller.hpp). It lives in control/
// because both use it: the controller sits below adjustment, whose loops run it.
//
// A keyframe asks for contacts (demonstration/keyframe.hpp): for each, a point on the object (ch. 6
// mapped it onto the new object), a point on the body part or the table, their relative orientation
// and their distance along the object's normal (for a hand: the middle knuckle's, 4.3). The cost
// (7.1), "a weighted sum of several parameters whose weights are hand-selected", has these terms:
//   1. arm:                 sum of squared differences of the arm angles from the reference, rad^2;
//   2. object position:     squared distance of the object frame's origin from the reference's, m^2;
//   3. object orientation:  ||R_WO - R_WO,ref||_F^2 (= 4 (1 - cos angle));
//   4. per contact:
//      a. position:    the squared distance between the contact's point on the part and the line
//                      through its point on the object along the object's normal (m^2): the thesis's
//                      "squared distance between the two points" with the along-normal part moved to
//                      4c, so that a recorded contact scores zero (a hand's knuckle is 1-3 cm off the
//                      surface: the literal reading would pull it onto the object, against 4c);
//      b. orientation: ||R_PO - R_PO,recorded||_F^2, the part-object relative orientation;
//      c. distance:    |desired distance - current distance|, the distance along the object's normal
//                      from its point to the part's (m; linear, as the thesis writes it). The loops of
//                      7.2.2 and 7.3 deepen the desired distance of a contact that is not made or slips;
//   5. penetration: sum of (depth - limit)^2 over colliding pairs deeper than the limit, 1.27 mm
//      (0.05 in, 7.1). Our reading of the two the thesis allows: the squared excess, continuous at the
//      limit. The pairs that count (ours; the thesis does not say): every robot collision shape
//      (spheres and capsules) against the object (its deepest primitive); the arms' and hands' shapes
//      against the table top (a slab of KeyframeCostOptions::table_thickness: an arm beneath the
//      table does not collide); the object against the table top (its lowest point below z = 0); and
//      the hands and lower arms against the torso and head and against the other arm's hand and
//      lower arm (not the legs: an idle arm rests on the lap, under the table). A part with a desired contact is
//      allowed down to its desired depth (limit = max(1.27 mm, -desired distance)): the loops deepen contacts on
//      purpose;
//   6. table (7.5), for the end and table-depart keyframes only: d_target - d when the object's lowest
//      point is d above the table top and d < d_target, else 0; linear, with a high weight.
// Every weight and threshold is a field of KeyframeCostOptionsTpl (the thesis gives none).
//
// The variables (KeyframeCost): the 14 arm angles (right arm then left, each shoulder first) and,
// unless the keyframe's object pose is fixed (the first keyframe with the robot touching: the object
// has not moved yet, 6.4.3), the object pose as a position and a rotation vector w, R_WO = exp(w)
// R_WO,ref. The hands keep the angles of the configuration the cost is built with: the grasp
// controllers, not adjustment, move the fingers (the caller passes the hands' open preshape).
//
// Cost per evaluation: one forward kinematics, the robot's collision shapes against the object's
// primitives (pruned by bounding boxes; spheres in closed form, capsules by GJK/EPA), the table, and
// the self-collision pairs (pruned by per-link bounding spheres).
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "wbgrasp/concepts/optimizer.hpp"
#include "wbgrasp/concepts/robot.hpp"
#include "wbgrasp/concepts/shape.hpp"
#include "wbgrasp/demonstration/keyframe.hpp"
#include "wbgrasp/geometry/convex_distance.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/posed_primitives.hpp"
#include "wbgrasp/geometry/table.hpp"
#include "wbgrasp/robot/robot_traits.hpp"  // the core's RobotModel as a GraspingRobot

namespace wbgrasp {

// ---- the terms, one function each -------------------------------------------------------------

/// Term 1: sum of squared differences of the arm angles from the reference, rad^2.
template <class V1, class V2>
[[nodiscard]] auto arm_angle_cost(const Eigen::MatrixBase<V1>& q, const Eigen::MatrixBase<V2>& q_ref) {
  return (q - q_ref).squaredNorm();
}

/// Term 2: squared distance of the object's position from the reference's, m^2.
template <Scalar S>
[[nodiscard]] S object_position_cost(const Vec3<S>& p, const Vec3<S>& p_ref) {
  return (p - p_ref).squaredNorm();
}

/// Term 3 (and 4b): the sum of squared differences of the elements of two rotation matrices,
/// ||R - R_ref||_F^2 = 4 (1 - cos angle) for the angle between them.
template <Scalar S>
[[nodiscard]] S orientation_cost(const Mat3<S>& R, const Mat3<S>& R_ref) {
  return (R - R_ref).squaredNorm();
}

/// Term 4a: the squared distance (m^2) between the part's point p_P and the line through the
/// object's point p_O along the object's unit normal n (all world): zero when the part point is
/// anywhere on the normal, so the distance along it is 4c's alone.
template <Scalar S>
[[nodiscard]] S contact_position_cost(const Vec3<S>& p_O, const Vec3<S>& n, const Vec3<S>& p_P) {
  const Vec3<S> v = p_P - p_O;
  return (v - n.dot(v) * n).squaredNorm();
}

/// The distance along the object's unit normal n from its point p_O to the part's p_P (m; < 0:
/// the part point is inside the object's surface there).
template <Scalar S>
[[nodiscard]] S contact_normal_distance(const Vec3<S>& p_O, const Vec3<S>& n, const Vec3<S>& p_P) {
  return n.dot(p_P - p_O);
}

/// Term 4c: |desired - current| distance along the normal, m (linear, as 7.1 writes it).
template <Scalar S>
[[nodiscard]] S contact_distance_cost(S desired, S current) {
  return std::abs(desired - current);
}

/// Term 4c smoothed (ours, for the grasp controller's least-squares phases): the pseudo-Huber
/// function sqrt(e^2 + delta^2) - delta of e = desired - current, m: |e| - delta far from 0 (the
/// thesis's linear term less a constant), e^2 / (2 delta) within delta of it, so that its residual
/// sign(e) sqrt(...) is smooth and Gauss-Newton converges (|e| has no curvature to model).
template <Scalar S>
[[nodiscard]] S smoothed_contact_distance_cost(S desired, S current, S delta) {
  const S e = desired - current;
  return std::sqrt(e * e + delta * delta) - delta;
}

/// Term 5 for one colliding pair: (depth - allowed)^2 past `allowed` (m^2), 0 otherwise;
/// allowed = max(limit, exempt_depth), exempt_depth a desired contact's depth (-desired distance).
template <Scalar S>
[[nodiscard]] S penetration_cost(S depth, S limit, S exempt_depth = S(0)) {
  const S excess = depth - std::max(limit, exempt_depth);
  return excess > S(0) ? excess * excess : S(0);
}

/// Term 6 (7.5): target - clearance when the object's lowest point is `clearance` above the table
/// top and that is less than `target`, else 0 (m; linear).
template <Scalar S>
[[nodiscard]] S table_cost(S clearance, S target) {
  return clearance < target ? target - clearance : S(0);
}

// ---- settings and results -------------------------------------------------------------------

/// The weights of the terms (ours, the thesis gives none). Magnitudes: a 1 cm contact error along
/// the surface costs 0.2, 1 cm along the normal 0.5, 5 mm of penetration past the limit 5, 1 cm
/// short of the table clearance 5, one arm joint 0.3 rad off the reference 0.09.
struct KeyframeCostWeights {
  double arm = 1;                    ///< term 1, per rad^2
  double object_position = 100;      ///< term 2, per m^2
  double object_orientation = 0.5;   ///< term 3, per unit of ||dR||_F^2
  double contact_position = 2000;    ///< term 4a, per m^2
  double contact_orientation = 0.2;  ///< term 4b, per unit of ||dR||_F^2
  double contact_distance = 50;      ///< term 4c, per m
  double penetration = 2e5;          ///< term 5, per m^2 past the limit
  double table = 500;                ///< term 6, per m short of the clearance
};

/// Settings of the keyframe cost.
struct KeyframeCostOptions {
  KeyframeCostWeights weights{};
  double penetration_limit = 0.05 * 0.0254;  ///< m: 0.05 in (7.1); shallower collisions are free
  double table_clearance = 0.03;             ///< m: d_target of 7.5, the object's lowest point above the table top
  bool collisions = true;                    ///< term 5 (the quick pass that gives the initial guess leaves it out)
  bool self_collisions = true;               ///< term 5's hands and lower arms against the body and each other
  bool arm_table_collisions = true;          ///< term 5's arms and hands against the table top
  double object_range = 0.5;                 ///< m: the object position's bounds about the reference
  Table table{};                             ///< the table top's extent (the arms' table collisions count over it)
  /// m: the table top's thickness for the arms' collisions with it: a shape collides when it
  /// reaches into the slab between z = -thickness and z = 0 over the table top (an arm hanging
  /// beneath the table does not). The simulator's robot never touches the table, so this check is
  /// the core's alone.
  double table_thickness = 0.03;
};

/// The value of each term and their weighted sum.
struct KeyframeCostTerms {
  double arm = 0, object_position = 0, object_orientation = 0;                 ///< terms 1-3, unweighted
  double contact_position = 0, contact_orientation = 0, contact_distance = 0;  ///< terms 4a-4c, summed over contacts
  double penetration = 0;                                                      ///< term 5, summed over pairs, m^2
  double table = 0;                                                            ///< term 6, m
  double deepest = 0;  ///< m: the deepest collision counted by term 5 (before the limit)
  /// The pair of the deepest collision: the robot part (or the table, for the object below the
  /// table top) and what it meets (the object, the table, or the body part it collides with).
  BodyPart deepest_part = BodyPart::table;
  std::optional<BodyPart> deepest_against;  ///< nullopt: the object
  int deepest_link = -1;                    ///< the robot link of deepest_part, -1 for the table
  double total = 0;                         ///< the weighted sum
};

/// What a keyframe asks for: its contacts (every non-hand contact, the table's included, and each
/// hand's knuckle contact) and whether it must hold the object off the table.
struct KeyframeTargets {
  std::vector<KeyframeContact> contacts;
  bool avoid_table = false;
};

/// The targets of a keyframe: its contacts and its hands' knuckle contacts; avoid_table as the
/// keyframe says, else for the end and table-depart kinds (7.5).
[[nodiscard]] inline KeyframeTargets keyframe_targets(const Keyframe& k) {
  KeyframeTargets t;
  t.contacts = k.contacts;
  for (const HandState& h : k.hands)
    if (h.contact) t.contacts.push_back(*h.contact);
  t.avoid_table = k.avoid_table.value_or(k.kind == KeyframeKind::end || k.kind == KeyframeKind::table_depart);
  return t;
}

/// A configuration with each hand at the open angles of the preshape its keyframe commands: what
/// the cost's collision terms see, since the grasp controllers, not adjustment, close the fingers
/// (7.2.1), and a world reset opens the hands to their commanded preshape.
template <GraspingRobot R>
[[nodiscard]] Eigen::VectorXd with_open_hands(const R& robot, const Eigen::VectorXd& q,
                                              const std::array<HandState, 2>& hands) {
  Eigen::VectorXd out = q;
  for (Side s : both_sides) {
    const auto idx = robot_traits<R>::hand_q_indices(robot, s);
    const auto& open = robot_traits<R>::preshape(robot, s, hands[index_of(s)].preshape).open;
    for (std::size_t j = 0; j < idx.size(); ++j) out[idx[j]] = open[static_cast<Eigen::Index>(j)];
  }
  return out;
}

namespace detail {

/// The lowest point of an object (posed primitives) above the table top, m (< 0: below it).
template <Scalar S>
S lowest_point_z(std::span<const PosedPrimitive<S>> primitives) {
  S low = std::numeric_limits<S>::infinity();
  for (const PosedPrimitive<S>& p : primitives) {
    const Vec3<S> d = p.X_WP.R.transpose() * Vec3<S>(S(0), S(0), S(-1));
    const Vec3<S> s = std::visit([&](const auto& prim) { return support_point(prim, d); }, p.shape);
    low = std::min(low, (p.X_WP * s).z());
  }
  return low;
}

/// The depth of the deepest overlap of a sphere or capsule (world) with any primitive, 0 if none.
template <Scalar S>
S deepest_in_object(const CollisionShapeTpl<S>& c, std::span<const PosedPrimitive<S>> primitives) {
  using Kind = typename CollisionShapeTpl<S>::Kind;
  S deepest = S(0);
  for (const PosedPrimitive<S>& p : primitives) {
    if (!may_overlap(p, c.p_a, c.p_b, c.radius)) continue;
    DistanceResult<S> r;
    const DistanceRequest<S> req{};
    if (c.kind == Kind::sphere) {
      const SphereTpl<S> s{c.radius};
      std::visit([&](const auto& prim) { distance(s, RigidTransform<S>::translation(c.p_a), prim, p.X_WP, req, r); },
                 p.shape);
    } else {
      const auto [cap, X] = as_posed_capsule(c);
      std::visit([&](const auto& prim) { distance(cap, X, prim, p.X_WP, req, r); }, p.shape);
    }
    deepest = std::max(deepest, -r.signed_distance);
  }
  return deepest;
}

/// The overlap depth of two spheres-or-capsules (world), 0 if apart.
template <Scalar S>
S shape_overlap(const CollisionShapeTpl<S>& a, const CollisionShapeTpl<S>& b) {
  const auto seg = [](const CollisionShapeTpl<S>& c) {
    const Vec3<S> d = c.p_b - c.p_a;
    const S len = d.norm();
    return std::tuple<Vec3<S>, Vec3<S>, S>{(c.p_a + c.p_b) / S(2), len > S(0) ? Vec3<S>(d / len) : Vec3<S>::UnitZ(),
                                           len / S(2)};
  };
  const auto [pa, ua, ha] = seg(a);
  const auto [pb, ub, hb] = seg(b);
  const auto [ca, cb] = closest_points_on_segments<S>(pa, ua, ha, pb, ub, hb);
  return std::max(S(0), a.radius + b.radius - (cb - ca).norm());
}

/// Whether a part's shapes take part in the self-collision pairs, and on which side of them: the
/// hands and lower arms move (group 1 of their side); the torso and head are the body (group 2);
/// the upper arms and shoulders none (they meet the torso at the shoulder), nor the legs and
/// buttocks: an idle arm rests on the lap (the demonstrations' left arm, 17 mm into the legs'
/// capsules), under the table top, where no object goes.
constexpr int self_collision_group(BodyPart p) {
  switch (p) {
    case BodyPart::left_hand:
    case BodyPart::right_hand:
    case BodyPart::left_lower_arm:
    case BodyPart::right_lower_arm:
      return 1;
    case BodyPart::torso:
    case BodyPart::head:
      return 2;
    default:
      return 0;
  }
}

}  // namespace detail

/// The cost of one keyframe over its variables (file comment): a CostFunction for the optimisers
/// of concepts/optimizer.hpp, with its bounds, its start, and each term for reports.
/// @tparam R a GraspingRobot in double (robot_traits<R>::scalar_type == double)
/// Holds references to the robot and the object: both must outlive it. Not thread-safe (it keeps
/// a kinematics workspace); copy it per thread.
template <GraspingRobot R>
class KeyframeCost {
  static_assert(std::is_same_v<robot_scalar_t<R>, double>, "KeyframeCost works in double (the optimisers do)");
  using traits = robot_traits<R>;

 public:
  /// @param q          the whole configuration: its arm angles are the reference (terms 1) and the
  ///                   start, its hand angles stay as given
  /// @param X_WO       the object pose of the reference (terms 2-3) and the start
  /// @param fix_object whether the object pose is fixed at X_WO (the first keyframe with contact)
  KeyframeCost(const R& robot, const PlacedObject& object, const Eigen::VectorXd& q, const RigidTransform<double>& X_WO,
               KeyframeTargets targets, bool fix_object, KeyframeCostOptions options = {})
      : robot_(&robot),
        object_(&object),
        q_ref_(q),
        X_WO_ref_(X_WO),
        targets_(std::move(targets)),
        fix_object_(fix_object),
        options_(options),
        data_(traits::make_data(robot)),
        X_OM_(object.X_MO.inverse()) {
    if (q.size() != traits::configuration_size(robot))
      throw std::invalid_argument("KeyframeCost: the configuration has " + std::to_string(q.size()) +
                                  " angles, the robot " + std::to_string(traits::configuration_size(robot)));
    std::size_t k = 0;
    for (Side s : arm_sides)
      for (Eigen::Index i : traits::arm_q_indices(robot, s)) arm_index_[k++] = i;
    for (const KeyframeContact& c : targets_.contacts)
      if (c.desired() < 0) {
        double& e = exempt_[index_of(c.part)];
        e = std::max(e, -c.desired());
      }
  }

  /// The arms' order in the variables: right, then left.
  static constexpr std::array<Side, 2> arm_sides{Side::right, Side::left};
  static constexpr Eigen::Index arm_variables = 2 * static_cast<Eigen::Index>(arm_joint_count);

  /// 14, or 20 with the object pose.
  [[nodiscard]] Eigen::Index size() const { return arm_variables + (fix_object_ ? 0 : 6); }
  /// The reference as variables (the object's rotation vector 0).
  [[nodiscard]] Eigen::VectorXd start() const {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(size());
    for (Eigen::Index k = 0; k < arm_variables; ++k) x[k] = q_ref_[arm_index_[static_cast<std::size_t>(k)]];
    if (!fix_object_) x.segment<3>(arm_variables) = X_WO_ref_.p;
    return x;
  }
  /// Joint limits; the object position within object_range of the reference, each rotation-vector
  /// component within [-pi, pi].
  [[nodiscard]] BoxBounds bounds() const {
    BoxBounds b{Eigen::VectorXd(size()), Eigen::VectorXd(size())};
    for (Eigen::Index k = 0; k < arm_variables; ++k) {
      b.lower[k] = traits::lower_limits(*robot_)[arm_index_[static_cast<std::size_t>(k)]];
      b.upper[k] = traits::upper_limits(*robot_)[arm_index_[static_cast<std::size_t>(k)]];
    }
    if (!fix_object_) {
      b.lower.segment<3>(arm_variables) = X_WO_ref_.p.array() - options_.object_range;
      b.upper.segment<3>(arm_variables) = X_WO_ref_.p.array() + options_.object_range;
      b.lower.segment<3>(arm_variables + 3).setConstant(-std::numbers::pi);
      b.upper.segment<3>(arm_variables + 3).setConstant(std::numbers::pi);
    }
    return b;
  }
  /// The whole configuration and the object pose the variables stand for.
  [[nodiscard]] std::pair<Eigen::VectorXd, RigidTransform<double>> configuration(const Eigen::VectorXd& x) const {
    Eigen::VectorXd q = q_ref_;
    for (Eigen::Index k = 0; k < arm_variables; ++k) q[arm_index_[static_cast<std::size_t>(k)]] = x[k];
    RigidTransform<double> X = X_WO_ref_;
    if (!fix_object_) {
      X.p = x.segment<3>(arm_variables);
      const Vec3<double> w = x.segment<3>(arm_variables + 3);
      const double a = w.norm();
      if (a > 0) X.R = Eigen::AngleAxisd(a, w / a).toRotationMatrix() * X_WO_ref_.R;
    }
    return {q, X};
  }
  /// The variables of a configuration and object pose (the rotation vector of R_WO R_WO,ref^T).
  [[nodiscard]] Eigen::VectorXd variables(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) const {
    Eigen::VectorXd x(size());
    for (Eigen::Index k = 0; k < arm_variables; ++k) x[k] = q[arm_index_[static_cast<std::size_t>(k)]];
    if (!fix_object_) {
      x.segment<3>(arm_variables) = X_WO.p;
      const Eigen::AngleAxisd aa(Mat3<double>(X_WO.R * X_WO_ref_.R.transpose()));
      x.segment<3>(arm_variables + 3) = aa.angle() * aa.axis();
    }
    return x;
  }

  /// Every term at x, and the weighted sum.
  [[nodiscard]] KeyframeCostTerms terms(const Eigen::VectorXd& x) {
    const auto [q, X_WO] = configuration(x);
    return terms(q, X_WO);
  }
  /// Every term at a configuration and object pose.
  [[nodiscard]] KeyframeCostTerms terms(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO) {
    KeyframeCostTerms t;
    traits::forward_kinematics(*robot_, data_, q);
    for (std::size_t k = 0; k < arm_index_.size(); ++k) {
      const double d = q[arm_index_[k]] - q_ref_[arm_index_[k]];
      t.arm += d * d;
    }
    t.object_position = object_position_cost(X_WO.p, X_WO_ref_.p);
    t.object_orientation = orientation_cost(X_WO.R, X_WO_ref_.R);
    for (const KeyframeContact& c : targets_.contacts) {
      const RigidTransform<double> X_WP = traits::body_part_pose(*robot_, data_, c.part);
      const Vec3<double> p_O = X_WO * c.p_O, n = X_WO.R * c.n_O, p_P = X_WP * c.p_P;
      t.contact_position += contact_position_cost(p_O, n, p_P);
      t.contact_orientation += orientation_cost(Mat3<double>(X_WP.R.transpose() * X_WO.R), c.R_PO);
      t.contact_distance += contact_distance_cost(c.desired(), contact_normal_distance(p_O, n, p_P));
    }
    const std::vector<PosedPrimitive<double>> prims = posed_primitives(object_->model, X_WO * X_OM_);
    const double low = detail::lowest_point_z<double>(prims);
    if (targets_.avoid_table) t.table = table_cost(low, options_.table_clearance);
    if (options_.collisions) add_penetration(prims, low, t);
    const KeyframeCostWeights& w = options_.weights;
    t.total = w.arm * t.arm + w.object_position * t.object_position + w.object_orientation * t.object_orientation +
              w.contact_position * t.contact_position + w.contact_orientation * t.contact_orientation +
              w.contact_distance * t.contact_distance + w.penetration * t.penetration + w.table * t.table;
    return t;
  }
  /// The weighted sum at x (the CostFunction).
  double operator()(const Eigen::VectorXd& x) { return terms(x).total; }

  [[nodiscard]] const KeyframeTargets& targets() const { return targets_; }
  [[nodiscard]] const KeyframeCostOptions& options() const { return options_; }
  [[nodiscard]] bool object_fixed() const { return fix_object_; }

 private:
  void add_penetration(std::span<const PosedPrimitive<double>> prims, double low, KeyframeCostTerms& t) {
    const double limit = options_.penetration_limit;
    auto count = [&](double depth, double exempt, BodyPart part, int link, std::optional<BodyPart> against) {
      if (depth <= 0) return;
      if (depth > t.deepest) {
        t.deepest = depth;
        t.deepest_part = part;
        t.deepest_link = link;
        t.deepest_against = against;
      }
      t.penetration += penetration_cost(depth, limit, exempt);
    };
    count(-low, exempt_[index_of(BodyPart::table)], BodyPart::table, -1, std::nullopt);  // the object below the table
    shapes_ = traits::collision_shapes(*robot_, data_);
    const Table& table = options_.table;
    for (const PartShapeTpl<double>& s : shapes_) {
      count(detail::deepest_in_object<double>(s.shape, prims), exempt_[index_of(s.part)], s.part, s.link, std::nullopt);
      if (options_.arm_table_collisions && side_of(s.part) &&
          (s.part == hand_part(*side_of(s.part)) || s.part == lower_arm_part(*side_of(s.part)) ||
           s.part == upper_arm_part(*side_of(s.part)))) {
        const Vec3<double>& lo = s.shape.p_a.z() <= s.shape.p_b.z() ? s.shape.p_a : s.shape.p_b;
        const double z_low = lo.z() - s.shape.radius,
                     z_top = std::max(s.shape.p_a.z(), s.shape.p_b.z()) + s.shape.radius;
        if (std::abs(lo.x()) <= table.half_width && lo.y() >= 0 && lo.y() <= table.depth)
          count(std::min(-z_low, z_top + options_.table_thickness), 0, s.part, s.link, BodyPart::table);
      }
    }
    if (options_.self_collisions) add_self_collisions(count);
  }

  template <class Count>
  void add_self_collisions(Count& count) {
    // per-link bounding spheres of the shapes (links in order, a link's shapes together)
    links_.clear();
    for (std::size_t i = 0; i < shapes_.size(); ++i) {
      const PartShapeTpl<double>& s = shapes_[i];
      const int g = detail::self_collision_group(s.part);
      if (g == 0) continue;
      if (links_.empty() || links_.back().link != s.link)
        links_.push_back({s.link, s.part, g, i, i, Vec3<double>::Zero(), 0});
      links_.back().last = i;
    }
    for (LinkBound& L : links_) {
      Vec3<double> c = Vec3<double>::Zero();
      for (std::size_t i = L.first; i <= L.last; ++i) c += (shapes_[i].shape.p_a + shapes_[i].shape.p_b) / 2;
      c /= static_cast<double>(L.last - L.first + 1);
      double r = 0;
      for (std::size_t i = L.first; i <= L.last; ++i) {
        const CollisionShapeTpl<double>& sh = shapes_[i].shape;
        r = std::max({r, (sh.p_a - c).norm() + sh.radius, (sh.p_b - c).norm() + sh.radius});
      }
      L.centre = c;
      L.radius = r;
    }
    for (std::size_t a = 0; a < links_.size(); ++a) {
      if (links_[a].group != 1) continue;
      const Side side = *side_of(links_[a].part);
      for (std::size_t b = 0; b < links_.size(); ++b) {
        const LinkBound& B = links_[b];
        // the body, and the other arm's hand and lower arm (each such pair once: a on the right)
        const bool body = B.group == 2;
        const bool other_arm = B.group == 1 && side_of(B.part) != side && side == Side::right;
        if (!body && !other_arm) continue;
        if ((links_[a].centre - B.centre).norm() >= links_[a].radius + B.radius) continue;
        for (std::size_t i = links_[a].first; i <= links_[a].last; ++i)
          for (std::size_t j = B.first; j <= B.last; ++j)
            count(detail::shape_overlap(shapes_[i].shape, shapes_[j].shape), 0.0, links_[a].part, links_[a].link,
                  B.part);
      }
    }
  }

  struct LinkBound {
    int link;
    BodyPart part;
    int group;
    std::size_t first, last;
    Vec3<double> centre;
    double radius;
  };

  const R* robot_;
  const PlacedObject* object_;
  Eigen::VectorXd q_ref_;
  RigidTransform<double> X_WO_ref_;
  KeyframeTargets targets_;
  bool fix_object_;
  KeyframeCostOptions options_;
  robot_data_t<R> data_;
  RigidTransform<double> X_OM_;
  std::array<Eigen::Index, 2 * arm_joint_count> arm_index_{};
  std::array<double, body_part_count> exempt_{};  ///< m: per part, the deepest desired depth
  std::vector<PartShapeTpl<double>> shapes_;
  std::vector<LinkBound> links_;
};

}  // namespace wbgrasp
