// wbgrasp object: reading, describing and generating object files (thesis 3.4, 5.6.2).
//
//   wbgrasp object info FILE... [--robot R.json|R.urdf] [--robot-sidecar FILE] [--json]
//   wbgrasp object random --count N [--seed S] --out DIR [--json]
//
// `object info` reads every file before it prints anything: if any file is bad, each bad file
// gets its one line on stderr, nothing goes to stdout, and the exit code is 2. So a script gets
// either the whole answer or none of it. With --robot, each object must also stand clear of that
// robot at rest (the placement check world settle and demo record make): one that cannot is a bad
// file too ("<file>: <field>: cannot be placed: <reason>"), and each record names the robot.
//
// `object random` draws as random_objects.hpp says (the thesis's rules, then ours: unstable
// objects are redrawn, and each footprint is kept on the table top with a 2 cm margin; --help
// says both). It writes DIR/random-001.json ... (the number has at least 3 digits, more when N >
// 999), creating DIR if needed and replacing files of the same names. Each file is written
// atomically; if a write fails, the tool stops there with exit code 1: the files before it are
// complete, the failed one is absent (or left as it was), and no temporary file remains.
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <numbers>
#include <string>
#include <system_error>
#include <vector>

#include "commands.hpp"
#include "common.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/geometry/random_objects.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace wbgrasp::tool {

namespace {

namespace fs = std::filesystem;
using io::Json;

/// Largest --count accepted: guards against a slip of the finger filling the disk.
constexpr int max_random_count = 1000000;

// ---- object info -------------------------------------------------------------------------------

struct InfoOptions {
  std::vector<std::string> files;
  std::string robot, robot_sidecar;  // robot empty: no placement check
  bool json = false;
};

std::string shape_list(const ObjectModel& m) {
  std::string s;
  for (const Primitive& p : m.primitives) {
    if (!s.empty()) s += ", ";
    s += std::visit([](const auto& shape) { return std::string(shape_name(shape)); }, p);
  }
  return s;
}

/// The JSON record of one object; the field names are documented in README.md.
Json info_json(const std::string& file, const PlacedObject& o) {
  const RigidTransform<double> X_WO = o.X_WO();
  const Vec3<double> rpy = rpy_from_rotation(o.X_WM.R);
  Json j;
  j["file"] = file;
  j["name"] = o.model.name;
  j["primitive_count"] = o.model.primitives.size();
  Json shapes = Json::array();
  for (const Primitive& p : o.model.primitives)
    shapes.push_back(std::visit([](const auto& shape) { return std::string(shape_name(shape)); }, p));
  j["primitive_shapes"] = shapes;
  j["volume_m3"] = o.mass_M.volume;
  j["density_kg_m3"] = o.model.density;
  j["mass_kg"] = o.mass_M.mass;
  j["bbox_min_m"] = json_vec(o.box_W.min());
  j["bbox_max_m"] = json_vec(o.box_W.max());
  j["bbox_size_m"] = json_vec(o.box_W.sizes());
  j["object_frame"] = {{"origin_m", json_vec(X_WO.p)},
                       {"x_axis", json_vec(X_WO.R.col(0))},
                       {"y_axis", json_vec(X_WO.R.col(1))},
                       {"z_axis", json_vec(X_WO.R.col(2))}};
  j["inertia_diag_world_kg_m2"] = json_vec(o.inertia_W().diagonal());
  j["resting_pose"] = {{"position_m", json_vec(o.X_WM.p)},
                       {"rpy_rad", json_vec(rpy)},
                       {"rpy_deg", json_vec(rpy * (180.0 / std::numbers::pi))}};
  j["intended_templates"] = o.model.intended_templates;
  j["description"] = o.model.description;
  return j;
}

void print_info_text(const std::string& file, const PlacedObject& o) {
  const RigidTransform<double> X_WO = o.X_WO();
  const Vec3<double> rpy_deg = rpy_from_rotation(o.X_WM.R) * (180.0 / std::numbers::pi);
  std::string templates;
  for (int t : o.model.intended_templates) templates += (templates.empty() ? "" : ", ") + std::to_string(t);
  std::cout << o.model.name << "  (" << file << ")\n"
            << "  primitives    " << o.model.primitives.size() << ": " << shape_list(o.model) << "\n"
            << "  volume        " << num(o.mass_M.volume) << " m^3\n"
            << "  mass          " << num(o.mass_M.mass) << " kg  (density " << num(o.model.density) << " kg/m^3)\n"
            << "  bbox min      " << vec(o.box_W.min()) << " m\n"
            << "  bbox max      " << vec(o.box_W.max()) << " m\n"
            << "  bbox size     " << vec(o.box_W.sizes()) << " m\n"
            << "  object frame  origin " << vec(X_WO.p) << " m (centre of mass)\n"
            << "                x " << vec(X_WO.R.col(0)) << "  y " << vec(X_WO.R.col(1)) << "  z "
            << vec(X_WO.R.col(2)) << "\n"
            << "  inertia       " << vec(o.inertia_W().diagonal()) << " kg m^2 (Ixx, Iyy, Izz in world axes)\n"
            << "  resting pose  position " << vec(o.X_WM.p) << " m  rpy " << vec(rpy_deg) << " deg (model frame)\n"
            << "  templates     " << (templates.empty() ? "none" : templates) << "\n";
  if (!o.model.description.empty()) std::cout << "  description   " << o.model.description << "\n";
}

int run_info(const InfoOptions& opt) {
  std::vector<ObjectModel> models;
  bool bad = false;
  for (const std::string& file : opt.files) {
    if (std::optional<ObjectModel> m = read_or_report(io::read_object(file)))
      models.push_back(std::move(*m));
    else
      bad = true;
  }
  std::optional<RobotModel> robot;
  if (!opt.robot.empty() || !opt.robot_sidecar.empty()) {
    robot = read_robot_option(opt.robot, opt.robot_sidecar);
    if (!robot) return exit_bad_input;
  }
  if (bad) return exit_bad_input;
  std::vector<PlacedObject> placed;
  for (const ObjectModel& m : models) placed.push_back(place_on_table(m));
  if (robot)
    for (std::size_t i = 0; i < placed.size(); ++i)
      bad = !placeable_or_report(*robot, robot->neutral_configuration(), placed[i], opt.files[i]) || bad;
  if (bad) return exit_bad_input;

  Json all = Json::array();
  for (std::size_t i = 0; i < placed.size(); ++i) {
    const PlacedObject& o = placed[i];
    if (opt.json) {
      all.push_back(info_json(opt.files[i], o));
      if (robot) all.back()["placed_clear_of_robot"] = robot->name();
    } else {
      if (i > 0) std::cout << "\n";
      print_info_text(opt.files[i], o);
      if (robot) std::cout << "  placement     clear of the robot " << robot->name() << " at rest\n";
    }
  }
  if (opt.json) std::cout << all.dump(2) << "\n";
  return finish_output();
}

// ---- object random -----------------------------------------------------------------------------

struct RandomOptions {
  int count = 0;
  std::uint64_t seed = 1;
  std::string out;
  bool json = false;
};

/// The --help footer of `object random`: the thesis's rules and ours, with the generator's defaults.
std::string random_rules_help() {
  const RandomObjectSettings s;
  char text[1400];
  std::snprintf(
      text, sizeof text,
      "Thesis 5.6.2: %d-%d primitives of %.1f-%.1f mm bounding dimensions in a line along world x, y or z, yaw in "
      "+-%.0f deg, tipped to rest under gravity; upright objects with a sphere at the bottom, or a bottom face "
      "under %g of the bounding-box footprint, are eliminated and redrawn.\n"
      "Our rules on top (objects are never shrunk):\n"
      "  rolling: an object whose resting pose is not statically stable (its centre of mass must project at "
      "least %.0f mm inside a support polygon of positive area: so never a lone sphere, a cylinder lying on its "
      "side with nothing flat beneath, or an object balanced on an edge) is redrawn, not re-rested;\n"
      "  table: its whole footprint at rest (its world bounding box projected on the table) stays on the %.1f x "
      "%.1f m table top at least %.0f mm inside every edge, shifted to the nearest fitting position where the "
      "reach rule's does not fit; an object that fits nowhere on the table is redrawn;\n"
      "  reach: the centre of mass's x is drawn in [%.2f, %.2f] m and the footprint's near edge (toward the "
      "robot) in [%.2f, %.2f] m from the table's front edge, whatever the object's depth.\n"
      "So every object rests where its file puts it, inside the table top and within both hands' reach.",
      s.min_primitives, s.max_primitives, s.min_dimension * 1e3, s.max_dimension * 1e3, rad_to_deg(s.max_yaw),
      s.min_bottom_area_fraction, s.min_support_margin * 1e3, 2 * s.table.half_width, s.table.depth,
      s.table_margin * 1e3, s.com_x.x(), s.com_x.y(), s.near_edge_y.x(), s.near_edge_y.y());
  return text;
}

int run_random(const RandomOptions& opt) {
  if (opt.count < 1 || opt.count > max_random_count) {
    report("--count: must be from 1 to " + std::to_string(max_random_count) + ", got " + std::to_string(opt.count));
    return exit_bad_input;
  }
  const fs::path dir(opt.out);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    report(opt.out + ": --out: exists and is not a directory");
    return exit_bad_input;
  }
  fs::create_directories(dir, ec);
  if (ec) {
    report(opt.out + ": cannot create directory: " + ec.message());
    return exit_failed;
  }

  const std::vector<ObjectModel> models = random_objects(RandomObjectSettings{}, opt.seed, opt.count);
  const int digits = std::max(3, static_cast<int>(std::to_string(opt.count).size()));
  std::vector<std::string> written;
  for (std::size_t i = 0; i < models.size(); ++i) {
    std::string number = std::to_string(i + 1);
    number.insert(0, static_cast<std::size_t>(std::max(0, digits - static_cast<int>(number.size()))), '0');
    const std::string name = "random-" + number + ".json";
    const fs::path file = dir / name;
    if (io::Result<void> v = io::validate_object(models[i], file.string()); !v) {
      report("internal error: the generator made an invalid object: " + v.error().message);
      return exit_internal;
    }
    if (io::Result<void> w = io::write_object(file, models[i]); !w) {
      report(w.error().message);
      return exit_failed;
    }
    written.push_back(file.string());
  }

  if (opt.json) {
    Json j;
    j["out_dir"] = opt.out;
    j["seed"] = opt.seed;
    j["count"] = opt.count;
    j["files"] = written;
    std::cout << j.dump(2) << "\n";
  } else {
    const std::string first = fs::path(written.front()).filename().string();
    const std::string last = fs::path(written.back()).filename().string();
    std::cout << "wrote " << written.size() << " random object" << (written.size() == 1 ? "" : "s") << " (seed "
              << opt.seed << ") to " << opt.out << ": " << first << (written.size() == 1 ? "" : " .. " + last) << "\n";
  }
  return finish_output();
}

}  // namespace

void add_object_command(CLI::App& app, std::function<int()>& action) {
  CLI::App* object = app.add_subcommand("object", "Read, describe and generate object files (JSON)");
  object->require_subcommand(1);

  auto info = std::make_shared<InfoOptions>();
  CLI::App* info_cmd = object->add_subcommand(
      "info",
      "Describe objects placed on the table: volume, mass, world bounding box, object frame, inertia, resting "
      "pose. Every file is read first; if any is bad, each bad one is reported and nothing is printed (exit 2).");
  info_cmd->add_option("files", info->files, "Object files (.json)")->required()->type_name("FILE");
  add_robot_options(info_cmd, info->robot, info->robot_sidecar,
                    "Also check that each object stands clear of this robot at rest (.json or .urdf)");
  info_cmd->add_flag("--json", info->json, "Print one JSON array, one record per file, SI field names");
  info_cmd->callback([info, &action] { action = [info] { return run_info(*info); }; });

  auto random = std::make_shared<RandomOptions>();
  CLI::App* random_cmd = object->add_subcommand(
      "random",
      "Generate random test objects (thesis 5.6.2) into DIR/random-001.json ...; the same seed gives the same "
      "files, byte for byte");
  random_cmd->footer(random_rules_help());
  random_cmd->add_option("--count", random->count, "Number of objects, 1 to 1000000")->required();
  random_cmd->add_option("--seed", random->seed, "Seed of the generator")->capture_default_str();
  random_cmd->add_option("--out", random->out, "Directory to write to (created if needed)")
      ->required()
      ->type_name("DIR");
  random_cmd->add_flag("--json", random->json, "Print a JSON summary: out_dir, seed, count, files");
  random_cmd->callback([random, &action] { action = [random] { return run_random(*random); }; });
}

}  // namespace wbgrasp::tool
