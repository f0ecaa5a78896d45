#pragma once
// Simplification to a target vertex count by quadric error metric edge collapses (Garland &
// Heckbert 1997, SIGGRAPH; error of a point v: v^T Q v with Q the sum of the face plane quadrics,
// eq. 2), with OpenMesh's decimater. Collapses that would break the link condition (change the
// topology), flip a face normal or create a sliver are refused, so a closed genus-0 input stays closed genus 0.
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SimplifyOptions {
  int targetVertices = 50000;                 // the paper's endocasts had 50,000 vertices
  double maxNormalFlipDegrees = 60.0;         // refuse collapses that turn a face more than this
  double maxAspectRatio = 20.0;               // refuse collapses that create slivers thinner than 1 : this
};

struct SimplifyResult {
  TriangleMesh mesh;
  int verticesBefore = 0;
  int verticesAfter = 0;  // may stay above the target when no legal collapse remains
};

// Requires a manifold (closed or with boundary) input; throws InvalidInputError otherwise or when
// targetVertices < 4. An input already at or below the target is returned unchanged.
SimplifyResult simplifySurface(const TriangleMesh& mesh, const SimplifyOptions& options = {},
                               const Progress& progress = {});

}  // namespace ms
