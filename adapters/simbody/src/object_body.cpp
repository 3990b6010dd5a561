#include "wbgrasp/simbody/object_body.hpp"

#include "bridge.hpp"

namespace wbgrasp::simbody {

std::string simbody_version() { return bridge::simbody_version(); }

FreeFlightResult fly_free(const PlacedObject& object, const Vec3<double>& w_W, double seconds, bool gravity) {
  bridge::RigidBodySpec b;
  b.mass = object.mass_M.mass;
  b.com_B = object.mass_M.com;
  b.inertia_com = object.mass_M.inertia;
  b.R_WB = object.X_WM.R;
  b.p_WB = object.X_WM.p;
  const bridge::FreeFlight f = bridge::fly_free(b, w_W, seconds, gravity);
  return {f.com_W, f.angular_momentum_W, f.kinetic_energy, f.steps};
}

}  // namespace wbgrasp::simbody
