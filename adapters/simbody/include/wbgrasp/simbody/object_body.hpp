// wbgrasp::simbody: an object of primitives as a free Simbody body.
//
// The first piece of the adapter: it hands an object's mass properties to Simbody and steps the
// body without contact, which checks that the core's mass properties and frames are what the
// simulator sees. The world of the robot at its table builds on this (next stage).
#pragma once

#include <string>

#include "wbgrasp/geometry/placed_object.hpp"

namespace wbgrasp::simbody {

/// Version string of the Simbody library the adapter was built against.
std::string simbody_version();

/// What a free, contact-free flight of an object body reports.
struct FreeFlightResult {
  Vec3<double> com_W = Vec3<double>::Zero();               ///< centre of mass at the end, world
  Vec3<double> angular_momentum_W = Vec3<double>::Zero();  ///< about the centre of mass, world, at the end
  double kinetic_energy = 0;                               ///< J, at the end
  int steps = 0;                                           ///< integrator steps taken
};

/// Builds a Simbody system with the object as one free body (its mass, centre of mass and
/// inertia from the core), starts it at its table pose with angular velocity w_W (world, rad/s),
/// and integrates `seconds` with CPodes, gravity -9.81 z if `gravity`.
FreeFlightResult fly_free(const PlacedObject& object, const Vec3<double>& w_W, double seconds, bool gravity);

}  // namespace wbgrasp::simbody
