#pragma once
// Vertex-by-vertex improvement of a spherical map: fold repair and a barrier descent of the
// per-triangle angle distortion, both fold-free by construction.
//
// Each visited vertex v is moved in the gnomonic chart of the sphere at its position (central
// projection onto the tangent plane, u -> u / <u, f_v>): it maps great circles to lines, so a
// chordal triangle on the sphere is positively oriented exactly when its chart image is, and its
// star becomes a planar polygon. There
//  - a folded star is untangled by moving v to the Chebyshev centre of the star's kernel (the
//    point farthest inside every half-plane of the link edges, a 3-variable linear program),
//    when that kernel is not empty;
//  - a fold-free star is improved by Newton steps on the MIPS energy (Hormann & Greiner, "MIPS: an
//    efficient global parametrization method", 2000) with the surface's cotangent weights:
//        E(v) = sum_{T in star(v)} E_D(T) / A(T),   E_D = 1/4 sum_k cot(theta_k) |e_k|^2,
//    E_D / A = (s1^2 + s2^2) / (2 s1 s2) >= 1 with s1, s2 the singular values of the affine map
//    from the surface triangle to its image, equality exactly when the two are similar. Each
//    term is a convex quadratic over a positive linear function of v, so E is convex on the
//    star's kernel and infinite on its boundary: a barrier that no accepted step crosses.
// Every triangle counts once, as in the mean angle distortion that the quality report measures
// (FLASH's measure), whereas the cotangent energy of the refinement weights triangles by their
// image area. Vertices are visited in a fixed order (deterministic).
#include <array>
#include <vector>

#include "core/mesh/triangle_mesh.h"

namespace ms {

struct LocalPolishOptions {
  int sweeps = 3;              // MIPS sweeps over all vertices (0: only untangle)
  int newtonSteps = 2;         // per vertex and sweep
  int untangleSweeps = 20;     // sweeps over the vertices of folded triangles
  int regionSweeps = 10;       // MIPS sweeps over a re-embedded region
  // Only stars with a triangle whose E_D / A exceeds this are polished (1: all).
  double polishThreshold = 1.0;
  double minChartCosine = 0.5; // a star is moved only if all its vertices are within 60 degrees of v
  // An untangled vertex keeps its MIPS optimum only if no star triangle is thinner than this
  // (2 area / longest edge^2, as FoldUntanglingOptions::minShapeQuality); else the kernel's centre.
  double minShapeQuality = 1e-2;
};

struct LocalPolishResult {
  int initialFolds = 0;
  int finalFolds = 0;
  int untangleMoves = 0;
  int polishMoves = 0;
  int repairedRegions = 0;   // regions re-embedded (Floater weights in the gnomonic chart)
  int repairedVertices = 0;
  int sweeps = 0;
};

// `cotHalfWeights`: cot(theta_k) / 2 of the surface angle at corner k of each triangle (as
// prepareConformalRefinement computes them). `sphere`: unit vectors, updated in place. `pinned`:
// vertices that must not move (may be empty).
LocalPolishResult polishSphericalMapLocally(const std::vector<Triangle>& triangles,
                                            const std::vector<std::array<double, 3>>& cotHalfWeights,
                                            std::vector<Vec3>& sphere, const LocalPolishOptions& options = {});

}  // namespace ms
