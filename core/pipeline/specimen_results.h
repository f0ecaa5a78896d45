#pragma once
// The result objects of the run pipeline, one per step of the method (Specht, Lebrun & Zollikofer
// 2007, steps 1-7; docs/correspondence.md, docs/analysis-object.md). Each step reads only results
// of earlier steps, so a step is re-run exactly when one of its inputs changed:
//   SpecimenInput       mesh read and checked, landmarks projected onto it       (mesh file, landmarks)
//   SpecimenConformalMap  f_i: M_i -> S^2 and its quality                          (mesh only)
//   landmark images       f_i(l_ij) on S^2                                         (map, landmarks)
//   SampleAlignment      spherical Procrustes g_i and consensus c_j, kernel width (every landmark image)
//   SpecimenFlow        LDDMM d_i onto c_j and h_i(M_i) = d_i(g_i(f_i(M_i)))     (g_i, c_j, kernel, images)
//   SpecimenRemesh      h_i^-1 resampled on the icosphere                         (flow)
//   ShapeAnalysisResult unit volume, Procrustes, PCA, means, comparison           (every remesh + landmarks)
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/kernel_selection.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/mesh/sphere_folds.h"
#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"
#include "core/project/project.h"

namespace ms {

// A specimen left out before mapping: its mesh or landmarks are unusable.
struct SkippedSpecimen {
  std::string id;
  std::vector<std::string> reasons;  // sentences
};

// A valid specimen whose computation failed (its map, its landmark matching, ...): left out of the
// output, while the others are still mapped (docs/correspondence.md, "Failures").
struct FailedSpecimen {
  std::string id;
  std::string stage;    // "conformal_map", "landmark_images", "lddmm", "folds" or "resampling"
  std::string message;  // the error's sentence(s)
  bool numerical = true;  // NumericalError (else InvalidInputError)
};

// Wall time per named stage, in order (report.json "seconds").
using StageSeconds = std::vector<std::pair<std::string, double>>;

// Step 1: the mesh as read and checked, the landmarks on it.
struct SpecimenInput {
  TriangleMesh surface;  // emptied by a batch run once the specimen is remeshed (see keepSurfaces)
  int vertexCount = 0;   // of the surface, kept when the surface is dropped
  std::vector<std::optional<SurfacePoint>> landmarkPoints;  // template order; nullopt = missing
  std::vector<std::optional<Vec3>> landmarkPositions;      // evaluateSurfacePoint of landmarkPoints
  double landmarkProjectionMaxDistance = 0.0;              // how far the file's landmarks moved onto the surface
  std::vector<std::string> warnings;
  std::vector<std::string> meshProblems;  // unreadable, not a closed genus-0 surface
  std::vector<std::string> problems;      // meshProblems, then the landmarks'; non-empty: invalid (skipped)
};

// Step 2: the spherical conformal map f_i (same vertex order as the surface).
struct SpecimenConformalMap {
  std::vector<Vec3> sphere;  // f_i(v), unit vectors
  ConformalQuality quality;
  std::vector<std::string> notes;
  bool fromCache = false;    // read from the conformal-map cache instead of computed
};

// Step 3 (sample): spherical Procrustes of every mapped specimen's landmark images.
struct SampleAlignment {
  SphericalProcrustesResult procrustes;  // rotations[k] belongs to specimenIds[k]
  std::vector<std::string> specimenIds;  // the specimens the consensus was computed from
  double kernelWidth = 0.0;              // the one LDDMM kernel width of every specimen
  bool kernelWidthFromSettings = false;
  std::string kernelWidthSource;         // report.json kernel.width_source
  std::optional<KernelSelection> kernelSelection;  // when chosen from the data
};

// Step 4-5: the landmark-matching diffeomorphism d_i and the specimen's surface on the sphere.
struct SpecimenFlow {
  // What the flow was computed from: it is current while these equal the sample's (bit for bit).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // g_i
  std::vector<Vec3> sources;   // g_i(f_i(l_ij)), present landmarks only
  std::vector<Vec3> targets;   // c_j of the same landmarks
  double kernelWidth = 0.0;
  SphereLddmmResult lddmm;     // energy, residual, steps; the recorded flow field is dropped
  std::vector<Vec3> mapped;    // h_i(v) = d_i(g_i(f_i(v))) (spheres/<id>.ply); emptied by a batch run
  SphereFoldReport folds;
  double meshLandmarkResidual = 0.0;  // landmark images on the piecewise-flat h_i(M_i) vs c_j (rad)
};

// Step 6: the consistent remesh on the icosphere of settings.samplingLevel.
struct SpecimenRemesh {
  TriangleMesh remesh;  // icosphere connectivity, positions on the specimen's surface
  int fallbackPoints = 0;
  double maxFallbackDistance = 0.0;
  int skippedSphereTriangles = 0;
};

// Optional step 6b (settings.refinement): the group-wise sliding of the remesh vertices on the
// specimen's sphere (groupwise_refinement.h). The flow and remesh above stay the unrefined ones,
// so the refinement can be re-run from them; the output uses these.
struct SpecimenRefinement {
  std::vector<Vec3> mapped;          // h_i'(M_i) = psi_i^-1(h_i(M_i)); emptied by a batch run
  SpecimenRemesh remesh;             // resampled from `mapped`
  SphereFoldReport folds;            // of h_i' against g_i(f_i(M_i)), as SpecimenFlow::folds
  double landmarkResidual = 0.0;     // the exact landmark images moved by the refinement vs c_j (rad)
  double meshLandmarkResidual = 0.0; // as SpecimenFlow::meshLandmarkResidual, on h_i'(M_i)
  std::vector<double> distanceToMean;  // per iteration before its step, then after the last (specimen units)
  std::vector<std::pair<double, double>> bendingEnergy;  // per iteration: against its mean, before and after its step
  int acceptedSteps = 0;
};

// Everything known about one specimen of the project. Steps that have not run (or whose inputs
// changed since) are empty; `failure` is set when one of its steps failed.
struct SpecimenResults {
  SpecimenEntry entry;
  std::string meshHash;  // content hash of the mesh (hex), the conformal map's cache key part
  SpecimenInput input;
  std::optional<SpecimenConformalMap> map;
  std::vector<std::optional<Vec3>> sphereLandmarks;  // f_i(l_ij), template order (with the map)
  std::optional<SpecimenFlow> flow;
  std::optional<SpecimenRemesh> remesh;
  std::optional<SpecimenRefinement> refinement;  // settings.refinement only
  double procrustesResidual = 0.0;  // this specimen's mean geodesic distance to the consensus (rad)
  std::optional<FailedSpecimen> failure;
  StageSeconds seconds;  // stage -> wall time of the last time each step ran

  bool valid() const { return input.problems.empty(); }
  // In the output: valid, not failed, and remeshed.
  bool corresponded() const { return valid() && !failure && remesh.has_value(); }
  // What the output holds: the refined remesh and h_i(M_i) when refined, the flow's otherwise.
  const SpecimenRemesh& outputRemesh() const { return refinement ? refinement->remesh : *remesh; }
  const std::vector<Vec3>& outputSphere() const { return refinement ? refinement->mapped : flow->mapped; }
};

}  // namespace ms
