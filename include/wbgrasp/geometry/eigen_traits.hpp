// wbgrasp: the default geometry adaptation, Eigen types of any floating-point scalar.
#pragma once

#include <Eigen/Geometry>

#include "wbgrasp/concepts/geometry.hpp"

namespace wbgrasp {

template <Scalar S>
struct point_traits<Eigen::Matrix<S, 3, 1>> {
  using scalar_type = S;
  static S get(const Eigen::Matrix<S, 3, 1>& p, int i) { return p[i]; }
  static Eigen::Matrix<S, 3, 1> make(S x, S y, S z) { return {x, y, z}; }
};

template <Scalar S>
struct rotation_traits<Eigen::Matrix<S, 3, 3>> {
  using scalar_type = S;
  static Mat3<S> to_matrix(const Mat3<S>& r) { return r; }
  static Mat3<S> from_matrix(const Mat3<S>& m) { return m; }
};

template <Scalar S>
struct rotation_traits<Eigen::Quaternion<S>> {
  using scalar_type = S;
  static Mat3<S> to_matrix(const Eigen::Quaternion<S>& q) { return q.normalized().toRotationMatrix(); }
  static Eigen::Quaternion<S> from_matrix(const Mat3<S>& m) { return Eigen::Quaternion<S>(m); }
};

template <Scalar S>
struct transform_traits<Eigen::Transform<S, 3, Eigen::Isometry>> {
  using X = Eigen::Transform<S, 3, Eigen::Isometry>;
  using scalar_type = S;
  using point_type = Vec3<S>;
  using rotation_type = Mat3<S>;
  static Mat3<S> rotation(const X& x) { return x.linear(); }
  static Vec3<S> translation(const X& x) { return x.translation(); }
  static X make(const Mat3<S>& r, const Vec3<S>& p) {
    X x = X::Identity();
    x.linear() = r;
    x.translation() = p;
    return x;
  }
};

template <Scalar S>
struct transform_traits<RigidTransform<S>> {
  using scalar_type = S;
  using point_type = Vec3<S>;
  using rotation_type = Mat3<S>;
  static Mat3<S> rotation(const RigidTransform<S>& x) { return x.R; }
  static Vec3<S> translation(const RigidTransform<S>& x) { return x.p; }
  static RigidTransform<S> make(const Mat3<S>& r, const Vec3<S>& p) { return {r, p}; }
};

}  // namespace wbgrasp
