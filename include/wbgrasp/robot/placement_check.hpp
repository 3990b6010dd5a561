// wbgrasp: can an object be put on the table in front of the robot as its file says (3.2)?
#pragma once

#include <cstdio>
#include <optional>
#include <string>

#include "wbgrasp/geometry/convex_distance.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/table.hpp"
#include "wbgrasp/robot/forward_kinematics.hpp"

namespace wbgrasp {

/// Why an object cannot be placed, or nothing.
struct PlacementProblem {
  std::string field;   ///< the object file's field to blame ("pose.position", "primitives")
  std::string reason;  ///< one line, with the numbers
};

/// Checks an object resting at its table pose against the table top and the robot in
/// configuration q: its bounding box must lie on the table top (within `table`'s edges; the front
/// edge is y = 0), and no collision shape of the robot may overlap it (signed distance below
/// -tolerance). Complexity: one distance query per robot collision shape and primitive.
inline std::optional<PlacementProblem> placement_problem(const RobotModel& robot, const Eigen::VectorXd& q,
                                                         const PlacedObject& object, const Table& table = {},
                                                         double tolerance = 1e-4) {
  auto fmt = [](double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.3f", v);
    return std::string(b);
  };
  const AlignedBox3<double>& box = object.box_W;
  const Vec3<double> size = box.sizes();
  if (size.x() > 2 * table.half_width || size.y() > table.depth)
    return PlacementProblem{"primitives", "too large for the table top (" + fmt(2 * table.half_width) + " x " +
                                              fmt(table.depth) + " m): its bounding box is " + fmt(size.x()) + " x " +
                                              fmt(size.y()) + " m"};
  if (box.min().y() < 0)
    return PlacementProblem{"pose.position", "overhangs the table's front edge (y = 0): its bounding box reaches y = " +
                                                 fmt(box.min().y()) + " m"};
  if (box.max().y() > table.depth)
    return PlacementProblem{"pose.position", "overhangs the table's far edge (y = " + fmt(table.depth) +
                                                 " m): its bounding box reaches y = " + fmt(box.max().y()) + " m"};
  if (box.min().x() < -table.half_width || box.max().x() > table.half_width)
    return PlacementProblem{"pose.position", "overhangs the table's side edge (x = +-" + fmt(table.half_width) +
                                                 " m): its bounding box spans x = " + fmt(box.min().x()) + " to " +
                                                 fmt(box.max().x()) + " m"};
  RobotData data(robot);
  forward_kinematics(robot, data, q);
  for (const PartShapeTpl<double>& s : world_collision_shapes(robot, data)) {
    const auto [capsule, X_WC] = as_posed_capsule(s.shape);
    const ObjectDistanceResult<double> d = distance_to_object(capsule, X_WC, object.model, object.X_WM);
    if (d.signed_distance < -tolerance)
      return PlacementProblem{"pose.position", "overlaps the robot's " + std::string(name_of(s.part)) + " (link " +
                                                   robot.link(s.link).name + ") by " + fmt(-d.signed_distance) + " m"};
  }
  return std::nullopt;
}

}  // namespace wbgrasp
