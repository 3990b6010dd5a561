// targets_at (demonstration/stream.hpp): how a stream's samples become targets at any time.
#include <doctest/doctest.h>

#include <Eigen/Geometry>
#include <numbers>

#include "wbgrasp/demonstration/stream.hpp"

namespace demonstration_stream_test {  // each test file's own: unity batches

using namespace wbgrasp;

namespace {

StreamSample sample(double t) {
  StreamSample s;
  s.time = t;
  return s;
}

Mat3<double> rot_z(double a) { return Eigen::AngleAxisd(a, Vec3<double>::UnitZ()).toRotationMatrix(); }

}  // namespace

TEST_CASE("targets_at: positions are linear between the samples that give them and held outside") {
  DemonstrationStream s;
  StreamSample a = sample(1.0), b = sample(3.0), c = sample(4.0);
  a.arm[index_of(Side::right)].palm = Vec3<double>(0, 0.3, 0.2);
  b.arm[index_of(Side::right)].palm = Vec3<double>(0.2, 0.3, 0.0);
  c.arm[index_of(Side::right)].grasp = true;  // says nothing of the palm
  s.samples = {a, b, c};
  CHECK((*targets_at(s, Side::right, 0.0).palm - Vec3<double>(0, 0.3, 0.2)).norm() < 1e-15);  // before: first
  CHECK((*targets_at(s, Side::right, 2.0).palm - Vec3<double>(0.1, 0.3, 0.1)).norm() < 1e-15);
  CHECK((*targets_at(s, Side::right, 3.5).palm - Vec3<double>(0.2, 0.3, 0.0)).norm() < 1e-15);  // c skipped
  CHECK((*targets_at(s, Side::right, 9.0).palm - Vec3<double>(0.2, 0.3, 0.0)).norm() < 1e-15);  // after: held
  CHECK_FALSE(targets_at(s, Side::right, 2.0).elbow);
  CHECK_FALSE(targets_at(s, Side::left, 2.0).has_arm_target());
}

TEST_CASE("targets_at: orientations are interpolated on the sphere") {
  DemonstrationStream s;
  StreamSample a = sample(0.0), b = sample(2.0);
  a.arm[index_of(Side::left)].palm_orientation = rot_z(0);
  b.arm[index_of(Side::left)].palm_orientation = rot_z(std::numbers::pi / 2);
  s.samples = {a, b};
  const Mat3<double> R = *targets_at(s, Side::left, 1.0).palm_orientation;
  CHECK((R - rot_z(std::numbers::pi / 4)).norm() < 1e-12);
}

TEST_CASE("targets_at: hand switches hold their last value") {
  DemonstrationStream s;
  StreamSample a = sample(0.0), b = sample(1.0), c = sample(2.0);
  a.arm[index_of(Side::right)].preshape = Preshape::c_shape;
  b.arm[index_of(Side::right)].grasp = true;
  c.arm[index_of(Side::right)].force = GraspForce::low;
  s.samples = {a, b, c};
  const HandCommand before = targets_at(s, Side::right, 0.5).hand;
  CHECK(before.preshape == Preshape::c_shape);
  CHECK_FALSE(before.grasp);
  CHECK(before.force == GraspForce::high);  // the default
  const HandCommand after = targets_at(s, Side::right, 2.5).hand;
  CHECK(after == HandCommand{Preshape::c_shape, true, GraspForce::low});
  CHECK(targets_at(s, Side::left, 2.5).hand == HandCommand{Preshape::flat, false, GraspForce::high});
}

}  // namespace demonstration_stream_test
