#pragma once
// Faces of a triangle mesh that intersect other faces beyond a shared vertex or edge.
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SelfIntersectionResult {
  int intersectingFaces = 0;   // faces that intersect at least one other face
  int intersectingPairs = 0;   // unordered face pairs that intersect
  int skippedDegenerateFaces = 0;  // faces with collinear corners, not tested (reported as degenerate)
};

// The face-pair test of CGAL::Polygon_mesh_processing::self_intersections (CGAL 5.5,
// do_faces_intersect), applied to the index triples directly so that non-manifold meshes, which
// no CGAL halfedge graph can hold, are tested too. Candidate pairs come from CGAL's box
// intersection (Zomorodian & Edelsbrunner 2002); predicates are exact. O(n log n + k).
SelfIntersectionResult findSelfIntersections(const TriangleMesh& mesh, const Progress& progress = {});

}  // namespace ms
