// wbgrasp: the object coordinate frame of thesis 3.4.2.
//
// Origin at the centre of mass. With more than one primitive, z lies along the line through the
// primitive centres and points the way the object extends farthest from the centre of mass. A
// lone sphere takes the global z axis; a lone cylinder its axis; a lone box the axis whose two
// other edges are closest in length ("shaped somewhat like a cylinder"). Where several z axes are
// possible, the one closest to global +z is taken, then +x, then -y (3.4.2).
//
// The thesis leaves x and y open ("chosen mainly to ensure consistent assignment"). Our choice:
// if the object has a box, x is the box face normal perpendicular to z closest to global +x (then
// -y, then +z), so that box faces line up when frames are aligned (6.2.1); an object of spheres
// and cylinders only is symmetric about z and takes as x the projection of global +x onto the
// plane normal to z (or of -y, then +z, when that projection vanishes). y = z cross x. A lone
// sphere's frame is parallel to the world's.
//
// The frame depends on how the object stands (R_WM) and is computed once, at placement; it is
// then fixed in the body.
#pragma once

#include <array>
#include <vector>

#include "wbgrasp/geometry/placement.hpp"

namespace wbgrasp {

namespace detail {

/// Index of the candidate (world unit vectors) closest to +z, ties to +x, then to -y.
template <Scalar S>
std::size_t pick_by_global_preference(const std::vector<Vec3<S>>& c, const std::array<Vec3<S>, 3>& pref) {
  const S tol = S(1e-9) * S(100) * (std::is_same_v<S, float> ? S(1000) : S(1));
  std::vector<std::size_t> alive(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) alive[i] = i;
  for (const Vec3<S>& axis : pref) {
    S best = -std::numeric_limits<S>::infinity();
    for (std::size_t i : alive) best = std::max(best, c[i].dot(axis));
    std::vector<std::size_t> keep;
    for (std::size_t i : alive)
      if (c[i].dot(axis) >= best - tol) keep.push_back(i);
    alive = keep;
    if (alive.size() == 1) break;
  }
  return alive.front();
}

template <Scalar S>
std::array<Vec3<S>, 3> z_preference() {
  return {Vec3<S>::UnitZ(), Vec3<S>::UnitX(), -Vec3<S>::UnitY()};
}
template <Scalar S>
std::array<Vec3<S>, 3> x_preference() {
  return {Vec3<S>::UnitX(), -Vec3<S>::UnitY(), Vec3<S>::UnitZ()};
}

}  // namespace detail

/// The object frame X_MO (3.4.2) of the model standing with orientation R_WM: the pose of the
/// object frame in the model frame. Complexity O(number of primitives).
/// `mp` is the model's mass properties (mass_properties(m)), for callers that have them.
template <Scalar S>
RigidTransform<S> object_frame(const ObjectModelTpl<S>& m, const Mat3<S>& R_WM, const MassPropertiesTpl<S>& mp) {
  const AlignedBox3<S> box = bounding_box(m, RigidTransform<S>{});  // model frame
  const S scale = std::max(S(1e-9), box.sizes().maxCoeff());
  const S len_tol = S(1e-9) * scale * (std::is_same_v<S, float> ? S(1e4) : S(1));
  const Vec3<S> line_W = R_WM.col(2);

  std::vector<Vec3<S>> zc;  // candidate z axes, world frame
  if (m.primitives.size() > 1) {
    const S up = box.max().z() - mp.com.z();
    const S down = mp.com.z() - box.min().z();
    if (up > down + len_tol)
      zc = {line_W};
    else if (down > up + len_tol)
      zc = {-line_W};
    else
      zc = {line_W, -line_W};
  } else if (std::holds_alternative<SphereTpl<S>>(m.primitives[0])) {
    zc = {Vec3<S>::UnitZ()};
  } else if (std::holds_alternative<CylinderTpl<S>>(m.primitives[0])) {
    zc = {line_W, -line_W};
  } else {
    const Vec3<S> h = std::get<BoxTpl<S>>(m.primitives[0]).half_extents;
    std::array<S, 3> diff{std::abs(h.y() - h.z()), std::abs(h.x() - h.z()), std::abs(h.x() - h.y())};
    const S best = std::min({diff[0], diff[1], diff[2]});
    for (int i = 0; i < 3; ++i)
      if (diff[i] <= best + len_tol) {
        zc.push_back(R_WM.col(i));
        zc.push_back(-R_WM.col(i));
      }
  }
  const Vec3<S> z_W = zc[detail::pick_by_global_preference(zc, detail::z_preference<S>())];

  bool has_box = false;
  for (const auto& p : m.primitives) has_box = has_box || std::holds_alternative<BoxTpl<S>>(p);
  Vec3<S> x_W = Vec3<S>::UnitX();
  if (m.primitives.size() == 1 && std::holds_alternative<SphereTpl<S>>(m.primitives[0])) {
    x_W = Vec3<S>::UnitX();
  } else if (has_box) {
    std::vector<Vec3<S>> xc;
    for (int i = 0; i < 3; ++i) {
      const Vec3<S> a = R_WM.col(i);
      if (std::abs(a.dot(z_W)) < S(0.5)) {  // box axes are either along z or perpendicular to it
        xc.push_back(a);
        xc.push_back(-a);
      }
    }
    x_W = xc[detail::pick_by_global_preference(xc, detail::x_preference<S>())];
  } else {
    for (const Vec3<S>& g : detail::x_preference<S>()) {
      const Vec3<S> proj = g - g.dot(z_W) * z_W;
      if (proj.norm() > S(1e-6)) {
        x_W = proj.normalized();
        break;
      }
    }
  }
  Mat3<S> R_WO;
  R_WO.col(0) = x_W;
  R_WO.col(1) = z_W.cross(x_W);
  R_WO.col(2) = z_W;
  return {R_WM.transpose() * R_WO, mp.com};
}

template <Scalar S>
RigidTransform<S> object_frame(const ObjectModelTpl<S>& m, const Mat3<S>& R_WM) {
  return object_frame(m, R_WM, mass_properties(m));
}

}  // namespace wbgrasp
