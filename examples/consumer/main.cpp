// A downstream program: places a mug-like object with the header-only core, checks its mass
// properties in Simbody through the adapter, works on a point type of its own, and uses the
// selection (features, a k-d tree), adaptation (functional groups) and optimization (NLopt)
// modules.
#include <cmath>
#include <cstdio>

#include "wbgrasp/adaptation.hpp"
#include "wbgrasp/geometry.hpp"
#include "wbgrasp/optimization.hpp"
#include "wbgrasp/selection.hpp"
#include "wbgrasp/simbody/object_body.hpp"

namespace user {
struct Point {
  double x, y, z;
};
}  // namespace user

template <>
struct wbgrasp::point_traits<user::Point> {
  using scalar_type = double;
  static double get(const user::Point& p, int i) { return i == 0 ? p.x : i == 1 ? p.y : p.z; }
  static user::Point make(double x, double y, double z) { return {x, y, z}; }
};
static_assert(wbgrasp::Point3<user::Point>);

int main() {
  wbgrasp::ObjectModel mug;
  mug.name = "mug";
  mug.primitives = {wbgrasp::Cylinder{0.04, 0.05}, wbgrasp::Box{wbgrasp::Vec3<double>(0.01, 0.005, 0.03)}};
  const wbgrasp::PlacedObject placed = wbgrasp::place_on_table(mug);
  const auto com = wbgrasp::from_eigen<user::Point>(placed.com_W());
  const auto flight = wbgrasp::simbody::fly_free(placed, wbgrasp::Vec3<double>::Zero(), 0.1, true);
  const double drop = placed.com_W().z() - flight.com_W.z();  // g t^2 / 2 = 0.04905 m
  std::printf("%s: mass %.4f kg, com (%.4f, %.4f, %.4f) m, Simbody %s drop in 0.1 s %.5f m\n", mug.name.c_str(),
              placed.mass_M.mass, com.x, com.y, com.z, wbgrasp::simbody::simbody_version().c_str(), drop);
  // the mug's eight features in its three rotations, and its nearest rotation by the k-d tree
  const auto f = wbgrasp::rotated_features(placed);
  const std::vector<wbgrasp::FeatureVector> vectors(f.begin(), f.end());
  const wbgrasp::FeatureKdTreeTpl<double, std::vector<wbgrasp::FeatureVector>> tree(vectors);
  const bool nearest_ok = tree.nearest(f[0], 1).front().index == 0;
  // Figure 6.5: a two-primitive object has four functional group sets
  const bool groups_ok = wbgrasp::group_sets(2, wbgrasp::GroupSetRules::thesis()).size() == 4;
  std::printf("features: mass %.4f kg; nearest %s; group sets of two primitives: %zu\n", f[0][0],
              nearest_ok ? "ok" : "WRONG", wbgrasp::group_sets(2, wbgrasp::GroupSetRules::thesis()).size());
  // NLopt through the core's link interface: a quadratic whose bounded minimiser is (0.5, 1)
  const wbgrasp::BoxBounds box{Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1)};
  const auto bowl = [](const Eigen::VectorXd& x) { return (x - Eigen::Vector2d(0.5, 2)).squaredNorm(); };
  const wbgrasp::MinimizationResult m = wbgrasp::NloptMinimizer().minimize(bowl, box, Eigen::Vector2d(0, 0));
  const bool nlopt_ok = (m.x - Eigen::Vector2d(0.5, 1)).norm() < 1e-5;
  std::printf("%s: minimiser (%.5f, %.5f) in %d evaluations\n", m.method.c_str(), m.x[0], m.x[1], m.evaluations);
  return std::abs(drop - 0.5 * 9.81 * 0.01) < 1e-6 && nearest_ok && groups_ok && nlopt_ok ? 0 : 1;
}
