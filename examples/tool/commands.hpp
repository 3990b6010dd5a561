// wbgrasp tool: the command groups, each in its own file, registered on the top-level app.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>

namespace wbgrasp::tool {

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
