// wbgrasp: the command-line tool.
//
// Exit codes, for every command:
//   0  success
//   1  the job ran and did not succeed (e.g. a file could not be written)
//   2  bad input or usage: a malformed or missing file, a bad option (CLI11 parse errors too)
//   3  internal error: an exception nobody expected
// Errors go to stderr as one line each, "wbgrasp: <message>"; results go to stdout.
#include <CLI/CLI.hpp>

#include <exception>
#include <functional>
#include <iostream>
#include <string>

#include "commands.hpp"

#ifndef WBGRASP_VERSION
#error "WBGRASP_VERSION is set by examples/CMakeLists.txt from project(VERSION)"
#endif

namespace wbgrasp::tool {

namespace {

/// One line: CLI11 messages may span several.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

int run(int argc, char** argv) {
  CLI::App app{
      "wbgrasp: learn whole-body grasps from demonstrations and adapt them to new objects\n"
      "(after K. Hsiao, \"Imitation Learning of Whole-Body Grasps\", MIT 2005).\n"
      "Exit codes: 0 success, 1 the job did not succeed, 2 bad input or usage, 3 internal error.",
      "wbgrasp"};
  app.set_version_flag("--version", "wbgrasp " WBGRASP_VERSION);
  app.require_subcommand(1);
  std::function<int()> action;
  add_object_command(app, action);
  add_world_command(app, action);
  add_demo_command(app, action);
  add_select_command(app, action);
  add_adapt_command(app, action);
  add_adjust_command(app, action);
  add_robot_command(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    std::string message = e.what();
    if (app.remaining_size(true) > 0) message = "unknown command or argument: " + app.remaining(true).front();
    std::cerr << "wbgrasp: " << one_line(message) << " (see --help)\n";
    return 2;
  }
  if (!action) {  // require_subcommand makes this unreachable; say so rather than succeed silently
    std::cerr << "wbgrasp: no command given (see --help)\n";
    return 2;
  }
  return action();
}

}  // namespace
}  // namespace wbgrasp::tool

int main(int argc, char** argv) {
  try {
    return wbgrasp::tool::run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "wbgrasp: internal error: " << wbgrasp::tool::one_line(e.what()) << "\n";
  } catch (...) {
    std::cerr << "wbgrasp: internal error: unknown exception\n";
  }
  return 3;
}
