// wbgrasp: the vocabulary of the robot (thesis 3.2): body parts, sides, preshapes, and the
// collision shapes of a link in any frame.
//
// A body part is what the pipeline talks about: a contact is "on the right hand" or "on the
// torso", never on a link. Every link of the robot carries one body-part tag; the table and the
// floor are parts of the world that contacts may name too. Whether a contact on a part is
// recorded (it is part of a grasp) or the part is only an obstacle is fixed by the thesis (3.2):
// hands, lower and upper arms, shoulders and the torso are recorded; head, buttocks, legs and
// feet are obstacles; table and floor are the environment.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

/// The named body parts of 3.2 and the two environment parts contacts may name.
enum class BodyPart : std::uint8_t {
  left_hand,
  right_hand,
  left_lower_arm,
  right_lower_arm,
  left_upper_arm,
  right_upper_arm,
  left_shoulder,
  right_shoulder,
  torso,
  head,
  buttocks,
  legs,
  feet,
  table,
  floor,
};

/// Number of BodyPart values, and of the robot's own parts (all but table and floor).
inline constexpr std::size_t body_part_count = 15;
inline constexpr std::size_t robot_body_part_count = 13;

/// What a contact on a part means (3.2).
enum class BodyPartRole : std::uint8_t {
  recorded,     ///< hands, arms, shoulders, torso: contacts are part of a grasp
  obstacle,     ///< head, buttocks, legs, feet: contacts are not recorded
  environment,  ///< table, floor: not part of the robot
};

/// The two arms and hands. Index 0 is left, 1 is right (std::to_underlying for arrays).
enum class Side : std::uint8_t { left, right };

/// The three hand preshapes of 3.3.2 (Figure 3.3).
enum class Preshape : std::uint8_t {
  flat,     ///< flat hand, for wrapping around larger surfaces
  l_shape,  ///< thumb spread at a right angle to straight fingers, for medium objects
  c_shape,  ///< fingers and thumb curved into a C, for small objects between the tips
};

inline constexpr std::array<BodyPart, body_part_count> all_body_parts{
    BodyPart::left_hand,      BodyPart::right_hand,
    BodyPart::left_lower_arm, BodyPart::right_lower_arm,
    BodyPart::left_upper_arm, BodyPart::right_upper_arm,
    BodyPart::left_shoulder,  BodyPart::right_shoulder,
    BodyPart::torso,          BodyPart::head,
    BodyPart::buttocks,       BodyPart::legs,
    BodyPart::feet,           BodyPart::table,
    BodyPart::floor};
inline constexpr std::array<Side, 2> both_sides{Side::left, Side::right};
inline constexpr std::array<Preshape, 3> all_preshapes{Preshape::flat, Preshape::l_shape, Preshape::c_shape};

[[nodiscard]] constexpr std::size_t index_of(BodyPart p) { return static_cast<std::size_t>(p); }
[[nodiscard]] constexpr std::size_t index_of(Side s) { return static_cast<std::size_t>(s); }
[[nodiscard]] constexpr std::size_t index_of(Preshape p) { return static_cast<std::size_t>(p); }

/// The role of a part in contacts (3.2).
[[nodiscard]] constexpr BodyPartRole role_of(BodyPart p) {
  switch (p) {
    case BodyPart::head:
    case BodyPart::buttocks:
    case BodyPart::legs:
    case BodyPart::feet:
      return BodyPartRole::obstacle;
    case BodyPart::table:
    case BodyPart::floor:
      return BodyPartRole::environment;
    default:
      return BodyPartRole::recorded;
  }
}

/// The side a part belongs to, if it has one (hands, arms, shoulders).
[[nodiscard]] constexpr std::optional<Side> side_of(BodyPart p) {
  if (index_of(p) >= index_of(BodyPart::torso)) return std::nullopt;
  return index_of(p) % 2 == 0 ? Side::left : Side::right;
}

/// The same part on the other side (the left-right flip of 6.x); parts without a side map to themselves.
[[nodiscard]] constexpr BodyPart mirrored(BodyPart p) {
  if (!side_of(p)) return p;
  return static_cast<BodyPart>(index_of(p) ^ 1U);
}
[[nodiscard]] constexpr Side other(Side s) { return s == Side::left ? Side::right : Side::left; }

/// The hand, lower arm, upper arm and shoulder of one side.
[[nodiscard]] constexpr BodyPart hand_part(Side s) {
  return s == Side::left ? BodyPart::left_hand : BodyPart::right_hand;
}
[[nodiscard]] constexpr BodyPart lower_arm_part(Side s) {
  return s == Side::left ? BodyPart::left_lower_arm : BodyPart::right_lower_arm;
}
[[nodiscard]] constexpr BodyPart upper_arm_part(Side s) {
  return s == Side::left ? BodyPart::left_upper_arm : BodyPart::right_upper_arm;
}
[[nodiscard]] constexpr BodyPart shoulder_part(Side s) {
  return s == Side::left ? BodyPart::left_shoulder : BodyPart::right_shoulder;
}

/// snake_case names, as in files: "left_hand", ..., "table", "floor".
[[nodiscard]] constexpr std::string_view name_of(BodyPart p) {
  constexpr std::array<std::string_view, body_part_count> names{
      "left_hand",       "right_hand",    "left_lower_arm", "right_lower_arm", "left_upper_arm",
      "right_upper_arm", "left_shoulder", "right_shoulder", "torso",           "head",
      "buttocks",        "legs",          "feet",           "table",           "floor"};
  return names[index_of(p)];
}
[[nodiscard]] constexpr std::string_view name_of(Side s) { return s == Side::left ? "left" : "right"; }
/// "flat", "l", "c".
[[nodiscard]] constexpr std::string_view name_of(Preshape p) {
  constexpr std::array<std::string_view, 3> names{"flat", "l", "c"};
  return names[index_of(p)];
}

[[nodiscard]] constexpr std::optional<BodyPart> body_part_from_name(std::string_view n) {
  for (BodyPart p : all_body_parts)
    if (name_of(p) == n) return p;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<Side> side_from_name(std::string_view n) {
  for (Side s : both_sides)
    if (name_of(s) == n) return s;
  return std::nullopt;
}
[[nodiscard]] constexpr std::optional<Preshape> preshape_from_name(std::string_view n) {
  for (Preshape p : all_preshapes)
    if (name_of(p) == n) return p;
  return std::nullopt;
}

/// A collision shape of the robot: a sphere (p_b == p_a) or a capsule (the points within radius
/// of the segment p_a p_b), in the frame the context says (a link frame in the model, the world
/// frame in the output of world_collision_shapes). Spheres are the robot's contact surfaces in
/// the simulator too; capsules serve the core's own collision checks only.
template <Scalar S>
struct CollisionShapeTpl {
  enum class Kind : std::uint8_t { sphere, capsule };
  Kind kind = Kind::sphere;
  Vec3<S> p_a = Vec3<S>::Zero();  ///< sphere centre, or the capsule's first end point (m)
  Vec3<S> p_b = Vec3<S>::Zero();  ///< equal to p_a for a sphere, or the capsule's second end point (m)
  S radius{};                     ///< m, > 0
};

/// A collision shape placed in the world, with the part and link it belongs to.
template <Scalar S>
struct PartShapeTpl {
  BodyPart part = BodyPart::torso;
  int link = 0;
  CollisionShapeTpl<S> shape;  ///< world frame
};

}  // namespace wbgrasp
