// The initial grasp arm fit (thesis 6.4.3, 6.4.4) on the shipped humanoid: a contact made by a
// known configuration is reached with no awkwardness, one 1.5 m away is not, a palm-down hand on a
// box top collides when its knuckle is on the surface and less at the recorded 2.5 cm, push-outs
// never raise the score, the table weighs less than the object, and the palm-top template's own
// first hand contact is reached on its own object.
#include "wbgrasp/adaptation/arm_fit.hpp"

#include <doctest/doctest.h>

#include <filesystem>
#include <numbers>

#include "../robot/humanoid_fixture.hpp"
#include "wbgrasp/geometry/placed_object.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace adaptation_arm_fit_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid;
using V = Vec3<double>;

namespace {

constexpr double deg = std::numbers::pi / 180;

/// A box of the given half extents standing on the table with its centre of mass over xy.
PlacedObject box_at(double x, double y, V half_extents) {
  ObjectModel m;
  m.name = "box";
  m.primitives.push_back(Box{half_extents});
  m.placement.position_xy = {x, y};
  return place_on_table(m);
}

/// A configuration: neutral, with the right arm at the given angles (deg).
VectorX<double> with_right_arm(const RobotModel& robot, std::array<double, 7> a_deg) {
  VectorX<double> q = robot.neutral_configuration();
  ArmVectorTpl<double> a;
  for (int k = 0; k < 7; ++k) a[k] = a_deg[static_cast<std::size_t>(k)] * deg;
  robot.set_arm(Side::right, a, q);
  return robot.clamped(q);
}

/// The right hand's knuckle contact at configuration q on the top face of `object`, the knuckle
/// `distance` above the face (the object's top must be at the knuckle's height minus distance).
KeyframeContact knuckle_contact_on_top(const RobotModel& robot, const VectorX<double>& q, const PlacedObject& object,
                                       double distance) {
  RobotData d(robot);
  forward_kinematics(robot, d, q);
  const RigidTransform<double> X_WP = body_part_pose(robot, d, BodyPart::right_hand);
  const V k_W = knuckle_point(robot, d, Side::right);
  const RigidTransform<double> X_WO = object.X_WO();
  KeyframeContact c;
  c.part = BodyPart::right_hand;
  c.p_P = robot.hand(Side::right).knuckle.p_L;
  c.p_O = X_WO.inverse() * V(k_W - distance * V::UnitZ());
  c.n_O = X_WO.R.transpose() * V::UnitZ();
  c.R_PO = X_WP.R.transpose() * X_WO.R;
  c.distance = distance;
  return c;
}

/// The shifted placed object (a rigid move of the whole object, for "moved away").
PlacedObject moved(PlacedObject o, const V& t) {
  o.X_WM.p += t;
  return o;
}

constexpr std::array<std::optional<Preshape>, 2> right_flat{std::nullopt, Preshape::flat};

/// A palm-down right-hand configuration (palm face to -z, fingers forward), its palm point at p.
VectorX<double> palm_down_at(const RobotModel& robot, const V& p) {
  RobotData d(robot);
  ArmIkRequest req;
  req.side = Side::right;
  req.palm_position = p;
  Mat3<double> R;  // palm x up (the fingers curl towards palm -x), fingers (palm -z) forward
  R.col(0) = V::UnitZ();
  R.col(1) = -V::UnitX();
  R.col(2) = -V::UnitY();
  req.palm_orientation = R;
  req.starts = 64;
  const ArmIkResult r = solve_arm_ik(robot, d, robot.neutral_configuration(), req);
  REQUIRE(r.reached());
  VectorX<double> q = robot.neutral_configuration();
  robot.set_arm(Side::right, r.angles, q);
  return q;
}

}  // namespace

TEST_CASE("arm fit: a hand contact made by a known configuration has no awkwardness") {
  const RobotModel& robot = humanoid();
  RobotData d(robot);
  const VectorX<double> q_known = with_right_arm(robot, {50, 10, 10, 40, -30, 20, -10});
  forward_kinematics(robot, d, q_known);
  const V k_W = knuckle_point(robot, d, Side::right);
  const Mat3<double> R_WP = body_part_pose(robot, d, BodyPart::right_hand).R;
  REQUIRE(k_W.z() > 0.06);
  REQUIRE(k_W.y() > 0.05);
  const double distance = 0.02;
  const PlacedObject box = box_at(k_W.x(), k_W.y(), V(0.03, 0.03, (k_W.z() - distance) / 2));
  const KeyframeContact c = knuckle_contact_on_top(robot, q_known, box, distance);
  const VectorX<double> q_start = robot.neutral_configuration();

  const ArmFit fit = fit_initial_grasp(robot, d, q_start, box.X_WO(), box.model, box.X_WM,
                                       std::span<const KeyframeContact>(&c, 1), right_flat, ArmFitOptions{});
  MESSAGE("reachable contact: awkwardness ", fit.awkwardness, " m, ", fit.ik_calls, " IK calls, collision ",
          fit.collision, " m");
  CHECK(fit.awkwardness < 1e-3);
  CHECK(fit.sides[index_of(Side::right)].fitted);
  CHECK(fit.sides[index_of(Side::right)].status == IkStatus::reached);
  CHECK_FALSE(fit.sides[index_of(Side::left)].fitted);
  // the recovered knuckle pose
  forward_kinematics(robot, d, fit.q);
  CHECK((knuckle_point(robot, d, Side::right) - k_W).norm() < 1e-3);
  CHECK(detail::rotation_angle<double>(body_part_pose(robot, d, BodyPart::right_hand).R, R_WP) < 2e-3);
  // the other arm stays where it started, the fitted hand opens to the flat preshape
  CHECK(robot.arm_angles(Side::left, fit.q) == robot.arm_angles(Side::left, q_start));
  CHECK(robot.hand_angles(Side::right, fit.q) == robot.preshape(Side::right, Preshape::flat).open);

  SUBCASE("the same contact with the object 1.5 m away is awkward") {
    const PlacedObject far = moved(box, V(0, 1.5, 0));
    const ArmFit f = fit_initial_grasp(robot, d, q_start, far.X_WO(), far.model, far.X_WM,
                                       std::span<const KeyframeContact>(&c, 1), right_flat, ArmFitOptions{});
    MESSAGE("object 1.5 m away: awkwardness ", f.awkwardness, " m, ", f.ik_calls, " IK calls");
    CHECK(f.awkwardness > 0.5);
    CHECK(f.sides[index_of(Side::right)].status != IkStatus::reached);
  }
  SUBCASE("contacts on parts the arms do not move are ignored") {
    std::array<KeyframeContact, 2> cs{c, c};
    cs[1].part = BodyPart::table;
    const ArmFit f = fit_initial_grasp(robot, d, q_start, box.X_WO(), box.model, box.X_WM,
                                       std::span<const KeyframeContact>(cs), right_flat, ArmFitOptions{});
    CHECK(f.ignored_contacts == 1);
    CHECK(f.awkwardness == doctest::Approx(fit.awkwardness).epsilon(1e-9));
  }
}

TEST_CASE("arm fit: lower and upper arm contacts are reached through the elbow and palm targets") {
  const RobotModel& robot = humanoid();
  RobotData d(robot);
  const VectorX<double> q_known = with_right_arm(robot, {40, 20, 0, 50, 0, 0, 0});
  const VectorX<double> q_start = with_right_arm(robot, {20, 10, 0, 30, 0, 0, 0});
  const PlacedObject box = box_at(0.2, 0.4, V(0.02, 0.02, 0.02));  // any object; only X_WO matters
  const RigidTransform<double> X_WO = box.X_WO();
  for (BodyPart part : {BodyPart::right_lower_arm, BodyPart::right_upper_arm}) {
    CAPTURE(name_of(part));
    // a point on the part's surface, mid-way along it, where q_known puts it
    const V p_P = part == BodyPart::right_lower_arm ? V(0.0, 0.032, -0.12) : V(0.0, 0.042, -0.15);
    forward_kinematics(robot, d, q_known);
    const RigidTransform<double> X_WP = body_part_pose(robot, d, part);
    const V p_W = X_WP * p_P;
    KeyframeContact c;
    c.part = part;
    c.p_P = p_P;
    c.p_O = X_WO.inverse() * p_W;
    c.n_O = V::UnitZ();
    c.R_PO = X_WP.R.transpose() * X_WO.R;
    c.distance = 0;
    forward_kinematics(robot, d, q_start);
    const double before = (body_part_pose(robot, d, part) * p_P - p_W).norm();
    double last = before;
    for (int passes : {1, 2, 3}) {
      ArmFitOptions opt;
      opt.arm_part_passes = passes;
      const ArmFit f = fit_initial_grasp(robot, d, q_start, X_WO, box.model, box.X_WM,
                                         std::span<const KeyframeContact>(&c, 1), right_flat, opt);
      MESSAGE(name_of(part), " contact, ", passes, " passes: awkwardness ", f.awkwardness, " m (", before,
              " m at q_start), ", f.ik_calls, " IK calls");
      CHECK(f.sides[index_of(Side::right)].arm_part_contacts == 1);
      CHECK(f.sides[index_of(Side::right)].hand_contacts == 0);
      CHECK(f.awkwardness <= last + 1e-9);
      last = f.awkwardness;
      if (passes == 2) CHECK(f.awkwardness < 0.01);
    }
  }
}

TEST_CASE("arm fit: a palm-down hand with its knuckle on a box top collides and less so at the recorded distance") {
  const RobotModel& robot = humanoid();
  RobotData d(robot);
  const VectorX<double> q_known = palm_down_at(robot, V(0.15, 0.30, 0.10));
  forward_kinematics(robot, d, q_known);
  const V k_W = knuckle_point(robot, d, Side::right);
  const VectorX<double> q_start = robot.neutral_configuration();
  std::array<double, 2> initial{}, best{};
  std::array<double, 2> distances{0.0, 0.025};
  for (std::size_t i = 0; i < 2; ++i) {
    const double distance = distances[i];
    CAPTURE(distance);
    const PlacedObject box = box_at(k_W.x(), k_W.y(), V(0.12, 0.12, (k_W.z() - distance) / 2));
    const KeyframeContact c = knuckle_contact_on_top(robot, q_known, box, distance);
    const ArmFit f = fit_initial_grasp(robot, d, q_start, box.X_WO(), box.model, box.X_WM,
                                       std::span<const KeyframeContact>(&c, 1), right_flat, ArmFitOptions{});
    const ArmSideFit& r = f.sides[index_of(Side::right)];
    MESSAGE("palm-down, knuckle ", distance, " m above the top: awkwardness ", f.awkwardness, " m, collision initial ",
            f.collision_initial, " m (object depth ", r.initial.object_depth, ", ", r.initial.colliding,
            " pairs), best ", f.collision, " m at attempt ", r.best_attempt, " of ", r.attempts, ", ", f.ik_calls,
            " IK calls");
    CHECK(f.awkwardness < 1e-3);
    CHECK(f.collision <= f.collision_initial);
    CHECK(f.ik_calls == 1 + r.attempts);
    initial[i] = f.collision_initial;
    best[i] = f.collision;
    // the returned collision angles are the ones scored
    forward_kinematics(robot, d, f.q_collision);
    CHECK(hand_collisions(robot, d, Side::right, box.model, box.X_WM).score == doctest::Approx(f.collision));
  }
  CHECK(initial[0] > 0.01);
  CHECK(initial[1] < initial[0]);
  CHECK(best[0] < initial[0]);  // the push-outs lift the hand off the top

  SUBCASE("a hand 5 cm inside the box stays in it; pushing by depth frees it") {
    const PlacedObject box = box_at(k_W.x(), k_W.y(), V(0.12, 0.12, (k_W.z() + 0.05) / 2));
    KeyframeContact c = knuckle_contact_on_top(robot, q_known, box, 0.0);
    c.p_O.z() -= 0.05;  // the knuckle's target 5 cm under the top face, on the face's normal
    c.distance = 0;
    for (bool by_depth : {false, true}) {
      ArmFitOptions opt;
      opt.push_by_depth = by_depth;
      const ArmFit f = fit_initial_grasp(robot, d, q_start, box.X_WO(), box.model, box.X_WM,
                                         std::span<const KeyframeContact>(&c, 1), right_flat, opt);
      const ArmSideFit& r = f.sides[index_of(Side::right)];
      MESSAGE("knuckle 5 cm inside, push by depth ", by_depth, ": collision initial ", f.collision_initial, " m, best ",
              f.collision, " m at attempt ", r.best_attempt, " of ", r.attempts);
      CHECK(f.collision <= f.collision_initial);
      if (by_depth)
        CHECK(f.collision < f.collision_initial / 2);
      else
        CHECK(f.collision > best[0] + 1.0);
    }
  }
}

TEST_CASE("arm fit: below the table top weighs less than the same depth in the object") {
  const RobotModel& robot = humanoid();
  RobotData d(robot);
  const VectorX<double> q = palm_down_at(robot, V(0.15, 0.25, 0.004));
  forward_kinematics(robot, d, q);
  const V k_W = knuckle_point(robot, d, Side::right);
  const ArmFitOptions opt;

  const PlacedObject away = box_at(-0.4, 0.6, V(0.02, 0.02, 0.02));
  const HandCollision t = hand_collisions(robot, d, Side::right, away.model, away.X_WM, opt);
  MESSAGE("hand 1.2 cm into the table: table depth ", t.table_depth, " m over ", t.colliding, " shapes, score ",
          t.score, " m");
  CHECK(t.table_depth > 0.01);
  CHECK(t.object_depth == 0);
  CHECK(t.score == doctest::Approx(opt.table_weight * t.table_depth));
  CHECK(t.push.z() > 0);

  // a slab whose top is the table top, under the hand: the same depths, now in the object too
  PlacedObject slab = box_at(k_W.x(), k_W.y(), V(0.25, 0.25, 0.05));
  slab.X_WM.p.z() -= 0.1;  // top at z = 0
  const HandCollision o = hand_collisions(robot, d, Side::right, slab.model, slab.X_WM, opt);
  CHECK(o.object_depth == doctest::Approx(t.table_depth).epsilon(1e-9));
  CHECK(o.table_depth == doctest::Approx(t.table_depth).epsilon(1e-12));
  CHECK(opt.object_weight * o.object_depth > opt.table_weight * o.table_depth);
  CHECK(o.score == doctest::Approx(t.score * 5));  // 1 + 0.25 against 0.25

  SUBCASE("a fit whose knuckle target is on a 1 cm slab puts the palm below the table") {
    const PlacedObject thin = box_at(k_W.x(), k_W.y(), V(0.12, 0.12, 0.005));
    const VectorX<double> q_top = palm_down_at(robot, V(0.15, 0.25, 0.01));
    const KeyframeContact c = knuckle_contact_on_top(robot, q_top, thin, 0.0);
    const ArmFit f = fit_initial_grasp(robot, d, robot.neutral_configuration(), thin.X_WO(), thin.model, thin.X_WM,
                                       std::span<const KeyframeContact>(&c, 1), right_flat, opt);
    const ArmSideFit& r = f.sides[index_of(Side::right)];
    MESSAGE("knuckle on a 1 cm slab: table depth ", r.initial.table_depth, " m, object depth ", r.initial.object_depth,
            " m, collision ", f.collision_initial, " -> ", f.collision, " m");
    CHECK(r.initial.table_depth > 0);
    CHECK(f.collision <= f.collision_initial);
  }
}

TEST_CASE("arm fit: the palm-top template reaches its own first hand contact") {
  auto seq =
      io::read_sequence(std::filesystem::path(WBGRASP_SOURCE_DIR) / "examples/data/templates/3-palm-top.sequence.json");
  REQUIRE(seq);
  const GraspSequence& s = seq.value();
  const RobotModel& robot = humanoid();
  RobotData d(robot);
  const Keyframe& k = s.keyframes.at(1);
  const HandState& hand = k.hands[index_of(Side::right)];
  REQUIRE(hand.contact);
  const PlacedObject jar = place_on_table(s.object);
  MESSAGE("keyframe 1's object pose is ", (k.X_WO.p - jar.X_WO().p).norm() * 1000, " mm and ",
          detail::rotation_angle<double>(k.X_WO.R, jar.X_WO().R) / deg, " deg from the start pose");
  const std::array<std::optional<Preshape>, 2> preshapes{std::nullopt, hand.preshape};
  const KeyframeContact& c = *hand.contact;

  for (int from : {0, 1}) {
    CAPTURE(from);
    const VectorX<double>& q_start = s.keyframes.at(static_cast<std::size_t>(from)).q;
    const ArmFit f = fit_initial_grasp(robot, d, q_start, jar.X_WO(), jar.model, jar.X_WM,
                                       std::span<const KeyframeContact>(&c, 1), preshapes, ArmFitOptions{});
    const ArmSideFit& r = f.sides[index_of(Side::right)];
    MESSAGE("palm-top template, q_start from keyframe ", from, ": awkwardness ", f.awkwardness * 1000,
            " mm, collision ", f.collision * 1000, " mm (initial ", f.collision_initial * 1000, " mm, object ",
            r.initial.object_depth * 1000, " mm, table ", r.initial.table_depth * 1000, " mm), ", f.ik_calls,
            " IK calls");
    CHECK(f.awkwardness < 0.02);
    CHECK(f.collision < 0.01);
    CHECK(f.collision <= f.collision_initial);
  }
}

TEST_CASE("arm fit: float instantiation") {
  const RobotModelTpl<float>& robot = test::humanoid_as<float>();
  RobotDataTpl<float> d(robot);
  const RobotModel& rd = humanoid();
  const VectorX<double> q_known = with_right_arm(rd, {50, 10, 10, 40, -30, 20, -10});
  RobotData dd(rd);
  forward_kinematics(rd, dd, q_known);
  const V k_W = knuckle_point(rd, dd, Side::right);
  const PlacedObject box = box_at(k_W.x(), k_W.y(), V(0.03, 0.03, (k_W.z() - 0.02) / 2));
  const KeyframeContact c = knuckle_contact_on_top(rd, q_known, box, 0.02);
  const PlacedObjectTpl<float> boxf = place_on_table(
      ObjectModelTpl<float>{"box",
                            {BoxTpl<float>{std::get<Box>(box.model.primitives[0]).half_extents.cast<float>()}},
                            267.f,
                            {box.model.placement.position_xy.cast<float>(), Vec3<float>::Zero()},
                            {},
                            ""});
  const ArmFitTpl<float> f =
      fit_initial_grasp(robot, d, robot.neutral_configuration(), boxf.X_WO(), boxf.model, boxf.X_WM,
                        std::span<const KeyframeContact>(&c, 1), right_flat, ArmFitOptionsTpl<float>{});
  MESSAGE("float: awkwardness ", f.awkwardness, " m");
  CHECK(f.awkwardness < 2e-3f);
}

}  // namespace adaptation_arm_fit_test
