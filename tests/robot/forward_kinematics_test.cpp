#include "wbgrasp/robot/forward_kinematics.hpp"

#include <doctest/doctest.h>

#include <numbers>
#include <random>

#include "humanoid_fixture.hpp"

namespace robot_forward_kinematics_test {  // each test file's own: unity batches

using namespace wbgrasp;
using wbgrasp::test::humanoid_as;
using wbgrasp::test::random_configuration;

namespace {

template <Scalar S>
S tol() {
  return std::is_same_v<S, float> ? S(2e-5) : S(1e-12);
}

/// Brute-force oracle: a link's pose as the product of every joint transform from the world out,
/// written as 4x4 homogeneous matrices.
template <Scalar S>
Eigen::Matrix<S, 4, 4> chain_pose(const RobotModelTpl<S>& m, const VectorX<S>& q, int link) {
  Eigen::Matrix<S, 4, 4> X = Eigen::Matrix<S, 4, 4>::Identity();
  std::vector<int> chain;
  for (int l = link; l >= 0; l = m.parent(l)) chain.insert(chain.begin(), l);
  for (int l : chain) {
    Eigen::Matrix<S, 4, 4> T = Eigen::Matrix<S, 4, 4>::Identity(), Q = Eigen::Matrix<S, 4, 4>::Identity();
    T.template topLeftCorner<3, 3>() = m.joint(l).X_PJ.R;
    T.template topRightCorner<3, 1>() = m.joint(l).X_PJ.p;
    if (m.q_index(l) >= 0)
      Q.template topLeftCorner<3, 3>() = Eigen::AngleAxis<S>(q[m.q_index(l)], m.joint(l).axis).toRotationMatrix();
    X = X * T * Q;
  }
  return X;
}

}  // namespace

TEST_CASE_TEMPLATE("forward_kinematics: every link equals the product of its chain", S, double, float) {
  const RobotModelTpl<S>& m = humanoid_as<S>();
  RobotDataTpl<S> d(m);
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const VectorX<S> q = random_configuration(m, rng);
    forward_kinematics(m, d, q);
    for (int l = 0; l < m.link_count(); ++l) {
      const auto X = chain_pose(m, q, l);
      CHECK((link_pose(d, l).R - X.template topLeftCorner<3, 3>()).cwiseAbs().maxCoeff() <= tol<S>());
      CHECK((link_pose(d, l).p - X.template topRightCorner<3, 1>()).cwiseAbs().maxCoeff() <= tol<S>());
    }
  }
}

TEST_CASE_TEMPLATE("forward_kinematics: the zero pose hangs the arms straight down from the shoulders", S, double,
                   float) {
  const RobotModelTpl<S>& m = humanoid_as<S>();
  RobotDataTpl<S> d(m);
  forward_kinematics(m, d, VectorX<S>(VectorX<S>::Zero(m.configuration_size())));
  for (Side s : both_sides) {
    const Vec3<S> shoulder = link_pose(d, *m.part_link(shoulder_part(s))).p;
    const S x = s == Side::left ? S(-0.175) : S(0.175);
    CHECK((shoulder - Vec3<S>(x, S(-0.20), S(0.34))).norm() <= tol<S>());
    // elbow 0.30 below the shoulder, just above the table top (3.2: the table at elbow height)
    CHECK((elbow_point(m, d, s) - (shoulder - Vec3<S>(0, 0, S(0.30)))).norm() <= tol<S>());
    CHECK(elbow_point(m, d, s).z() == doctest::Approx(0.04));
    // palm point 0.23 + 0.05 below the elbow, knuckle further down
    CHECK((palm_point(m, d, s) - (shoulder - Vec3<S>(0, 0, S(0.58)))).norm() <= tol<S>());
    CHECK(knuckle_point(m, d, s).z() == doctest::Approx(0.34 - 0.53 - 0.095));
    // the palm faces the body's midline: the palm-side normal of the right hand is -x
    const Vec3<S> thumb_base = link_pose(d, m.hand(s).joints[0]).p;
    CHECK(thumb_base.y() > palm_point(m, d, s).y());  // the thumb is forward
  }
}

TEST_CASE_TEMPLATE("forward_kinematics: elbow at 90 degrees lays the forearm forward on the table", S, double, float) {
  const RobotModelTpl<S>& m = humanoid_as<S>();
  RobotDataTpl<S> d(m);
  VectorX<S> q = VectorX<S>::Zero(m.configuration_size());
  for (Side s : both_sides) q[m.arm_q_indices(s)[3]] = std::numbers::pi_v<S> / 2;
  forward_kinematics(m, d, q);
  for (Side s : both_sides) {
    const Vec3<S> e = elbow_point(m, d, s);
    const Vec3<S> wrist = link_pose(d, m.arm(s).joints[4]).p;
    CHECK((wrist - (e + Vec3<S>(0, S(0.23), 0))).norm() <= tol<S>());
    CHECK(wrist.y() > 0);  // the wrist reaches past the table edge
    // the forearm's collision spheres clear the table top, and only just
    S lowest = 1;
    for (const auto& ps : world_collision_shapes(m, d))
      if (ps.part == lower_arm_part(s) && ps.shape.kind == CollisionShapeTpl<S>::Kind::sphere)
        lowest = std::min(lowest, ps.shape.p_a.z() - ps.shape.radius);
    CHECK(lowest > S(0));
    CHECK(lowest < S(0.01));
    // flexing the wrist curls the fingers toward the body's midline (the palm side)
    VectorX<S> q2 = q;
    q2[m.arm_q_indices(s)[5]] = S(0.5);
    RobotDataTpl<S> d2(m);
    forward_kinematics(m, d2, q2);
    const S inward = s == Side::left ? S(1) : S(-1);
    CHECK(inward * (knuckle_point(m, d2, s).x() - knuckle_point(m, d, s).x()) > S(0.02));
  }
}

TEST_CASE_TEMPLATE("forward_kinematics: the same angles give mirror-image arms", S, double, float) {
  const RobotModelTpl<S>& m = humanoid_as<S>();
  RobotDataTpl<S> d(m);
  std::mt19937_64 rng(11);
  const Vec3<S> flip(-1, 1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    VectorX<S> q = random_configuration(m, rng);
    m.set_arm(Side::left, m.arm_angles(Side::right, q), q);
    m.set_hand(Side::left, m.hand_angles(Side::right, q), q);
    forward_kinematics(m, d, q);
    CHECK((knuckle_point(m, d, Side::left) - flip.cwiseProduct(knuckle_point(m, d, Side::right))).norm() <= tol<S>());
    CHECK((elbow_point(m, d, Side::left) - flip.cwiseProduct(elbow_point(m, d, Side::right))).norm() <= tol<S>());
    const auto tip_l = link_pose(d, m.hand(Side::left).joints[16]).p;
    const auto tip_r = link_pose(d, m.hand(Side::right).joints[16]).p;
    CHECK((tip_l - flip.cwiseProduct(tip_r)).norm() <= tol<S>());
  }
}

TEST_CASE_TEMPLATE("point_jacobian: equals central finite differences", S, double, float) {
  const RobotModelTpl<S>& m = humanoid_as<S>();
  RobotDataTpl<S> d(m), dp(m), dm(m);
  std::mt19937_64 rng(3);
  const S h = std::is_same_v<S, float> ? S(1e-2) : S(1e-6);
  const S t = std::is_same_v<S, float> ? S(2e-3) : S(1e-8);
  for (int trial = 0; trial < 5; ++trial) {
    const VectorX<S> q = random_configuration(m, rng);
    forward_kinematics(m, d, q);
    for (Side s : both_sides) {
      const PointOnLinkTpl<S> tip{m.hand(s).joints[10], Vec3<S>(0, 0, S(-0.02))};  // middle fingertip
      Eigen::Matrix<S, 3, Eigen::Dynamic> J, Jw;
      point_jacobian(m, d, tip, J);
      angular_jacobian(m, d, tip.link, Jw);
      for (Eigen::Index k = 0; k < m.configuration_size(); ++k) {
        VectorX<S> qp = q, qm = q;
        qp[k] += h;
        qm[k] -= h;
        forward_kinematics(m, dp, qp);
        forward_kinematics(m, dm, qm);
        const Vec3<S> fd = (point_in_world(dp, tip) - point_in_world(dm, tip)) / (2 * h);
        CHECK((J.col(k) - fd).norm() <= t);
        // angular: dR/dq R^T = [w]x
        const Mat3<S> dR = (link_pose(dp, tip.link).R - link_pose(dm, tip.link).R) / (2 * h);
        const Mat3<S> W = dR * link_pose(d, tip.link).R.transpose();
        CHECK((Vec3<S>(W(2, 1), W(0, 2), W(1, 0)) - Jw.col(k)).norm() <= t * 10);
      }
    }
  }
}

TEST_CASE("world_collision_shapes: every shape lands where its link carries it") {
  const RobotModelTpl<double>& m = humanoid_as<double>();
  RobotDataTpl<double> d(m);
  std::mt19937_64 rng(5);
  forward_kinematics(m, d, random_configuration(m, rng));
  const auto shapes = world_collision_shapes(m, d);
  std::size_t n = 0;
  for (const auto& L : m.links()) n += L.spheres.size() + L.capsules.size();
  CHECK(shapes.size() == n);
  for (const auto& ps : shapes) {
    CHECK(ps.part == m.link(ps.link).part);
    CHECK(ps.shape.radius > 0);
  }
  // every link that can touch an object (hands, arms) has spheres for the simulator
  for (int l = 0; l < m.link_count(); ++l) {
    const auto& L = m.link(l);
    if (L.inertial.mass > 0.006 && side_of(L.part) && L.part != shoulder_part(*side_of(L.part)))
      CHECK_MESSAGE(!L.spheres.empty(), L.name);
  }
  // a capsule round trip through as_posed_capsule
  for (const auto& ps : shapes) {
    const auto [cap, X] = as_posed_capsule(ps.shape);
    CHECK((X * Vec3<double>(0, 0, -cap.half_length) - ps.shape.p_a).norm() < 1e-12);
    CHECK((X * Vec3<double>(0, 0, cap.half_length) - ps.shape.p_b).norm() < 1e-12);
  }
}

TEST_CASE("body_part_pose: parts are their frame links, table and floor are world planes") {
  const RobotModelTpl<double>& m = humanoid_as<double>();
  RobotDataTpl<double> d(m);
  forward_kinematics(m, d, m.neutral_configuration());
  CHECK((body_part_pose(m, d, BodyPart::torso).p - Vec3<double>(0, -0.2, 0.34)).norm() < 1e-15);
  CHECK(body_part_pose(m, d, BodyPart::table).p.norm() == 0);
  CHECK(body_part_pose(m, d, BodyPart::floor).p.z() == doctest::Approx(-0.65));
  CHECK(body_part_pose(m, d, BodyPart::right_hand).p == link_pose(d, m.hand(Side::right).palm).p);
  // the torso sits 0.15-0.25 m behind the table edge and the head above the shoulders
  CHECK(body_part_pose(m, d, BodyPart::head).p.z() > 0.34);
  // the feet rest just above the floor
  double lowest = 1;
  for (const auto& ps : world_collision_shapes(m, d))
    if (ps.part == BodyPart::feet)
      lowest = std::min(lowest, std::min(ps.shape.p_a.z(), ps.shape.p_b.z()) - ps.shape.radius);
  CHECK(lowest == doctest::Approx(-0.645).epsilon(0.01));
}

TEST_CASE("forward_kinematics: a configuration of the wrong size is a programming error") {
  const RobotModelTpl<double>& m = humanoid_as<double>();
  RobotDataTpl<double> d(m);
  CHECK_THROWS_AS(forward_kinematics(m, d, VectorX<double>(VectorX<double>::Zero(3))), std::invalid_argument);
}

}  // namespace robot_forward_kinematics_test
