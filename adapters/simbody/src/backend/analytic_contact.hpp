// wbgrasp::simbody, C++17 backend: the analytic contact element (bridge::ContactModel::analytic).
//
// One Simbody Force::Custom computes every contact of the world in closed form: robot contact
// spheres against object and fixture primitives and against each other, and the object's support
// points against the table top and the fixtures. Nearest points come from the core's geometry kernel
// (bridge::nearest_surface_point). Normal force Hunt-Crossley; friction an elastic spring between two
// anchors, one on each body, kept in one auto-update discrete variable of the force subsystem and
// moved to the contact point after every accepted step (see bridge::AnalyticContactSettings).
// The same pass, run without side effects on a realized state, gives the contact records.
#pragma once

#include <Simbody.h>

#include <cstdint>
#include <vector>

#include "../bridge.hpp"

namespace wbgrasp::simbody::bridge::detail {

/// A robot link as the element sees it: its body, spheres (link frame) and their bounding sphere.
struct ContactLink {
  SimTK::MobilizedBody body;
  int link = -1;
  int body_part = -1;
  std::vector<ContactSphereSpec> spheres;
  int first_sphere = 0;  ///< global index of spheres[0] among all links' spheres
  SimTK::Vec3 bound_center{0};
  double bound_radius = 0;
  bool immovable = false;  ///< welded to the ground: never touches the fixtures
};

/// A rigid solid of primitives, the object (movable) or a fixture, with its support points.
struct ContactSolid {
  SimTK::MobilizedBody body;
  std::vector<PrimitiveSpec> primitives;  ///< X_OP: in the body frame
  std::vector<SimTK::Transform> X_BP;     ///< per primitive, its pose in the body frame
  std::vector<double> bound_radius;       ///< per primitive, about its centre
  /// Per primitive, body-fixed support points (body frame): a box's corners, a cylinder's rim points;
  /// empty for a sphere, whose support point moves with the direction of the surface it meets.
  std::vector<std::vector<SimTK::Vec3>> supports;
};

/// The object or a fixture on `body` as the element sees it: primitives, bounds and support points
/// (a cylinder's rims as polygons within `rim_bump` of the circle).
ContactSolid make_contact_solid(const SimTK::MobilizedBody& body, const ObjectSpec& shape, double rim_bump);

class AnalyticContact : public SimTK::Force::Custom::Implementation {
 public:
  /// `link_pairs`: the (lower, higher) link indices (into `links`) whose spheres may touch each other.
  AnalyticContact(const SimTK::GeneralForceSubsystem& forces, const AnalyticContactSettings& settings,
                  std::vector<ContactLink> links, std::vector<std::pair<int, int>> link_pairs, bool has_object,
                  ContactSolid object, std::vector<ContactSolid> fixtures, SimTK::MobilizedBody table);

  void realizeTopology(SimTK::State& s) const override;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }

  /// Every contact at a state realized to Velocity, with the force it exerts there (no side
  /// effects). ContactRecord::link and fixture are the caller's indices as given at construction.
  std::vector<ContactRecord> records(const SimTK::State& s) const;
  /// Support points of the object's boxes and cylinders (bridge::SimulationBackend::object_support_spheres).
  int object_support_points() const;
  /// Calls of calcForce since construction (an evaluation count for benchmarks).
  long evaluations() const { return evaluations_; }

  /// One friction anchor: a point on each body of a contact, body frames.
  struct Anchor {
    std::uint64_t key = 0;
    SimTK::Vec3 a_A{0}, a_B{0};
  };
  using Anchors = std::vector<Anchor>;  ///< sorted by key

 private:
  struct Touch;
  /// Calls sink(touch) for every pair whose surfaces overlap by more than min_depth (m).
  template <class Sink>
  void for_each_touch(const SimTK::State& s, double min_depth, Sink&& sink) const;
  // the passes of for_each_touch; the robot-sphere passes read link_poses_ and link_bounds_
  template <class Sink>
  void spheres_against_solid(const SimTK::State& s, const ContactSolid& solid, int fixture, double min_depth,
                             Sink& sink) const;
  template <class Sink>
  void spheres_against_spheres(double min_depth, Sink& sink) const;
  template <class Sink>
  void object_against_table(const SimTK::State& s, double min_depth, Sink& sink) const;
  template <class Sink>
  void object_against_fixtures(const SimTK::State& s, double min_depth, Sink& sink) const;
  /// The force on body A at the touch's point and the anchor to keep (false: none).
  bool force_of(const SimTK::State& s, const Touch& t, const Anchors& old, SimTK::Vec3& F_A, Anchor& next) const;

  const SimTK::GeneralForceSubsystem& forces_;
  AnalyticContactSettings settings_;
  std::vector<ContactLink> links_;
  std::vector<std::pair<int, int>> link_pairs_;
  bool has_object_;
  ContactSolid object_;
  std::vector<ContactSolid> fixtures_;
  SimTK::MobilizedBody table_;
  mutable SimTK::DiscreteVariableIndex anchors_;
  // scratch of one pass (for_each_touch): each link's pose and bounding-sphere centre, ground
  mutable std::vector<SimTK::Transform> link_poses_;
  mutable std::vector<SimTK::Vec3> link_bounds_;
  mutable long evaluations_ = 0;
};

}  // namespace wbgrasp::simbody::bridge::detail
