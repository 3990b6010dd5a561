// wbgrasp robot: robot files (thesis 3.2).
//
//   wbgrasp robot export-urdf ROBOT --out FILE.urdf [--sidecar FILE] [--robot-sidecar FILE]
//
// export-urdf reads a robot (a wbgrasp-robot .json, or a .urdf with its sidecar, --robot-sidecar)
// and writes it as URDF plus the sidecar of what URDF cannot say (io/robot_urdf.hpp), by default
// FILE.sidecar.json beside FILE.urdf. Both files are written atomically, the sidecar first; the
// shipped examples/data/robot/humanoid.urdf and humanoid.sidecar.json are this command's output for
// humanoid.json. Exit 0 written, 1 a file could not be written, 2 bad input.
#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "common.hpp"
#include "wbgrasp/io/robot_urdf.hpp"

namespace wbgrasp::tool {
namespace {

struct ExportUrdfOptions {
  std::string robot, robot_sidecar;
  std::string out, sidecar;
};

int run_export_urdf(const ExportUrdfOptions& opt) {
  const std::optional<RobotModel> robot = read_robot_option(opt.robot, opt.robot_sidecar);
  if (!robot) return exit_bad_input;
  if (std::filesystem::path(opt.out).extension() != ".urdf") {
    report(opt.out + ": --out: must end in .urdf");
    return exit_bad_input;
  }
  const std::filesystem::path sidecar =
      opt.sidecar.empty() ? io::robot_sidecar_path(opt.out) : std::filesystem::path(opt.sidecar);
  if (std::filesystem::path(sidecar).extension() != ".json") {
    report(sidecar.string() + ": --sidecar: must end in .json");
    return exit_bad_input;
  }
  if (!output_directory_or_report(opt.out) || !output_directory_or_report(sidecar.string())) return exit_bad_input;
  if (io::Result<void> w = io::write_robot_urdf(opt.out, *robot, sidecar); !w) {
    report(w.error().message);
    return exit_failed;
  }
  std::cout << "wrote " << opt.out << " (" << robot->link_count() << " links, " << robot->configuration_size()
            << " revolute joints) and its sidecar " << sidecar.string() << "\n";
  return finish_output();
}

}  // namespace

void add_robot_command(CLI::App& app, std::function<int()>& action) {
  CLI::App* robot = app.add_subcommand("robot", "Robot files: the wbgrasp-robot JSON format and URDF with a sidecar");
  robot->require_subcommand(1);
  auto opt = std::make_shared<ExportUrdfOptions>();
  CLI::App* cmd = robot->add_subcommand(
      "export-urdf",
      "Write a robot as URDF plus a sidecar (body parts, root placement, floor, arms, hands, knuckles, "
      "preshapes: what URDF cannot say); --robot reads both back");
  cmd->add_option("robot", opt->robot, "Robot file to read (.json, or .urdf with its sidecar)")
      ->required()
      ->type_name("ROBOT");
  cmd->add_option("--robot-sidecar", opt->robot_sidecar,
                  "Sidecar of ROBOT if it is a .urdf (default: its .sidecar.json)")
      ->type_name("FILE");
  cmd->add_option("--out", opt->out, "URDF file to write")->required()->type_name("FILE.urdf");
  cmd->add_option("--sidecar", opt->sidecar, "Sidecar file to write (default: FILE.sidecar.json)")->type_name("FILE");
  cmd->callback([opt, &action] { action = [opt] { return run_export_urdf(*opt); }; });
}

}  // namespace wbgrasp::tool
