#include "wbgrasp/robot/robot_model.hpp"

#include <doctest/doctest.h>

#include <numbers>
#include <set>
#include <stdexcept>
#include <string>

#include "humanoid_fixture.hpp"
#include "wbgrasp/robot/body_part.hpp"

namespace robot_robot_model_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid;

TEST_CASE("RobotModel: the humanoid has the joints of thesis 3.2") {
  const RobotModel& m = humanoid();
  CHECK(m.link_count() == 55);
  CHECK(m.configuration_size() == 2 * (7 + 17));
  for (Side s : both_sides) {
    std::set<Eigen::Index> seen;
    for (Eigen::Index k : m.arm_q_indices(s)) seen.insert(k);
    for (Eigen::Index k : m.hand_q_indices(s)) seen.insert(k);
    CHECK(seen.size() == 24);
    CHECK(m.link(m.hand(s).palm).part == hand_part(s));
    CHECK(m.link(m.arm(s).elbow.link).part == lower_arm_part(s));
  }
  // every fixed body part is fixed: no revolute joint moves the torso, head, buttocks, legs, feet, shoulders
  for (BodyPart p : {BodyPart::torso, BodyPart::head, BodyPart::buttocks, BodyPart::legs, BodyPart::feet,
                     BodyPart::left_shoulder, BodyPart::right_shoulder})
    for (int l = *m.part_link(p); l >= 0; l = m.parent(l)) CHECK(m.q_index(l) < 0);
  // q layout: q_index and joint_of_q are inverse
  for (Eigen::Index k = 0; k < m.configuration_size(); ++k) CHECK(m.q_index(m.joint_of_q(k)) == k);
}

TEST_CASE("RobotModel: humanoid sizes, masses and strength follow 3.2.1") {
  const RobotModel& m = humanoid();
  const int r_elbow = *m.find_joint("r_elbow");
  const int r_wrist = *m.find_joint("r_wrist_pronation");
  const int r_shoulder = *m.find_link("r_shoulder");
  const int l_shoulder = *m.find_link("l_shoulder");
  CHECK(m.joint(r_elbow).X_PJ.p.norm() == doctest::Approx(0.30));  // upper arm 0.186 H
  CHECK(m.joint(r_wrist).X_PJ.p.norm() == doctest::Approx(0.23));  // forearm 0.146 H
  const double shoulders = (m.joint(r_shoulder).X_PJ.p - m.joint(l_shoulder).X_PJ.p).norm();
  CHECK(shoulders + 2 * 0.04 == doctest::Approx(0.43).epsilon(0.05));  // about 0.41 m across the deltoids
  // arm masses: about 3.5 kg per arm, 0.4 kg per hand
  for (Side s : both_sides) {
    double arm = 0, hand = 0;
    for (int l = 0; l < m.link_count(); ++l) {
      const BodyPart p = m.link(l).part;
      if (p == hand_part(s)) hand += m.link(l).inertial.mass;
      if (p == hand_part(s) || p == lower_arm_part(s) || p == upper_arm_part(s)) arm += m.link(l).inertial.mass;
    }
    CHECK(arm == doctest::Approx(3.5).epsilon(0.05));
    CHECK(hand == doctest::Approx(0.4).epsilon(0.1));
  }
  // strength: the shoulder holds its own arm horizontally plus 11.3 N m (2.27 kg at 0.51 m)
  const double g = 9.81;
  double own = 0;
  {
    // horizontal moment arm of each arm link's centre of mass at full extension = its distance along the arm
    for (int l = 0; l < m.link_count(); ++l) {
      const BodyPart p = m.link(l).part;
      if (p != BodyPart::right_hand && p != BodyPart::right_lower_arm && p != BodyPart::right_upper_arm) continue;
      double along = -m.link(l).inertial.p_LCm.z();
      for (int a = l; a != r_shoulder; a = m.parent(a)) along += -m.joint(a).X_PJ.p.z();
      own += m.link(l).inertial.mass * g * along;
    }
  }
  const double effort = m.joint(*m.find_joint("r_shoulder_flexion")).effort;
  CHECK(effort - own == doctest::Approx(2.27 * g * 0.508).epsilon(0.05));
  CHECK(m.joint(r_elbow).effort == doctest::Approx(0.6 * effort));
  CHECK(m.joint(r_wrist).effort == doctest::Approx(0.2 * effort));
}

TEST_CASE("RobotModel: the left side mirrors the right") {
  const RobotModel& m = humanoid();
  const Mat3<double> M = Vec3<double>(-1, 1, 1).asDiagonal();
  for (int l = 0; l < m.link_count(); ++l) {
    const std::string& n = m.link(l).name;
    if (n.rfind("r_", 0) != 0) continue;
    const int k = *m.find_link("l_" + n.substr(2));
    CHECK(m.link(k).part == mirrored(m.link(l).part));
    CHECK(m.parent(k) == *m.find_link(m.link(m.parent(l)).name.rfind("r_", 0) == 0
                                          ? "l_" + m.link(m.parent(l)).name.substr(2)
                                          : m.link(m.parent(l)).name));
    CHECK((m.joint(k).X_PJ.p - M * m.joint(l).X_PJ.p).norm() < 1e-15);
    CHECK((m.joint(k).X_PJ.R - M * m.joint(l).X_PJ.R * M).norm() < 1e-12);
    if (m.joint(l).type == JointType::revolute) CHECK((m.joint(k).axis + M * m.joint(l).axis).norm() < 1e-15);
    REQUIRE(m.link(k).spheres.size() == m.link(l).spheres.size());
    for (std::size_t s = 0; s < m.link(l).spheres.size(); ++s)
      CHECK((m.link(k).spheres[s].p_LC - M * m.link(l).spheres[s].p_LC).norm() < 1e-15);
  }
}

TEST_CASE("RobotModel: preshapes lie within the hand's limits and close the fingers") {
  const RobotModel& m = humanoid();
  for (Side s : both_sides)
    for (Preshape p : all_preshapes) {
      const auto& P = m.preshape(s, p);
      VectorX<double> q = m.neutral_configuration();
      m.set_hand(s, P.open, q);
      CHECK(m.within_limits(q, 1e-12));
      m.set_hand(s, P.closed, q);
      CHECK(m.within_limits(q, 1e-12));
      for (Finger f : {Finger::index, Finger::middle, Finger::ring, Finger::little}) {
        const FingerJoints j = hand_joint_layout(f);
        for (std::size_t k = j.first; k < j.first + j.count; ++k)
          CHECK(P.closed[static_cast<Eigen::Index>(k)] > P.open[static_cast<Eigen::Index>(k)]);
      }
      CHECK((m.preshape_angles(s, p, 0.5) - (P.open + P.closed) / 2).norm() < 1e-15);
    }
  // the L preshape spreads the thumb 90 degrees from the fingers
  const auto& L = m.preshape(Side::right, Preshape::l_shape).open;
  CHECK(L[0] == doctest::Approx(50 * std::numbers::pi / 180));
}

TEST_CASE("body_part: roles, sides, names and mirrors") {
  CHECK(role_of(BodyPart::left_hand) == BodyPartRole::recorded);
  CHECK(role_of(BodyPart::torso) == BodyPartRole::recorded);
  CHECK(role_of(BodyPart::right_shoulder) == BodyPartRole::recorded);
  CHECK(role_of(BodyPart::head) == BodyPartRole::obstacle);
  CHECK(role_of(BodyPart::feet) == BodyPartRole::obstacle);
  CHECK(role_of(BodyPart::table) == BodyPartRole::environment);
  CHECK(mirrored(BodyPart::left_upper_arm) == BodyPart::right_upper_arm);
  CHECK(mirrored(BodyPart::torso) == BodyPart::torso);
  CHECK(side_of(BodyPart::right_lower_arm) == Side::right);
  CHECK(!side_of(BodyPart::head));
  for (BodyPart p : all_body_parts) CHECK(body_part_from_name(name_of(p)) == p);
  for (Preshape p : all_preshapes) CHECK(preshape_from_name(name_of(p)) == p);
  CHECK(!body_part_from_name("elbow"));
  CHECK(hand_joint_layout(Finger::thumb).count == 5);
  CHECK(hand_joint_layout(Finger::little).first == 14);
}

TEST_CASE("RobotModel: a broken description is refused with the place it breaks") {
  RobotDescription d = humanoid().description();
  d.joints[7].parent = 9;
  CHECK_THROWS_WITH_AS(RobotModel{d}, doctest::Contains("joints[7].parent: must be a link index from 0 to 6, got 9"),
                       std::invalid_argument);
  d = humanoid().description();
  d.links[3].inertial.mass = 0;
  CHECK(check_robot_description(d) == "links[3].inertial.mass: must be a finite number > 0, got 0");
  d = humanoid().description();
  d.arms[1].joints[2] = d.arms[0].joints[2];
  CHECK(check_robot_description(d).rfind("arms.right.joints[2]", 0) == 0);
  d = humanoid().description();
  d.hands[0].preshapes[1].closed[6] = 3.0;
  CHECK(check_robot_description(d).find("hands.left.preshapes.l.closed[6]: must be within the limits") == 0);
}

}  // namespace robot_robot_model_test
