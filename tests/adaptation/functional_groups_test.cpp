// Functional group sets and matches (thesis 6.1-6.2, 6.5): the thesis's own counts under its
// reading, the default reading's counts, the parallel-line rule and the pairing order.
#include <doctest/doctest.h>

#include <filesystem>
#include <set>

#include "wbgrasp/adaptation/functional_groups.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/object_json.hpp"

namespace adaptation_functional_groups_test {  // each test file's own: unity batches

using namespace wbgrasp;
using V = Vec3<double>;

namespace {

PlacedObject load(const std::string& rel) {
  auto m = io::read_object(std::filesystem::path(WBGRASP_SOURCE_DIR) / "examples/data/objects" / rel);
  REQUIRE(m);
  return place_on_table(m.value());
}

MatchObject view(const PlacedObject& o) { return match_object(o.model, o.X_WM, o.X_MO); }

ObjectModel line_of(std::vector<Primitive> prims, V rpy_deg = V::Zero()) {
  ObjectModel m;
  m.name = "t";
  m.primitives = std::move(prims);
  m.placement.rpy = rpy_deg * (std::numbers::pi / 180);
  return m;
}

std::set<std::string> names(const std::vector<GroupSet>& sets) {
  std::set<std::string> r;
  for (const auto& s : sets) r.insert(to_string(s));
  return r;
}

}  // namespace

TEST_CASE("functional groups: a two-primitive object has the four sets of Figure 6.5 under either reading") {
  const std::set<std::string> fig65{"[0]", "[1]", "[0][1]", "[0-1]"};
  CHECK(names(group_sets(2, GroupSetRules::thesis())) == fig65);
  CHECK(names(group_sets(2, GroupSetRules::contiguous_runs())) == fig65);
  CHECK(group_sets(2, GroupSetRules::thesis()).size() == 4);
}

TEST_CASE("functional groups: three primitives, thesis reading 9 sets, contiguous runs 11, with gaps 12") {
  CHECK(names(group_sets(3, GroupSetRules::thesis())) ==
        std::set<std::string>{"[0]", "[1]", "[2]", "[0-2]", "[0][1]", "[1][2]", "[0-1][2]", "[0][1-2]", "[0][1][2]"});
  const auto runs = names(group_sets(3, GroupSetRules::contiguous_runs()));
  CHECK(runs.size() == 11);
  CHECK(runs.count("[0-1]") == 1);
  CHECK(runs.count("[1-2]") == 1);
  CHECK(runs.count("[0][2]") == 0);  // the middle is skipped between two groups
  const auto gaps = names(group_sets(3, GroupSetRules{true, true}));
  CHECK(gaps.size() == 12);
  CHECK(gaps.count("[0][2]") == 1);
  CHECK(group_sets(1).size() == 1);
  // every set: groups disjoint, contiguous, in model order, non-empty
  for (int n = 1; n <= 5; ++n)
    for (const auto& s : group_sets(n, GroupSetRules{true, true})) {
      REQUIRE(!s.groups.empty());
      for (std::size_t g = 0; g < s.size(); ++g) {
        CHECK(s.groups[g].first <= s.groups[g].last);
        if (g > 0) CHECK(s.groups[g].first > s.groups[g - 1].last);
      }
    }
}

TEST_CASE("functional groups: left_out and group_of") {
  const GroupSet s{3, {{1, 2}}};
  CHECK(s.left_out() == std::vector<int>{0});
  CHECK(!s.group_of(0));
  CHECK(s.group_of(2) == 0);
}

TEST_CASE("functional groups: sign against paddle gives the thesis's 40 matches, 80 with the flip (6.2.2)") {
  const PlacedObject sign = load("templates/7-under-arm.json");
  // The thesis's counts hold with the two objects lying along the same axis (6.2.2): the paddle
  // turned to lie like the sign, handle toward the robot's right. Lying across each other, both
  // +90 and -90 line them up (44 matches), a test below.
  ObjectModel paddle_model = load("paddle.json").model;
  paddle_model.placement.rpy = V(90, 0, -90) * (std::numbers::pi / 180);
  const PlacedObject paddle = place_on_table(paddle_model);
  REQUIRE(sign.model.primitives.size() == 2);
  REQUIRE(paddle.model.primitives.size() == 3);
  const MatchOptions thesis_plain{GroupSetRules::thesis(), false};
  const auto plain = matches(view(sign), view(paddle), thesis_plain);
  CHECK(plain.size() == 40);
  int two_groups = 0;
  for (const auto& m : plain) two_groups += m.template_groups.size() == 2;
  CHECK(two_groups == 4);  // only one rotation lines the two handles up, for each of the paddle's 4 two-group sets
  CHECK(matches(view(sign), view(paddle), MatchOptions{GroupSetRules::thesis(), true}).size() == 80);
  // the default reading adds the paddle's [0-1] and [1-2] single groups: 3 x 6 x 3 + 4 = 58
  CHECK(matches(view(sign), view(paddle), MatchOptions{GroupSetRules::contiguous_runs(), false}).size() == 58);
  CHECK(matches(view(sign), view(paddle)).size() == 116);
}

TEST_CASE("functional groups: objects lying across each other line up under both quarter turns") {
  const PlacedObject sign = load("templates/7-under-arm.json");
  const PlacedObject paddle = load("paddle.json");  // lying along y, the sign along x
  const auto plain = matches(view(sign), view(paddle), MatchOptions{GroupSetRules::thesis(), false});
  CHECK(plain.size() == 44);
  for (const auto& m : plain)
    if (m.template_groups.size() == 2) CHECK(m.rotation != TemplateRotation::none);
}

TEST_CASE("functional groups: two three-primitive objects, 65 matches per template side under the thesis reading") {
  const ObjectModel a = line_of({Sphere{0.02}, Cylinder{0.015, 0.06}, Box{V(0.1, 0.01, 0.12)}}, V(0, 90, 0));
  const ObjectModel b = line_of({Box{V(0.02, 0.02, 0.02)}, Cylinder{0.02, 0.05}, Sphere{0.04}}, V(0, -90, 0));
  const PlacedObject pa = place_on_table(a), pb = place_on_table(b);
  CHECK(matches(view(pa), view(pb), MatchOptions{GroupSetRules::thesis(), false}).size() == 65);
  CHECK(matches(view(pa), view(pb), MatchOptions{GroupSetRules::thesis(), true}).size() == 130);
  CHECK(matches(view(pa), view(pb), MatchOptions{GroupSetRules::contiguous_runs(), false}).size() == 125);
}

TEST_CASE("functional groups: upright objects keep their lines parallel under all three rotations") {
  const PlacedObject a = place_on_table(line_of({Cylinder{0.03, 0.1}, Sphere{0.03}}));
  const PlacedObject b = place_on_table(line_of({Box{V(0.03, 0.03, 0.05)}, Cylinder{0.02, 0.04}}));
  // one-group: 3 x 3 x 3 = 27; two-group: 1 x 1 x 3 = 3
  CHECK(matches(view(a), view(b), MatchOptions{GroupSetRules::thesis(), false}).size() == 30);
}

TEST_CASE("functional groups: groups pair in their order along the common line") {
  // b is a's mirror image along its line (its primitives listed in the opposite order, lying the same way)
  const PlacedObject a = place_on_table(line_of({Box{V(0.05, 0.01, 0.05)}, Cylinder{0.01, 0.05}}, V(0, 90, 0)));
  const PlacedObject b = place_on_table(line_of({Cylinder{0.01, 0.05}, Box{V(0.05, 0.01, 0.05)}}, V(0, -90, 0)));
  for (const auto& m : matches(view(a), view(b), MatchOptions{GroupSetRules::thesis(), false})) {
    if (m.template_groups.size() != 2) continue;
    const V axis_T = m.R_NT * view(a).axis_O;
    const V axis_N = view(b).axis_O;
    // a's box (group 0) lies toward -axis_T; it must pair with b's box, b's group 1
    if (axis_T.dot(axis_N) < 0)
      CHECK(m.pairing == std::vector<std::size_t>{1, 0});
    else
      CHECK(m.pairing == std::vector<std::size_t>{0, 1});
    const std::size_t box_in_b = 1;
    CHECK(m.pairing[0] == box_in_b);
  }
}

TEST_CASE(
    "functional groups: the lined-up rotation is a proper signed permutation, and identity for an object and itself") {
  const PlacedObject p = load("paddle.json");
  for (TemplateRotation r : all_template_rotations) {
    const Mat3<double> R = lined_up_rotation(view(p), view(p), r);
    CHECK(R.determinant() == doctest::Approx(1));
    CHECK((R.cwiseAbs().colwise().sum().array() == 1).all());
  }
  CHECK(lined_up_rotation(view(p), view(p), TemplateRotation::none) == Mat3<double>::Identity());
  // snapping a yaw of 30 degrees gives the unrotated frame; 60 degrees the +90 one
  CHECK(snap_to_axes<double>(world_z_rotation<double>(TemplateRotation::none)) == Mat3<double>::Identity());
  const Mat3<double> R60 = Eigen::AngleAxisd(std::numbers::pi / 3, V::UnitZ()).toRotationMatrix();
  CHECK(snap_to_axes<double>(R60) == world_z_rotation<double>(TemplateRotation::plus_90));
}

TEST_CASE("functional groups: the flipped view mirrors the frame and the line") {
  const PlacedObject p = load("templates/7-under-arm.json");
  const MatchObject v = view(p), f = flipped(view(p));
  CHECK(f.flipped);
  CHECK(f.A_WO.determinant() == doctest::Approx(1));
  CHECK(f.axis_O.isApprox(flip_mirror<double>() * v.axis_O));
  CHECK(flipped(f).A_WO == v.A_WO);
  // a mirrored group's box is the mirror of the box
  const GroupShape g = group_shape(p.model, p.X_MO, {0, 0});
  const GroupShape m = mirrored(g);
  CHECK(m.box.min().x() == doctest::Approx(-g.box.max().x()));
  CHECK(m.centre().isApprox(flip_mirror<double>() * g.centre()));
}

}  // namespace adaptation_functional_groups_test
