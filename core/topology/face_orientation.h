#pragma once
// Consistent orientation of the faces of a triangle mesh by breadth-first flipping across manifold
// edges (edges with exactly two faces). Two faces agree when they run over their shared edge in
// opposite directions. A patch is a set of faces connected through manifold edges.
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/topology/mesh_edges.h"

namespace ms {

struct FaceOrientation {
  // Per face: 1 when flipping it makes its patch consistent. Per patch the smaller of the two
  // consistent choices is taken (ties keep the patch's first face); non-orientable patches get 0.
  std::vector<char> flip;
  std::vector<int> patchOfFace;  // -1 for faces with a repeated vertex
  int patchCount = 0;
  std::vector<char> patchOrientable;
  std::vector<char> patchClosed;  // every edge of the patch has exactly two faces
  std::vector<int> patchFaces;    // faces per patch
  int inconsistentEdges = 0;      // manifold edges whose two faces run over them in the same direction
};

// Deterministic: faces are visited in index order, neighbours in side order.
FaceOrientation orientFaces(const TriangleMesh& mesh, const MeshEdges& edges);

}  // namespace ms
