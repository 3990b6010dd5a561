// C++17 translation unit: the robot, the object, the table and fixtures as one Simbody system
// (see ../bridge.hpp for why this is C++17). Contact is the analytic element of
// analytic_contact.hpp, or Simbody's elastic foundation on object meshes as the reference; the
// integrator is CPodes BDF/Newton driven by cpodes_stepper.hpp.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "analytic_contact.hpp"
#include "control.hpp"
#include "world_backend.hpp"

namespace wbgrasp::simbody::bridge {
namespace {
using namespace SimTK;
using detail::from_simtk;
using detail::to_simtk;

/// Who owns a contact surface.
enum class Owner { table, link, object, fixture };

struct SurfaceOwner {
  Owner owner = Owner::table;
  int index = -1;  ///< link or fixture index
  int sub = -1;    ///< sphere index on the link, primitive index on the object or fixture
};

/// The table top: ContactGeometry::HalfSpace fills x > 0 with outward normal -x; turning it by
/// +90 degrees about y sends -x to +z, so the body's space z < 0 is the table.
Transform table_surface_frame() { return {Rotation(Pi / 2, YAxis), Vec3(0)}; }

/// Where the table body sits when the table is "removed": far enough below that nothing falling
/// reaches it within a simulation (45 s of free fall).
constexpr double kTableAway = -1e4;

ContactMaterial material(const MaterialSpec& m) {
  return {m.stiffness, m.dissipation, m.static_friction, m.dynamic_friction, m.viscous_friction};
}

MassProperties mass_properties(const MassSpec& m) {
  const Vec3 com = to_simtk(m.com);
  Mat33 I;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I(i, j) = m.inertia_com(i, j);
  return {m.mass, com, Inertia(I).shiftFromMassCenter(com, m.mass)};
}

/// A rotation R_a whose z column is the unit joint axis, so Rot(axis, q) = R_a Rz(q) R_a^T.
Rotation axis_to_z(const Eigen::Vector3d& axis) { return Rotation(UnitVec3(to_simtk(axis)), ZAxis); }

/// The joint servos of 3.3.1 as one Simbody force element: a torque on every revolute mobility.
/// The servos' targets live outside the State (the SimulationBackend owns them); whoever changes them
/// discontinuously restarts the integrator with the Dynamics cache invalidated.
class ServoForce : public Force::Custom::Implementation {
 public:
  ServoForce(const std::vector<detail::JointServo>* servos, const std::vector<MobilizedBody>* links)
      : servos_(servos), links_(links) {}
  void calcForce(const State& s, Vector_<SpatialVec>&, Vector_<Vec3>&, Vector& mobility_forces) const override {
    const double t = s.getTime();
    for (const detail::JointServo& j : *servos_) {
      const MobilizedBody& mb = (*links_)[j.link];
      const double q = mb.getOneQ(s, MobilizerQIndex(0));
      const double u = mb.getOneU(s, MobilizerUIndex(0));
      mb.applyOneMobilityForce(s, MobilizerUIndex(0), j.torque(t, q, u), mobility_forces);
    }
  }
  Real calcPotentialEnergy(const State&) const override { return 0; }

 private:
  const std::vector<detail::JointServo>* servos_;
  const std::vector<MobilizedBody>* links_;
};

bool part_less(const PartId& a, const PartId& b) {
  return a.kind != b.kind ? static_cast<int>(a.kind) < static_cast<int>(b.kind) : a.id < b.id;
}
bool part_equal(const PartId& a, const PartId& b) { return a.kind == b.kind && a.id == b.id; }
}  // namespace

/// Everything a world's future depends on: the Simbody State (time, q, u, z, every discrete variable
/// (the friction anchors, gravity's and the table lock's switches) and the caches as they were), the
/// servos (targets and their paths, gains) and hand controllers, which live outside the State, the
/// switches' settings, and the contact-event bookkeeping. Not the integrator's history: a restore
/// restarts CPodes.
struct WorldState {
  std::uint64_t world = 0;  ///< SimulationBackend::Impl::serial
  State state;
  bool gravity = true, table = true;
  std::vector<detail::JointServo> servos;
  std::vector<detail::HandController> hands;
  std::vector<PartId> touching;
  std::vector<ContactEvent> events;
  std::size_t drained = 0;
};

struct SimulationBackend::Impl {
  RobotSpec robot;
  ObjectSpec object;
  WorldSettings settings;

  MultibodySystem system;
  SimbodyMatterSubsystem matter;
  GeneralForceSubsystem forces;
  ContactTrackerSubsystem tracker;
  CompliantContactSubsystem contact;
  Force::Gravity gravity;

  std::vector<MobilizedBody> links;
  std::vector<int> q_of_link;  // -1 for fixed joints and the root
  int num_q = 0;
  MobilizedBody::Free object_body;
  bool has_object = false;
  MobilizedBody::Slider table_body;
  std::vector<MobilizedBody> fixtures;
  int object_faces = 0;
  int support_spheres = 0;
  double object_max_edge = 0;

  // surfaces as added (body, ordinal on the body, owner); mapped to ContactSurfaceIndex after topology
  struct Added {
    MobilizedBodyIndex body;
    int ordinal;
    SurfaceOwner owner;
  };
  std::vector<Added> added;
  std::vector<SurfaceOwner> owners;  // by ContactSurfaceIndex

  /// Tells this world's snapshots from another's (a State fits only the system it was made by).
  std::uint64_t serial = next_serial();
  std::unique_ptr<detail::CPodesStepper> stepper;
  /// The system's state as realized to Model stage, before any switch or step: reset starts from
  /// it, so that no discrete variable of an earlier run (the analytic contact's friction anchors)
  /// reaches the run after a reset
  State model_state;
  /// ContactModel::analytic: the contact element (owned by the force subsystem); null for mesh.
  const detail::AnalyticContact* analytic = nullptr;
  long restarts = 0;

  // servo and hands (3.3)
  std::vector<detail::JointServo> servos;  // by q index
  std::vector<detail::HandController> hands;
  // contact events: the parts touching the object at the last sample, and the events since reset
  std::vector<PartId> touching;
  std::vector<ContactEvent> events;
  std::size_t drained = 0;
  std::vector<char> link_touches;
  std::vector<double> link_forces;

  static std::uint64_t next_serial() {
    static std::atomic<std::uint64_t> count{0};
    return ++count;
  }

  Impl(const RobotSpec& r, const ObjectSpec& o, const WorldSettings& s)
      : robot(r), object(o), settings(s), matter(system), forces(system), tracker(system), contact(system, tracker) {
    gravity = Force::Gravity(forces, matter, -ZAxis, settings.g);
    contact.setTransitionVelocity(settings.transition_velocity);
    build();
  }

  void add_primitives(Body::Rigid& body, const ObjectSpec& shape, const ContactMaterial& mat,
                      const std::vector<ContactCliqueId>& cliques, Owner owner, int index, bool count_faces,
                      std::vector<std::pair<int, SurfaceOwner>>& out, const ContactCliqueId* spheres_skip = nullptr) {
    for (int k = 0; k < static_cast<int>(shape.primitives.size()); ++k) {
      const PrimitiveSpec& p = shape.primitives[k];
      ContactSurface surface;
      switch (p.kind) {
        case PrimitiveKind::sphere:
          if (!(p.radius > 0)) throw std::invalid_argument("object sphere: radius must be positive");
          surface = ContactSurface(ContactGeometry::Sphere(p.radius), mat);
          break;
        case PrimitiveKind::box: {
          if (!(p.half_extents.minCoeff() > 0))
            throw std::invalid_argument("object box: half extents must be positive");
          ContactGeometry::TriangleMesh m = detail::brick_mesh(to_simtk(p.half_extents), settings.max_mesh_edge);
          if (count_faces) note_mesh(m);
          surface = ContactSurface(m, mat, settings.mesh_thickness);
          break;
        }
        case PrimitiveKind::cylinder: {
          if (!(p.radius > 0 && p.half_length > 0))
            throw std::invalid_argument("object cylinder: radius and half length must be positive");
          ContactGeometry::TriangleMesh m = detail::cylinder_mesh(p.radius, p.half_length, settings.max_mesh_edge);
          if (count_faces) note_mesh(m);
          surface = ContactSurface(m, mat, settings.mesh_thickness);
          break;
        }
      }
      for (ContactCliqueId c : cliques)
        if (!(spheres_skip && p.kind == PrimitiveKind::sphere && c == *spheres_skip)) surface.joinClique(c);
      const int ordinal = body.addContactSurface(to_simtk(p.X_OP), surface);
      out.push_back({ordinal, SurfaceOwner{owner, index, k}});
    }
  }

  /// The support spheres of TableContact::support_points for the object's boxes and cylinders
  /// (its spheres meet the table as they are), owned by their primitive.
  void add_supports(Body::Rigid& body, const ObjectSpec& shape, const std::vector<ContactCliqueId>& cliques,
                    std::vector<std::pair<int, SurfaceOwner>>& out) {
    const ContactMaterial mat = material(settings.support_material);
    if (!(settings.support_radius > 0 && settings.support_bump > 0))
      throw std::invalid_argument("support_radius and support_bump must be positive");
    auto add = [&](const PrimitiveSpec& p, int k, const Vec3& c_P, double r) {
      ContactSurface surface(ContactGeometry::Sphere(r), mat);
      for (ContactCliqueId c : cliques) surface.joinClique(c);
      const int ordinal = body.addContactSurface(to_simtk(p.X_OP) * Transform(c_P), surface);
      out.push_back({ordinal, SurfaceOwner{Owner::object, 0, k}});
      ++support_spheres;
    };
    for (int k = 0; k < static_cast<int>(shape.primitives.size()); ++k) {
      const PrimitiveSpec& p = shape.primitives[k];
      if (p.kind == PrimitiveKind::box) {
        const Vec3 h = to_simtk(p.half_extents);
        const double r = std::min(settings.support_radius, 0.5 * min(h));
        for (int corner = 0; corner < 8; ++corner) {
          const Vec3 sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
          add(p, k, Vec3(sign[0] * (h[0] - r), sign[1] * (h[1] - r), sign[2] * (h[2] - r)), r);
        }
      } else if (p.kind == PrimitiveKind::cylinder) {
        const double r = std::min({settings.support_radius, 0.5 * p.radius, 0.5 * p.half_length});
        const int m =
            std::max(24, static_cast<int>(std::ceil(Pi * std::sqrt((p.radius - r) / (2 * settings.support_bump)))));
        for (int end = -1; end <= 1; end += 2)
          for (int i = 0; i < m; ++i) {
            const double a = 2 * Pi * i / m;
            add(p, k, Vec3((p.radius - r) * std::cos(a), (p.radius - r) * std::sin(a), end * (p.half_length - r)), r);
          }
      }
    }
  }

  void note_mesh(const ContactGeometry::TriangleMesh& m) {
    object_faces += m.getNumFaces();
    object_max_edge = std::max(object_max_edge, detail::max_triangle_edge(m));
  }

  void record(const MobilizedBody& mb, const std::vector<std::pair<int, SurfaceOwner>>& surfaces) {
    for (const auto& [ordinal, owner] : surfaces) added.push_back({mb.getMobilizedBodyIndex(), ordinal, owner});
  }

  // ---- ContactModel::analytic: what the contact element needs
  std::vector<detail::ContactLink> contact_links;
  std::vector<detail::ContactSolid> contact_fixtures;

  /// Throws for a primitive no contact model can take (the mesh path checks as it meshes).
  static void check_primitives(const ObjectSpec& shape) {
    for (const PrimitiveSpec& p : shape.primitives) {
      const bool ok = p.kind == PrimitiveKind::sphere ? p.radius > 0
                      : p.kind == PrimitiveKind::box  ? p.half_extents.minCoeff() > 0
                                                      : p.radius > 0 && p.half_length > 0;
      if (!ok) throw std::invalid_argument("object primitive: its dimensions must be positive");
    }
  }

  detail::ContactLink contact_link(const MobilizedBody& mb, int i, bool immovable) {
    const LinkSpec& L = robot.links[i];
    detail::ContactLink c;
    c.body = mb;
    c.link = i;
    c.body_part = L.body_part;
    c.spheres = L.spheres;
    c.immovable = immovable;
    c.first_sphere = contact_links.empty()
                         ? 0
                         : contact_links.back().first_sphere + static_cast<int>(contact_links.back().spheres.size());
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (const ContactSphereSpec& sp : L.spheres) centre += sp.center_L;
    centre /= static_cast<double>(L.spheres.size());
    double r = 0;
    for (const ContactSphereSpec& sp : L.spheres) r = std::max(r, (sp.center_L - centre).norm() + sp.radius);
    c.bound_center = to_simtk(centre);
    c.bound_radius = r;
    return c;
  }

  /// The contact element, with the link pairs that may collide: not joined (a link and its parent,
  /// or its nearest ancestor with spheres), not of one group, not both welded to the ground.
  void add_analytic_contact(const std::vector<std::pair<int, int>>& joined) {
    std::vector<std::pair<int, int>> pairs;
    for (int a = 0; a < static_cast<int>(contact_links.size()); ++a)
      for (int b = a + 1; b < static_cast<int>(contact_links.size()); ++b) {
        const int i = contact_links[a].link, j = contact_links[b].link;
        const LinkSpec &Li = robot.links[i], &Lj = robot.links[j];
        if (Li.group >= 0 && Li.group == Lj.group) continue;
        if (contact_links[a].immovable && contact_links[b].immovable) continue;
        const bool is_joined = std::any_of(joined.begin(), joined.end(), [&](const std::pair<int, int>& p) {
          return (p.first == i && p.second == j) || (p.first == j && p.second == i);
        });
        if (!is_joined) pairs.push_back({a, b});
      }
    detail::ContactSolid solid;
    if (has_object) solid = detail::make_contact_solid(object_body, object, settings.analytic.rim_bump);
    support_spheres = 0;
    auto* element = new detail::AnalyticContact(forces, settings.analytic, contact_links, std::move(pairs), has_object,
                                                std::move(solid), contact_fixtures, table_body);
    Force::Custom(forces, element);
    analytic = element;
    support_spheres = element->object_support_points();
  }

  /// The cliques of mesh contact (a surface that shares any clique with another never touches it)
  /// and the contact model, for the parts of build().
  struct BuildContext {
    bool mesh = false;      ///< ContactModel::mesh
    bool supports = false;  ///< TableContact::support_points
    std::vector<ContactCliqueId> link_vs_table, link_vs_supports;
    ContactCliqueId immovable, fixture_vs_supports, mesh_vs_table;
  };

  /// The table: a half-space on a body that slides along world z, locked at 0 (on) or far below (off).
  void add_table(const BuildContext& c) {
    Body::Rigid body(MassProperties(1, Vec3(0), UnitInertia(1)));
    int ordinal = -1;
    if (c.mesh) {
      ContactSurface top(ContactGeometry::HalfSpace(), material(settings.table_material));
      top.joinClique(c.immovable);
      if (c.supports) top.joinClique(c.mesh_vs_table);
      for (ContactCliqueId c : c.link_vs_table) top.joinClique(c);
      ordinal = body.addContactSurface(table_surface_frame(), top);
    }
    const Rotation x_to_z(-Pi / 2, YAxis);  // the slider moves along its frames' x axis
    table_body = MobilizedBody::Slider(matter.Ground(), Transform(x_to_z), body, Transform(x_to_z));
    if (c.mesh) record(table_body, {{ordinal, SurfaceOwner{Owner::table, -1, 0}}});
  }

  /// Joined links never collide: a link and its parent, and a link and its nearest ancestor with
  /// contact surfaces when the links between have none (the massless links of a multi-axis
  /// joint: a shoulder's three axes join the shoulder to the upper arm, whose spheres overlap).
  /// Fills each link's joint cliques and whether it is welded to the ground; returns the joined pairs.
  std::vector<std::pair<int, int>> link_relations(std::vector<std::vector<ContactCliqueId>>& joint_cliques,
                                                  std::vector<bool>& welded_to_ground) {
    const int n = static_cast<int>(robot.links.size());
    std::vector<std::pair<int, int>> joined;  // (child, parent or nearest ancestor with surfaces)
    joint_cliques.assign(n, {});
    welded_to_ground.assign(n, false);
    for (int i = 0; i < n; ++i) {
      const LinkSpec& L = robot.links[i];
      if (i == 0 && L.parent != -1) throw std::invalid_argument("robot: link 0 is the root and has no parent");
      if (i > 0 && (L.parent < 0 || L.parent >= i))
        throw std::invalid_argument("robot: link " + std::to_string(i) + " (" + L.name + ") needs a parent below it");
      if (i > 0) {
        const ContactCliqueId c = ContactSurface::createNewContactClique();
        joint_cliques[i].push_back(c);
        joint_cliques[L.parent].push_back(c);
        int a = L.parent;
        while (a > 0 && robot.links[a].spheres.empty()) a = robot.links[a].parent;
        if (a != L.parent) joint_cliques[a].push_back(c);
        joined.push_back({i, L.parent});
        joined.push_back({i, a});
      }
      welded_to_ground[i] = i == 0 || (L.joint == JointKind::fixed && welded_to_ground[L.parent]);
    }
    return joined;
  }

  /// The robot's links: bodies, contact spheres (mesh) or contact links (analytic), mobilizers.
  void add_links(const BuildContext& c, const std::vector<std::vector<ContactCliqueId>>& joint_cliques,
                 const std::vector<bool>& welded_to_ground) {
    const ContactMaterial robot_mat = material(settings.robot_material);
    const int n = static_cast<int>(robot.links.size());
    std::vector<std::pair<int, ContactCliqueId>> group_cliques;
    auto group_clique = [&](int g) {
      for (const auto& [id, c] : group_cliques)
        if (id == g) return c;
      group_cliques.push_back({g, ContactSurface::createNewContactClique()});
      return group_cliques.back().second;
    };

    q_of_link.assign(n, -1);
    for (int i = 0; i < n; ++i) {
      const LinkSpec& L = robot.links[i];
      const bool revolute = i > 0 && L.joint == JointKind::revolute;
      if (revolute && !(L.mass.mass > 0))
        throw std::invalid_argument("robot: link " + std::to_string(i) + " (" + L.name +
                                    ") is on a revolute joint and needs a positive mass");
      Body::Rigid body(mass_properties(L.mass));
      std::vector<ContactCliqueId> cliques{c.link_vs_table[i], c.link_vs_supports[i]};
      cliques.insert(cliques.end(), joint_cliques[i].begin(), joint_cliques[i].end());
      if (L.group >= 0) cliques.push_back(group_clique(L.group));
      if (welded_to_ground[i]) cliques.push_back(c.immovable);
      std::vector<std::pair<int, SurfaceOwner>> surfaces;
      for (int k = 0; k < static_cast<int>(L.spheres.size()); ++k) {
        const ContactSphereSpec& sp = L.spheres[k];
        if (!(sp.radius > 0)) throw std::invalid_argument("robot: link " + L.name + ": sphere radius must be positive");
        if (!c.mesh) continue;
        ContactSurface surface(ContactGeometry::Sphere(sp.radius), robot_mat);
        for (ContactCliqueId c : cliques) surface.joinClique(c);
        surfaces.push_back(
            {body.addContactSurface(Transform(to_simtk(sp.center_L)), surface), SurfaceOwner{Owner::link, i, k}});
      }
      MobilizedBody mb;
      if (i == 0) {
        mb = MobilizedBody::Weld(matter.Ground(), to_simtk(robot.X_W0), body, Transform());
      } else if (!revolute) {
        mb = MobilizedBody::Weld(links[L.parent], to_simtk(L.X_PJ), body, Transform());
      } else {
        // Pin turns about z of its frames: X_PB = X_PJ R_a Rz(q) R_a^T = X_PJ Rot(axis, q), R_a z = axis.
        if (std::abs(L.axis_J.norm() - 1) > 1e-9)
          throw std::invalid_argument("robot: link " + L.name + ": joint axis must be a unit vector");
        const Rotation R_a = axis_to_z(L.axis_J);
        mb = MobilizedBody::Pin(links[L.parent], to_simtk(L.X_PJ) * Transform(R_a), body, Transform(R_a));
        q_of_link[i] = num_q++;
      }
      links.push_back(mb);
      record(mb, surfaces);
      if (!c.mesh && !L.spheres.empty()) contact_links.push_back(contact_link(mb, i, welded_to_ground[i]));
    }
  }

  /// The servos, one per revolute joint.
  void add_servos() {
    const int n = static_cast<int>(robot.links.size());
    for (int i = 0; i < n; ++i) {
      if (q_of_link[i] < 0) continue;
      const LinkSpec& L = robot.links[i];
      detail::JointServo j;
      j.link = i;
      j.limited = L.q_min < L.q_max;
      j.q_min = L.q_min;
      j.q_max = L.q_max;
      j.effort = std::max(0.0, L.max_effort);
      j.gains = {settings.servo_k_p, j.effort / settings.servo_saturation_speed};
      j.limit_stiffness = settings.limit_stiffness * std::max(j.effort, 0.01);
      j.limit_dissipation = settings.limit_dissipation;
      servos.push_back(j);
    }
    if (!servos.empty()) Force::Custom(forces, new ServoForce(&servos, &links));
    link_touches.assign(n, 0);
    link_forces.assign(n, 0.0);
  }

  /// The fixtures, welded to the world.
  void add_fixtures(const BuildContext& c) {
    const ContactMaterial object_mat = material(settings.object_material);
    for (int f = 0; f < static_cast<int>(settings.fixtures.size()); ++f) {
      const FixtureSpec& fx = settings.fixtures[f];
      MassSpec m = fx.shape.mass;
      if (!(m.mass > 0)) m = MassSpec{1, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity()};
      Body::Rigid body(mass_properties(m));
      std::vector<std::pair<int, SurfaceOwner>> surfaces;
      if (c.mesh)
        add_primitives(body, fx.shape, object_mat,
                       {c.immovable, c.fixture_vs_supports, ContactSurface::createNewContactClique()}, Owner::fixture,
                       f, false, surfaces);
      else
        check_primitives(fx.shape);
      fixtures.push_back(MobilizedBody::Weld(matter.Ground(), to_simtk(fx.X_WF), body, Transform()));
      record(fixtures.back(), surfaces);
      if (!c.mesh)
        contact_fixtures.push_back(detail::make_contact_solid(fixtures.back(), fx.shape, settings.analytic.rim_bump));
    }
  }

  /// The object, a free body.
  void add_object(const BuildContext& c) {
    const ContactMaterial object_mat = material(settings.object_material);
    if (!object.primitives.empty()) {
      if (!(object.mass.mass > 0)) throw std::invalid_argument("object: mass must be positive");
      Body::Rigid body(mass_properties(object.mass));
      std::vector<std::pair<int, SurfaceOwner>> surfaces;
      std::vector<ContactCliqueId> cliques{ContactSurface::createNewContactClique()};
      if (!c.mesh) {
        check_primitives(object);
      } else if (c.supports) {
        cliques.push_back(c.mesh_vs_table);
        std::vector<ContactCliqueId> support_cliques = c.link_vs_supports;
        support_cliques.push_back(c.fixture_vs_supports);
        add_supports(body, object, support_cliques, surfaces);
      }
      // spheres are analytic against the table either way: with c.supports they stay out of c.mesh_vs_table
      if (c.mesh)
        add_primitives(body, object, object_mat, cliques, Owner::object, 0, true, surfaces,
                       c.supports ? &c.mesh_vs_table : nullptr);
      object_body = MobilizedBody::Free(matter.Ground(), Transform(), body, Transform());
      has_object = true;
      record(object_body, surfaces);
    }
  }

  /// Topology, model, the table's and gravity's switches, and the integrator.
  void start_integrator() {
    // No body frames or joint axes when a viewer draws the world (visualizer.cpp draws the
    // contact surfaces); affects nothing else.
    matter.setShowDefaultGeometry(false);
    State s = system.realizeTopology();
    owners.assign(tracker.getNumSurfaces(), SurfaceOwner{});
    for (const Added& a : added) owners[tracker.getContactSurfaceIndex(a.body, a.ordinal)] = a.owner;
    system.realizeModel(s);
    model_state = s;
    apply_switches(s);

    detail::CPodesStepper::Settings cs;
    cs.accuracy = settings.accuracy;
    cs.internal_step_limit = settings.internal_step_limit;
    cs.max_step = settings.max_step;
    cs.newton_iterations = settings.newton_iterations;
    cs.newton_coefficient = settings.newton_coefficient;
    cs.interpolate = settings.interpolate_reports;
    // every internal step comes back to step_to, which samples the contacts of the state there
    // (realized already); a step past the report time is interpolated back to it first
    stepper = std::make_unique<detail::CPodesStepper>(system, cs);
    stepper->initialize(s);
  }

  /// The table's and gravity's switches as set, into a state at Model stage.
  void apply_switches(State& s) {
    table_body.lockAt(s, settings.table ? 0.0 : kTableAway);
    if (!settings.gravity) gravity.disable(s);
  }

  void build() {
    // Cliques switch contact off between their members.
    // A surface that shares any clique with another never touches it. One clique for all robot
    // links and the table would switch self contact off too, so each link shares a clique of its
    // own with the table.
    const int n = static_cast<int>(robot.links.size());
    BuildContext c;
    c.link_vs_table.resize(n);
    for (ContactCliqueId& id : c.link_vs_table) id = ContactSurface::createNewContactClique();
    c.immovable = ContactSurface::createNewContactClique();  // table, fixtures, welded links
    // With support points (TableContact) the object's meshes skip the table and its support
    // spheres meet nothing but the table: each link shares a second clique of its own with them,
    // and every fixture one with them.
    c.mesh = settings.contact_model == ContactModel::mesh;
    c.supports = settings.table_contact == TableContact::support_points;
    c.link_vs_supports.resize(n);
    for (ContactCliqueId& id : c.link_vs_supports) id = ContactSurface::createNewContactClique();
    c.fixture_vs_supports = ContactSurface::createNewContactClique();
    c.mesh_vs_table = ContactSurface::createNewContactClique();

    add_table(c);
    std::vector<std::vector<ContactCliqueId>> joint_cliques;
    std::vector<bool> welded_to_ground;
    const std::vector<std::pair<int, int>> joined = link_relations(joint_cliques, welded_to_ground);
    add_links(c, joint_cliques, welded_to_ground);
    add_servos();
    add_fixtures(c);
    add_object(c);
    if (!c.mesh) add_analytic_contact(joined);
    start_integrator();
  }

  /// Copies the integrator's state, lets `edit` change it, and restarts the integrator there.
  /// The servo targets live outside the State, so the Dynamics cache is invalidated every time.
  template <class Edit>
  void restart(Edit edit) {
    State s = stepper->state();
    edit(s);
    s.invalidateAllCacheAtOrAbove(Stage::Dynamics);
    stepper->initialize(s);
    ++restarts;
  }

  /// After a change of the servo targets that keeps every target continuous in time (a ramp from
  /// where it is): the integrator goes on without a restart, its state's forces recomputed. A
  /// restart costs CPodes a new Jacobian (one evaluation per state) and a first-order start.
  void refresh() { stepper->invalidate_dynamics(); }

  /// From when a continuous target change (one followed by refresh()) takes effect: the
  /// integrator's advanced time, which is past time() when the present state is interpolated. A
  /// change from time() would alter the forces over an interval CPodes has already integrated,
  /// a jump to its next step (10x the error-test failures of the under-arm replay, measured).
  double change_time() const { return stepper->advanced_time(); }

  bool controllers_active() const {
    return std::any_of(hands.begin(), hands.end(), [](const detail::HandController& h) { return h.active(); });
  }

  /// Who the object touches in an active contact between surfaces a and b (kind other: not the object).
  PartId object_part(const SurfaceOwner& a, const SurfaceOwner& b, int* link) const {
    const bool a_obj = a.owner == Owner::object, b_obj = b.owner == Owner::object;
    if (a_obj == b_obj) return {};
    const SurfaceOwner& o = a_obj ? b : a;
    switch (o.owner) {
      case Owner::table:
        return {ContactKind::object_table, -1};
      case Owner::link:
        *link = o.index;
        return {ContactKind::object_link, robot.links[o.index].body_part};
      case Owner::fixture:
        return {ContactKind::object_fixture, o.index};
      case Owner::object:
        break;
    }
    return {};
  }

  /// One sampling instant: the touching parts and their gain and loss events, then the grasp
  /// controllers. Restarts the integrator when a controller made a target jump.
  void sample() {
    const State& s = realized(Stage::Position);
    const double t = s.getTime();
    std::fill(link_touches.begin(), link_touches.end(), 0);
    std::vector<PartId> now;
    std::vector<ContactRecord> records;  // analytic: every contact now
    if (analytic) {
      records = analytic->records(realized(Stage::Velocity));
      for (const ContactRecord& r : records) {
        const PartId part = part_of(r);
        if (part.kind == ContactKind::other) continue;
        if (r.kind == ContactKind::object_link) link_touches[r.link] = 1;
        now.push_back(part);
      }
    } else {
      const ContactSnapshot& snap = tracker.getActiveContacts(s);
      for (int c = 0; c < snap.getNumContacts(); ++c) {
        const Contact& ct = snap.getContact(c);
        int link = -1;
        const PartId part = object_part(owners[ct.getSurface1()], owners[ct.getSurface2()], &link);
        if (part.kind == ContactKind::other) continue;
        if (link >= 0) link_touches[link] = 1;
        now.push_back(part);
      }
    }
    std::sort(now.begin(), now.end(), part_less);
    now.erase(std::unique(now.begin(), now.end(), part_equal), now.end());
    // both lists sorted: a merge finds what was gained and lost
    const std::size_t events_before = events.size();
    std::size_t i = 0, k = 0;
    while (i < touching.size() || k < now.size()) {
      if (k == now.size() || (i < touching.size() && part_less(touching[i], now[k]))) {
        events.push_back({t, false, touching[i++]});
      } else if (i == touching.size() || part_less(now[k], touching[i])) {
        events.push_back({t, true, now[k++]});
      } else {
        ++i;
        ++k;
      }
    }
    touching = std::move(now);
    // A part gained or lost changes the contact forces' structure: CPodes' Jacobian from before is
    // stale, and a stale stiff one lets the Newton iteration accept tiny corrections (an object
    // that leaves the table then floats on at its last speed). The restart builds a new one.
    const bool changed = analytic && events.size() != events_before;

    if (!controllers_active()) {
      if (changed) restart([](State&) {});
      return;
    }
    const bool forces = std::any_of(hands.begin(), hands.end(), [](const auto& h) { return h.needs_forces(); });
    if (forces) read_link_forces(analytic ? records : read_contacts());
    std::vector<double> q(num_q);
    for (const detail::JointServo& j : servos) q[q_of_link[j.link]] = links[j.link].getOneQ(s, MobilizerQIndex(0));
    detail::HandInputs in{t, change_time(), &q, &link_touches, forces ? &link_forces : nullptr};
    bool jumped = false;
    for (detail::HandController& h : hands) jumped = h.update(in, servos) || jumped;
    if (jumped || changed) restart([](State&) {});
  }

  /// Per link, the normal component of the force of its contacts with the object, summed, now:
  /// the grip force a finger regulates (friction does not squeeze).
  void read_link_forces(const std::vector<ContactRecord>& records) {
    std::fill(link_forces.begin(), link_forces.end(), 0.0);
    for (const ContactRecord& r : records)
      if (r.kind == ContactKind::object_link) link_forces[r.link] += std::max(0.0, -r.f_W.dot(r.n_W));
  }

  /// The part a contact record's object touches (kind other: the record is not the object's).
  static PartId part_of(const ContactRecord& r) {
    switch (r.kind) {
      case ContactKind::object_table:
        return {r.kind, -1};
      case ContactKind::object_link:
        return {r.kind, r.body_part};
      case ContactKind::object_fixture:
        return {r.kind, r.fixture};
      default:
        return {};
    }
  }

  const State& realized(Stage stage) const {
    const State& s = stepper->state();
    system.realize(s, stage);
    return s;
  }

  Transform part_frame(const SurfaceOwner& o, const State& s) const {
    switch (o.owner) {
      case Owner::table:
        return Transform();  // the world frame (the table top is z = 0 of it)
      case Owner::link:
        return links[o.index].getBodyTransform(s);
      case Owner::fixture:
        return fixtures[o.index].getBodyTransform(s);
      case Owner::object:
        return object_body.getBodyTransform(s);
    }
    return Transform();
  }

  /// The kind of a mesh contact between the owners of its two surfaces, and which plays the
  /// object's role ("first"): the object, else the lower-numbered link, else a link.
  static bool first_is_surface1(const SurfaceOwner& o1, const SurfaceOwner& o2, ContactKind& kind) {
    auto is = [](const SurfaceOwner& o, Owner w) { return o.owner == w; };
    if (is(o1, Owner::object) || is(o2, Owner::object)) {
      const bool first_is_1 = is(o1, Owner::object);
      const SurfaceOwner& other = first_is_1 ? o2 : o1;
      kind = other.owner == Owner::table  ? ContactKind::object_table
             : other.owner == Owner::link ? ContactKind::object_link
                                          : ContactKind::object_fixture;
      return first_is_1;
    }
    if (is(o1, Owner::link) && is(o2, Owner::link)) {
      kind = ContactKind::link_link;
      return o1.index < o2.index;
    }
    if (is(o1, Owner::link) || is(o2, Owner::link)) {
      const bool first_is_1 = is(o1, Owner::link);
      kind = (first_is_1 ? o2 : o1).owner == Owner::fixture ? ContactKind::link_fixture : ContactKind::other;
      return first_is_1;
    }
    kind = ContactKind::other;
    return true;
  }

  /// A patch's normal from surface 1 into surface 2 (its elements' normals weighted by their
  /// normal forces, else the first element's, else the resultant's direction) and its deepest
  /// deformation; false when it has none of these.
  static bool patch_normal(const ContactPatch& patch, const Vec3& F2, Vec3& n12, double& depth) {
    n12 = Vec3(0);
    depth = 0;
    for (int d = 0; d < patch.getNumDetails(); ++d) {
      const ContactDetail& e = patch.getContactDetail(d);
      const Vec3 n = e.getContactNormal();
      n12 += std::max(0.0, static_cast<double>(dot(e.getForceOnSurface2(), n))) * n;
      depth = std::max(depth, static_cast<double>(e.getDeformation()));
    }
    if (n12.norm() > 0) return true;
    if (patch.getNumDetails() > 0)
      n12 = patch.getContactDetail(0).getContactNormal().asVec3();
    else if (F2.norm() > 0)
      n12 = F2;
    else
      return false;
    return true;
  }

  /// The record's links, primitive, fixture and body part from its two owners.
  void name_owners(const SurfaceOwner& first, const SurfaceOwner& part, ContactRecord& r) const {
    if (first.owner == Owner::object) r.primitive = first.sub;
    if (r.kind == ContactKind::link_link) {
      r.link2 = first.index;
      r.primitive = first.sub;
    }
    if (part.owner == Owner::link) {
      r.link = part.index;
      r.sphere = part.sub;
    } else if (first.owner == Owner::link && r.kind != ContactKind::link_link) {
      r.link = first.index;  // link_fixture: the link is "first"
      r.sphere = first.sub;
    }
    if (part.owner == Owner::fixture) r.fixture = part.index;
    if (r.link >= 0) r.body_part = robot.links[r.link].body_part;
  }

  std::vector<ContactRecord> read_contacts() const {
    const State& s = realized(Stage::Velocity);
    if (analytic) return analytic->records(s);
    std::vector<ContactRecord> out;
    const ContactSnapshot& snap = tracker.getActiveContacts(s);
    for (int c = 0; c < snap.getNumContacts(); ++c) {
      const Contact& ct = snap.getContact(c);
      const SurfaceOwner o1 = owners[ct.getSurface1()];
      const SurfaceOwner o2 = owners[ct.getSurface2()];
      ContactRecord r;
      const bool first_is_1 = first_is_surface1(o1, o2, r.kind);
      const SurfaceOwner& first = first_is_1 ? o1 : o2;
      const SurfaceOwner& part = first_is_1 ? o2 : o1;

      ContactPatch patch;
      if (!contact.calcContactPatchDetailsById(s, ct.getContactId(), patch)) continue;
      const ContactForce& resultant = patch.getContactForce();
      const Vec3 F2 = resultant.getForceOnSurface2()[1];
      Vec3 n12;
      double depth = 0;
      if (!patch_normal(patch, F2, n12, depth)) continue;
      const UnitVec3 n_first(first_is_1 ? n12 : Vec3(-n12));  // out of the first body toward the part
      const Vec3 f_first = first_is_1 ? Vec3(-F2) : F2;
      const Vec3 p_W = resultant.getContactPoint();
      r.p_W = from_simtk(p_W);
      r.n_W = from_simtk(Vec3(n_first));
      r.depth = depth;
      r.f_W = from_simtk(f_first);
      r.force = f_first.norm();
      // undeformed surfaces overlap by `depth` along the normal, centred on the contact point
      r.p_O = from_simtk(part_frame(first, s).shiftBaseStationToFrame(p_W + 0.5 * depth * n_first));
      r.p_P = from_simtk(part_frame(part, s).shiftBaseStationToFrame(p_W - 0.5 * depth * n_first));
      name_owners(first, part, r);
      out.push_back(r);
    }
    return out;
  }
};

namespace detail {
SceneHandles scene_handles(const SimulationBackend& world) {
  const SimulationBackend::Impl& w = *world.impl_;
  SceneHandles h;
  h.system = &w.system;
  h.stepper = w.stepper.get();
  h.robot = &w.robot;
  h.object = &w.object;
  h.settings = &w.settings;
  for (const MobilizedBody& mb : w.links) h.links.push_back(mb.getMobilizedBodyIndex());
  for (const MobilizedBody& mb : w.fixtures) h.fixtures.push_back(mb.getMobilizedBodyIndex());
  h.has_object = w.has_object;
  if (w.has_object) h.object_body = w.object_body.getMobilizedBodyIndex();
  h.table_body = w.table_body.getMobilizedBodyIndex();
  return h;
}
}  // namespace detail

SimulationBackend::SimulationBackend(const RobotSpec& robot, const ObjectSpec& object, const WorldSettings& settings)
    : impl_(std::make_unique<Impl>(robot, object, settings)) {}
SimulationBackend::~SimulationBackend() = default;
SimulationBackend::SimulationBackend(SimulationBackend&&) noexcept = default;
SimulationBackend& SimulationBackend::operator=(SimulationBackend&&) noexcept = default;

int SimulationBackend::num_links() const { return static_cast<int>(impl_->links.size()); }
bool SimulationBackend::has_object() const { return impl_->has_object; }
int SimulationBackend::q_index(int link) const { return impl_->q_of_link.at(link); }
int SimulationBackend::num_q() const { return impl_->num_q; }

void SimulationBackend::reset(const Eigen::VectorXd& q, const Pose& X_WO) {
  if (q.size() != impl_->num_q)
    throw std::invalid_argument("SimulationBackend::reset: " + std::to_string(q.size()) + " joint angles for " +
                                std::to_string(impl_->num_q) + " revolute joints");
  Impl& w = *impl_;
  w.restart([&](State& s) {
    // a fresh world's state, the switches as set (a reset leaves no trace of what ran before)
    s = w.model_state;
    w.apply_switches(s);
    s.setTime(0);
    for (int i = 0; i < num_links(); ++i)
      if (w.q_of_link[i] >= 0) w.links[i].setOneQ(s, MobilizerQIndex(0), q[w.q_of_link[i]]);
    if (w.has_object) w.object_body.setQToFitTransform(s, to_simtk(X_WO));
    // rest: every mobility's speed to zero (the locked table's too)
    s.updU() = 0;
  });
  // the servos hold the reset angles; hands stop; the event history starts again
  for (detail::JointServo& j : w.servos) j.target.hold(q[w.q_of_link[j.link]], 0);
  for (detail::HandController& h : w.hands) h.stop();
  w.touching.clear();
  w.events.clear();
  w.drained = 0;
  w.sample();
}

void SimulationBackend::set_gravity(bool on) {
  impl_->settings.gravity = on;
  impl_->restart([&](State& s) {
    if (on)
      impl_->gravity.enable(s);
    else
      impl_->gravity.disable(s);
  });
}

void SimulationBackend::set_table(bool on) {
  impl_->settings.table = on;
  impl_->restart([&](State& s) { impl_->table_body.lockAt(s, on ? 0.0 : kTableAway); });
}

bool SimulationBackend::gravity() const { return impl_->settings.gravity; }
bool SimulationBackend::table() const { return impl_->settings.table; }

int SimulationBackend::step_to(double t_end) {
  Impl& w = *impl_;
  const long steps0 = w.stepper->counts().steps;
  const double dt = w.settings.event_interval;
  // One internal step at a time, the contacts sampled after each. While a grasp controller acts
  // the integrator also reports on the grid k dt of simulated time (the controller changes its
  // targets there), interpolating back when a step passed it.
  int stalled = 0, retries = 0;
  while (w.stepper->time() < t_end) {
    detail::CPodesStepper& stepper = *w.stepper;
    const double before = stepper.time();
    const bool active = w.controllers_active();
    double t_next = t_end;
    if (active && dt > 0) t_next = std::min(t_end, (std::floor(before / dt + 1e-9) + 1) * dt);
    try {
      stepper.step(t_next);
    } catch (const std::exception&) {
      // CPodes gave up (its error test failed down to its smallest step). Once per interval, start
      // it again from the last accepted state: a first-order start with a fresh Jacobian gets past
      // what a stale Jacobian and a high order could not. A second failure is the caller's.
      if (++retries > 1) throw;
      w.restart([](State&) {});
      continue;
    }
    w.sample();
    stalled = stepper.time() > before ? 0 : stalled + 1;
    if (stalled > 10)
      throw std::runtime_error(
          "SimulationBackend::step_to: the integrator made no progress at t = " + std::to_string(before) + " s");
  }
  return static_cast<int>(w.stepper->counts().steps - steps0);
}

double SimulationBackend::time() const { return impl_->stepper->time(); }

Eigen::VectorXd SimulationBackend::q() const {
  const State& s = impl_->stepper->state();
  Eigen::VectorXd q(impl_->num_q);
  for (int i = 0; i < num_links(); ++i)
    if (impl_->q_of_link[i] >= 0) q[impl_->q_of_link[i]] = impl_->links[i].getOneQ(s, MobilizerQIndex(0));
  return q;
}

Pose SimulationBackend::link_pose(int link) const {
  return from_simtk(impl_->links.at(link).getBodyTransform(impl_->realized(Stage::Position)));
}

Pose SimulationBackend::object_pose() const {
  if (!impl_->has_object) return {};
  return from_simtk(impl_->object_body.getBodyTransform(impl_->realized(Stage::Position)));
}

Eigen::Vector3d SimulationBackend::object_angular_velocity() const {
  if (!impl_->has_object) return Eigen::Vector3d::Zero();
  return from_simtk(impl_->object_body.getBodyAngularVelocity(impl_->realized(Stage::Velocity)));
}

Eigen::Vector3d SimulationBackend::object_velocity() const {
  if (!impl_->has_object) return Eigen::Vector3d::Zero();
  return from_simtk(impl_->object_body.getBodyOriginVelocity(impl_->realized(Stage::Velocity)));
}

std::vector<ContactRecord> SimulationBackend::contacts() const { return impl_->read_contacts(); }

// ---- the servo

namespace {
void check_joints(const Eigen::VectorXd& q_d, int num_q, const char* what) {
  if (q_d.size() != num_q)
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(q_d.size()) + " targets for " +
                                std::to_string(num_q) + " revolute joints");
}
}  // namespace

void SimulationBackend::set_joint_targets(const Eigen::VectorXd& q_d) {
  check_joints(q_d, impl_->num_q, "SimulationBackend::set_joint_targets");
  const double t = time();
  for (int j = 0; j < impl_->num_q; ++j) impl_->servos[j].target.hold(q_d[j], t);
  impl_->restart([](State&) {});
}

void SimulationBackend::set_joint_targets(const std::vector<int>& joints, const Eigen::VectorXd& values) {
  move_joints_to(joints, values, 0);
}

void SimulationBackend::move_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds) {
  if (values.size() != static_cast<Eigen::Index>(joints.size()))
    throw std::invalid_argument("SimulationBackend::move_joints_to: " + std::to_string(values.size()) +
                                " targets for " + std::to_string(joints.size()) + " joints");
  const double t = seconds > 0 ? impl_->change_time() : time();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    detail::JointTarget& target = impl_->servos.at(joints[k]).target;
    const double v = values[static_cast<Eigen::Index>(k)];
    const double speed = seconds > 0 ? std::abs(v - target.at(t)) / seconds : 0;
    if (speed > 0)
      target.ramp(t, v, speed);
    else
      target.hold(v, t);
  }
  if (seconds > 0)
    impl_->refresh();
  else
    impl_->restart([](State&) {});
}

void SimulationBackend::track_joints_to(const std::vector<int>& joints, const Eigen::VectorXd& values, double seconds) {
  if (values.size() != static_cast<Eigen::Index>(joints.size()))
    throw std::invalid_argument("SimulationBackend::track_joints_to: " + std::to_string(values.size()) +
                                " targets for " + std::to_string(joints.size()) + " joints");
  if (!(seconds > 0)) return move_joints_to(joints, values, 0);
  const double t = impl_->change_time();
  for (std::size_t k = 0; k < joints.size(); ++k)
    impl_->servos.at(joints[k]).target.track(t, values[static_cast<Eigen::Index>(k)], seconds);
  impl_->refresh();
}

void SimulationBackend::set_joint_target(int joint, double q_d) {
  impl_->servos.at(joint).target.hold(q_d, time());
  impl_->restart([](State&) {});
}

void SimulationBackend::move_joints_to(const Eigen::VectorXd& q_d, double seconds) {
  check_joints(q_d, impl_->num_q, "SimulationBackend::move_joints_to");
  if (!(seconds > 0)) return set_joint_targets(q_d);
  const double t = impl_->change_time();
  for (int j = 0; j < impl_->num_q; ++j) {
    detail::JointTarget& target = impl_->servos[j].target;
    const double speed = std::abs(q_d[j] - target.at(t)) / seconds;
    if (speed > 0)
      target.ramp(t, q_d[j], speed);
    else
      target.hold(q_d[j], t);
  }
  impl_->refresh();
}

Eigen::VectorXd SimulationBackend::joint_targets() const {
  Eigen::VectorXd q_d(impl_->num_q);
  for (int j = 0; j < impl_->num_q; ++j) q_d[j] = impl_->servos[j].target_at(time());
  return q_d;
}

void SimulationBackend::set_servo_gains(double k_p, double saturation_speed) {
  if (!(k_p >= 0 && saturation_speed > 0))
    throw std::invalid_argument("SimulationBackend::set_servo_gains: k_p >= 0 and saturation speed > 0 needed");
  for (detail::JointServo& j : impl_->servos) j.gains = {k_p, j.effort / saturation_speed};
  impl_->restart([](State&) {});
}

void SimulationBackend::set_servo_gains(int joint, const ServoGains& gains) {
  impl_->servos.at(joint).gains = gains;
  impl_->restart([](State&) {});
}

ServoGains SimulationBackend::servo_gains(int joint) const { return impl_->servos.at(joint).gains; }

Eigen::VectorXd SimulationBackend::servo_torques() const {
  const State& s = impl_->stepper->state();
  Eigen::VectorXd tau(impl_->num_q);
  for (int j = 0; j < impl_->num_q; ++j) {
    const detail::JointServo& servo = impl_->servos[j];
    const MobilizedBody& mb = impl_->links[servo.link];
    tau[j] = servo.torque(s.getTime(), mb.getOneQ(s, MobilizerQIndex(0)), mb.getOneU(s, MobilizerUIndex(0)));
  }
  return tau;
}

Eigen::VectorXd SimulationBackend::stop_torques() const {
  const State& s = impl_->stepper->state();
  Eigen::VectorXd tau(impl_->num_q);
  for (int j = 0; j < impl_->num_q; ++j) {
    const detail::JointServo& servo = impl_->servos[j];
    const MobilizedBody& mb = impl_->links[servo.link];
    tau[j] = servo.stop_torque(mb.getOneQ(s, MobilizerQIndex(0)), mb.getOneU(s, MobilizerUIndex(0)));
  }
  return tau;
}

Eigen::VectorXd SimulationBackend::servo_saturation() const {
  const State& s = impl_->stepper->state();
  Eigen::VectorXd out(impl_->num_q);
  for (int j = 0; j < impl_->num_q; ++j) {
    const detail::JointServo& servo = impl_->servos[j];
    const MobilizedBody& mb = impl_->links[servo.link];
    const double tau =
        servo.drive_torque(s.getTime(), mb.getOneQ(s, MobilizerQIndex(0)), mb.getOneU(s, MobilizerUIndex(0)));
    out[j] = servo.effort > 0 ? std::min(1.0, std::abs(tau) / servo.effort) : 0.0;
  }
  return out;
}

// ---- snapshots

std::shared_ptr<const WorldState> SimulationBackend::snapshot() const {
  const Impl& w = *impl_;
  auto out = std::make_shared<WorldState>();
  out->world = w.serial;
  out->state = w.stepper->state();
  out->gravity = w.settings.gravity;
  out->table = w.settings.table;
  out->servos = w.servos;
  out->hands = w.hands;
  out->touching = w.touching;
  out->events = w.events;
  out->drained = w.drained;
  return out;
}

void SimulationBackend::restore(const WorldState& state) {
  Impl& w = *impl_;
  if (state.world != w.serial)
    throw std::invalid_argument("SimulationBackend::restore: the snapshot is of another world");
  if (state.hands.size() != w.hands.size() || state.servos.size() != w.servos.size())
    throw std::invalid_argument("SimulationBackend::restore: the snapshot was taken with " +
                                std::to_string(state.hands.size()) + " hands, the world has " +
                                std::to_string(w.hands.size()));
  w.settings.gravity = state.gravity;
  w.settings.table = state.table;
  w.servos = state.servos;  // the vector the servo force element reads, assigned in place
  w.hands = state.hands;
  w.touching = state.touching;
  w.events = state.events;
  w.drained = state.drained;
  // as restart(): the copy's caches from Dynamics on are recomputed (the targets are read from
  // outside the State), CPodes starts afresh at first order with a new Jacobian
  State s = state.state;
  s.invalidateAllCacheAtOrAbove(Stage::Dynamics);
  w.stepper->initialize(s);
  ++w.restarts;
}

double SimulationBackend::time_of(const WorldState& state) { return state.state.getTime(); }

// ---- hands

int SimulationBackend::add_hand(const HandSpec& hand) {
  std::vector<int> joints;
  for (int link : hand.links) {
    if (link < 0 || link >= num_links() || impl_->q_of_link[link] < 0)
      throw std::invalid_argument("SimulationBackend::add_hand: link " + std::to_string(link) +
                                  " is not on a revolute joint");
    joints.push_back(impl_->q_of_link[link]);
  }
  // per hand link: itself and its descendants (parents come before children)
  const int n = num_links();
  std::vector<std::vector<int>> distal;
  for (int link : hand.links) {
    std::vector<char> below(n, 0);
    below[link] = 1;
    std::vector<int> list{link};
    for (int i = link + 1; i < n; ++i)
      if (impl_->robot.links[i].parent >= 0 && below[impl_->robot.links[i].parent]) below[i] = 1, list.push_back(i);
    distal.push_back(std::move(list));
  }
  // the hand's servos: soft and smoothly saturating (WorldSettings::hand_saturation_speed)
  for (int j : joints) {
    detail::JointServo& servo = impl_->servos[j];
    servo.gains.k_v = servo.effort / impl_->settings.hand_saturation_speed;
    servo.smooth = true;
  }
  impl_->hands.emplace_back(hand, std::move(joints), std::move(distal));
  impl_->restart([](State&) {});
  return static_cast<int>(impl_->hands.size()) - 1;
}

void SimulationBackend::preshape(int hand) {
  impl_->hands.at(hand).preshape(time(), impl_->servos);
  impl_->restart([](State&) {});
}

void SimulationBackend::grasp(int hand, GraspForce level) {
  impl_->hands.at(hand).grasp(impl_->change_time(), level, impl_->servos);
  impl_->refresh();  // every target ramps from where it is
}

void SimulationBackend::release(int hand) {
  impl_->hands.at(hand).release(impl_->change_time(), impl_->servos);
  impl_->refresh();  // every target ramps from where it is
}

void SimulationBackend::set_hand_shape(int hand, const Eigen::VectorXd& open, const Eigen::VectorXd& closed) {
  impl_->hands.at(hand).set_shape(open, closed);
}

void SimulationBackend::set_grasp_force(int hand, GraspForce level) { impl_->hands.at(hand).set_force_level(level); }
bool SimulationBackend::grasping(int hand) const { return impl_->hands.at(hand).grasping(); }

std::vector<FingerPhase> SimulationBackend::finger_phases(int hand) const { return impl_->hands.at(hand).phases(); }
std::vector<double> SimulationBackend::finger_forces(int hand) const { return impl_->hands.at(hand).finger_forces(); }

// ---- contact events

const std::vector<ContactEvent>& SimulationBackend::contact_events() const { return impl_->events; }

std::vector<ContactEvent> SimulationBackend::drain_contact_events() {
  std::vector<ContactEvent> out(impl_->events.begin() + static_cast<std::ptrdiff_t>(impl_->drained),
                                impl_->events.end());
  impl_->drained = impl_->events.size();
  return out;
}

std::vector<PartTouch> SimulationBackend::touching_parts() const {
  std::vector<PartTouch> out;
  std::vector<Eigen::Vector3d> sums;
  for (const ContactRecord& c : contacts()) {
    const PartId part = Impl::part_of(c);
    if (part.kind == ContactKind::other) continue;
    std::size_t k = 0;
    while (k < out.size() && !part_equal(out[k].part, part)) ++k;
    if (k == out.size()) {
      out.push_back({part, 0, 0});
      sums.push_back(Eigen::Vector3d::Zero());
    }
    ++out[k].contacts;
    sums[k] += c.f_W;
  }
  for (std::size_t k = 0; k < out.size(); ++k) out[k].force = sums[k].norm();
  std::sort(out.begin(), out.end(), [](const PartTouch& a, const PartTouch& b) { return part_less(a.part, b.part); });
  return out;
}

int SimulationBackend::object_mesh_faces() const { return impl_->object_faces; }
double SimulationBackend::object_mesh_max_edge() const { return impl_->object_max_edge; }
int SimulationBackend::object_support_spheres() const { return impl_->support_spheres; }

SimulationStatistics SimulationBackend::statistics() const {
  const detail::StepperCounts c = impl_->stepper->counts();
  SimulationStatistics s;
  s.steps = c.steps;
  s.realizations = c.evaluations;
  s.error_test_failures = c.error_test_failures;
  s.convergence_failures = c.convergence_failures;
  s.jacobians = c.jacobians;
  s.restarts = impl_->restarts;
  s.contact_evaluations = impl_->analytic ? impl_->analytic->evaluations() : 0;
  return s;
}

}  // namespace wbgrasp::simbody::bridge
