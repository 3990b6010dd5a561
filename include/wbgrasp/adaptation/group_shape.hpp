// wbgrasp: the geometry of a functional group (thesis 6.1-6.3) in its object's frame.
//
// A functional group is a run of contiguous primitives of an object (primitives stacked along the
// model z axis, geometry/object_model.hpp). Everything the adaptation stage computes about a
// group (its bounding box for dimensionally normalised coordinates, its centre for lining groups
// up, its samples for the volume ratios) is expressed in the object frame O of 3.4.2, whose axes
// are the model axes up to a signed permutation when the object has a box, and whose z is the
// model z axis up to sign otherwise. So a primitive's or group's bounding box in O is tight.
#pragma once

#include <vector>

#include "wbgrasp/geometry/placement.hpp"

namespace wbgrasp {

/// A run of contiguous primitives, [first, last] in model order (0 is the bottom primitive).
struct PrimitiveRun {
  int first = 0;
  int last = 0;
  [[nodiscard]] constexpr int size() const { return last - first + 1; }
  [[nodiscard]] constexpr bool contains(int i) const { return first <= i && i <= last; }
  friend constexpr bool operator==(const PrimitiveRun&, const PrimitiveRun&) = default;
};

/// A group's primitives posed in the object frame, and their bounding box there.
template <Scalar S>
struct GroupShapeTpl {
  PrimitiveRun run;                         ///< which primitives of the object
  std::vector<PrimitiveTpl<S>> primitives;  ///< the run's primitives, in model order
  std::vector<RigidTransform<S>> X_OP;      ///< pose of each primitive in the object frame
  AlignedBox3<S> box;                       ///< tight bounding box of the group, object frame
  S volume{};                               ///< m^3
  Vec3<S> com = Vec3<S>::Zero();            ///< centre of volume of the group, object frame
  [[nodiscard]] bool single() const { return primitives.size() == 1; }
  /// The centre the thesis lines groups up by and normalises from: the primitive's centre for a
  /// single primitive, the bounding box's centre for a group (6.2, 6.3).
  [[nodiscard]] Vec3<S> centre() const { return single() ? Vec3<S>(X_OP.front().p) : Vec3<S>(box.center()); }
};
using GroupShape = GroupShapeTpl<double>;

/// The shape of the run of primitives of model m, in the object frame whose pose in the model
/// frame is X_MO (PlacedObject::X_MO). Precondition: 0 <= run.first <= run.last < primitive count.
/// Complexity O(run size).
template <Scalar S>
[[nodiscard]] GroupShapeTpl<S> group_shape(const ObjectModelTpl<S>& m, const RigidTransform<S>& X_MO,
                                           PrimitiveRun run) {
  GroupShapeTpl<S> g;
  g.run = run;
  const auto X_MP = primitive_poses(m);
  const RigidTransform<S> X_OM = X_MO.inverse();
  Vec3<S> moment = Vec3<S>::Zero();
  for (int i = run.first; i <= run.last; ++i) {
    const auto& prim = m.primitives[static_cast<std::size_t>(i)];
    const RigidTransform<S> X_OP = X_OM * X_MP[static_cast<std::size_t>(i)];
    g.primitives.push_back(prim);
    g.X_OP.push_back(X_OP);
    const Vec3<S> h = std::visit([&](const auto& s) { return rotated_half_extents(s, X_OP.R); }, prim);
    g.box.extend(X_OP.p - h);
    g.box.extend(X_OP.p + h);
    const S v = std::visit([](const auto& s) { return volume(s); }, prim);
    g.volume += v;
    moment += v * X_OP.p;
  }
  if (g.volume > S(0)) g.com = moment / g.volume;
  return g;
}

}  // namespace wbgrasp
