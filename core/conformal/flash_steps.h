#pragma once
// The two linear steps of FLASH (Choi, Lam & Lui, "FLASH: Fast landmark aligned spherical harmonic
// parameterization for genus-0 closed brain surfaces", SIAM J. Imaging Sci. 8(1), 2015).
#include <functional>
#include <string>
#include <vector>

#include "core/conformal/closed_surface_graph.h"
#include "core/conformal/sparse_spd_solver.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct NorthPoleStepResult {
  std::vector<Vec3> sphere;          // unit vectors; the big triangle surrounds the north pole
  int bigTriangle = -1;
  bool usedTutteFallback = false;
  int clampedWeights = 0;  // non-Delaunay edges whose negative cotangent weight was raised
};

// The most regular triangle (edge lengths closest to a third of the perimeter) is punctured and
// fixed in the plane with its own shape; the rest is the harmonic map L z = 0 (cotangent Laplacian,
// Sec. 3.1, Eq. 3.3), rescaled so the north and south triangles get equal size, then lifted by the
// inverse stereographic projection. If that planar map folds (negative cotangent weights), it is
// recomputed with those weights raised to a small positive floor (clampEdgeWeights), which is an
// embedding; the refinement then works on the exact cotangent energy. When the cotangent system fails (degenerate triangles), the
// Tutte embedding (uniform weights) is used and usedTutteFallback is set. `solver` is asked for
// only once the first system is assembled (its symbolic analysis may still be running on another
// thread until then); on return it holds the factorization of that matrix (identity rows at the
// big triangle), reused by the refinement.
struct NorthPoleStepOptions {
  // Raise negative cotangent weights when the planar harmonic map folds (an embedding, but a
  // globally different map); false keeps FLASH's map and leaves its folds to a later repair.
  bool clampWeightsWhenFolded = true;
};
NorthPoleStepResult flashNorthPoleStep(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                                       const std::function<SurfaceSpdSolver&()>& solver,
                                       const NorthPoleStepOptions& options = {});

struct SouthPoleStepResult {
  int fixedVertices = 0;
  int attempts = 0;  // > 1 when more vertices had to be fixed (reported as a note)
};

// Projects from the south pole, computes the Beltrami coefficient of the planar map back to the
// surface and composes with the quasi-conformal map of that coefficient (linear Beltrami solver,
// Sec. 3.2), keeping the `fixedFraction` of vertices nearest the south pole in place; only the
// northern rest (around the puncture) is solved for, so the system is small. Updates `sphere` in
// place; throws NumericalError if no attempt gives a finite map.
SouthPoleStepResult flashSouthPoleStep(const TriangleMesh& surface, const ClosedSurfaceGraph& graph,
                                       double fixedFraction, std::vector<Vec3>& sphere);

}  // namespace ms
