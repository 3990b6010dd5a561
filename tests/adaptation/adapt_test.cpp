// adapt_candidates and map_sequence (thesis 6.2-6.6) on the shipped templates: a template matched
// with its own object, and with its own mirror image through the flipped template, maps every
// contact onto itself; the template's first touch finds its object at rest, so the over-shoulder
// lumber lying on the robot's right is taken by the right hand; mapped contacts lie on the new
// object; contacts on left-out primitives are
// counted; and with the shipped labels and learned coefficients every example and training
// object's best candidate is acceptable or optimal (the thesis's 35 of 35, 6.8.1).
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "wbgrasp/adaptation/adapt.hpp"
#include "wbgrasp/io/adaptation_json.hpp"
#include "wbgrasp/io/database_json.hpp"
#include "wbgrasp/io/object_json.hpp"
#include "wbgrasp/io/robot_json.hpp"
#include "wbgrasp/io/sequence_json.hpp"

namespace adaptation_adapt_test {  // each test file's own: unity batches

using namespace wbgrasp;
namespace fs = std::filesystem;

namespace {

const fs::path data = fs::path(WBGRASP_SOURCE_DIR) / "examples" / "data";

const RobotModel& robot() {
  static const RobotModel r = io::read_robot(data / "robot" / "humanoid.json").value();
  return r;
}
GraspSequence templ(const std::string& name) {
  return io::read_sequence(data / "templates" / (name + ".sequence.json")).value();
}
QualityCoefficients shipped_coefficients() {
  return io::read_coefficients(data / "adaptation" / "coefficients.json").value().coefficients;
}
const AdaptationCandidate& find(const Adaptation& a, const std::string& tg, const std::string& og, int rot, bool flip) {
  for (const auto& c : a.candidates)
    if (to_string(c.match.template_groups) == tg && to_string(c.match.object_groups) == og &&
        degrees_of(c.match.rotation) == rot && c.match.flipped == flip)
      return c;
  FAIL("no candidate " << tg << " -> " << og << " " << rot << (flip ? " flipped" : ""));
  return a.candidates.front();
}
/// The shipped template whose file name starts with its id ("3-palm-top.sequence.json").
GraspSequence template_with_id(int id) {
  for (const auto& e : fs::directory_iterator(data / "templates"))
    if (e.path().filename().string().starts_with(std::to_string(id) + "-") &&
        e.path().string().ends_with(".sequence.json"))
      return io::read_sequence(e.path()).value();
  FAIL("no template " << id);
  return {};
}
/// Distance from an object-frame point to the object's surface.
double surface_distance(const PlacedObject& o, const Vec3<double>& p_O) {
  return std::abs(
      nearest_point(o.model, RigidTransform<double>::identity(), Vec3<double>(o.X_MO * p_O)).signed_distance);
}
/// The mirror image of an object in the world plane x = 0: position x and yaw negated, roll
/// negated (primitives are symmetric, so the model mirrored is the model turned).
ObjectModel mirror_image(ObjectModel m) {
  m.placement.position_xy.x() = -m.placement.position_xy.x();
  const Mat3<double> D = flip_mirror<double>();
  const Mat3<double> R = rotation_from_rpy(m.placement.rpy);
  // D R D is a proper rotation; the mirrored body is D R (model) = (D R D) (D model) and D model is
  // the model itself up to its own symmetry (every primitive is symmetric in its model x = 0 plane)
  m.placement.rpy = rpy_from_rotation(Mat3<double>(D * R * D));
  return m;
}

}  // namespace

TEST_CASE("adapt: a template matched with its own object, primitive for primitive, maps every contact onto itself") {
  // Each primitive its own group ("[0]", "[0][1]"): a contact maps onto the point of its primitive's
  // surface nearest to it (recorded contacts lie off the surface by their penetration or gap).
  // Whole multi-primitive groups do not map onto themselves: a point goes through the group's
  // bounding box (6.3, Figure 6.9), so they are not the identity.
  // Itself: the template as adaptation maps it, its object at rest at the first touch
  // (at_rest_at_first_touch; palm-side's bottle and under-arm's sign had moved by then).
  for (const std::string name : {"3-palm-top", "4-palm-side", "7-under-arm"}) {
    CAPTURE(name);
    const GraspSequence t = at_rest_at_first_touch(templ(name));
    const PlacedObject o = place_on_table(t.object);
    const Adaptation a = adapt_candidates(robot(), t, o, shipped_coefficients());
    const std::string each = o.model.primitives.size() == 1 ? "[0]" : "[0][1]";
    const AdaptationCandidate& self = find(a, each, each, 0, false);
    for (Penalty p :
         {Penalty::unscaled_template, Penalty::unscaled_object, Penalty::scaled_template, Penalty::scaled_object,
          Penalty::part_scaled_template, Penalty::part_scaled_object, Penalty::left_out_contacts})
      CHECK(self.penalties[p] < 1e-9);
    CHECK(self.penalties[Penalty::awkwardness] < 0.02);  // the demonstration reached it
    CHECK(self.match.R_NT == Mat3<double>::Identity());
    const GraspSequence mapped = map_sequence(robot(), t, o, self.match);
    REQUIRE(mapped.keyframes.size() == t.keyframes.size());
    double off_surface = 0;  // the sum over the non-table contacts, an upper bound of penalty 7
    auto expect_on_itself = [&](const KeyframeContact& c0, const KeyframeContact& c1) {
      const double d = surface_distance(o, c0.p_O);
      // the nearest surface point of the contact's own primitive, which is the object's nearest
      // point unless the contact is within d of another primitive
      CHECK((c0.p_O - c1.p_O).norm() <= d + 1e-9);
      CHECK(surface_distance(o, c1.p_O) < 1e-9);
      CHECK(c0.part == c1.part);
      CHECK((c0.R_PO - c1.R_PO).norm() < 1e-12);
      off_surface += d;
    };
    for (std::size_t k = 0; k < t.keyframes.size(); ++k) {
      for (std::size_t i = 0; i < t.keyframes[k].contacts.size(); ++i)
        if (t.keyframes[k].contacts[i].part != BodyPart::table)
          expect_on_itself(t.keyframes[k].contacts[i], mapped.keyframes[k].contacts[i]);
      for (Side s : both_sides)
        if (const auto& h = t.keyframes[k].hands[index_of(s)].contact) {
          REQUIRE(mapped.keyframes[k].hands[index_of(s)].contact);
          expect_on_itself(*h, *mapped.keyframes[k].hands[index_of(s)].contact);
        }
      CHECK(mapped.keyframes[k].q == t.keyframes[k].q);
    }
    CHECK(self.penalties[Penalty::contact_distance] <= off_surface + 1e-9);
    MESSAGE(name << ": contacts off the surface by " << off_surface * 1e3 << " mm in all, penalty 7 "
                 << self.penalties[Penalty::contact_distance] * 1e3 << " mm");
    // the start keyframe's object pose is the new object's start pose
    CHECK((mapped.keyframes.front().X_WO.p - o.X_WO().p).norm() < 1e-12);
  }
}

TEST_CASE("at_rest_at_first_touch: the over-shoulder club rolled in the hand and the hand stayed") {
  // The club rolled 93 degrees about its axis, and 28 mm along the table, while the recorded grasp
  // closed. The first touch's pose becomes the start, and its contacts land on the club there at
  // most that move from where they were in the world, each part keeping its turn; later keyframes
  // are as recorded.
  const GraspSequence recorded = templ("6-over-shoulder");
  const GraspSequence t = at_rest_at_first_touch(recorded);
  const std::size_t first = first_touch(recorded).value();
  REQUIRE(first == 1);
  const Keyframe &a = recorded.keyframes[first], &b = t.keyframes[first];
  CHECK(moved_from(a.X_WO, recorded.keyframes.front().X_WO));
  CHECK(b.X_WO.p == recorded.keyframes.front().X_WO.p);
  CHECK(b.X_WO.R == recorded.keyframes.front().X_WO.R);
  const double move = (a.X_WO.p - recorded.keyframes.front().X_WO.p).norm();
  CHECK(move == doctest::Approx(0.030).epsilon(0.1));
  const PlacedObject club = place_on_table(t.object);
  int checked = 0;
  auto same_in_world = [&](const KeyframeContact& c0, const KeyframeContact& c1) {
    CHECK((a.X_WO * c0.p_O - b.X_WO * c1.p_O).norm() <= move + surface_distance(club, c0.p_O) + 1e-9);
    CHECK(surface_distance(club, c1.p_O) < 1e-9);
    CHECK((a.X_WO.R * c0.R_PO.transpose() - b.X_WO.R * c1.R_PO.transpose()).norm() < 1e-9);  // the part's turn
    CHECK(c0.desired() == c1.desired());
    ++checked;
  };
  for (std::size_t i = 0; i < a.contacts.size(); ++i) same_in_world(a.contacts[i], b.contacts[i]);
  REQUIRE(a.hands[index_of(Side::right)].contact);
  same_in_world(*a.hands[index_of(Side::right)].contact, *b.hands[index_of(Side::right)].contact);
  CHECK(checked == 2);  // the table and the hand's knuckle
  // the knuckle's target is above the table top, where the recorded hand was (kept in the club's
  // rolled frame at rest, it would be 9 cm from it)
  const KeyframeContact& h = *b.hands[index_of(Side::right)].contact;
  CHECK((b.X_WO * Vec3<double>(h.p_O + h.desired() * h.n_O)).z() > 0.02);
  // other keyframes, and a template that did not move, are left as they were
  for (std::size_t k : {std::size_t{0}, std::size_t{2}, std::size_t{3}}) {
    CHECK(t.keyframes[k].X_WO.p == recorded.keyframes[k].X_WO.p);
    CHECK(t.keyframes[k].contacts.front().p_O == recorded.keyframes[k].contacts.front().p_O);
  }
  const GraspSequence palm_top = templ("3-palm-top");
  const GraspSequence same_seq = at_rest_at_first_touch(palm_top);
  for (std::size_t k = 0; k < palm_top.keyframes.size(); ++k)
    for (std::size_t i = 0; i < palm_top.keyframes[k].contacts.size(); ++i)
      CHECK(same_seq.keyframes[k].contacts[i].p_O == palm_top.keyframes[k].contacts[i].p_O);
}

TEST_CASE("at_rest_at_first_touch: the under-arm sign tilted and lifted by its handle keeps its grip") {
  // 49 degrees about an axis across the handle and 77 mm up: the hand carried it, so every contact
  // keeps its place on the sign; only the first touch's pose becomes the start. (Projected onto the
  // sign at rest from where they were in the world, the hand's contact slid 6 cm down the handle to
  // its end in the board, with the knuckle 7 cm above: one finger pressed on the sign.)
  const GraspSequence recorded = templ("7-under-arm");
  const GraspSequence t = at_rest_at_first_touch(recorded);
  const std::size_t first = first_touch(recorded).value();
  CHECK(moved_from(recorded.keyframes[first].X_WO, recorded.keyframes.front().X_WO));
  CHECK(t.keyframes[first].X_WO.p == recorded.keyframes.front().X_WO.p);
  for (std::size_t k = first; k < t.keyframes.size(); ++k)
    for (Side s : both_sides)
      if (const auto& h = recorded.keyframes[k].hands[index_of(s)].contact)
        CHECK(t.keyframes[k].hands[index_of(s)].contact->p_O == h->p_O);
  for (std::size_t k = first + 1; k < t.keyframes.size(); ++k)
    CHECK(t.keyframes[k].X_WO.p == recorded.keyframes[k].X_WO.p);
}

TEST_CASE("adapt: the over-shoulder lumber lying on the robot's right is taken by the right hand") {
  // With the club's roll left in the template, the lumber (a box) inherited it: the mapped hand sat
  // beside a side face with its fingers pointing into the table, the arm fit scored that, and the
  // flipped template (the left hand, reaching across the body) ranked first.
  const PlacedObject lumber = place_on_table(io::read_object(data / "objects" / "examples" / "6-lumber.json").value());
  REQUIRE(lumber.X_WO().p.x() > 0.1);  // on the right
  const Adaptation a = adapt_candidates(robot(), templ("6-over-shoulder"), lumber, shipped_coefficients());
  REQUIRE(a.best());
  CHECK_FALSE(a.best()->match.flipped);
  const GraspSequence m = map_sequence(robot(), templ("6-over-shoulder"), lumber, a.best()->match);
  CHECK(m.keyframes[1].hands[index_of(Side::right)].contact.has_value());
  CHECK_FALSE(m.keyframes[1].hands[index_of(Side::left)].contact.has_value());
  // the first touch's guessed pose is the lumber at rest
  CHECK((m.keyframes[1].X_WO.p - lumber.X_WO().p).norm() < 1e-12);
}

TEST_CASE("adapt: the flipped template matches the mirror image of its object, contacts mirrored onto it") {
  const GraspSequence t = templ("7-under-arm");  // the sign, handle to the right, grasped by the right hand
  const PlacedObject mirrored_sign = place_on_table(mirror_image(t.object));
  CHECK(mirrored_sign.X_WO().p.x() == doctest::Approx(-place_on_table(t.object).X_WO().p.x()));
  const Adaptation a = adapt_candidates(robot(), t, mirrored_sign, shipped_coefficients());
  const AdaptationCandidate& flipped = find(a, "[0][1]", "[0][1]", 0, true);
  const Adaptation own = adapt_candidates(robot(), t, place_on_table(t.object), shipped_coefficients());
  const AdaptationCandidate& self = find(own, "[0][1]", "[0][1]", 0, false);
  // as far as the contacts are off the surface, no farther (the self-match's own figure)
  CHECK(flipped.penalties[Penalty::contact_distance] == doctest::Approx(self.penalties[Penalty::contact_distance]));
  CHECK(flipped.penalties[Penalty::scaled_template] == 0);
  CHECK(flipped.penalties[Penalty::unscaled_object] == 0);
  // the unflipped template does not line up with the mirror image: its handle would meet the board
  const AdaptationCandidate& plain = find(a, "[0][1]", "[0][1]", 0, false);
  CHECK(plain.penalties[Penalty::contact_distance] > 0.05);
  CHECK(a.best()->match.flipped);
  const GraspSequence m = map_sequence(robot(), t, mirrored_sign, flipped.match);
  const Keyframe& grasp = m.keyframes[1];
  CHECK(grasp.hands[index_of(Side::left)].contact.has_value());  // the right hand's grasp, now the left's
  CHECK(!grasp.hands[index_of(Side::right)].contact.has_value());
  CHECK(grasp.hands[index_of(Side::left)].contact->part == BodyPart::left_hand);
  // the mirrored configuration swaps the arms
  CHECK(robot().arm_angles(Side::left, grasp.q) == robot().arm_angles(Side::right, t.keyframes[1].q));
  // the end: the sign under the right arm
  CHECK(m.keyframes.back().touches(BodyPart::right_upper_arm));
  CHECK(!m.keyframes.back().touches(BodyPart::left_upper_arm));
}

TEST_CASE("adapt: every mapped contact lies on the new object, for every candidate of a multi-primitive pair") {
  const GraspSequence t = templ("7-under-arm");
  const PlacedObject paddle = place_on_table(io::read_object(data / "objects" / "paddle.json").value());
  const Adaptation a = adapt_candidates(robot(), t, paddle, shipped_coefficients());
  REQUIRE(a.candidates.size() == 124);  // contiguous runs: (3 x 6 x 3 + 4 x 2 rotations) x 2 flips, lying across
  std::size_t checked = 0;
  for (const AdaptationCandidate& c : a.candidates) {
    const GraspSequence m = map_sequence(robot(), t, paddle, c.match);
    for (const Keyframe& k : m.keyframes) {
      for (const KeyframeContact& x : k.contacts) {
        CHECK(surface_distance(paddle, x.p_O) < 1e-9);
        ++checked;
      }
      for (const HandState& h : k.hands)
        if (h.contact) {
          CHECK(surface_distance(paddle, h.contact->p_O) < 1e-9);
          ++checked;
        }
    }
  }
  CHECK(checked > 1000);
}

TEST_CASE("adapt: contacts on left-out primitives are counted and mapped through the nearest group") {
  const GraspSequence t = templ("7-under-arm");
  const PlacedObject sign = place_on_table(t.object);
  const Adaptation a = adapt_candidates(robot(), t, sign, shipped_coefficients());
  // the board alone: the hand's contacts on the handle are left out
  const AdaptationCandidate& board = find(a, "[1]", "[1]", 0, false);
  int hand_contacts = 0;
  for (const Keyframe& k : t.keyframes)
    for (const HandState& h : k.hands) hand_contacts += h.contact.has_value();
  CHECK(hand_contacts > 0);
  CHECK(board.penalties[Penalty::left_out_contacts] >= hand_contacts);
  // the handle alone: the torso and arm contacts on the board are left out
  const AdaptationCandidate& handle = find(a, "[0]", "[0]", 0, false);
  CHECK(handle.penalties[Penalty::left_out_contacts] > 0);
  const AdaptationCandidate& whole = find(a, "[0][1]", "[0][1]", 0, false);
  CHECK(whole.penalties[Penalty::left_out_contacts] == 0);
  CHECK(a.best()->penalties[Penalty::left_out_contacts] == 0);
}

TEST_CASE("adapt: the shipped labels and coefficients put an acceptable candidate first for all 35 objects (6.8.1)") {
  const io::LabelsFile labels = io::read_labels(data / "adaptation" / "labels.json").value();
  const io::CoefficientsFile coefficients = io::read_coefficients(data / "adaptation" / "coefficients.json").value();
  CHECK(coefficients.group_sets == labels.group_sets);
  REQUIRE(labels.objects.size() == 35);  // 21 example and 14 training objects
  std::vector<LabelledObject> objects;
  int acceptable = 0, optimal = 0;
  for (const io::ObjectLabels& ol : labels.objects) {
    CAPTURE(ol.object);
    const std::string name = fs::path(ol.object).stem().string();
    CHECK(name.substr(0, 1) == std::to_string(ol.template_id));  // each under its own template
    const GraspSequence t = template_with_id(ol.template_id);
    AdaptOptions opt;
    opt.match.rules = labels.group_sets;
    const Adaptation a = adapt_candidates(robot(), t, place_on_table(io::read_object(ol.object_path).value()),
                                          coefficients.coefficients, opt);
    REQUIRE(!a.candidates.empty());
    const CandidateLabel best = ol.label(a.candidates.front().match);
    CHECK(best != CandidateLabel::unacceptable);
    acceptable += best != CandidateLabel::unacceptable;
    optimal += best == CandidateLabel::optimal;
  }
  CHECK(acceptable == 35);
  REQUIRE(coefficients.learned);
  CHECK(coefficients.learned->best_acceptable == acceptable);
  CHECK(coefficients.learned->best_optimal == optimal);
  MESSAGE("best candidate acceptable or optimal for " << acceptable << " of 35, optimal for " << optimal);
}

TEST_CASE("adapt: the mapped object poses keep every contact above the table for the 35 objects") {
  // A keyframe's guessed pose moves the new object by the template object's displacement: its
  // turn is taken in the object's own frame and carried over by the match's R_NT. Applied in the
  // world frame instead, the over-shoulder club's 93 degree roll about its own axis pitched the
  // baseball bat, lying at another angle, until its grasped end was 22 cm under the table top.
  const io::LabelsFile labels = io::read_labels(data / "adaptation" / "labels.json").value();
  const io::CoefficientsFile coefficients = io::read_coefficients(data / "adaptation" / "coefficients.json").value();
  double lowest = 1;
  std::string where;
  for (const io::ObjectLabels& ol : labels.objects) {
    CAPTURE(ol.object);
    const GraspSequence t = template_with_id(ol.template_id);
    AdaptOptions opt;
    opt.match.rules = labels.group_sets;
    const PlacedObject o = place_on_table(io::read_object(ol.object_path).value());
    const Adaptation a = adapt_candidates(robot(), t, o, coefficients.coefficients, opt);
    REQUIRE(!a.candidates.empty());
    const GraspSequence m = map_sequence(robot(), t, o, a.candidates.front().match);
    for (std::size_t k = 1; k < m.keyframes.size(); ++k) {
      auto check = [&](const KeyframeContact& c) {
        if (c.part == BodyPart::table) return;
        const double z = (m.keyframes[k].X_WO * c.p_O).z();
        CHECK(z > -0.01);
        if (z < lowest) lowest = z, where = ol.object + " keyframe " + std::to_string(k);
      };
      for (const KeyframeContact& c : m.keyframes[k].contacts) check(c);
      for (const HandState& h : m.keyframes[k].hands)
        if (h.contact) check(*h.contact);
    }
  }
  MESSAGE("the lowest mapped contact is " << lowest * 1e3 << " mm above the table top (" << where << ")");
}

TEST_CASE("adapt: mirrored_configuration swaps the arms and hands and is its own inverse") {
  Eigen::VectorXd q = robot().neutral_configuration();
  for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = 0.01 * double(i);
  const Eigen::VectorXd m = mirrored_configuration(robot(), q);
  CHECK(robot().arm_angles(Side::left, m) == robot().arm_angles(Side::right, q));
  CHECK(robot().hand_angles(Side::right, m) == robot().hand_angles(Side::left, q));
  CHECK(mirrored_configuration(robot(), m) == q);
}

}  // namespace adaptation_adapt_test
