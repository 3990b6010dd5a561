// wbgrasp::simbody: the world built from the core's values (a robot model and a placed object).
#pragma once

#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/robot/robot_model.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace wbgrasp::simbody {

/// How the world computes contact.
enum class ContactModel {
  /// Closed-form sphere-primitive, sphere-sphere and support-point contact in one force element,
  /// Hunt-Crossley normal force and anchored (sticking) friction: the default.
  analytic,
  /// Simbody's own compliant contact with the object's boxes and cylinders as triangle meshes: the
  /// slow reference the analytic contact is checked against.
  mesh
};

/// The switches and numbers of a world that users set; the rest are the adapter's measured defaults.
struct WorldOptions {
  ContactModel contact = ContactModel::analytic;
  bool gravity = true;
  bool table = true;
  double friction = 0.75;  ///< static, every contact (3.2.1)
  // ---- ContactModel::mesh only
  double transition_velocity = 1e-4;  ///< m/s: Simbody's default 0.01 lets loaded contacts creep
  double max_mesh_edge = 0.002;       ///< m, longest triangle edge of the object's meshes
  /// The object meets the table through support spheres at its box corners and cylinder rims
  /// (true, fast; bridge::TableContact says what this approximates) or through its meshes (false).
  bool table_support_points = true;
  double accuracy = 1e-3;  ///< the CPodes integrator's relative accuracy
  /// CPodes' Newton iteration: iterations per step on its Jacobian before it builds a new one, and
  /// the convergence coefficient (see bridge::WorldSettings for the measurements behind 10 and 0.003;
  /// CPodes' own default is 3 with Simbody's 0.01).
  int newton_iterations = 10;
  double newton_coefficient = 0.003;
};

/// The robot at its table with the object, its body frame the object frame O of 3.4.2, reset to
/// the robot's neutral configuration and the object at its table pose. Throws std::invalid_argument
/// with validate_object's message when the object breaks a rule of the object format (its bounds).
Simulation make_simulation(const RobotModel& robot, const PlacedObject& object, const WorldOptions& options = {});

}  // namespace wbgrasp::simbody
