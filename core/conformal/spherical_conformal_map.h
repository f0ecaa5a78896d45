#pragma once
// Spherical conformal map f: M -> S^2 of a closed genus-0 triangle mesh.
//
// Pipeline (see docs/conformal-map.md):
//  1. FLASH north-pole step (Choi, Lam & Lui, SIAM J. Imaging Sci. 8(1), 2015, Sec. 3.1): a
//     cotangent-Laplacian harmonic map into the plane with one well-shaped "big" triangle fixed,
//     then inverse stereographic projection.
//  2. FLASH south-pole step (ibid. Sec. 3.2): stereographic projection from the south pole and a
//     linear Beltrami solve that cancels the distortion left near the puncture.
//  3. Möbius zero-mass-centre normalization (Gu & Yau 2004): sum_v A_v f(v) = 0 (mobius_centring.h).
//  4. Refinement beyond FLASH: preconditioned descent of the discrete conformal energy on the
//     sphere with a fold-safe line search (conformal_refinement.h), then centring again.
#include <array>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"

namespace ms {

struct SphericalConformalMapOptions {
  // FLASH south-pole step: fraction of the vertices nearest the south pole held fixed in the
  // linear Beltrami solve. The reference code fixes 1/10 and solves for the rest; holding 9/10 fixed
  // solves only the cap around the puncture (a system of a tenth the size), and the refinement
  // reaches the same energy minimum from either start. Set 0.1 and refinementIterations = 0 to
  // reproduce FLASH.
  double southPoleFixedFraction = 0.9;
  // Refinement iterations of the conformal-energy descent (0: FLASH + centring only).
  int refinementIterations = 3;
  // The refinement stops early when an iteration lowers the conformal energy by less than this
  // fraction.
  double refinementRelativeDecrease = 1e-4;
  // Sweeps of the corner-angle descent after the refinement (angle_polish.h; 0: none).
  int anglePolishSweeps = 1;
  // Zero-mass-centre normalization: target |sum_v A_v f(v)| / sum_v A_v.
  bool centreMass = true;
  double massCentreTolerance = 1e-10;
  int massCentreMaxIterations = 100;
  // Raise negative cotangent weights where FLASH's planar harmonic map folds (the old behaviour:
  // an embedding in the plane, but more distortion); by default the folds are repaired locally.
  bool clampFoldingWeights = false;
  // Threads for the data-parallel loops (0: the hardware's). The output does not depend on it.
  int threads = 0;
};

struct ConformalQuality {
  // |angle on the sphere - angle on the surface| over every corner of every triangle, in degrees;
  // angles of the sphere mesh are those of its flat (chordal) triangles, as in FLASH.
  double angleDistortionMeanDeg = 0.0;
  double angleDistortionSdDeg = 0.0;  // standard deviation of those absolute differences
  double angleDistortionMaxDeg = 0.0;
  // Mean over triangles of |log((a_sphere / A_sphere) / (a_surface / A_surface))|.
  double areaDistortion = 0.0;
  // Triangles with det(f_a, f_b, f_c) <= 0, i.e. not counter-clockwise seen from outside.
  int foldedTriangles = 0;
  // |sum_v A_v f(v)| / sum_v A_v with A_v the barycentric vertex areas on the surface.
  double massCentreNorm = 0.0;
};

struct SphericalMapResult {
  TriangleMesh sphere;  // same vertex order and triangles as the input; unit vertices
  ConformalQuality quality;
  std::vector<std::pair<std::string, double>> stageSeconds;  // wall time per stage, in order
  double seconds = 0.0;                                      // whole computation
  std::vector<std::string> notes;  // fallbacks and anything unusual, as sentences; never silent
};

// Throws InvalidInputError when the mesh is not one closed, manifold, consistently oriented
// genus-0 surface (the message says what is wrong), NumericalError when no map could be found.
SphericalMapResult computeSphericalConformalMap(const TriangleMesh& surface,
                                                const SphericalConformalMapOptions& options = {},
                                                const Progress& progress = {});

struct ClosedSurfaceGraph;
class SurfaceSpdSolver;

// The stateful form of computeSphericalConformalMap (as geometry-central pairs one-off functions
// with solvers): the topology check (closed-surface graph) and the sparse system's fill-reducing
// ordering (symbolic analysis) are done once for a connectivity, and every map() of a surface with
// those triangles only refactorizes numerically and runs the steps. Pays where one connectivity is
// mapped repeatedly: specimens remeshed to one template, a surface mapped again after its vertices
// moved, a sweep of options. The output equals computeSphericalConformalMap's bit for bit.
class SphericalConformalMapper {
public:
  // Throws InvalidInputError when the triangles are not one closed, manifold, oriented genus-0 surface.
  explicit SphericalConformalMapper(const TriangleMesh& connectivity, SphericalConformalMapOptions options = {});
  ~SphericalConformalMapper();
  SphericalConformalMapper(const SphericalConformalMapper&) = delete;
  SphericalConformalMapper& operator=(const SphericalConformalMapper&) = delete;

  // InvalidInputError when `surface` has other triangles or a non-finite vertex; NumericalError as
  // computeSphericalConformalMap. Not safe to call from two threads at once (one mapper per thread).
  SphericalMapResult map(const TriangleMesh& surface, const Progress& progress = {});
  int mapsComputed() const { return maps_; }

private:
  std::vector<Triangle> triangles_;
  int vertexCount_ = 0;
  SphericalConformalMapOptions options_;
  std::unique_ptr<const ClosedSurfaceGraph> graph_;
  std::unique_ptr<SurfaceSpdSolver> solver_;
  int maps_ = 0;
};

// Distortion of a spherical map `sphere` (same vertex order and triangles) of `surface`.
ConformalQuality measureConformalQuality(const TriangleMesh& surface, const TriangleMesh& sphere);

// What those measures need from the surface alone, to compute ahead (as the map does while its
// solver's ordering runs on another core); the result is the same.
struct ConformalQualityReference {
  std::vector<std::array<double, 3>> cornerAngles;  // radians, corner k of each triangle
  std::vector<double> triangleAreas;
  double totalArea = 0.0;
  std::vector<double> vertexAreas;  // the mass centre's weights (vertexAreas in mobius_centring.h)
};
ConformalQualityReference conformalQualityReference(const TriangleMesh& surface);
ConformalQuality measureConformalQuality(const TriangleMesh& surface, const ConformalQualityReference& reference,
                                         const TriangleMesh& sphere);

}  // namespace ms
