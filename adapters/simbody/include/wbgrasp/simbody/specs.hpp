// wbgrasp::simbody: the plain data that describes a simulation (the robot as a kinematic tree, the
// object and fixtures as primitives, the world's settings, hands) and what it reports (contact
// records, events, statistics), in namespace wbgrasp::simbody::bridge.
//
// Plain structs of Eigen types and enums, readable at both language levels: Debian's Simbody 3.7
// headers do not compile as C++20 (simbody/simbody#710, fixed in 3.8), so the adapter's
// translation units that include <Simbody.h> are C++17 and read these same structs. A user builds
// a Simulation (simulation.hpp) from them directly, or from the core's values with make_simulation
// (make_world.hpp).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace wbgrasp::simbody::bridge {

// ---- the world: a robot at its table with one object (world.cpp in backend/) ----------------

/// A rigid transform: X_AB maps B coordinates to A coordinates, p_A = R * p_B + p.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

/// Mass, centre of mass (body frame) and inertia about the centre of mass (body axes).
struct MassSpec {
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
};

// ---- the robot contract ----
// A kinematic tree. Link 0 is the root, welded to ground at RobotSpec::X_W0. Every other link i has
// parent(i) < i and one joint, revolute or fixed, and
//   X_W,i = X_W,parent * X_PJ(i) * Rot(axis_i, q_i)
// with X_PJ a rigid transform in the parent link frame and axis_i a unit vector in the joint frame
// (Rot is the identity for a fixed joint). The core's forward kinematics must equal this.

enum class JointKind { fixed, revolute };

/// A contact sphere on a link: centre in the link frame, radius.
struct ContactSphereSpec {
  Eigen::Vector3d center_L = Eigen::Vector3d::Zero();
  double radius = 0;
};

struct LinkSpec {
  std::string name;
  int parent = -1;                                    ///< index of the parent link; -1 for the root
  JointKind joint = JointKind::fixed;                 ///< the joint to the parent (ignored for the root)
  Pose X_PJ;                                          ///< joint frame in the parent link frame (ignored for the root)
  Eigen::Vector3d axis_J = Eigen::Vector3d::UnitZ();  ///< unit rotation axis in the joint frame
  double q_min = 0, q_max = 0;                        ///< joint limits, rad (stored; the servo enforces them)
  double max_effort = 0;                              ///< N m (stored; the servo enforces it)
  MassSpec mass;                                      ///< in the link frame
  std::vector<ContactSphereSpec> spheres;
  int body_part = -1;  ///< the core's body-part id, copied into contact records
  /// Links with the same non-negative group never collide with each other (one hand's fingers
  /// and palm, say). Parent and child never collide whatever their groups.
  int group = -1;
};

struct RobotSpec {
  Pose X_W0;                    ///< the root link in the world
  std::vector<LinkSpec> links;  ///< topologically ordered: parent(i) < i; may be empty (no robot)
};

// ---- the object ----

enum class PrimitiveKind { sphere, box, cylinder };

/// One primitive of an object, as the core gives it: centred on its own frame P, a cylinder's
/// axis is P's z axis.
struct PrimitiveSpec {
  PrimitiveKind kind = PrimitiveKind::sphere;
  double radius = 0;                                       ///< sphere, cylinder
  double half_length = 0;                                  ///< cylinder, along P's z
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< box
  Pose X_OP;                                               ///< the primitive in the object body frame O
};

/// A rigid object of primitives: one body, one contact surface per primitive. Boxes and
/// cylinders become triangle meshes (Simbody's cylinder is infinite and its brick makes no force
/// against spheres or bricks); spheres stay analytic.
struct ObjectSpec {
  std::vector<PrimitiveSpec> primitives;  ///< empty: no object
  MassSpec mass;                          ///< in the object frame O
};

/// A static obstacle welded to the world (a cradle, a wall): an object that never moves.
struct FixtureSpec {
  ObjectSpec shape;
  Pose X_WF;
};

/// Material of one side of a contact, Simbody's ContactMaterial.
struct MaterialSpec {
  double stiffness = 1e6;   ///< Pa: elastic foundation modulus (meshes), Hertz modulus (spheres)
  double dissipation = 10;  ///< s/m, Hunt-Crossley
  double static_friction = 0.75;
  double dynamic_friction = 0.5;
  double viscous_friction = 0;
};

/// How the object's boxes and cylinders meet the table top.
///
/// support_points (the default, an approximation named as such): small analytic spheres, inset so
/// that their surfaces touch the primitive's, at a box's eight corners and along a cylinder's two
/// rims, against the half-space (Hertz contact). A convex solid touches a plane only at its
/// support points, so a box meets the table exactly where its corners would (a tilted box's corner
/// sits at most (sqrt(3) - 1) support_radius, 1.5 mm, higher than the true corner) and a cylinder
/// as the polygon of its rim spheres (a lying cylinder rolls as that polygon). The object's 2 mm
/// meshes still make every contact with the robot and the fixtures.
/// mesh: the object's 2 mm meshes against the half-space (elastic foundation): the same contact
/// model as the robot's, but every face on the table is a spring, which dominated the run time
/// (a 30 cm box face is 45,000 springs); kept for comparison.
enum class TableContact { support_points, mesh };

/// How robot, object, table and fixtures touch.
///
/// analytic (the default): one force element (backend/analytic_contact.cpp) computes every contact in
/// closed form from the core's geometry kernel: each robot contact sphere against each object and
/// fixture primitive (sphere, box, finite cylinder: exact signed distance, nearest points, normal),
/// robot spheres against each other where two links may collide, and the object against the table
/// top and the fixtures through its support points (a box's eight corners, the points of a
/// cylinder's two rims, a sphere's nearest point; exact for a plane, since a convex solid meets a
/// plane at its support points, a cylinder up to its rim polygon). Hunt-Crossley normal force;
/// friction an elastic spring anchored where the contact started sticking (AnalyticContactSettings).
/// mesh (the reference): Simbody's CompliantContactSubsystem with the object's boxes and cylinders
/// as triangle meshes of edges at most max_mesh_edge (elastic foundation), the robot's spheres and
/// object spheres analytic (Hertz), Simbody's Stribeck friction at transition_velocity, and the
/// table through support spheres or the meshes (TableContact). 10-100 times slower while hands touch.
enum class ContactModel { analytic, mesh };

/// The analytic contact's numbers (ContactModel::analytic). Normal force per contact
/// f_n = k d^1.5 (1 + 1.5 c d'), d the overlap of the undeformed surfaces, no force when negative.
/// Friction: f_t = -(k_t s + c_t v_t) capped at mu f_n, s the tangential stretch between two points,
/// one on each body, anchored where the contact was at the last accepted step (keeping the capped
/// stretch), v_t the slip velocity. k_t = mu f_el / stick_stretch (f_el = k d^1.5), so the elastic
/// deflection at the friction limit is stick_stretch whatever the load, and c_t = stick_time k_t.
/// A loaded contact that sticks does not creep (a purely velocity-dependent friction always does).
struct AnalyticContactSettings {
  /// N/m^1.5, a sphere (robot or object) against anything: about 0.5 mm at 1.5 N, 1.4 mm at 7 N
  /// (prototypes: 1e6 took 1.6 times the integrator evaluations of 1e5 on a gripper).
  double sphere_stiffness = 1e5;
  double sphere_dissipation = 1;  ///< s/m
  /// N/m^1.5, a support point (box corner, rim point, a sphere's lowest point) against the table
  /// or a fixture: a 5 kg box on four corners sinks 0.06 mm.
  double support_stiffness = 1e8;
  /// s/m: a stiff, lightly damped support rings (c = 5 took 25 times the evaluations of 50). A
  /// light object pressed on the table by the fingers (the precision grasps' lift-off) rang at
  /// c = 50 too; 200, with stick_time 10 ms, took the precision-side and palm-top replays from
  /// 27,300 and 24,800 evaluations to 21,500 and 15,100 (bench_world, one run).
  double support_dissipation = 200;
  double friction = 0.75;       ///< one coefficient, static = dynamic (3.2.1)
  double stick_stretch = 1e-4;  ///< m, elastic tangential deflection at the friction limit
  /// s, tangential damping per tangential stiffness: the stretch's time constant. 2.5 ms left the
  /// fingertips' stick springs ringing while a hand held an object (steps of 0.7 ms on the
  /// precision-side replay); 10 ms halved the steps of the precision and palm replays.
  double stick_time = 1e-2;
  /// The friction force is the spring-damper's up to this fraction of mu f_n, then bends smoothly
  /// (tanh, continuous slope) to mu f_n: a hard cap's kink made CPodes fail its error test while
  /// loaded contacts began to slide (palm-top replay: 72,000 evaluations with the hard cap, 47,000
  /// with 0.8). Below the fraction the anchor keeps the whole stretch: no creep.
  double stick_fraction = 0.8;
  double rim_bump = 3e-5;  ///< m: a cylinder's rim polygon departs from the circle by at most this
  /// m: surfaces this close count as touching in the contact records and events (with zero force),
  /// so that an object placed on the table touches it from the start.
  double touch_tolerance = 1e-6;
};

struct WorldSettings {
  ContactModel contact_model = ContactModel::analytic;
  AnalyticContactSettings analytic{};
  bool gravity = true;  ///< -9.81 m/s^2 along world z; switchable later
  double g = 9.81;
  bool table = true;                  ///< the table top at z = 0; switchable later (7.5)
  double transition_velocity = 1e-4;  ///< m/s; Simbody's default 0.01 makes loaded contacts creep
  MaterialSpec object_material{};     ///< objects and fixtures
  MaterialSpec robot_material{};
  /// The table: stiff, and dissipative enough (100 s/m, Hunt-Crossley) that an object set down
  /// on it stops bouncing within 0.05 s (at 10 s/m a 50 g box still bounced after 0.2 s).
  MaterialSpec table_material{1e8, 100, 0.75, 0.5, 0};
  /// How the object meets the table top (see TableContact). The object's meshes always meet the
  /// robot and the fixtures.
  TableContact table_contact = TableContact::support_points;
  /// Material of the support spheres (against the table's): stiff, so that a 20 kg object sinks
  /// about 0.1 mm.
  MaterialSpec support_material{1e9, 100, 0.75, 0.5, 0};
  double support_radius = 0.002;  ///< m, of a support sphere (at most half a box's smallest half extent)
  /// m: a cylinder's rim spheres are close enough that the polygon of their centres departs from
  /// the circle by at most this (so a lying cylinder rolls smoothly: the bumps are shallower than
  /// the contact's own compression); m = pi sqrt(R / (2 bump)) spheres per rim, at least 24.
  double support_bump = 3e-5;
  double mesh_thickness = 0.01;         ///< m, elastic foundation layer of object meshes
  double max_mesh_edge = 0.002;         ///< m, longest triangle edge of an object mesh
  double accuracy = 1e-3;               ///< CPodes BDF/Newton
  int internal_step_limit = 100000000;  ///< CPodes' default of 500 ends stepTo early
  /// s, the integrator's longest step (0: none). At rest CPodes' steps grow without bound, and a
  /// contact that starts within a step of seconds is met late and deep.
  double max_step = 0.01;
  /// CPodes' Newton iteration: at most this many iterations per step on the Jacobian it has, then a
  /// new Jacobian (one evaluation per state variable, about 110 on the humanoid), and the
  /// convergence coefficient of its test. CPodes' default 3 iterations built a new Jacobian every
  /// 7 steps on the under-arm replay. With more iterations a slowly converging one passes the
  /// test sooner, so the coefficient is tighter than Simbody's 0.01 (10 with 0.01 left 4 of the
  /// 100 random objects of seed 1 with velocity spikes of up to 1.8 mm/s at rest; 10 with 0.003
  /// none above 0.03 mm/s, 3 with 0.01 one at 0.14 mm/s). Measured (bench_world, evaluations, 3
  /// and 0.01 against 10 and 0.003, with the contact's earlier support dissipation 50 s/m and stick
  /// time 2.5 ms; bench_world's newton argument compares them today): template replays
  /// 1-7 18.4k/13.0k, 26.0k/27.3k, 29.6k/24.8k, 16.9k/15.4k, 14.3k/9.5k, 39.6k/30.4k, 103.3k/58.8k (Jacobians 683/222
  /// on the last); the hand closing on a cylinder 16.0k/13.4k. 4, 5, 6 and 8 iterations were each worse on some
  /// replays.
  int newton_iterations = 10;
  double newton_coefficient = 0.003;
  /// true: CPodes steps freely and a report time it passed (step_to's end, a grasp controller's
  /// sampling instant) gets a state interpolated back there; a continuous target change made then
  /// takes effect from the integrator's own time, up to one step later. false: it stops at every
  /// report time. Measured on the template replays (evaluations, true against false): 25k/26k,
  /// 32k/55k, 26k/72k, 19k/20k, 26k/8k, 76k/50k, 175k/96k for templates 1 to 7; the hand closing on
  /// a cylinder 17k/31k. Neither is uniformly better: stopping restarts CPodes' step-size
  /// history every report; stepping freely meets the arm targets' kinks every 10 ms at longer
  /// steps and fails CPodes' error test more often.
  bool interpolate_reports = true;
  std::vector<FixtureSpec> fixtures;  ///< static obstacles

  // ---- the joint servo (3.3.1): tau = clamp(k_v (k_p (q_d - q) - u), -effort, effort)
  double servo_k_p = 10;  ///< 1/s, desired speed per radian of error
  /// rad/s: the speed error at which a joint reaches its full effort, so k_v = max_effort / this.
  /// Small is the thesis's "as much force as necessary, up to the maximum" (ODE's motors); at
  /// rest under a load tau the angle error is tau / (k_v k_p) = (tau / effort) (speed / k_p).
  double servo_saturation_speed = 0.01;
  /// rad/s, the saturation speed of the hands' joints (SimulationBackend::add_hand sets their k_v from it), with
  /// a smooth saturation tau = effort tanh(k_v (v_d - u) / effort) (the same slope at zero): a
  /// 20 g phalanx on the arm's 0.01 rad/s would have a time constant of 1e-7 s, which makes the
  /// integrator take tiny steps while fingers touch.
  double hand_saturation_speed = 1.0;
  /// Joint stops: beyond a limit a one-sided spring of this stiffness per newton metre of the
  /// joint's effort (N m/rad per N m), Hunt-Crossley damped, pushes back without the effort cap.
  double limit_stiffness = 1000;
  double limit_dissipation = 1;  ///< s/rad, Hunt-Crossley: tau = -k d (1 + c d')

  /// The contacts are looked at (contact events, grasp controllers) after every integrator step
  /// and at the end of each step_to; while a grasp controller acts, also at least every
  /// `event_interval` s of simulated time (the integrator stops on that grid). 0: no such grid.
  double event_interval = 1e-3;
};

/// What touches what in a contact record.
enum class ContactKind {
  object_table,    ///< the object and the table top
  object_link,     ///< the object and a robot link
  object_fixture,  ///< the object and a fixture
  link_link,       ///< two robot links (self contact)
  link_fixture,    ///< a robot link and a fixture
  other            ///< anything else (a fixture on the table)
};

/// One active contact with a force. "Part" is the robot link, the table (world frame) or the
/// fixture. For a link-link contact the first link plays the object's role.
struct ContactRecord {
  ContactKind kind = ContactKind::other;
  int link = -1;       ///< robot link index (object_link, link_fixture; the second link of link_link)
  int link2 = -1;      ///< link_link: the first link
  int body_part = -1;  ///< body part of `link`
  int fixture = -1;    ///< fixture index
  int primitive = -1;  ///< object primitive index (object_*), sphere index on link2 (link_link)
  int sphere = -1;     ///< contact sphere index on `link`
  /// Point on the object's surface, object frame (link_link: on link2, link_fixture: on the link, in its frame)
  Eigen::Vector3d p_O = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_P = Eigen::Vector3d::Zero();  ///< point on the part's surface, part frame
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< the contact point (centre of pressure), world
  Eigen::Vector3d n_W = Eigen::Vector3d::Zero();  ///< unit normal, world, out of the object toward the part
  double depth = 0;                               ///< m, largest overlap of the undeformed surfaces
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();  ///< force on the object by the part, world, at p_W
  double force = 0;                               ///< |f_W|, N
};

// ---- the joint servo and the hand grasp controller (3.3) ----

/// Servo gains of one joint: desired speed k_p (q_d - q), torque k_v (desired - actual speed).
struct ServoGains {
  double k_p = 0;  ///< 1/s
  double k_v = 0;  ///< N m s/rad
};

/// One finger: the links of its bend joints, base first; the last is the tip link.
struct FingerSpec {
  std::vector<int> links;
};

/// A hand for the grasp controller (3.3.2): which joints it moves and how its preshape opens and closes.
struct HandSpec {
  std::vector<int> links;  ///< every revolute link the hand moves (the fingers' included)
  Eigen::VectorXd open;    ///< the preshape's open angles, one per entry of `links`
  Eigen::VectorXd closed;  ///< the preshape's closed angles (the fist it curls toward)
  std::vector<FingerSpec> fingers;
  double close_rate = 1.0;  ///< rad/s at which a curling joint's target moves toward `closed`
  double low_force = 1.0;   ///< N, a finger's grip force at the low level (9.3)
  double high_force = 3.0;  ///< N, at the high level
  double force_gain = 0.5;  ///< rad/s per N: base joint target speed per newton of force error
};

enum class GraspForce { low, high };

/// Where one finger of a grasping hand is.
enum class FingerPhase {
  idle,      ///< not grasping (preshaped, released or never commanded)
  curling,   ///< joints moving toward closed; touching links hold
  pressing,  ///< the tip touched: distal joints fixed, the base joint keeps the grip force
  closed     ///< every joint reached `closed` without the tip touching
};

// ---- contact events (the object against the table, robot body parts and fixtures) ----

/// A part that can touch the object: the table, a robot body part (LinkSpec::body_part) or a fixture.
struct PartId {
  ContactKind kind = ContactKind::other;  ///< object_table, object_link or object_fixture
  int id = -1;                            ///< body part (object_link), fixture index (object_fixture), -1 (table)
};

/// A part that touches the object now, with the total force it exerts on it.
struct PartTouch {
  PartId part;
  int contacts = 0;  ///< contact patches
  double force = 0;  ///< N, |sum of the forces on the object by the part|
};

/// The object gained or lost contact with a part, seen at a sampling instant.
struct ContactEvent {
  double time = 0;  ///< s, the sampling instant at which the change was first seen
  bool gained = true;
  PartId part;
};

/// What the integrator did since the world was built (counts, not seconds: they do not depend on
/// the machine's load, so benchmarks and tuning compare them).
struct SimulationStatistics {
  long steps = 0;                 ///< integrator steps taken
  long realizations = 0;          ///< evaluations of the equations of motion (Jacobian columns included)
  long error_test_failures = 0;   ///< steps CPodes retried with a smaller step
  long convergence_failures = 0;  ///< Newton iterations that did not converge
  long jacobians = 0;             ///< finite-difference Jacobians CPodes built (one evaluation per state each)
  long restarts = 0;              ///< integrator restarts (a target jumped, a part touched or let go)
  long contact_evaluations = 0;   ///< passes of the analytic contact element's force
};

}  // namespace wbgrasp::simbody::bridge
