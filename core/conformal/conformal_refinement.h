#pragma once
// Refinement of a spherical map beyond FLASH: descent of the discrete conformal energy
//   E_C(f) = E_D(f) - A(f),  E_D = 1/4 sum_T sum_k cot(theta_k) |f_i - f_j|^2,  A = chordal area,
// over maps with unit vertices (Gu & Yau 2004 minimize E_D on the sphere; Lévy et al. 2002 / Desbrun
// et al. 2002 use E_D - A in the plane). Per triangle E_D - A >= 0 with equality exactly when the
// spherical (chordal) triangle is similar to the surface triangle, so E_C measures angle distortion.
// Steps are tangent gradients preconditioned by the surface Laplacian (one factorization reused),
// with an Armijo line search that rejects any step creating a fold.
#include <array>
#include <vector>

#include "core/common/progress.h"
#include "core/conformal/sparse_spd_solver.h"
#include "core/mesh/triangle_mesh.h"
#include "core/mesh/vertex_stars.h"

namespace ms {

struct ConformalRefinementOptions {
  int iterations = 6;               // preconditioned steps at most
  double relativeDecrease = 1e-4;   // stop when a step lowers E_C by less than this fraction
  int maxHalvings = 12;             // line-search backtracking steps
  int freezeRounds = 8;             // rounds of holding back the vertices of triangles a step would fold
  double maxFrozenFraction = 0.01;  // more held back than this share of the vertices: shorter step
  int threads = 0;                  // loop threads; 0: the hardware's. Results do not depend on it.
};

struct ConformalRefinementResult {
  double initialEnergy = 0.0;
  double finalEnergy = 0.0;
  int iterations = 0;
  int rejectedSteps = 0;  // iterations whose line search found no fold-free decrease
  int frozenVertices = 0; // vertex moves held back because they would have folded a triangle
};

// What the refinement needs from the surface alone, so it can be computed ahead (for example while
// the solver's ordering still runs on another core).
struct ConformalRefinementSurface {
  std::vector<std::array<double, 3>> cornerWeights;  // cot(theta_k) / 2 for corner k of each triangle
  VertexStars stars;  // each vertex's corners in (triangle, corner) order
};
ConformalRefinementSurface prepareConformalRefinement(const TriangleMesh& surface, int threads = 0);

// `prepared` is prepareConformalRefinement of `surface`. `preconditioner` must hold a factorization
// of a Laplacian-like SPD matrix on the surface's vertex graph whose rows of `pinned` are
// identity; those vertices do not move. `sphere` holds unit vectors, updated in place.
ConformalRefinementResult refineSphericalConformalMap(const TriangleMesh& surface,
                                                      const ConformalRefinementSurface& prepared,
                                                      const SurfaceSpdSolver& preconditioner,
                                                      const std::vector<int>& pinned, std::vector<Vec3>& sphere,
                                                      const ConformalRefinementOptions& options = {},
                                                      const Progress& progress = {});

// E_C of the map (see above), with the cotangent weights of `surface`.
double sphericalConformalEnergy(const TriangleMesh& surface, const std::vector<Vec3>& sphere);

}  // namespace ms
