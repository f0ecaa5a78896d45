#pragma once
// Closing and cleaning: CGAL's 3D alpha wrapping (Portaneri, Rouxel-Labbé, Hemmer, Cohen-Steiner,
// Alliez 2022, "Alpha Wrapping with an Offset", ACM TOG 41(4)) turns any triangle soup (holes,
// non-manifold parts, self-intersections, several pieces) into a closed, 2-manifold, outward-
// oriented surface that lies at distance `offset` outside the input and does not enter cavities
// narrower than `alpha`. The largest component is then kept.
#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct AlphaWrapOptions {
  // Both are fractions of the input's bounding-box diagonal. alpha: the radius of the ball that
  // cannot pass through gaps; smaller follows the shape closer but keeps more tunnels.
  // offset: how far outside the input the wrap lies (its smallest possible deviation).
  // Defaults: alpha = diag/150, offset = diag/4000 (0.025 %), measured on the finch skulls
  // (docs/prepare.md) to keep the mean deviation well under 0.5 % of the diagonal.
  double alphaRelative = 1.0 / 150.0;
  double offsetRelative = 1.0 / 4000.0;
  bool keepLargestComponent = true;
};

struct AlphaWrapResult {
  TriangleMesh mesh;
  double alpha = 0.0;   // in mesh units
  double offset = 0.0;  // in mesh units
  int wrapComponents = 0;     // components of the raw wrap
  int removedComponents = 0;  // dropped by keepLargestComponent
  bool reoriented = false;    // the wrap came out inward and was flipped
};

// Throws InvalidInputError for an empty input or non-positive alpha/offset.
AlphaWrapResult alphaWrapSurface(const TriangleMesh& mesh, const AlphaWrapOptions& options = {},
                                 const Progress& progress = {});

}  // namespace ms
