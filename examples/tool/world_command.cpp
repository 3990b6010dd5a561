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
#include <set>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "contact_option.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/table.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/robot/placement_check.hpp"
#include "wbgrasp/simbody/make_world.hpp"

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
  const RigidTransform<double> X_start = world.object_pose();
  const double dt = 0.01;  // sampling of the object's motion, s
  const double last_second_from = std::max(0.0, opt.seconds - 1.0);
  double max_speed_last = 0, max_angular_last = 0;
  Vec3<double> p_last_from = X_start.p;
  for (int k = 1; k * dt <= opt.seconds + 1e-9; ++k) {
    world.step_to(k * dt);
    if (world.time() <= last_second_from + 1e-9) p_last_from = world.object_pose().p;
    if (world.time() > last_second_from + 1e-9) {
      max_speed_last = std::max(max_speed_last, world.object_velocity().norm());
      max_angular_last = std::max(max_angular_last, world.object_angular_velocity().norm());
    }
  }
  const auto wall_end = std::chrono::steady_clock::now();
  const RigidTransform<double> X_end = world.object_pose();
  const double moved_last = (X_end.p - p_last_from).norm();
  const double displacement = (X_end.p - X_start.p).norm();
  const double rotation = Eigen::AngleAxisd(X_end.R * X_start.R.transpose()).angle();
  std::set<std::string> others;
  for (const simbody::ContactRecord& c : world.contacts())
    if (c.kind == simbody::ContactKind::object_link || c.kind == simbody::ContactKind::object_fixture)
      others.insert(c.body_part >= 0 ? std::string(name_of(static_cast<BodyPart>(c.body_part))) : "a fixture");
  // the centre of mass must still be over the table top: an object launched off the table is
  // at rest on nothing the world models, not settled
  const Table table;
  const Vec3<double> com = X_end.p;
  const bool on_table = com.z() > 0 && std::abs(com.x()) <= table.half_width && com.y() >= 0 && com.y() <= table.depth;
  const bool settled = moved_last < 1e-3 && others.empty() && on_table;
  // why not, in words: the object keeps moving (it rolls or slides), something holds it up, or it left the table
  std::string reason;
  if (!on_table)
    reason = "left the table top: its centre of mass is at " + vec(com) + " m (the simulation launched it)";
  if (moved_last >= 1e-3 && on_table)
    reason = "still moving: " + num(moved_last * 1e3) + " mm in the last second, turning at up to " +
             num(max_angular_last) + " rad/s (rolling or sliding on the table)";
  if (!others.empty()) {
    std::string parts;
    for (const std::string& o : others) parts += (parts.empty() ? "" : ", ") + o;
    reason += (reason.empty() ? "" : "; ") + std::string("touches ") + parts + " besides the table";
  }
  const double wall = std::chrono::duration<double>(wall_end - wall_built).count();
  const double rtf = wall > 0 ? opt.seconds / wall : 0;
  const double build_s = std::chrono::duration<double>(wall_built - wall_start).count();
  const Vec3<double> rpy_deg = rpy_from_rotation(X_end.R) * (180.0 / std::numbers::pi);

  if (opt.json) {
    Json j;
    j["file"] = opt.object;
    j["name"] = placed.model.name;
    j["seconds"] = opt.seconds;
    j["settled"] = settled;
    if (!settled) j["reason"] = reason;
    j["final_pose"] = {{"position_m", json_vec(X_end.p)}, {"rpy_deg", json_vec(rpy_deg)}};
    j["displacement_m"] = displacement;
    j["rotation_deg"] = rotation * 180.0 / std::numbers::pi;
    j["moved_last_second_m"] = moved_last;
    j["max_speed_last_second_m_s"] = max_speed_last;
    j["max_angular_speed_last_second_rad_s"] = max_angular_last;
    j["touches_other_than_table"] = !others.empty();
    j["touching"] = std::vector<std::string>(others.begin(), others.end());
    j["real_time_factor"] = rtf;
    j["build_seconds"] = build_s;
    j["mesh_faces"] = world.object_mesh_faces();
    j["contact"] = opt.contact;
    j["table_contact"] = opt.table_contact;
    j["support_spheres"] = world.object_support_spheres();
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << placed.model.name << "  (" << opt.object << ")  " << (settled ? "settled" : "NOT settled: " + reason)
              << "\n"
              << "  final pose     position " << vec(X_end.p) << " m  rpy " << vec(rpy_deg) << " deg\n"
              << "  displacement   " << num(displacement) << " m, turned " << num(rotation * 180 / std::numbers::pi)
              << " deg in " << num(opt.seconds) << " s\n"
              << "  last second    moved " << num(moved_last) << " m, top speed " << num(max_speed_last) << " m/s\n"
              << "  touching       table" << (others.empty() ? " only" : "") << "\n";
    for (const std::string& o : others) std::cout << "                 " << o << "\n";
    std::cout << "  real time      x" << num(rtf) << " (" << world.object_mesh_faces() << " mesh faces, built in "
              << num(build_s) << " s)\n";
  }
  const int out = finish_output();
  return out != exit_ok ? out : (settled ? exit_ok : exit_failed);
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
