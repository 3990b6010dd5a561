// Compile-fail pair: a point type whose traits lack make() is not a Point3, and an algorithm
// constrained on Point3 refuses it, naming the missing requirement.
// expect: required expression .*point_traits<P>::make
#include "wbgrasp/concepts/geometry.hpp"

namespace user {
struct Point {
  double x, y, z;
};
}  // namespace user

template <>
struct wbgrasp::point_traits<user::Point> {
  using scalar_type = double;
  static double get(const user::Point& p, int i) { return i == 0 ? p.x : i == 1 ? p.y : p.z; }
#ifndef WBGRASP_FAILTEST_KO
  static user::Point make(double x, double y, double z) { return {x, y, z}; }
#endif
};

wbgrasp::Vec3<double> use() { return wbgrasp::to_eigen(user::Point{1, 2, 3}); }
