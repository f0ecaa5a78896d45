#include "core/topology/face_defects.h"

#include <algorithm>
#include <array>

#include "core/topology/mesh_edges.h"

namespace ms {

std::vector<char> findDegenerateFaces(const TriangleMesh& mesh, double areaRelative) {
  // The size is that of the finite vertices: one infinite coordinate must not make every other face
  // "degenerate" (faces with a non-finite corner are reported as such, not as degenerate).
  BoundingBox box;
  bool any = false;
  for (const Vec3& v : mesh.vertices) {
    if (!v.allFinite()) continue;
    box.min = any ? box.min.cwiseMin(v) : v;
    box.max = any ? box.max.cwiseMax(v) : v;
    any = true;
  }
  const double diagonal = any ? box.diagonal() : 0.0;
  const double threshold = areaRelative * diagonal * diagonal;
  std::vector<char> degenerate(mesh.triangles.size(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    const Triangle& t = mesh.triangles[f];
    if (hasRepeatedVertex(t)) {
      degenerate[f] = 1;
      continue;
    }
    const bool finite = mesh.vertices[t[0]].allFinite() && mesh.vertices[t[1]].allFinite() && mesh.vertices[t[2]].allFinite();
    degenerate[f] = finite && triangleArea(mesh, f) <= threshold ? 1 : 0;
  }
  return degenerate;
}

std::vector<char> findDuplicateFaces(const TriangleMesh& mesh) {
  // Counting sort of the faces on their smallest vertex, then a sort of each small bucket on
  // (middle, largest, face index): linear overall, and the earliest face of a group stays unmarked.
  const int faceCount = mesh.triangleCount();
  std::vector<int> bucketBegin(mesh.vertices.size() + 1, 0);
  std::vector<Triangle> keys(mesh.triangles);
  for (Triangle& t : keys) {
    std::sort(t.begin(), t.end());
    ++bucketBegin[t[0] + 1];
  }
  for (size_t v = 1; v < bucketBegin.size(); ++v) bucketBegin[v] += bucketBegin[v - 1];
  std::vector<std::array<int, 3>> bucketed(static_cast<size_t>(faceCount));  // (middle, largest, face)
  {
    std::vector<int> fill(bucketBegin.begin(), bucketBegin.end() - 1);
    for (int f = 0; f < faceCount; ++f) bucketed[fill[keys[f][0]]++] = {keys[f][1], keys[f][2], f};
  }
  std::vector<char> duplicate(static_cast<size_t>(faceCount), 0);
  for (size_t v = 0; v + 1 < bucketBegin.size(); ++v) {
    const auto first = bucketed.begin() + bucketBegin[v];
    const auto last = bucketed.begin() + bucketBegin[v + 1];
    std::sort(first, last);
    for (auto it = first; it != last; ++it) {
      if (it != first && (*it)[0] == (*(it - 1))[0] && (*it)[1] == (*(it - 1))[1]) duplicate[(*it)[2]] = 1;
    }
  }
  return duplicate;
}

std::vector<char> findUnreferencedVertices(const TriangleMesh& mesh) {
  std::vector<char> unreferenced(mesh.vertices.size(), 1);
  for (const Triangle& t : mesh.triangles) {
    for (int v : t) unreferenced[v] = 0;
  }
  return unreferenced;
}

std::vector<char> findNonFiniteVertices(const TriangleMesh& mesh) {
  std::vector<char> nonFinite(mesh.vertices.size(), 0);
  for (size_t v = 0; v < mesh.vertices.size(); ++v) nonFinite[v] = mesh.vertices[v].allFinite() ? 0 : 1;
  return nonFinite;
}

std::vector<char> findCoincidentVertices(const TriangleMesh& mesh) {
  const std::vector<char> unreferenced = findUnreferencedVertices(mesh);
  std::vector<int> order;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (!unreferenced[v] && mesh.vertices[v].allFinite()) order.push_back(v);
  auto less = [&](int a, int b) {
    const Vec3& p = mesh.vertices[a];
    const Vec3& q = mesh.vertices[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<char> coincident(mesh.vertices.size(), 0);
  for (size_t i = 1; i < order.size(); ++i)
    if (mesh.vertices[order[i]] == mesh.vertices[order[i - 1]]) coincident[order[i]] = 1;
  return coincident;
}

}  // namespace ms
