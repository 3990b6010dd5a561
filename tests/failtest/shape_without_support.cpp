// Compile-fail pair: a shape type without a core support mapping is not a ConvexShape, and the
// support query refuses it, naming the missing requirement.
// expect: required expression .*shape_traits<T>::core_support
#include "wbgrasp/concepts/shape.hpp"

namespace user {
struct Blob {
  double r;
};
}  // namespace user

template <>
struct wbgrasp::shape_traits<user::Blob> : wbgrasp::convex_shape_traits_base<double> {
#ifndef WBGRASP_FAILTEST_KO
  static Vec3<double> core_support(const user::Blob&, const Vec3<double>&) { return Vec3<double>::Zero(); }
#endif
};

wbgrasp::Vec3<double> use() { return wbgrasp::support_point(user::Blob{1}, wbgrasp::Vec3<double>::UnitX()); }
