// wbgrasp tool: the command groups, each in its own file, registered on the top-level app.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace wbgrasp {
struct GraspSequence;
}

namespace wbgrasp::tool {

/// The inputs of the adaptation stage (selection, then adaptation, ch. 5-6), which `adapt` runs
/// and later stages run first when given an object instead of a sequence (adjust OBJECT.json).
struct AdaptStageOptions {
  std::string object;
  int template_id = 0;  ///< 0: the database's choice
  std::string database;
  std::string coefficients;
  std::string robot, robot_sidecar;
  std::string group_sets;       ///< empty: the coefficients file's
  std::string candidate = "1";  ///< --candidate K, 1-based; checked once the candidates are counted
};

/// Defaults of the adaptation stage's files, and its options on `cmd` (--template, --database,
/// --coefficients, --group-sets, --candidate; not the robot's). (adapt_command.cpp)
void add_adapt_stage_options(CLI::App* cmd, AdaptStageOptions& opt);

/// The sequence `adapt --out` would write for `opt`: the template (--template's or the
/// database's choice) mapped onto the object through the K-th ranked candidate. On failure it
/// reports why and returns the exit code (bad input 2, no candidate 1). (adapt_command.cpp)
int mapped_sequence_or_report(const AdaptStageOptions& opt, GraspSequence& out);

/// Registers `object` and its subcommands on `app`; when one of them is chosen on the command line,
/// `action` is set to the function that runs it and returns the exit code. (object_command.cpp)
void add_object_command(CLI::App& app, std::function<int()>& action);

/// Registers `world` and its subcommands (world_command.cpp).
void add_world_command(CLI::App& app, std::function<int()>& action);

/// Registers `demo` and its subcommands: record, show (demo_command.cpp), teleop.
void add_demo_command(CLI::App& app, std::function<int()>& action);

/// Registers `teleop` on the `demo` command (teleop_command.cpp).
void add_teleop_command(CLI::App& demo, std::function<int()>& action);

/// Registers `select`: rank the template grasps for an object (select_command.cpp).
void add_select_command(CLI::App& app, std::function<int()>& action);

/// Registers `adapt` and `learn`: adapt a template to an object, learn the coefficients (adapt_command.cpp).
void add_adapt_command(CLI::App& app, std::function<int()>& action);

/// Registers `adjust`: keyframe adjustment of a mapped sequence (adjust_command.cpp).
void add_adjust_command(CLI::App& app, std::function<int()>& action);

/// Registers `robot` and its subcommand export-urdf: write a robot as URDF and sidecar (robot_command.cpp).
void add_robot_command(CLI::App& app, std::function<int()>& action);

}  // namespace wbgrasp::tool
