#pragma once
// A coarse stand-in for a large surface, for drawing it while the camera moves: vertex clustering
// (Rossignac & Borrel 1993). The vertices in one cell of a uniform grid merge into their mean; a
// triangle survives when its three corners fall in three different cells (once, however many
// triangles collapse onto the same three cells) and keeps its orientation. Linear in the size.
// The result is a drawing proxy, not a surface for geometry: it may have small holes or
// non-manifold spots where the surface is thinner than a cell.
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct ClusteredMesh {
  TriangleMesh mesh;
  std::vector<int> clusterOf;  // per input vertex: its vertex in `mesh`
  double cellSize = 0.0;       // the grid's cell edge
};

// About `targetTriangles` triangles (a closed surface keeps about twice as many triangles as it has
// occupied cells; the cell is sized from the surface area accordingly). Deterministic.
// InvalidInputError for targetTriangles < 4 or an empty mesh.
ClusteredMesh clusterVertices(const TriangleMesh& mesh, int targetTriangles);

// The mean of `values` (one per input vertex) over each cluster.
std::vector<double> clusterMeans(const ClusteredMesh& clustered, const std::vector<double>& values);
// The normalized sum of `normals` (one per input vertex) over each cluster.
std::vector<Vec3> clusterNormals(const ClusteredMesh& clustered, const std::vector<Vec3>& normals);

}  // namespace ms
