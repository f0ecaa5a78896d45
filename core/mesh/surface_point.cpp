#include "core/mesh/surface_point.h"

#include <cmath>
#include <string>

#include "core/common/errors.h"

namespace ms {
namespace {

void checkTriangle(const TriangleMesh& mesh, const SurfacePoint& point) {
  if (point.triangle < 0 || point.triangle >= mesh.triangleCount())
    throw InvalidInputError("Surface point refers to triangle " + std::to_string(point.triangle) +
                            " of a mesh with " + std::to_string(mesh.triangleCount()) + " triangles.");
}

}  // namespace

Vec3 evaluateSurfacePoint(const TriangleMesh& mesh, const SurfacePoint& point) {
  return evaluateSurfacePoint(mesh, mesh.vertices, point);
}

Vec3 evaluateSurfacePoint(const TriangleMesh& mesh, const std::vector<Vec3>& perVertex, const SurfacePoint& point) {
  checkTriangle(mesh, point);
  const Triangle& t = mesh.triangles[static_cast<size_t>(point.triangle)];
  for (int corner : t)
    if (corner < 0 || corner >= static_cast<int>(perVertex.size()))
      throw InvalidInputError("Surface point triangle " + std::to_string(point.triangle) + " refers to vertex " +
                              std::to_string(corner) + " beyond the per-vertex data.");
  return point.barycentric[0] * perVertex[static_cast<size_t>(t[0])] +
         point.barycentric[1] * perVertex[static_cast<size_t>(t[1])] +
         point.barycentric[2] * perVertex[static_cast<size_t>(t[2])];
}

bool isValidSurfacePoint(const TriangleMesh& mesh, const SurfacePoint& point, double tolerance) {
  if (point.triangle < 0 || point.triangle >= mesh.triangleCount()) return false;
  for (int i = 0; i < 3; ++i)
    if (!(point.barycentric[i] >= -tolerance && point.barycentric[i] <= 1.0 + tolerance)) return false;
  return std::abs(point.barycentric.sum() - 1.0) <= tolerance;
}

}  // namespace ms
