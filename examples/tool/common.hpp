// wbgrasp tool: what every command shares: exit codes, error lines, number formatting, the robot options.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "wbgrasp/concepts/geometry.hpp"
#include "wbgrasp/io/json_text.hpp"
#include "wbgrasp/io/result.hpp"
#include "wbgrasp/io/robot_urdf.hpp"
#include "wbgrasp/robot/placement_check.hpp"

namespace wbgrasp::tool {

inline constexpr int exit_ok = 0;         ///< success
inline constexpr int exit_failed = 1;     ///< the job ran and did not succeed
inline constexpr int exit_bad_input = 2;  ///< bad input or usage
inline constexpr int exit_internal = 3;   ///< an error nobody expected

/// One line on stderr: "wbgrasp: <message>".
inline void report(const std::string& message) { std::cerr << "wbgrasp: " << message << "\n"; }

/// Flushes stdout; exit code 1 with a message if it could not be written (a closed pipe, a full disk).
inline int finish_output() {
  std::cout.flush();
  if (std::cout) return exit_ok;
  report("cannot write to standard output");
  return exit_failed;
}

/// The value of a file read, or nullopt after reporting the read's error (its message names the
/// file, the field and the value); the caller then exits with exit_bad_input.
template <class T>
std::optional<T> read_or_report(io::Result<T> read) {
  if (!read) {
    report(read.error().message);
    return std::nullopt;
  }
  return std::move(read).value();
}

/// A file of the shipped data (examples/data): under $WBGRASP_DATA if set, else the installed data
/// beside the tool (../share/wbgrasp/data), else the source tree the tool was built from.
inline std::string data_file(const std::filesystem::path& rel) {
  namespace fs = std::filesystem;
  if (const char* d = std::getenv("WBGRASP_DATA"); d != nullptr && *d != 0) return (fs::path(d) / rel).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = exe.parent_path().parent_path() / "share" / "wbgrasp" / "data" / rel;
    if (fs::exists(installed, ec)) return installed.string();
  }
  return (fs::path(WBGRASP_SOURCE_DATA_DIR) / rel).string();
}

/// The shipped robot (used when --robot is not given).
inline std::string default_robot_path() { return data_file(std::filesystem::path("robot") / "humanoid.json"); }

/// Adds --robot FILE (a wbgrasp-robot .json or a .urdf) and --robot-sidecar FILE (the sidecar of a
/// URDF robot; default: the URDF's name with .sidecar.json) to cmd. An empty robot means the shipped
/// humanoid; `robot` may hold a default already (then it is shown in --help). `help` replaces the
/// description of --robot.
inline void add_robot_options(CLI::App* cmd, std::string& robot, std::string& sidecar, std::string help = {}) {
  if (help.empty())
    help = robot.empty() ? "Robot file, .json or .urdf (default: the shipped humanoid)" : "Robot file, .json or .urdf";
  CLI::Option* o = cmd->add_option("--robot", robot, help);
  if (!robot.empty()) o->capture_default_str();
  o->type_name("R.json|R.urdf");
  cmd->add_option("--robot-sidecar", sidecar,
                  "Sidecar of a URDF robot: body parts, root placement, arms, hands (default: R.sidecar.json)")
      ->type_name("FILE");
}

/// The robot of the --robot and --robot-sidecar options, read by io::read_robot_any (a .json
/// robot file, or a .urdf with its sidecar); empty robot: the shipped humanoid. On a bad file,
/// reports its one line ("<file>:<line>: <element> ...: <problem>, got <value>") and returns
/// nullopt: the caller exits with exit_bad_input.
/// The robot file of a --robot option (empty: the shipped humanoid).
inline std::string robot_file_of(const std::string& robot) { return robot.empty() ? default_robot_path() : robot; }

inline std::optional<RobotModel> read_robot_option(const std::string& robot, const std::string& sidecar) {
  const std::string file = robot_file_of(robot);
  std::optional<std::filesystem::path> side;
  if (!sidecar.empty()) side = sidecar;
  return read_or_report(io::read_robot_any(file, side));
}

/// True if the object can stand where its file puts it with the robot at q; else reports why
/// ("<file>: <field>: cannot be placed: <reason>") and returns false (the caller exits 2).
inline bool placeable_or_report(const RobotModel& robot, const Eigen::VectorXd& q, const PlacedObject& placed,
                                const std::string& object_file) {
  const auto problem = placement_problem(robot, q, placed);
  if (!problem) return true;
  report(object_file + ": " + problem->field + ": cannot be placed: " + problem->reason);
  return false;
}

/// True if the directory an output file goes to exists; else reports it and returns false.
inline bool output_directory_or_report(const std::string& out) {
  const std::filesystem::path dir = std::filesystem::absolute(out).parent_path();
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return true;
  report(out + ": cannot write: the directory " + dir.string() + " does not exist");
  return false;
}

inline io::Json json_vec(const Vec3<double>& v) { return io::Json::array({v.x(), v.y(), v.z()}); }

/// A number for people: 6 significant digits, rounding noise below 1e-12 shown as 0.
inline std::string num(double v) {
  if (std::abs(v) < 1e-12) v = 0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}
inline std::string vec(const Vec3<double>& v) { return "(" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + ")"; }

}  // namespace wbgrasp::tool
