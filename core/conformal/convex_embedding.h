#pragma once
// A spherical embedding of a closed genus-0 triangulation that has no folded triangle by
// construction: the last resort of the conformal map when FLASH's repaired map and the planar
// embedding's both keep folds (very coarse meshes such as libcgal-demo's u.off, 86 vertices).
//
// Steinitz's theorem by Tutte's embedding and the Maxwell-Cremona lifting (Richter-Gebert,
// "Realization Spaces of Polytopes", LNM 1643, 1996, ch. 12; Lovász, "Steinitz representations of
// polyhedra and the Colin de Verdière number", JCTB 82, 2001):
//  1. Tutte: one triangle is fixed as the outer face of the plane, every other vertex sits at the
//     mean of its neighbours (uniform weights: a planar straight-line embedding, Tutte 1963).
//  2. The weights are an equilibrium stress at every inner vertex, so the embedding lifts to a
//     piecewise-linear height over the outer triangle whose gradient jumps across each inner edge
//     by its weight times the edge turned by 90 degrees (Maxwell-Cremona): a strictly convex
//     function whose graph, closed by the outer triangle, is a convex polyhedron.
//  3. Seen from a point inside (the vertices' centroid), every face of a convex polyhedron is
//     counter-clockwise, so the radial projection onto the unit sphere has det(a, b, c) > 0 on every
//     triangle: the orientation test of sphere_folds.h.
// Exact arithmetic guarantees it; in double precision Tutte's embedding crowds deep vertices
// exponentially, so on large meshes the result is checked like any other map.
#include <array>
#include <vector>

#include "core/conformal/closed_surface_graph.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct RadialCentringResult {
  double finalCentreNorm = 0.0;  // |sum_v A_v f_v| / sum_v A_v
  int iterations = 0;
  bool converged = false;  // finalCentreNorm <= tolerance
};

// `surface`: closed, manifold, consistently oriented genus-0, and `graph` its
// buildClosedSurfaceGraph (the edges);
// `outerTriangle`: the face fixed as the outer face; `vertexAreas`: the weights of the zero mass
// centre, approached by the choice of the projection's centre inside the polyhedron
// (centreByRadialProjection), which turns no triangle. Where Tutte's embedding crowds vertices
// (long protrusions: exponentially), the centre it needs sits closer to them than double precision
// resolves and `centring.converged` is false; a Möbius map then finishes (and may fold).
// `cornerWeights` (cot(theta_k) / 2 per corner, as prepareConformalRefinement gives them): the
// Tutte weights are the cotangent weights raised to a small positive floor (Floater 2003), a start
// closer to conformal; null: uniform weights. Throws NumericalError when the Tutte system cannot be
// solved or its lifting is not convex in double precision.
struct ConvexEmbedding {
  std::vector<Vec3> sphere;  // unit vectors, one per vertex
  RadialCentringResult centring;
};
ConvexEmbedding convexSphericalEmbedding(const TriangleMesh& surface, const ClosedSurfaceGraph& graph, int outerTriangle,
                                         const std::vector<double>& vertexAreas, double centreTolerance = 1e-10,
                                         const std::vector<std::array<double, 3>>* cornerWeights = nullptr);


// Zero mass centre without turning a triangle: `points` are the vertices of a closed polyhedral
// surface whose triangles are all counter-clockwise seen from the origin (a convex polyhedron
// around it, or a fold-free spherical map). Seen from any other point O of its kernel (the
// intersection of the triangles' inner half-spaces, a convex set) they stay so, and the radial
// projection f_v = (p_v - O) / |p_v - O| keeps every triangle's orientation. Damped Newton on O
// for sum_v A_v f_v = 0; a step is halved until no triangle folds (the exact test of
// sphere_folds.h) and the centre's norm decreases. `points` becomes the unit vectors f_v; when the
// kernel does not reach far enough, the best O found is used and converged is false.
RadialCentringResult centreByRadialProjection(const std::vector<Triangle>& triangles, std::vector<Vec3>& points,
                                              const std::vector<double>& vertexAreas, double tolerance = 1e-10,
                                              int maxIterations = 100);

}  // namespace ms
