#include "core/topology/face_defects.h"

#include <algorithm>
#include <array>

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

}  // namespace ms
