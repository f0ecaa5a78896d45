#pragma once
// The one triangle-mesh type of the core: positions and index triples, nothing else.
// Per-vertex data lives beside it (see VertexAttributes in core/io/mesh_io.h).
#include <Eigen/Core>
#include <Eigen/Geometry>  // Vec3::cross is used wherever meshes are
#include <array>
#include <cstdint>
#include <vector>

namespace ms {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Triangle = std::array<int, 3>;

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;

  int vertexCount() const { return static_cast<int>(vertices.size()); }
  int triangleCount() const { return static_cast<int>(triangles.size()); }
};

// Row-major n x 3 views, for Eigen algorithms that want matrices without copying.
using PositionMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
inline Eigen::Map<const PositionMatrix> positionsAsMatrix(const TriangleMesh& mesh) {
  return Eigen::Map<const PositionMatrix>(mesh.vertices.empty() ? nullptr : mesh.vertices.front().data(),
                                          mesh.vertexCount(), 3);
}
inline Eigen::Map<PositionMatrix> positionsAsMatrix(TriangleMesh& mesh) {
  return Eigen::Map<PositionMatrix>(mesh.vertices.empty() ? nullptr : mesh.vertices.front().data(),
                                    mesh.vertexCount(), 3);
}

// Basic geometry. Indices are assumed valid (readers guarantee it).
Vec3 triangleNormal(const TriangleMesh& mesh, int triangle);  // unnormalized, |n| = 2 * area
double triangleArea(const TriangleMesh& mesh, int triangle);
double surfaceArea(const TriangleMesh& mesh);
// Signed enclosed volume (divergence theorem); positive for a closed outward-oriented surface.
double signedVolume(const TriangleMesh& mesh);
// One third of the area of every incident triangle (barycentric vertex area).
std::vector<double> vertexAreas(const TriangleMesh& mesh);
struct BoundingBox {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();
  double diagonal() const { return (max - min).norm(); }
};
BoundingBox boundingBox(const TriangleMesh& mesh);
// Unit outward vertex normals, area-weighted average of incident face normals.
std::vector<Vec3> vertexNormals(const TriangleMesh& mesh);

}  // namespace ms
