// Shared benchmark fixtures: seeded random shapes and poses, so that every run (and every
// benchmark file) measures the same inputs. Sizes and spreads are those of the robot's links and
// the thesis's objects: a few centimetres to a few decimetres.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <vector>

#include "wbgrasp/geometry/shapes.hpp"
#include "wbgrasp/io/robot_json.hpp"

namespace wbgrasp::bench {

/// The shipped humanoid (examples/data/robot/humanoid.json), loaded once.
inline const RobotModel& humanoid() {
  static const RobotModel m =
      io::read_robot(std::filesystem::path(__FILE__).parent_path() / "../examples/data/robot/humanoid.json").value();
  return m;
}

/// Seeded random draws (std::mt19937_64, so the same seed gives the same inputs everywhere).
class Random {
 public:
  explicit Random(std::uint64_t seed) : gen_(seed) {}

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(gen_); }
  /// Log-uniform in [lo, hi]: thin and fat shapes alike.
  double size(double lo = 0.02, double hi = 0.3) { return std::exp(uniform(std::log(lo), std::log(hi))); }
  Vec3<double> unit() {
    Vec3<double> v;
    do v = Vec3<double>(normal_(gen_), normal_(gen_), normal_(gen_));
    while (v.norm() < 1e-6);
    return v.normalized();
  }
  Mat3<double> rotation() {
    return Eigen::Quaterniond(normal_(gen_), normal_(gen_), normal_(gen_), normal_(gen_))
        .normalized()
        .toRotationMatrix();
  }
  /// A random rotation and a position within `spread` of the origin along each axis.
  RigidTransform<double> pose(double spread) {
    return {rotation(), Vec3<double>(uniform(-spread, spread), uniform(-spread, spread), uniform(-spread, spread))};
  }

  template <class Shape>
  Shape shape();

 private:
  std::mt19937_64 gen_;
  std::normal_distribution<double> normal_;
};

template <>
inline Sphere Random::shape<Sphere>() {
  return {size()};
}
template <>
inline Capsule Random::shape<Capsule>() {
  return {size(), size()};
}
template <>
inline Box Random::shape<Box>() {
  return {Vec3<double>(size(), size(), size())};
}
template <>
inline Cylinder Random::shape<Cylinder>() {
  return {size(), size()};
}

/// A pair of shapes and their poses in the world.
template <class A, class B>
struct PosedPair {
  A a;
  RigidTransform<double> X_WA;
  B b;
  RigidTransform<double> X_WB;
};

/// `count` random pairs of shapes A and B, B's centre placed at a random direction and distance
/// (up to 1.1 times the sum of the bounding radii) from A's. `keep(pair)` accepts a pair (e.g. only
/// separated ones); draws are repeated until `count` are kept. Deterministic for a seed.
template <class A, class B, class Keep>
std::vector<PosedPair<A, B>> random_pairs(std::uint64_t seed, int count, Keep&& keep) {
  Random r(seed);
  std::vector<PosedPair<A, B>> out;
  while (static_cast<int>(out.size()) < count) {
    PosedPair<A, B> p{r.shape<A>(), r.pose(0.5), r.shape<B>(), RigidTransform<double>{}};
    const double reach = local_half_extents(p.a).norm() + local_half_extents(p.b).norm();
    p.X_WB = {r.rotation(), p.X_WA.p + r.uniform(0.0, 1.1) * reach * r.unit()};
    if (keep(p)) out.push_back(p);
  }
  return out;
}

}  // namespace wbgrasp::bench
