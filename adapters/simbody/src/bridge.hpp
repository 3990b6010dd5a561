// wbgrasp::simbody, internal: the plain-data boundary between the core and Simbody.
//
// Debian's Simbody 3.7 headers do not compile as C++20 (its index types' operator== becomes
// ambiguous with C++20's reversed candidates: simbody/simbody#710, fixed upstream in 3.8 by
// #748). So every translation unit that includes <Simbody.h> is built as C++17 (src/backend/),
// and the core's C++20 values reach it through the plain structs of this header, which both
// language levels can read. Keep it free of concepts and of Simbody.
#pragma once

#include <Eigen/Core>

namespace wbgrasp::simbody::bridge {

struct RigidBodySpec {
  double mass = 0;
  Eigen::Vector3d com_B = Eigen::Vector3d::Zero();        ///< centre of mass in the body frame
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  ///< about the centre of mass, body axes
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();     ///< initial pose of the body frame
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
};

struct FreeFlight {
  Eigen::Vector3d com_W = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_momentum_W = Eigen::Vector3d::Zero();
  double kinetic_energy = 0;
  int steps = 0;
};

/// "major.minor" of the linked SimTKcommon.
const char* simbody_version();

/// One free body, angular velocity w_W about its centre of mass, integrated with CPodes.
FreeFlight fly_free(const RigidBodySpec& body, const Eigen::Vector3d& w_W, double seconds, bool gravity);

}  // namespace wbgrasp::simbody::bridge
