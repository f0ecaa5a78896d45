#pragma once
// Removes folded and degenerate triangles from a spherical map by moving only their vertices.
//
// A linear map that is an embedding in the plane can still fold on the sphere: the inverse
// stereographic projection bends straight planar edges into circles that are not great circles,
// so a triangle thinner than that bend (a cap sliver with an angle near pi, or a triangle crowded
// to near-zero size at the tip of a protrusion) ends up on the wrong side of the great circle
// through its other two corners, or so close to it that any later deformation of the sphere (the
// landmark-matching flow) flips it. Each vertex of such a triangle is moved, Gauss-Seidel in
// increasing vertex order, to the normalized mean of its one-ring on the sphere (a local spherical
// Tutte step, cf. Gotsman, Gu & Sheffer, "Fundamentals of spherical parameterization for 3D
// meshes", SIGGRAPH 2003); a move is kept only if it folds fewer triangles around the vertex, or
// as many but with a better worst shape.
#include <vector>

#include "core/mesh/sphere_folds.h"  // isFoldedOnSphere
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct FoldUntanglingOptions {
  // Shape quality q = 2 area / (longest edge)^2 of the chordal triangle (equilateral: 0.87, a
  // microradian sliver: ~1e-6). Triangles below it count as degenerate. No triangle of the
  // benchmark maps (brain, lion, david) is below 1e-2.
  double minShapeQuality = 1e-2;
  int maxSweeps = 50;
};

struct FoldUntanglingResult {
  int initialFolds = 0;
  int initialDegenerate = 0;  // positively oriented but below minShapeQuality
  int finalFolds = 0;
  int finalDegenerate = 0;
  int movedVertices = 0;  // accepted moves, counted with repetition over sweeps
  int sweeps = 0;
};

// `sphere`: unit vectors, one per vertex, updated in place. Deterministic (fixed visiting order).
FoldUntanglingResult untangleSphericalMap(const std::vector<Triangle>& triangles, std::vector<Vec3>& sphere,
                                          const FoldUntanglingOptions& options = {});

// 2 area / (longest edge)^2 of the chordal triangle (a, b, c), unsigned (0 when degenerate): the
// shape quality that FoldUntanglingOptions::minShapeQuality bounds.
double chordalShapeQuality(const Vec3& a, const Vec3& b, const Vec3& c);

// Folded triangles plus positively oriented ones below `minShapeQuality`.
int countBadSphericalTriangles(const std::vector<Triangle>& triangles, const std::vector<Vec3>& sphere,
                               double minShapeQuality);

}  // namespace ms
