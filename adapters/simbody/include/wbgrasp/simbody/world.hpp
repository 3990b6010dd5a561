// wbgrasp::simbody: the simulated world, a robot at its table with one object (thesis ch. 3).
//
// The C++20 face of the Simbody world. It is built from the adapter's plain specs
// (src/bridge.hpp: RobotSpec, ObjectSpec, WorldSettings; the robot contract is written there) and
// speaks the core's types otherwise. Objects are rigid bodies of primitives whose boxes and
// cylinders are fine triangle meshes; the robot's contact surfaces are analytic spheres; the
// table top is a stiff half-space at z = 0, infinite in x and y (its front edge at y = 0 is not
// modelled: nothing below y = 0 is off the table); the integrator is CPodes BDF/Newton.
#pragma once

#include <memory>
#include <vector>

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp::simbody {

namespace bridge {
struct RobotSpec;
struct ObjectSpec;
struct WorldSettings;
class World;
}  // namespace bridge

/// What touches what in a contact (mirrors bridge::ContactKind).
enum class ContactKind { object_table, object_link, object_fixture, link_link, link_fixture, other };

/// One active contact and its force. Every field is SI, frames in the monogram style.
struct ContactRecord {
  ContactKind kind = ContactKind::other;
  int link = -1;       ///< robot link touching (object_link, link_fixture; the higher link of link_link)
  int link2 = -1;      ///< link_link: the lower link, which plays the object's role in p_O
  int body_part = -1;  ///< the body part of `link` (from the robot spec)
  int fixture = -1;    ///< fixture index (object_fixture, link_fixture)
  int primitive = -1;  ///< object primitive touched
  int sphere = -1;     ///< contact sphere of `link` touched
  /// Point on the object's surface, object frame (link_link: on link2, link_fixture: on the link, in its frame)
  Vec3<double> p_O = Vec3<double>::Zero();
  Vec3<double> p_P = Vec3<double>::Zero();  ///< point on the part's surface, part frame (table: world)
  Vec3<double> p_W = Vec3<double>::Zero();  ///< contact point (centre of pressure), world
  Vec3<double> n_W = Vec3<double>::Zero();  ///< unit normal out of the object toward the part, world
  double depth = 0;                         ///< overlap of the undeformed surfaces, m
  Vec3<double> f_W = Vec3<double>::Zero();  ///< force on the object, world, N
  double force = 0;                         ///< |f_W|, N
};

/// The robot, one object, the table and any fixtures as one Simbody system with its integrator.
/// A System/State pair behind one handle: const members read the current state; reset, the
/// switches and step_to change it.
class World {
 public:
  /// Builds the system. Throws std::invalid_argument for a malformed robot or object.
  World(const bridge::RobotSpec& robot, const bridge::ObjectSpec& object, const bridge::WorldSettings& settings);
  ~World();
  World(World&&) noexcept;
  World& operator=(World&&) noexcept;

  [[nodiscard]] int num_links() const;
  [[nodiscard]] int num_q() const;  ///< one angle per revolute joint, in link order
  [[nodiscard]] bool has_object() const;

  /// Time 0, joint angles q (rad, num_q of them), object pose X_WO, every speed zero.
  void reset(const Eigen::VectorXd& q, const RigidTransform<double>& X_WO);
  /// Gravity (-9.81 m/s^2 along world z) on or off, from now on.
  void set_gravity(bool on);
  /// The table top in place or removed (7.5), from now on.
  void set_table(bool on);
  [[nodiscard]] bool gravity() const;
  [[nodiscard]] bool table() const;

  /// Integrates until time t_end (s); returns the integrator steps taken.
  int step_to(double t_end);
  [[nodiscard]] double time() const;

  [[nodiscard]] Eigen::VectorXd q() const;
  [[nodiscard]] RigidTransform<double> link_pose(int link) const;  ///< X_WL
  [[nodiscard]] RigidTransform<double> object_pose() const;        ///< X_WO
  [[nodiscard]] Vec3<double> object_velocity() const;              ///< of the object frame origin, world
  [[nodiscard]] Vec3<double> object_angular_velocity() const;      ///< world
  [[nodiscard]] std::vector<ContactRecord> contacts() const;       ///< active contacts with force, now

  [[nodiscard]] int object_mesh_faces() const;        ///< triangles of the object's meshes
  [[nodiscard]] double object_mesh_max_edge() const;  ///< their longest edge, m

 private:
  std::unique_ptr<bridge::World> world_;
};

}  // namespace wbgrasp::simbody
