#include "core/topology/mesh_edges.h"

#include <algorithm>
#include <utility>

namespace ms {

MeshEdges buildMeshEdges(const TriangleMesh& mesh) {
  const int vertexCount = mesh.vertexCount();
  const int faceCount = mesh.triangleCount();
  MeshEdges result;
  result.faceEdges.assign(static_cast<size_t>(faceCount), {-1, -1, -1});

  // Counting sort of the sides on their smaller vertex: O(n) and independent of any hashing.
  std::vector<int> bucketBegin(static_cast<size_t>(vertexCount) + 1, 0);
  for (int f = 0; f < faceCount; ++f) {
    const Triangle& t = mesh.triangles[f];
    if (hasRepeatedVertex(t)) continue;
    for (int k = 0; k < 3; ++k) ++bucketBegin[std::min(t[k], t[(k + 1) % 3]) + 1];
  }
  for (int v = 0; v < vertexCount; ++v) bucketBegin[v + 1] += bucketBegin[v];
  std::vector<std::pair<int, int>> bucketed(static_cast<size_t>(bucketBegin[vertexCount]));  // (larger vertex, side)
  {
    std::vector<int> fill(bucketBegin.begin(), bucketBegin.end() - 1);
    for (int f = 0; f < faceCount; ++f) {
      const Triangle& t = mesh.triangles[f];
      if (hasRepeatedVertex(t)) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = t[k];
        const int b = t[(k + 1) % 3];
        bucketed[fill[std::min(a, b)]++] = {std::max(a, b), 3 * f + k};
      }
    }
  }

  result.sides.reserve(bucketed.size());
  result.sideBegin.reserve(bucketed.size() / 2 + 1);
  result.vertices.reserve(bucketed.size() / 2);  // a closed surface has two sides per edge
  for (int v = 0; v < vertexCount; ++v) {
    const auto first = bucketed.begin() + bucketBegin[v];
    const auto last = bucketed.begin() + bucketBegin[v + 1];
    std::sort(first, last);  // buckets hold a vertex's few sides: sorting them is cheap
    for (auto it = first; it != last; ++it) {
      if (it == first || it->first != (it - 1)->first) {
        result.vertices.push_back({v, it->first});
        result.sideBegin.push_back(static_cast<int>(result.sides.size()));
      }
      const int edge = static_cast<int>(result.vertices.size()) - 1;
      result.sides.push_back(it->second);
      result.faceEdges[it->second / 3][it->second % 3] = edge;
    }
  }
  result.sideBegin.push_back(static_cast<int>(result.sides.size()));
  return result;
}

std::optional<UnpairedEdge> firstUnpairedEdge(const TriangleMesh& mesh, const MeshEdges& edges) {
  for (int e = 0; e < edges.edgeCount(); ++e) {
    const int first = edges.sides[edges.sideBegin[e]];
    const Triangle& t = mesh.triangles[first / 3];
    UnpairedEdge problem{t[first % 3], t[(first % 3 + 1) % 3], edges.faceCount(e), false};
    int forward = 0;
    for (int s = edges.sideBegin[e]; s < edges.sideBegin[e + 1]; ++s) forward += edges.runsForward(mesh, edges.sides[s]) ? 1 : 0;
    const int backward = problem.sideCount - forward;
    if (forward == 1 && backward == 1) continue;
    problem.sameDirection = forward > 1 || backward > 1;
    if (problem.sameDirection && (forward > 1) != (problem.from < problem.to)) std::swap(problem.from, problem.to);
    return problem;
  }
  return std::nullopt;
}

}  // namespace ms
