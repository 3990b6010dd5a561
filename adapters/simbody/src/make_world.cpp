#include "wbgrasp/simbody/make_world.hpp"

#include <stdexcept>
#include <string>

#include "bridge.hpp"
#include "convert.hpp"
#include "wbgrasp/geometry/validate_object.hpp"

namespace wbgrasp::simbody {

Simulation make_simulation(const RobotModel& robot, const PlacedObject& object, const WorldOptions& options) {
  // the one object validation (validate_object.hpp), as every other entry point applies it
  if (Result<void> v = validate_object(object.model, object.model.name.empty() ? "object" : object.model.name); !v)
    throw std::invalid_argument("simbody::make_simulation: " + v.error().message);
  bridge::WorldSettings settings;
  settings.contact_model =
      options.contact == ContactModel::mesh ? bridge::ContactModel::mesh : bridge::ContactModel::analytic;
  settings.analytic.friction = options.friction;
  settings.gravity = options.gravity;
  settings.table = options.table;
  settings.transition_velocity = options.transition_velocity;
  settings.max_mesh_edge = options.max_mesh_edge;
  settings.accuracy = options.accuracy;
  settings.newton_iterations = options.newton_iterations;
  settings.newton_coefficient = options.newton_coefficient;
  settings.table_contact =
      options.table_support_points ? bridge::TableContact::support_points : bridge::TableContact::mesh;
  settings.object_material.static_friction = options.friction;
  settings.robot_material.static_friction = options.friction;
  settings.table_material.static_friction = options.friction;
  Simulation world(detail::to_robot_spec(robot), detail::to_object_spec(object), settings);
  world.reset(robot.neutral_configuration(), object.X_WO());
  return world;
}

}  // namespace wbgrasp::simbody
