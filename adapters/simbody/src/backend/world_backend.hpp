// wbgrasp::simbody, C++17 backend internals shared by world.cpp and mesh.cpp (see ../bridge.hpp).
#pragma once

#include <Simbody.h>

#include <vector>

#include "../bridge.hpp"
#include "cpodes_stepper.hpp"

namespace wbgrasp::simbody::bridge::detail {

inline SimTK::Vec3 to_simtk(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline Eigen::Vector3d from_simtk(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

inline SimTK::Transform to_simtk(const Pose& X) {
  SimTK::Mat33 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = X.R(i, j);
  // trusted as orthonormal (the bool): re-orthogonalising would move poses by more than 1e-12
  return {SimTK::Rotation(R, true), to_simtk(X.p)};
}

inline Pose from_simtk(const SimTK::Transform& X) {
  Pose r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r.R(i, j) = X.R().asMat33()(i, j);
  r.p = from_simtk(X.p());
  return r;
}

/// What a viewer (visualizer.cpp) draws from: the world's Simbody handles and specs, owned by
/// the SimulationBackend (valid while it lives; its Impl does not move when the SimulationBackend handle does).
struct SceneHandles {
  const SimTK::MultibodySystem* system = nullptr;
  const CPodesStepper* stepper = nullptr;  ///< state(): the world's present state
  const RobotSpec* robot = nullptr;
  const ObjectSpec* object = nullptr;
  const WorldSettings* settings = nullptr;
  std::vector<SimTK::MobilizedBodyIndex> links;     ///< by link index
  std::vector<SimTK::MobilizedBodyIndex> fixtures;  ///< by fixture index
  SimTK::MobilizedBodyIndex object_body;            ///< valid only if has_object
  bool has_object = false;
  SimTK::MobilizedBodyIndex table_body;  ///< the table top's body: world-aligned, its top at z = 0 when in place
};

/// Longest edge of any triangle of the mesh, m.
double max_triangle_edge(const SimTK::ContactGeometry::TriangleMesh& mesh);

/// A box of half extents `half` centred on its frame, as a triangle mesh whose every triangle edge
/// (quad diagonals included) is at most `max_edge`.
SimTK::ContactGeometry::TriangleMesh brick_mesh(const SimTK::Vec3& half, double max_edge);

/// A cylinder about its frame's z axis, every triangle edge at most `max_edge`.
SimTK::ContactGeometry::TriangleMesh cylinder_mesh(double radius, double half_length, double max_edge);

}  // namespace wbgrasp::simbody::bridge::detail
