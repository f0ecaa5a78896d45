#include "core/analysis/shared_connectivity.h"

#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/topology/mesh_edges.h"

namespace ms {

void requireClosedOrientedConnectivity(const std::vector<Triangle>& triangles, int vertexCount,
                                       const std::string& what) {
  if (triangles.empty()) throw InvalidInputError(what + " has no triangles.");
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
    }
  }
  TriangleMesh surface;
  surface.vertices.resize(static_cast<std::size_t>(vertexCount));
  surface.triangles = triangles;
  const std::optional<UnpairedEdge> problem = firstUnpairedEdge(surface, buildMeshEdges(surface));
  if (!problem) return;
  const std::string edge = "(" + std::to_string(problem->from) + ", " + std::to_string(problem->to) + ")";
  if (problem->sameDirection)
    throw InvalidInputError(what + ": the directed edge " + edge +
                            " occurs twice; the surface is non-manifold or inconsistently oriented.");
  throw InvalidInputError(what + ": the edge " + edge +
                          " has no opposite half-edge; the surface is open or inconsistently oriented.");
}

}  // namespace ms
