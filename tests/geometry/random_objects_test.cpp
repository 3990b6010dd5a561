// The random test set of thesis 5.6.2: determinism, bounds, the elimination rules, distribution.
#include <doctest/doctest.h>

#include <array>
#include <map>
#include <numbers>

#include "geometry_oracles.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/geometry/random_objects.hpp"

namespace geometry_random_objects_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {

bool same_primitive(const Primitive& a, const Primitive& b) {
  if (a.index() != b.index()) return false;
  if (const auto* s = std::get_if<Sphere>(&a)) return s->radius == std::get<Sphere>(b).radius;
  if (const auto* c = std::get_if<Cylinder>(&a))
    return c->radius == std::get<Cylinder>(b).radius && c->half_length == std::get<Cylinder>(b).half_length;
  return std::get<Box>(a).half_extents == std::get<Box>(b).half_extents;
}

bool same_model(const ObjectModel& a, const ObjectModel& b) {
  if (a.name != b.name || a.description != b.description || a.density != b.density ||
      a.primitives.size() != b.primitives.size() || a.placement.rpy != b.placement.rpy ||
      a.placement.position_xy != b.placement.position_xy || a.intended_templates != b.intended_templates)
    return false;
  for (std::size_t i = 0; i < a.primitives.size(); ++i)
    if (!same_primitive(a.primitives[i], b.primitives[i])) return false;
  return true;
}

/// The bounding dimensions the generator drew for a primitive.
std::vector<double> dimensions(const Primitive& p) {
  if (const auto* s = std::get_if<Sphere>(&p)) return {2 * s->radius};
  if (const auto* c = std::get_if<Cylinder>(&p)) return {2 * c->radius, 2 * c->half_length};
  const V e = 2 * std::get<Box>(p).half_extents;
  return {e.x(), e.y(), e.z()};
}

}  // namespace

TEST_CASE("detail::uniform01, uniform_int: fixed outputs for a fixed engine state, in range") {
  std::mt19937_64 rng(7);
  std::mt19937_64 copy = rng;
  const std::uint64_t first = copy();
  CHECK(detail::uniform01(rng) == static_cast<double>(first >> 11) / 9007199254740992.0);
  std::array<int, 3> hits{};
  for (int i = 0; i < 3000; ++i) {
    const double u = detail::uniform01(rng);
    REQUIRE(u >= 0.0);
    REQUIRE(u < 1.0);
    const int k = detail::uniform_int(rng, 1, 3);
    REQUIRE(k >= 1);
    REQUIRE(k <= 3);
    ++hits[k - 1];
  }
  for (int h : hits) CHECK(h == doctest::Approx(1000).epsilon(0.1));
  CHECK(detail::uniform_int(rng, 5, 5) == 5);
}

TEST_CASE("random_objects: the same seed gives identical models, another seed other ones") {
  const RandomObjectSettings s;
  const auto a = random_objects(s, 42, 25);
  const auto b = random_objects(s, 42, 25);
  REQUIRE(a.size() == 25);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(same_model(a[i], b[i]));
  const auto c = random_objects(s, 43, 25);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += !same_model(a[i], c[i]);
  CHECK(differ == 25);
  // object i depends only on (seed, i): a longer set extends a shorter one
  const auto longer = random_objects(s, 42, 40);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(same_model(a[i], longer[i]));
  CHECK(a[0].name == "random-001");
  CHECK(a[24].name == "random-025");
  CHECK(a[3].description.find("seed 42, object 4:") != std::string::npos);
  CHECK(random_objects(s, 1, 0).empty());
}

TEST_CASE("random_objects: fixed draws for a fixed seed (guards the platform-independent stream)") {
  // The draws depend only on mt19937_64 and our own mappings, both fully specified, so these hold
  // with every standard library (to rounding, should a compiler fuse a multiply-add). If they
  // change, the generator's stream changed: update them on purpose, and say so. (Updated for the
  // rolling and table rules, steps 7 and 8: objects 0 and 1 of seed 5 are now the third and
  // second draws of their streams; and for the reach rule, step 9: object 0's y, its footprint's
  // near edge now 5 to 10 cm from the table's front edge.)
  const RandomObjectSettings s;
  auto approx = [](double v) { return doctest::Approx(v).epsilon(1e-14); };
  const RandomObjectDraw d0 = random_object(s, 5, 0);
  CHECK(d0.line == LineAxis::x);
  CHECK(d0.roll == 0);
  CHECK(d0.yaw == approx(-0.2235203618770385));
  CHECK(d0.eliminated == 0);
  CHECK(d0.unstable == 2);  // two draws that would roll came first
  CHECK(d0.too_large == 0);
  REQUIRE(d0.model.primitives.size() == 1);
  CHECK(std::get<Box>(d0.model.primitives[0]).half_extents.x() == approx(0.13465984884147594));
  CHECK(std::get<Box>(d0.model.primitives[0]).half_extents.y() == approx(0.01648695104966847));
  CHECK(std::get<Box>(d0.model.primitives[0]).half_extents.z() == approx(0.092333043598980535));
  CHECK(d0.model.placement.position_xy.x() == approx(0.094970997837310417));
  CHECK(d0.model.placement.position_xy.y() == approx(0.09341460703368783));

  const RandomObjectDraw d1 = random_object(s, 5, 1);
  CHECK(d1.line == LineAxis::z);
  CHECK(d1.roll == 0);
  CHECK(d1.yaw == approx(-0.12387980624636752));
  CHECK(d1.unstable == 1);
  REQUIRE(d1.model.primitives.size() == 2);
  CHECK(std::get<Cylinder>(d1.model.primitives[0]).radius == approx(0.049345345767465562));
  CHECK(std::get<Cylinder>(d1.model.primitives[1]).radius == approx(0.037051027044268069));
  CHECK(std::get<Cylinder>(d1.model.primitives[1]).half_length == approx(0.029401060923884281));

  const RandomObjectDraw d2 = random_object(s, 5, 2);
  CHECK(d2.line == LineAxis::x);
  CHECK(d2.eliminated == 1);
  CHECK(d2.unstable == 1);
  CHECK(d2.rest.tipped);
  REQUIRE(d2.model.primitives.size() == 3);
  CHECK(std::get<Sphere>(d2.model.primitives[0]).radius == approx(0.051918966579261441));
}

TEST_CASE("random_objects: every object obeys the thesis's bounds, and every vertical one the elimination rules") {
  const RandomObjectSettings s;
  for (int i = 0; i < 300; ++i) {
    CAPTURE(i);
    const RandomObjectDraw d = random_object(s, 9, i);
    const ObjectModel& m = d.model;
    CHECK(m.primitives.size() >= 1);
    CHECK(m.primitives.size() <= 3);
    CHECK(m.density == default_density);
    for (const Primitive& p : m.primitives)
      for (double e : dimensions(p)) {
        CHECK(e >= 0.0254 - 1e-15);  // 1 inch
        CHECK(e <= 0.3048 + 1e-15);  // 12 inches
      }
    CHECK(std::abs(d.yaw) <= std::numbers::pi / 4);
    CHECK(d.rest.converged);
    CHECK(rests_stably(d.rest));
    const PlacedObject o = place_on_table(m);
    CHECK(o.box_W.min().z() == doctest::Approx(0).scale(1));
    CHECK(o.com_W().head<2>().isApprox(m.placement.position_xy, 1e-12));
    CHECK((o.X_WM.R - d.rest.X_WM.R).norm() < 1e-12);
    if (d.line == LineAxis::z) {
      CHECK(d.roll == 0);
      CHECK_FALSE(std::holds_alternative<Sphere>(m.primitives.front()));
      CHECK(passes_elimination_rules(m));
      CHECK_FALSE(d.rest.tipped);  // balanced on a flat bottom face, centre of mass over it
      CHECK(o.X_WM.R.col(2).z() == doctest::Approx(1));
    } else {
      CHECK((d.roll == 0 || d.roll == std::numbers::pi / 2));
      if (!d.rest.tipped) CHECK(o.X_WM.R.col(2).z() == doctest::Approx(0).scale(1));  // still horizontal
    }
    CHECK((rotation_from_rpy(d.start_rpy) - start_rotation(d.line, d.roll, d.yaw)).norm() < 1e-12);
    if (!d.rest.tipped) {
      // untipped: the line points along the drawn world axis turned by the drawn yaw
      const V axis = d.line == LineAxis::x ? V::UnitX() : (d.line == LineAxis::y ? V::UnitY() : V::UnitZ());
      CHECK((o.X_WM.R.col(2) - Eigen::AngleAxisd(d.yaw, V::UnitZ()) * axis).norm() < 1e-12);
    }
  }
}

TEST_CASE("passes_elimination_rules: sphere bottoms and small bottom faces are eliminated") {
  ObjectModel m;
  m.primitives = {Sphere{0.05}, Box{V(0.05, 0.05, 0.05)}};
  CHECK_FALSE(passes_elimination_rules(m));
  m.primitives = {Box{V(0.05, 0.05, 0.05)}, Sphere{0.05}};
  CHECK(passes_elimination_rules(m));
  // bottom cylinder of radius 2 cm under a 20 cm box: pi 4e-4 < 1/4 of 0.04
  m.primitives = {Cylinder{0.02, 0.05}, Box{V(0.1, 0.1, 0.02)}};
  CHECK_FALSE(passes_elimination_rules(m));
  // a cylinder's disc against its own square footprint: pi/4 > 1/4
  m.primitives = {Cylinder{0.02, 0.05}};
  CHECK(passes_elimination_rules(m));
  // exactly at a quarter: 0.1 x 0.1 bottom box under a 0.2 x 0.2 one passes
  m.primitives = {Box{V(0.05, 0.05, 0.05)}, Box{V(0.1, 0.1, 0.05)}};
  CHECK(passes_elimination_rules(m));
}

TEST_CASE("random_objects: distribution over 1000 objects") {
  const RandomObjectSettings s;
  std::map<LineAxis, int> lines;
  std::array<int, 4> counts{};
  std::array<int, 3> shapes{};
  int tipped = 0, eliminated = 0, unstable = 0, rolled = 0, horizontal = 0;
  double yaw_sum = 0;
  for (int i = 0; i < 1000; ++i) {
    const RandomObjectDraw d = random_object(s, 2005, i);
    ++lines[d.line];
    ++counts[d.model.primitives.size()];
    for (const Primitive& p : d.model.primitives) ++shapes[p.index()];
    tipped += d.rest.tipped;
    eliminated += d.eliminated;
    unstable += d.unstable;
    if (d.line != LineAxis::z) {
      ++horizontal;
      rolled += d.roll != 0;
    }
    yaw_sum += d.yaw;
  }
  // Every line axis and primitive count appears. The thesis's eliminations make vertical objects
  // rarer, but the rolling rule (step 7) redraws horizontal ones more often (lying cylinders and
  // spheres roll), so vertical ones end up the most common; for the same reason boxes outnumber
  // cylinders and spheres.
  CHECK(lines[LineAxis::x] > 250);
  CHECK(lines[LineAxis::y] > 250);
  CHECK(lines[LineAxis::z] > 250);
  CHECK(lines[LineAxis::z] > lines[LineAxis::x]);
  CHECK(lines[LineAxis::x] == doctest::Approx(lines[LineAxis::y]).epsilon(0.2));
  CHECK(counts[0] == 0);
  for (int k = 1; k <= 3; ++k) CHECK(counts[k] > 250);
  for (int k = 0; k < 3; ++k) CHECK(shapes[k] > 300);
  CHECK(shapes[2] > shapes[1]);  // boxes > cylinders
  CHECK(shapes[1] > shapes[0]);  // cylinders > spheres
  CHECK(rolled == doctest::Approx(horizontal / 2.0).epsilon(0.15));
  CHECK(eliminated > 100);
  CHECK(unstable > 500);  // the rolling rule redraws most
  CHECK(tipped > 50);
  CHECK(std::abs(yaw_sum / 1000) < 0.1);
}

TEST_CASE("random_objects: the README's breakdown of object random --count 100 --seed 1") {
  const RandomObjectSettings s;
  std::map<LineAxis, int> lines;
  std::array<int, 4> counts{};
  int tipped = 0;
  for (int i = 0; i < 100; ++i) {
    const RandomObjectDraw d = random_object(s, 1, i);
    ++lines[d.line];
    ++counts[d.model.primitives.size()];
    tipped += d.rest.tipped;
  }
  CHECK(counts[1] == 29);
  CHECK(counts[2] == 44);
  CHECK(counts[3] == 27);
  CHECK(lines[LineAxis::x] == 34);
  CHECK(lines[LineAxis::y] == 30);
  CHECK(lines[LineAxis::z] == 36);
  CHECK(tipped == 28);
}

namespace {

/// The table rule's oracle: the object as world settle places it (place_on_table, the placement
/// check's bounding box) lies on the table top with `margin` to every edge; returns the least
/// distance to an edge.
double table_clearance(const PlacedObject& o, const Table& t = {}) {
  const AlignedBox3<double>& b = o.box_W;
  return std::min({b.min().x() + t.half_width, t.half_width - b.max().x(), b.min().y(), t.depth - b.max().y()});
}

}  // namespace

TEST_CASE("random_objects: every object of several seeds rests stably with its footprint on the table top") {
  // Independent oracles: the exact contact points at the pose the file gives (not rest_on_table's
  // stand-in balls) must surround the centre of mass by the rolling rule's margin (less 1 mm for
  // the oracle's own sampling); the world bounding box must keep the table rule's margin.
  const RandomObjectSettings s;
  int shifted = 0, redrawn_rolling = 0, redrawn_large = 0, tipped = 0;
  for (std::uint64_t seed : {1u, 2u, 9u, 2005u, 2027u}) {
    for (int i = 0; i < 200; ++i) {
      CAPTURE(seed);
      CAPTURE(i);
      const RandomObjectDraw d = random_object(s, seed, i);
      const PlacedObject o = place_on_table(d.model);
      CHECK(table_clearance(o) >= s.table_margin - 1e-9);
      const std::vector<V> contacts = test::contact_points(o.model, o.X_WM, 1e-6);
      CHECK(test::support_depth(contacts, o.com_W()) >= s.min_support_margin - 1e-3);
      CHECK_FALSE(rest_on_table(o.model).tipped);  // it rests where the file puts it
      const Eigen::Vector2d p = d.model.placement.position_xy;
      const double near_edge = bounding_box(o.model, o.X_WM).min().y();
      shifted += p.x() < s.com_x.x() - 1e-12 || p.x() > s.com_x.y() + 1e-12 || near_edge < s.near_edge_y.x() - 1e-9 ||
                 near_edge > s.near_edge_y.y() + 1e-9;
      redrawn_rolling += d.unstable;
      redrawn_large += d.too_large;
      tipped += d.rest.tipped;
    }
  }
  MESSAGE("of 1000: shifted out of the region " << shifted << ", draws redrawn for rolling " << redrawn_rolling
                                                << ", for the table " << redrawn_large << ", tipped " << tipped);
  CHECK(shifted > 0);          // long objects are shifted, not refused
  CHECK(shifted < 50);         // most fit inside the region
  CHECK(redrawn_rolling > 0);  // the rolling rule bites
  CHECK(tipped > 100);         // objects still tip to rest
}

TEST_CASE("random_objects: the rules off give the thesis's draws, which do roll and overhang") {
  // Without our rolling and table rules some objects rest on a point or a line, and some long ones
  // overhang the table from the reach rule's region: what the rules are for. (With the near edge 5 to
  // 10 cm from the front edge only an object deeper than 70 cm overhangs the 80 cm table, so the
  // table here is 40 cm deep.)
  RandomObjectSettings off;
  off.eliminate_rolling = false;
  off.fit_table = false;
  off.table.depth = 0.4;
  int rolling = 0, overhang = 0;
  for (int i = 0; i < 200; ++i) {
    const RandomObjectDraw d = random_object(off, 1, i);
    CHECK(d.unstable == 0);
    CHECK(d.too_large == 0);
    const Eigen::Vector2d p = d.model.placement.position_xy;
    CHECK(p.x() >= off.com_x.x());
    CHECK(p.x() <= off.com_x.y());
    // the reach rule alone: the footprint's near edge in near_edge_y, whatever the object's depth
    const PlacedObject o = place_on_table(d.model);
    CHECK(bounding_box(o.model, o.X_WM).min().y() >= off.near_edge_y.x() - 1e-9);
    CHECK(bounding_box(o.model, o.X_WM).min().y() <= off.near_edge_y.y() + 1e-9);
    rolling += !rests_stably(d.rest);
    overhang += table_clearance(place_on_table(d.model), off.table) < 0;
  }
  CHECK(rolling > 20);
  CHECK(overhang > 0);
}

TEST_CASE("rests_stably, footprint_range: points, lines and thin margins are unstable; ranges shrink by the box") {
  ObjectModel ball;
  ball.primitives = {Sphere{0.05}};
  CHECK_FALSE(rests_stably(rest_on_table(ball)));
  ObjectModel lying;  // a cylinder on its side: a line of contact
  lying.primitives = {Cylinder{0.04, 0.1}};
  lying.placement.rpy = V(std::numbers::pi / 2, 0, 0);
  CHECK_FALSE(rests_stably(rest_on_table(lying)));
  ObjectModel upright = lying;  // the same cylinder on its end
  upright.placement.rpy = V::Zero();
  CHECK(rests_stably(rest_on_table(upright)));
  CHECK_FALSE(rests_stably(rest_on_table(upright), 0.041));  // its margin is the radius, 4 cm
  ObjectModel box;
  box.primitives = {Box{V(0.1, 0.05, 0.02)}};
  CHECK(rests_stably(rest_on_table(box)));

  const Table t;  // 1.2 x 0.8 m
  const FootprintRange r = footprint_range({-0.1, -0.2}, {0.3, 0.05}, t, 0.02);
  CHECK(r.min.x() == doctest::Approx(-0.6 + 0.02 + 0.1));
  CHECK(r.max.x() == doctest::Approx(0.6 - 0.02 - 0.3));
  CHECK(r.min.y() == doctest::Approx(0.02 + 0.2));
  CHECK(r.max.y() == doctest::Approx(0.8 - 0.02 - 0.05));
  CHECK_FALSE(r.empty());
  CHECK(footprint_range({-0.6, -0.1}, {0.58, 0.1}, t, 0.02).empty());        // 1.18 m wide: too wide with 2 cm margins
  CHECK_FALSE(footprint_range({-0.6, -0.1}, {0.55, 0.1}, t, 0.02).empty());  // 1.15 m: fits
  CHECK(footprint_range({-0.1, -0.4}, {0.1, 0.39}, t, 0.02).empty());        // 0.79 m deep: too deep with 2 cm margins
}

}  // namespace geometry_random_objects_test
