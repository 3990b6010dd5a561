// The Simbody world: objects at rest on the table, the robot contract's kinematics, contacts.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "test_links.hpp"
#include "wbgrasp/simbody/simulation.hpp"

namespace simbody_world_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace bridge = wbgrasp::simbody::bridge;
using V = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

namespace {
constexpr double kDensity = 267;  // kg/m^3, DESIGN.md
constexpr double kPi = std::numbers::pi;

M3 rot(const V& axis, double angle) { return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix(); }

bridge::ObjectSpec one_primitive(const bridge::PrimitiveSpec& p, double volume, const M3& unit_inertia) {
  bridge::ObjectSpec o;
  o.primitives = {p};
  o.mass.mass = kDensity * volume;
  o.mass.inertia_com = kDensity * unit_inertia;
  return o;
}

bridge::ObjectSpec box_object(const V& half) {
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::box;
  p.half_extents = half;
  const V e = 2 * half;
  const double vol = e.prod();
  const V d(e.y() * e.y() + e.z() * e.z(), e.x() * e.x() + e.z() * e.z(), e.x() * e.x() + e.y() * e.y());
  return one_primitive(p, vol, M3((vol / 12 * d).asDiagonal()));
}

bridge::ObjectSpec cylinder_object(double r, double half_length) {
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::cylinder;
  p.radius = r;
  p.half_length = half_length;
  const double vol = kPi * r * r * 2 * half_length;
  const double ixx = vol * (3 * r * r + 4 * half_length * half_length) / 12;
  return one_primitive(p, vol, M3(V(ixx, ixx, vol * r * r / 2).asDiagonal()));
}

bridge::ObjectSpec sphere_object(double r) {
  bridge::PrimitiveSpec p;
  p.kind = bridge::PrimitiveKind::sphere;
  p.radius = r;
  const double vol = 4.0 / 3.0 * kPi * r * r * r;
  return one_primitive(p, vol, M3::Identity() * (0.4 * vol * r * r));
}

RigidTransform<double> pose(const M3& R, const V& p) { return {R, p}; }

/// Steps `seconds` with the object placed at X_WO and reports its largest displacement from there.
constexpr double kSettle = 1.0;  // s: a sphere on EF contacts is still creeping up at 0.5 s
struct Rest {
  double settled = 0;           // m, how far the object sank in while settling
  double max_displacement = 0;  // m, of the object origin after settling
  double max_rotation = 0;      // rad
  double real_time_factor = 0;  // of the 5 s at rest
  double settle_wall = 0;       // s of wall time spent settling
};
Rest rest(simbody::Simulation& world, const RigidTransform<double>& X_WO, double seconds) {
  const auto t_settle = std::chrono::steady_clock::now();
  world.reset(Eigen::VectorXd::Zero(world.num_q()), X_WO);
  // The object first sinks into its compliant contacts (a sphere on two cylinders by about 0.3 mm);
  // being at rest is measured from there.
  world.step_to(kSettle);
  Rest r;
  r.settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_settle).count();
  r.settled = (world.object_pose().p - X_WO.p).norm();
  const RigidTransform<double> X0 = world.object_pose();
  const auto t0 = std::chrono::steady_clock::now();
  const int samples = 50;
  for (int k = 1; k <= samples; ++k) {
    world.step_to(kSettle + seconds * k / samples);
    const RigidTransform<double> X = world.object_pose();
    r.max_displacement = std::max(r.max_displacement, (X.p - X0.p).norm());
    r.max_rotation = std::max(r.max_rotation, Eigen::AngleAxisd(X.R * X0.R.transpose()).angle());
  }
  r.real_time_factor = seconds / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// The robot contract's forward kinematics, written out independently of the adapter.
std::vector<RigidTransform<double>> contract_fk(const bridge::RobotSpec& robot, const Eigen::VectorXd& q) {
  std::vector<RigidTransform<double>> X_WL;
  int qi = 0;
  for (std::size_t i = 0; i < robot.links.size(); ++i) {
    const bridge::LinkSpec& L = robot.links[i];
    if (i == 0) {
      X_WL.push_back({robot.X_W0.R, robot.X_W0.p});
      continue;
    }
    const RigidTransform<double> X_PJ{L.X_PJ.R, L.X_PJ.p};
    RigidTransform<double> joint;
    if (L.joint == bridge::JointKind::revolute) joint.R = rot(L.axis_J, q[qi++]);
    X_WL.push_back(X_WL[L.parent] * X_PJ * joint);
  }
  return X_WL;
}

bridge::LinkSpec link(int parent, bridge::JointKind joint, const M3& R_PJ, const V& p_PJ, const V& axis, double mass) {
  return test::test_link(parent, joint, R_PJ, p_PJ, axis,
                         {.mass = mass, .com = V(0.01, -0.02, 0.1), .inertia = M3(V(2e-3, 3e-3, 1e-3).asDiagonal())});
}

/// A three-joint arm on a welded base, with a fixed end link, a sphere on every link.
bridge::RobotSpec test_arm() {
  bridge::RobotSpec r;
  r.X_W0 = {rot(V(0.3, -0.2, 1), 0.7), V(0.1, -0.4, 0.6)};
  using J = bridge::JointKind;
  r.links.push_back(link(-1, J::fixed, M3::Identity(), V::Zero(), V::UnitZ(), 5));
  r.links.push_back(link(0, J::revolute, rot(V(1, 0, 0), 0.3), V(0, 0.1, 0.05), V(0, 0, 1), 1.5));
  r.links.push_back(link(1, J::revolute, rot(V(0, 1, 1), -0.5), V(0.02, 0, 0.3), V(1, 2, -0.5), 1.0));
  r.links.push_back(link(2, J::revolute, M3::Identity(), V(0, 0, 0.25), V(0, 1, 0), 0.5));
  r.links.push_back(link(3, J::fixed, rot(V(0, 0, 1), 1.0), V(0, 0.03, 0.08), V::UnitZ(), 0.3));
  for (int i = 0; i < 5; ++i) {
    r.links[i].name = "link" + std::to_string(i);
    r.links[i].body_part = 10 + i;
    r.links[i].spheres = {{V(0, 0, 0.05), 0.03}};
  }
  return r;
}
}  // namespace

TEST_CASE("World: a box, a lying cylinder and a sphere in a cradle rest on the table within 0.1 mm for 5 s") {
  bridge::WorldSettings settings;
  SUBCASE("box") {
    // 5 x 4 x 3 cm: every 2 mm face on the bottom is an elastic-foundation spring in contact, and
    // the cost grows with that area (an 8 x 6 cm bottom runs at about real time)
    const V half(0.025, 0.02, 0.015);
    const auto t_build = std::chrono::steady_clock::now();
    simbody::Simulation world({}, box_object(half), settings);
    std::printf("built in %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count());
    CHECK(world.object_mesh_max_edge() <= settings.max_mesh_edge);
    const Rest r = rest(world, pose(rot(V::UnitZ(), 0.3), V(0.05, 0.2, half.z())), 5.0);
    std::printf(
        "rest box (%d faces): sank %.3g m, then moved %.3g m, turned %.3g rad, real-time factor %.2f (settling %.2f s "
        "wall)\n",
        world.object_mesh_faces(), r.settled, r.max_displacement, r.max_rotation, r.real_time_factor, r.settle_wall);
    CHECK(r.settled < 1e-3);
    CHECK(r.max_displacement < 1e-4);
    CHECK(r.max_rotation < 1e-3);
  }
  SUBCASE("lying cylinder") {
    const double radius = 0.03, half_length = 0.06;
    const auto t_build = std::chrono::steady_clock::now();
    simbody::Simulation world({}, cylinder_object(radius, half_length), settings);
    std::printf("built in %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count());
    CHECK(world.object_mesh_max_edge() <= settings.max_mesh_edge);
    // axis along world x
    const Rest r = rest(world, pose(rot(V::UnitY(), kPi / 2), V(0, 0.25, radius)), 5.0);
    std::printf(
        "rest lying cylinder (%d faces): sank %.3g m, then moved %.3g m, turned %.3g rad, real-time factor %.2f "
        "(settling %.2f s wall)\n",
        world.object_mesh_faces(), r.settled, r.max_displacement, r.max_rotation, r.real_time_factor, r.settle_wall);
    CHECK(r.settled < 1e-3);
    CHECK(r.max_displacement < 1e-4);
    CHECK(r.max_rotation < 1e-2);
  }
  SUBCASE("sphere in a cradle of two fixed lying cylinders") {
    const double rc = 0.02, gap = 0.03, rs = 0.025;  // cylinder radius, axis offset from the middle, sphere radius
    for (double y : {-gap, gap}) {
      bridge::FixtureSpec f;
      f.shape = cylinder_object(rc, 0.08);
      f.X_WF = {rot(V::UnitY(), kPi / 2), V(0, 0.3 + y, rc)};
      settings.fixtures.push_back(f);
    }
    const auto t_build = std::chrono::steady_clock::now();
    simbody::Simulation world({}, sphere_object(rs), settings);
    std::printf("built in %.2f s\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t_build).count());
    const double z = rc + std::sqrt((rs + rc) * (rs + rc) - gap * gap);
    const Rest r = rest(world, pose(M3::Identity(), V(0, 0.3, z)), 5.0);
    std::printf("rest sphere in cradle: sank %.3g m, then moved %.3g m, real-time factor %.2f (settling %.2f s wall)\n",
                r.settled, r.max_displacement, r.real_time_factor, r.settle_wall);
    CHECK(r.settled < 1e-3);
    CHECK(r.max_displacement < 1e-4);
  }
}

TEST_CASE("World: Simbody's link poses equal the robot contract's forward kinematics to 1e-9") {
  const bridge::RobotSpec robot = test_arm();
  bridge::WorldSettings settings;
  settings.gravity = false;
  simbody::Simulation world(robot, {}, settings);
  REQUIRE(world.num_links() == 5);
  REQUIRE(world.num_q() == 3);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd q(3);
    for (int j = 0; j < 3; ++j) q[j] = angle(rng);
    world.reset(q, {});
    const std::vector<RigidTransform<double>> X = contract_fk(robot, q);
    for (int i = 0; i < 5; ++i) {
      const RigidTransform<double> S = world.link_pose(i);
      CHECK((S.p - X[i].p).norm() < 1e-9);
      CHECK((S.R - X[i].R).norm() < 1e-9);
    }
    CHECK((world.q() - q).norm() < 1e-12);
  }
}

TEST_CASE("World::contacts: a box resting on the table carries m g through its table contacts") {
  const V half(0.04, 0.03, 0.02);
  const bridge::ObjectSpec box = box_object(half);
  simbody::Simulation world({}, box, {});
  world.reset({}, pose(M3::Identity(), V(0, 0.2, half.z())));
  world.step_to(0.2);
  double fz = 0;
  int n = 0;
  for (const simbody::ContactRecord& c : world.contacts()) {
    CHECK(c.kind == simbody::ContactKind::object_table);
    CHECK(c.n_W.z() == doctest::Approx(-1).epsilon(1e-6));         // out of the box, into the table
    CHECK(c.p_O.z() == doctest::Approx(-half.z()).epsilon(1e-3));  // on the bottom face
    CHECK(std::abs(c.p_P.z()) < 1e-5);                             // on the table top, world frame
    fz += c.f_W.z();
    ++n;
  }
  CHECK(n >= 1);
  CHECK(fz == doctest::Approx(box.mass.mass * 9.81).epsilon(0.05));
}

TEST_CASE("World::contacts: a robot sphere pressed on an object is tagged with its link and body part") {
  const V half(0.04, 0.03, 0.02);
  const double r = 0.01, depth = 5e-4;
  const V p_WO(0, 0.2, half.z());
  bridge::RobotSpec robot;
  robot.X_W0 = {M3::Identity(), V(0, 0.2, 0.5)};
  using J = bridge::JointKind;
  robot.links.push_back(link(-1, J::fixed, M3::Identity(), V::Zero(), V::UnitZ(), 1));
  // a pendulum hanging down from the base, its sphere 1 cm off the box's centre line
  robot.links.push_back(link(0, J::revolute, M3::Identity(), V::Zero(), V::UnitX(), 0.5));
  const V tip_L(0.01, 0, -(0.5 - 2 * half.z() - r + depth));
  robot.links[1].spheres = {{tip_L, r}};
  robot.links[1].body_part = 3;
  bridge::WorldSettings settings;
  settings.gravity = false;
  simbody::Simulation world(robot, box_object(half), settings);
  world.reset(Eigen::VectorXd::Zero(1), pose(M3::Identity(), p_WO));
  bool found = false;
  for (const simbody::ContactRecord& c : world.contacts()) {
    if (c.kind != simbody::ContactKind::object_link) continue;
    found = true;
    CHECK(c.link == 1);
    CHECK(c.body_part == 3);
    CHECK(c.sphere == 0);
    CHECK(c.primitive == 0);
    CHECK(c.n_W.z() == doctest::Approx(1).epsilon(1e-3));  // out of the box's top
    CHECK(c.depth == doctest::Approx(depth).epsilon(0.1));
    CHECK((c.p_O - V(0.01, 0, half.z())).norm() < 5e-4);  // the top face under the sphere, object frame
    CHECK((c.p_P - (tip_L - V(0, 0, r))).norm() < 5e-4);  // the sphere's lowest point, link frame
    CHECK(c.force > 0);
    CHECK(c.f_W.z() < 0);  // the sphere pushes the box down
  }
  CHECK(found);
}

TEST_CASE("World: parent and child never collide, other links and groups as asked") {
  using J = bridge::JointKind;
  bridge::RobotSpec robot;
  robot.links.push_back(link(-1, J::fixed, M3::Identity(), V::Zero(), V::UnitZ(), 1));
  robot.links.push_back(link(0, J::revolute, M3::Identity(), V::Zero(), V::UnitX(), 1));
  robot.links.push_back(link(1, J::revolute, M3::Identity(), V::Zero(), V::UnitX(), 1));
  // spheres 3 cm apart along x with radius 3.5 cm: every pair overlaps (coincident centres would not
  // do: Simbody finds no contact normal for concentric spheres)
  for (int i = 0; i < 3; ++i) robot.links[i].spheres = {{V(0.03 * i, 0, 0), 0.035}};
  bridge::WorldSettings settings;
  settings.gravity = false;
  settings.table = false;
  auto pairs = [&](const bridge::RobotSpec& r) {
    simbody::Simulation world(r, {}, settings);
    world.reset(Eigen::VectorXd::Zero(2), {});
    std::vector<std::pair<int, int>> out;
    for (const simbody::ContactRecord& c : world.contacts())
      if (c.kind == simbody::ContactKind::link_link) out.push_back({c.link2, c.link});
    return out;
  };
  const auto p = pairs(robot);
  REQUIRE(p.size() == 1);  // 0-1 and 1-2 are adjacent; 0-2 touch
  CHECK(p[0] == std::pair<int, int>(0, 2));
  robot.links[0].group = robot.links[2].group = 4;
  CHECK(pairs(robot).empty());
  // a link without contact surfaces between two (a multi-axis joint's massless link) joins them
  robot.links[0].group = robot.links[2].group = -1;
  robot.links[1].spheres.clear();
  CHECK(pairs(robot).empty());
}

TEST_CASE("World::set_table: without the table the object falls, without gravity it floats") {
  const V half(0.03, 0.03, 0.03);
  simbody::Simulation world({}, box_object(half), {});
  world.reset({}, pose(M3::Identity(), V(0, 0.2, half.z())));
  world.set_table(false);
  world.step_to(0.1);
  CHECK(half.z() - world.object_pose().p.z() == doctest::Approx(0.5 * 9.81 * 0.01).epsilon(1e-3));
  world.reset({}, pose(M3::Identity(), V(0, 0.2, 0.5)));
  world.set_gravity(false);
  world.step_to(0.1);
  CHECK(std::abs(world.object_pose().p.z() - 0.5) < 1e-9);
}

TEST_CASE("World: objects dropped 5 mm onto the table come to rest where they were set, and do not bounce off") {
  struct Case {
    const char* name;
    bridge::ObjectSpec object;
    M3 R;
    double z;  // the resting height of the origin
  };
  const std::vector<Case> cases{
      {"box", box_object(V(0.05, 0.03, 0.02)), M3::Identity(), 0.02},
      {"tilted box", box_object(V(0.03, 0.03, 0.03)), rot(V::UnitX(), kPi / 4), 0.03 * std::sqrt(2.0)},
      {"lying cylinder", cylinder_object(0.03, 0.06), rot(V::UnitY(), kPi / 2), 0.03},
      {"upright cylinder", cylinder_object(0.03, 0.06), M3::Identity(), 0.06},
      {"sphere", sphere_object(0.04), M3::Identity(), 0.04}};
  for (const Case& c : cases) {
    CAPTURE(c.name);
    simbody::Simulation world({}, c.object, {});
    world.reset({}, pose(c.R, V(0, 0.3, c.z + 0.005)));
    double top_speed_after = 0, highest_after = 0;
    for (int k = 1; k <= 100; ++k) {
      world.step_to(0.01 * k);
      if (world.time() > 0.2) {
        top_speed_after = std::max(top_speed_after, world.object_velocity().norm());
        highest_after = std::max(highest_after, world.object_pose().p.z() - c.z);
      }
    }
    std::printf("drop %s: after 0.2 s at most %.3g m/s and %.3g m above its rest height; at 1 s %.3g m\n", c.name,
                top_speed_after, highest_after, world.object_pose().p.z() - c.z);
    CHECK(top_speed_after < 1e-3);                            // at rest, not launched
    CHECK(highest_after < 1e-4);                              // no bounce
    CHECK(std::abs(world.object_pose().p.z() - c.z) < 1e-4);  // on the table, sunk in by less than 0.1 mm
    CHECK((world.object_pose().p.head<2>() - V(0, 0.3, 0).head<2>()).norm() < 1e-3);  // where it was dropped
  }
}

TEST_CASE("World: the mesh reference and the analytic contact rest objects at the same heights within 0.2 mm") {
  bridge::WorldSettings mesh;
  mesh.contact_model = bridge::ContactModel::mesh;
  const std::vector<std::pair<bridge::ObjectSpec, M3>> objects{{box_object(V(0.03, 0.02, 0.015)), M3::Identity()},
                                                               {cylinder_object(0.025, 0.05), M3::Identity()},
                                                               {cylinder_object(0.02, 0.05), rot(V::UnitY(), kPi / 2)},
                                                               {sphere_object(0.03), M3::Identity()}};
  for (const auto& [object, R] : objects) {
    double z[2];
    for (int m = 0; m < 2; ++m) {
      simbody::Simulation world({}, object, m == 0 ? mesh : bridge::WorldSettings{});
      const double half_height = object.primitives[0].kind == bridge::PrimitiveKind::box      ? 0.015
                                 : object.primitives[0].kind == bridge::PrimitiveKind::sphere ? 0.03
                                 : R.isIdentity()                                             ? 0.05
                                                                                              : 0.02;
      world.reset({}, pose(R, V(0, 0.3, half_height)));
      world.step_to(1.0);
      z[m] = world.object_pose().p.z();
    }
    std::printf("rest heights: mesh %.6f m, analytic %.6f m\n", z[0], z[1]);
    CHECK(std::abs(z[0] - z[1]) < 2e-4);
  }
}

}  // namespace simbody_world_test
