#include "core/analysis/shared_connectivity.h"

#include <algorithm>
#include <string>

#include "core/common/errors.h"

namespace ms {

void requireClosedOrientedConnectivity(const std::vector<Triangle>& triangles, int vertexCount,
                                       const std::string& what) {
  if (triangles.empty()) throw InvalidInputError(what + " has no triangles.");
  // Outgoing half-edges of every vertex in compressed rows: start[a] .. start[a + 1].
  std::vector<int> start(static_cast<std::size_t>(vertexCount) + 1, 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    for (int c = 0; c < 3; ++c) {
      const int a = tri[c];
      const int b = tri[(c + 1) % 3];
      if (a < 0 || a >= vertexCount || b < 0 || b >= vertexCount) {
        throw InvalidInputError(what + ": triangle " + std::to_string(t) + " names a vertex outside 0.." +
                                std::to_string(vertexCount - 1) + ".");
      }
      if (a == b) throw InvalidInputError(what + ": triangle " + std::to_string(t) + " repeats vertex " + std::to_string(a) + ".");
      ++start[a + 1];
    }
  }
  for (int v = 0; v < vertexCount; ++v) start[v + 1] += start[v];
  std::vector<int> next = start;
  std::vector<int> heads(3 * triangles.size());
  for (const Triangle& tri : triangles) {
    for (int c = 0; c < 3; ++c) heads[next[tri[c]]++] = tri[(c + 1) % 3];
  }
  const auto edgeText = [](int a, int b) { return "(" + std::to_string(a) + ", " + std::to_string(b) + ")"; };
  const auto hasEdge = [&](int a, int b) {
    return std::find(heads.begin() + start[a], heads.begin() + start[a + 1], b) != heads.begin() + start[a + 1];
  };
  for (int a = 0; a < vertexCount; ++a) {
    for (int e = start[a]; e < start[a + 1]; ++e) {
      const int b = heads[e];
      if (std::find(heads.begin() + e + 1, heads.begin() + start[a + 1], b) != heads.begin() + start[a + 1]) {
        throw InvalidInputError(what + ": the directed edge " + edgeText(a, b) +
                                " occurs twice; the surface is non-manifold or inconsistently oriented.");
      }
      if (!hasEdge(b, a)) {
        throw InvalidInputError(what + ": the edge " + edgeText(a, b) +
                                " has no opposite half-edge; the surface is open or inconsistently oriented.");
      }
    }
  }
}

}  // namespace ms
