// wbgrasp world: the simulated world of thesis ch. 3 (the robot at its table, one object).
//
//   wbgrasp world settle OBJECT.json [--seconds T] [--contact analytic|mesh] [--table-contact support|mesh]
//                        [--robot R.json|R.urdf] [--robot-sidecar FILE] [--json]
//
// Places the object as its file says (resting on its lowest point), refuses it with exit 2 if it
// cannot stand there (off the table top, overlapping the robot), then steps T simulated seconds
// with the robot at rest in its neutral configuration and reports the object's final pose, its
// displacement, its largest speed in the last second, whether it touches anything but the table,
// and the real-time factor. Settled (exit 0): it moved less than 1 mm during the last second and
// touches nothing but the table; otherwise exit 1.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "contact_option.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/robot/placement_check.hpp"
#include "wbgrasp/simbody/make_world.hpp"
#include "wbgrasp/simbody/settle.hpp"

namespace wbgrasp::tool {
namespace {

namespace fs = std::filesystem;
using io::Json;

struct SettleOptions {
  std::string object;
  std::string robot, robot_sidecar;
  double seconds = 3.0;
  std::string table_contact = "support";
  std::string contact = "analytic";
  bool json = false;
};

/// The settle report, as JSON or for people.
void print_settle(const SettleOptions& opt, const std::string& name, const simbody::Simulation& world,
                  const simbody::SettleReport& r, double build_s) {
  const RigidTransform<double>& X_end = r.end;
  const Vec3<double> rpy_deg = rpy_from_rotation(X_end.R) * (180.0 / std::numbers::pi);

  if (opt.json) {
    Json j;
    j["file"] = opt.object;
    j["name"] = name;
    j["seconds"] = opt.seconds;
    j["settled"] = r.settled;
    if (!r.settled) j["reason"] = r.reason;
    j["final_pose"] = {{"position_m", json_vec(X_end.p)}, {"rpy_deg", json_vec(rpy_deg)}};
    j["displacement_m"] = r.displacement;
    j["rotation_deg"] = r.rotation * 180.0 / std::numbers::pi;
    j["moved_last_second_m"] = r.moved_in_window;
    j["max_speed_last_second_m_s"] = r.max_speed;
    j["max_angular_speed_last_second_rad_s"] = r.max_angular;
    j["touches_other_than_table"] = !r.touching.empty();
    j["touching"] = r.touching;
    j["real_time_factor"] = r.real_time_factor();
    j["build_seconds"] = build_s;
    j["mesh_faces"] = world.object_mesh_faces();
    j["contact"] = opt.contact;
    j["table_contact"] = opt.table_contact;
    j["support_spheres"] = world.object_support_spheres();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << name << "  (" << opt.object << ")  " << (r.settled ? "settled" : "NOT settled: " + r.reason) << "\n"
              << "  final pose     position " << vec(X_end.p) << " m  rpy " << vec(rpy_deg) << " deg\n"
              << "  displacement   " << num(r.displacement) << " m, turned " << num(r.rotation * 180 / std::numbers::pi)
              << " deg in " << num(opt.seconds) << " s\n"
              << "  last second    moved " << num(r.moved_in_window) << " m, top speed " << num(r.max_speed) << " m/s\n"
              << "  touching       table" << (r.touching.empty() ? " only" : "") << "\n";
    for (const std::string& o : r.touching) std::cout << "                 " << o << "\n";
    std::cout << "  real time      x" << num(r.real_time_factor()) << " (" << world.object_mesh_faces()
              << " mesh faces, built in " << num(build_s) << " s)\n";
  }
}

int run_settle(const SettleOptions& opt) {
  if (!(opt.seconds > 0) || opt.seconds > 600) {
    report("--seconds: must be in (0, 600], got " + num(opt.seconds));
    return exit_bad_input;
  }
  std::optional<ObjectModel> model = read_or_report(io::read_object(opt.object));
  if (!model) return exit_bad_input;
  const std::optional<RobotModel> robot = read_robot_option(opt.robot, opt.robot_sidecar);
  if (!robot) return exit_bad_input;
  const PlacedObject placed = place_on_table(std::move(*model));
  const Eigen::VectorXd q_rest = robot.value().neutral_configuration();
  if (!placeable_or_report(robot.value(), q_rest, placed, opt.object)) return exit_bad_input;

  const auto wall_start = std::chrono::steady_clock::now();
  simbody::WorldOptions options;
  options.contact = contact_model(opt.contact);
  options.table_support_points = opt.table_contact == "support";
  simbody::Simulation world = simbody::make_simulation(robot.value(), placed, options);
  const auto wall_built = std::chrono::steady_clock::now();
  simbody::SettleReport r;
  try {
    r = simbody::watch_settle(world, opt.seconds);
  } catch (const simbody::SimulationFailure& e) {  // the run's outcome, not an internal error
    report(opt.object + ": " + e.what());
    return exit_failed;
  }
  const double build_s = std::chrono::duration<double>(wall_built - wall_start).count();
  print_settle(opt, placed.model.name, world, r, build_s);
  const int out = finish_output();
  return out != exit_ok ? out : (r.settled ? exit_ok : exit_failed);
}

}  // namespace

void add_world_command(CLI::App& app, std::function<int()>& action) {
  CLI::App* world = app.add_subcommand("world", "The simulated world: the robot at its table with one object");
  world->require_subcommand(1);
  auto settle = std::make_shared<SettleOptions>();
  CLI::App* cmd = world->add_subcommand(
      "settle",
      "Place an object on the table, step the simulation with the robot at rest, and report whether it settles "
      "(moves < 1 mm in the last second, touches only the table): exit 0 settled, 1 not, 2 cannot be placed");
  cmd->add_option("object", settle->object, "Object file (.json)")->required()->type_name("OBJECT.json");
  cmd->add_option("--seconds", settle->seconds, "Simulated seconds")->capture_default_str();
  cmd->add_option("--table-contact", settle->table_contact,
                  "With --contact mesh, how the object meets the table: support (spheres at box corners and "
                  "cylinder rims, fast) or mesh (its 2 mm meshes)")
      ->check(CLI::IsMember({"support", "mesh"}))
      ->capture_default_str();
  add_contact_option(cmd, settle->contact);
  add_robot_options(cmd, settle->robot, settle->robot_sidecar);
  cmd->add_flag("--json", settle->json, "Print one JSON record, SI field names");
  cmd->callback([settle, &action] { action = [settle] { return run_settle(*settle); }; });
}

}  // namespace wbgrasp::tool
