// The random test set of thesis 5.6.2: determinism, bounds, the elimination rules, distribution.
#include <doctest/doctest.h>

#include <array>
#include <map>
#include <numbers>

#include "wbgrasp/geometry.hpp"
#include "wbgrasp/geometry/random_objects.hpp"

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
  // change, the generator's stream changed: update them on purpose, and say so.
  const RandomObjectSettings s;
  auto approx = [](double v) { return doctest::Approx(v).epsilon(1e-14); };
  const RandomObjectDraw d0 = random_object(s, 5, 0);
  CHECK(d0.line == LineAxis::x);
  CHECK(d0.roll == approx(std::numbers::pi / 2));
  CHECK(d0.yaw == approx(0.19438288275078153));
  CHECK(d0.eliminated == 0);
  REQUIRE(d0.model.primitives.size() == 1);
  CHECK(std::get<Cylinder>(d0.model.primitives[0]).radius == approx(0.096105523586224401));
  CHECK(std::get<Cylinder>(d0.model.primitives[0]).half_length == approx(0.13527144112096545));
  CHECK(d0.model.placement.position_xy.x() == approx(-0.027238476782994223));
  CHECK(d0.model.placement.position_xy.y() == approx(0.39666107240244075));

  const RandomObjectDraw d1 = random_object(s, 5, 1);
  CHECK(d1.line == LineAxis::y);
  CHECK(d1.roll == 0);
  CHECK(d1.yaw == approx(0.60215295390685153));
  REQUIRE(d1.model.primitives.size() == 2);
  CHECK(std::get<Sphere>(d1.model.primitives[0]).radius == approx(0.090756735843572411));
  CHECK(std::get<Cylinder>(d1.model.primitives[1]).radius == approx(0.10620714069747561));
  CHECK(std::get<Cylinder>(d1.model.primitives[1]).half_length == approx(0.026009047875116292));

  const RandomObjectDraw d2 = random_object(s, 5, 2);
  CHECK(d2.line == LineAxis::y);
  CHECK(d2.eliminated == 1);
  REQUIRE(d2.model.primitives.size() == 1);
  CHECK(std::get<Cylinder>(d2.model.primitives[0]).radius == approx(0.047999207066588639));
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
    CHECK(m.placement.position_xy.x() >= -0.10);
    CHECK(m.placement.position_xy.x() <= 0.10);
    CHECK(m.placement.position_xy.y() >= 0.25);
    CHECK(m.placement.position_xy.y() <= 0.40);
    CHECK(d.rest.converged);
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
  int tipped = 0, eliminated = 0, rolled = 0, horizontal = 0;
  double yaw_sum = 0;
  for (int i = 0; i < 1000; ++i) {
    const RandomObjectDraw d = random_object(s, 2005, i);
    ++lines[d.line];
    ++counts[d.model.primitives.size()];
    for (const Primitive& p : d.model.primitives) ++shapes[p.index()];
    tipped += d.rest.tipped;
    eliminated += d.eliminated;
    if (d.line != LineAxis::z) {
      ++horizontal;
      rolled += d.roll != 0;
    }
    yaw_sum += d.yaw;
  }
  // every line axis and primitive count appears; vertical objects are rarer for the eliminations
  CHECK(lines[LineAxis::x] > 250);
  CHECK(lines[LineAxis::y] > 250);
  CHECK(lines[LineAxis::z] > 50);
  CHECK(lines[LineAxis::z] < lines[LineAxis::x]);
  CHECK(lines[LineAxis::x] == doctest::Approx(lines[LineAxis::y]).epsilon(0.2));
  CHECK(counts[0] == 0);
  for (int k = 1; k <= 3; ++k) CHECK(counts[k] > 150);
  for (int k = 0; k < 3; ++k) CHECK(shapes[k] > 400);
  CHECK(rolled == doctest::Approx(horizontal / 2.0).epsilon(0.15));
  CHECK(eliminated > 100);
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
  CHECK(counts[1] == 35);
  CHECK(counts[2] == 37);
  CHECK(counts[3] == 28);
  CHECK(lines[LineAxis::x] == 44);
  CHECK(lines[LineAxis::y] == 35);
  CHECK(lines[LineAxis::z] == 21);
  CHECK(tipped == 28);
}
