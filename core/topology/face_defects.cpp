#include "core/topology/face_defects.h"

#include <algorithm>
#include <numeric>

#include "core/topology/mesh_edges.h"

namespace ms {

std::vector<char> findDegenerateFaces(const TriangleMesh& mesh, double areaRelative) {
  const double diagonal = boundingBox(mesh).diagonal();
  const double threshold = areaRelative * diagonal * diagonal;
  std::vector<char> degenerate(mesh.triangles.size(), 0);
  for (int f = 0; f < mesh.triangleCount(); ++f) {
    degenerate[f] = hasRepeatedVertex(mesh.triangles[f]) || triangleArea(mesh, f) <= threshold ? 1 : 0;
  }
  return degenerate;
}

std::vector<char> findDuplicateFaces(const TriangleMesh& mesh) {
  const int faceCount = mesh.triangleCount();
  std::vector<Triangle> keys(mesh.triangles);
  for (Triangle& t : keys) std::sort(t.begin(), t.end());
  std::vector<int> order(static_cast<size_t>(faceCount));
  std::iota(order.begin(), order.end(), 0);
  // Ties broken by face index, so the earliest face of a group stays unmarked.
  std::sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] != keys[b] ? keys[a] < keys[b] : a < b; });
  std::vector<char> duplicate(static_cast<size_t>(faceCount), 0);
  for (int i = 1; i < faceCount; ++i) {
    if (keys[order[i]] == keys[order[i - 1]]) duplicate[order[i]] = 1;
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

}  // namespace ms
