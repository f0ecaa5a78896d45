#include "core/mesh/triangle_mesh.h"

#include <Eigen/Geometry>

#include <limits>

namespace ms {

Vec3 triangleNormal(const TriangleMesh& mesh, int triangle) {
  const Triangle& t = mesh.triangles[triangle];
  const Vec3& a = mesh.vertices[t[0]];
  return (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a);
}

double triangleArea(const TriangleMesh& mesh, int triangle) { return 0.5 * triangleNormal(mesh, triangle).norm(); }

double surfaceArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (int t = 0; t < mesh.triangleCount(); ++t) area += triangleArea(mesh, t);
  return area;
}

double signedVolume(const TriangleMesh& mesh) {
  // Sum of signed tetrahedra to the centroid of the vertices, which keeps the terms small.
  Vec3 origin = Vec3::Zero();
  for (const Vec3& v : mesh.vertices) origin += v;
  if (!mesh.vertices.empty()) origin /= static_cast<double>(mesh.vertices.size());
  double volume = 0.0;
  for (const Triangle& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - origin;
    const Vec3 b = mesh.vertices[t[1]] - origin;
    const Vec3 c = mesh.vertices[t[2]] - origin;
    volume += a.dot(b.cross(c));
  }
  return volume / 6.0;
}

std::vector<double> vertexAreas(const TriangleMesh& mesh) {
  std::vector<double> areas(mesh.vertices.size(), 0.0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const double third = triangleArea(mesh, t) / 3.0;
    for (int corner : mesh.triangles[t]) areas[corner] += third;
  }
  return areas;
}

BoundingBox boundingBox(const TriangleMesh& mesh) {
  BoundingBox box;
  if (mesh.vertices.empty()) return box;
  box.min = Vec3::Constant(std::numeric_limits<double>::infinity());
  box.max = -box.min;
  for (const Vec3& v : mesh.vertices) {
    box.min = box.min.cwiseMin(v);
    box.max = box.max.cwiseMax(v);
  }
  return box;
}

std::vector<Vec3> vertexNormals(const TriangleMesh& mesh) {
  std::vector<Vec3> normals(mesh.vertices.size(), Vec3::Zero());
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Vec3 n = triangleNormal(mesh, t);
    for (int corner : mesh.triangles[t]) normals[corner] += n;
  }
  for (Vec3& n : normals) {
    const double length = n.norm();
    if (length > 0.0) n /= length;
  }
  return normals;
}

}  // namespace ms
