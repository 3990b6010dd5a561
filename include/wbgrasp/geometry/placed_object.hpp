// wbgrasp: an object model standing on the table, with everything derived from it once.
#pragma once

#include "wbgrasp/geometry/object_frame.hpp"

namespace wbgrasp {

/// An object model placed on the table (3.4): a value computed once by place_on_table.
/// Frames: W world, M model (construction), O object frame of 3.4.2.
template <Scalar S>
struct PlacedObjectTpl {
  ObjectModelTpl<S> model;
  MassPropertiesTpl<S> mass_M;  ///< in the model frame
  RigidTransform<S> X_WM;       ///< model frame in the world, resting on z = 0
  RigidTransform<S> X_MO;       ///< object frame in the model frame
  AlignedBox3<S> box_W;         ///< world axis-aligned bounding box

  [[nodiscard]] RigidTransform<S> X_WO() const { return X_WM * X_MO; }
  /// Centre of mass in the world.
  [[nodiscard]] Vec3<S> com_W() const { return X_WM * mass_M.com; }
  /// Inertia about the centre of mass in world axes.
  [[nodiscard]] Mat3<S> inertia_W() const { return mass_M.transformed(X_WM).inertia; }
  /// Inertia about the centre of mass in object-frame axes.
  [[nodiscard]] Mat3<S> inertia_O() const { return mass_M.transformed(X_MO.inverse()).inertia; }
};
using PlacedObject = PlacedObjectTpl<double>;

/// Places the model on the table at its placement (table_pose) and computes its mass
/// properties, object frame and world bounding box.
template <Scalar S>
PlacedObjectTpl<S> place_on_table(ObjectModelTpl<S> m) {
  PlacedObjectTpl<S> o;
  o.mass_M = mass_properties(m);
  o.X_WM = table_pose(m, o.mass_M.com);
  o.X_MO = object_frame(m, o.X_WM.R, o.mass_M);
  o.box_W = bounding_box(m, o.X_WM);
  o.model = std::move(m);
  return o;
}

}  // namespace wbgrasp
