// wbgrasp tool: the --contact option of the commands that simulate (world settle, demo record,
// demo teleop).
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "wbgrasp/simbody/make_world.hpp"

namespace wbgrasp::tool {

inline void add_contact_option(CLI::App* cmd, std::string& contact) {
  cmd->add_option("--contact", contact,
                  "How the world computes contact: analytic (closed form, the default) or mesh (Simbody's "
                  "triangle meshes, the slow reference)")
      ->check(CLI::IsMember({"analytic", "mesh"}))
      ->capture_default_str();
}

inline simbody::ContactModel contact_model(const std::string& contact) {
  return contact == "mesh" ? simbody::ContactModel::mesh : simbody::ContactModel::analytic;
}

}  // namespace wbgrasp::tool
