#pragma once
// Isotropic remeshing to a target edge length with CGAL (Botsch & Kobbelt 2004, "A remeshing
// approach to multiresolution modeling": split edges > 4/3 L, collapse edges < 4/5 L, flip to
// valence 6, tangential relaxation, project back onto the input).
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct RemeshOptions {
  double targetEdgeLength = 0.0;  // mesh units; required, > 0
  int iterations = 3;             // CGAL's default is 1; 3 gives near-equilateral triangles
};

struct RemeshResult {
  TriangleMesh mesh;
  int verticesBefore = 0;
  int verticesAfter = 0;
  double meanEdgeLengthAfter = 0.0;
};

// Requires a closed manifold input; throws InvalidInputError otherwise or for a length <= 0 or a
// length so small the result would exceed 20 million triangles.
RemeshResult remeshSurface(const TriangleMesh& mesh, const RemeshOptions& options, const Progress& progress = {});

}  // namespace ms
