// The core's geometry kernel for the C++17 contact element (bridge.hpp: nearest_surface_point).
#include "bridge.hpp"
#include "wbgrasp/geometry/nearest_point.hpp"

namespace wbgrasp::simbody::bridge {

SurfacePoint nearest_surface_point(const PrimitiveSpec& primitive, const Eigen::Vector3d& p_P) {
  NearestPoint<double> r;
  switch (primitive.kind) {
    case PrimitiveKind::sphere:
      r = nearest_point(Sphere{primitive.radius}, p_P);
      break;
    case PrimitiveKind::box:
      r = nearest_point(Box{primitive.half_extents}, p_P);
      break;
    case PrimitiveKind::cylinder:
      r = nearest_point(Cylinder{primitive.radius, primitive.half_length}, p_P);
      break;
  }
  return {r.point, r.normal, r.signed_distance};
}

}  // namespace wbgrasp::simbody::bridge
