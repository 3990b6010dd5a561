// C++17 translation unit: includes Simbody (see bridge.hpp).
#include <Simbody.h>

#include <string>

#include "../bridge.hpp"

namespace wbgrasp::simbody::bridge {
namespace {
SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }
SimTK::Mat33 to_simtk(const Eigen::Matrix3d& m) {
  SimTK::Mat33 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m(i, j);
  return r;
}
}  // namespace

const char* simbody_version() {
  static const std::string v = [] {
    int major = 0, minor = 0, build = 0;
    SimTK_version_SimTKcommon(&major, &minor, &build);
    return std::to_string(major) + "." + std::to_string(minor);
  }();
  return v.c_str();
}

FreeFlight fly_free(const RigidBodySpec& b, const Eigen::Vector3d& w_W, double seconds, bool gravity) {
  using namespace SimTK;
  MultibodySystem system;
  SimbodyMatterSubsystem matter(system);
  GeneralForceSubsystem forces(system);
  if (gravity) Force::UniformGravity(forces, matter, Vec3(0, 0, -9.81));

  const Vec3 com = to_simtk(b.com_B);
  const Inertia I_com(to_simtk(b.inertia_com));
  Body::Rigid body(MassProperties(b.mass, com, I_com.shiftFromMassCenter(com, b.mass)));
  MobilizedBody::Free free(matter.Ground(), Transform(), body, Transform());

  State state = system.realizeTopology();
  const Transform X_WB(Rotation(to_simtk(b.R_WB), true), to_simtk(b.p_WB));
  free.setQToFitTransform(state, X_WB);
  // spin about the centre of mass: the body origin moves at w x (origin - com)
  const Vec3 w = to_simtk(w_W);
  const Vec3 p_WC = X_WB * com;
  free.setUToFitVelocity(state, SpatialVec(w, w % (X_WB.p() - p_WC)));

  CPodesIntegrator integ(system, CPodes::BDF, CPodes::Newton);
  integ.setAccuracy(1e-8);
  integ.setInternalStepLimit(100000000);  // CPodes' default of 500 ends stepTo early
  integ.initialize(state);
  FreeFlight r;
  while (integ.getTime() < seconds) {
    integ.stepTo(seconds);
    ++r.steps;
  }
  const State& s = integ.getState();
  system.realize(s, Stage::Velocity);
  r.com_W = from_simtk(free.findStationLocationInGround(s, com));
  r.angular_momentum_W = from_simtk(matter.calcSystemCentralMomentum(s)[0]);
  r.kinetic_energy = system.calcKineticEnergy(s);
  return r;
}

}  // namespace wbgrasp::simbody::bridge
