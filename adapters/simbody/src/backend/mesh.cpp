// C++17 translation unit: object meshes fine enough for the elastic foundation (see ../bridge.hpp).
//
// Simbody's elastic foundation puts one spring at each face centroid, so a fingertip pressing a
// coarse mesh feels nothing or a spike depending on where it lands (measured before the analytic
// contact replaced it as the default). The mesh generators take a "resolution", not an edge length; here the resolution
// is raised until the generated triangles' longest edge is within the bound.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "world_backend.hpp"

namespace wbgrasp::simbody::bridge::detail {
namespace {
using SimTK::ContactGeometry;
using SimTK::PolygonalMesh;

constexpr int kMaxResolution = 2000;  // a 4 m box at 2 mm; beyond this the mesh is the wrong tool

/// Longest distance between two vertices of one face: a bound on every edge of any triangulation
/// of the face (a quad's diagonal included), without building the contact mesh and its tree.
double max_face_span(const PolygonalMesh& mesh) {
  double longest = 0;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const int n = mesh.getNumVerticesForFace(f);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const SimTK::Vec3 d =
            mesh.getVertexPosition(mesh.getFaceVertex(f, a)) - mesh.getVertexPosition(mesh.getFaceVertex(f, b));
        longest = std::max(longest, static_cast<double>(d.norm()));
      }
  }
  return longest;
}

template <class Make>
ContactGeometry::TriangleMesh refine_until(int resolution, double max_edge, const char* what, Make make) {
  if (!(max_edge > 0)) throw std::invalid_argument(std::string(what) + ": max_mesh_edge must be positive");
  for (;;) {
    const PolygonalMesh polygons = make(resolution);
    const double e = max_face_span(polygons);
    if (e <= max_edge) return ContactGeometry::TriangleMesh(polygons);
    // edges shrink about as 1/resolution: jump close to the bound, then creep
    const int next = std::max(resolution + 1, static_cast<int>(std::ceil(resolution * e / max_edge)));
    if (next > kMaxResolution)
      throw std::invalid_argument(std::string(what) + ": too large for a mesh with edges of " +
                                  std::to_string(max_edge) + " m");
    resolution = next;
  }
}
}  // namespace

double max_triangle_edge(const ContactGeometry::TriangleMesh& mesh) {
  double longest = 0;
  for (int f = 0; f < mesh.getNumFaces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const SimTK::Vec3& a = mesh.getVertexPosition(mesh.getFaceVertex(f, k));
      const SimTK::Vec3& b = mesh.getVertexPosition(mesh.getFaceVertex(f, (k + 1) % 3));
      longest = std::max(longest, static_cast<double>((a - b).norm()));
    }
  return longest;
}

ContactGeometry::TriangleMesh brick_mesh(const SimTK::Vec3& half, double max_edge) {
  // resolution = extra vertices on the longest edge; quads of side s split into triangles with a
  // diagonal of s*sqrt(2), so start at s = max_edge / sqrt(2).
  const double longest = 2 * SimTK::max(half);
  const int start = std::max(0, static_cast<int>(std::ceil(longest * std::sqrt(2.0) / max_edge)) - 1);
  return refine_until(start, max_edge, "box", [&](int res) { return PolygonalMesh::createBrickMesh(half, res); });
}

ContactGeometry::TriangleMesh cylinder_mesh(double radius, double half_length, double max_edge) {
  return refine_until(1, max_edge, "cylinder", [&](int res) {
    return PolygonalMesh::createCylinderMesh(SimTK::UnitVec3(SimTK::ZAxis), radius, half_length, res);
  });
}

}  // namespace wbgrasp::simbody::bridge::detail
