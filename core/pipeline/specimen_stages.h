#pragma once
// The per-specimen stages of the run pipeline (internal to core/pipeline).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/common/progress.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/mesh/sphere_folds.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_projection.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/project/project.h"

namespace ms::pipeline {

struct SpecimenWork {
  const SpecimenEntry* entry = nullptr;
  // Stage 1: loading and checking.
  TriangleMesh surface;
  std::vector<std::optional<SurfacePoint>> landmarkPoints;  // template order
  std::vector<std::optional<Vec3>> landmarkPositions;      // on the surface
  double landmarkProjectionMaxDistance = 0.0;
  std::vector<std::string> warnings;
  std::vector<std::string> problems;  // non-empty: the specimen is invalid
  // Stages 2-6: the stage running now (for the failure report) and the failure, if any.
  std::string stage;
  std::optional<FailedSpecimen> failure;
  // Stage 2: conformal map f_i and landmark images f_i(l_ij).
  std::vector<Vec3> sphere;
  ConformalQuality conformalQuality;
  std::vector<std::string> conformalNotes;
  std::vector<std::optional<Vec3>> sphereLandmarks;
  // Stage 3: spherical Procrustes (this specimen's rotation g_i and residual).
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double gpaResidual = 0.0;
  // Stages 4-6: d_i, folds, resampling.
  SphereLddmmResult lddmm;             // the flow itself is dropped after use
  double meshLandmarkResidual = 0.0;   // landmark images on the piecewise-flat h_i(M_i) vs c_j (rad)
  SphereFoldReport folds;
  int resamplingFallbacks = 0;
  double resamplingMaxFallbackDistance = 0.0;
  int resamplingSkippedTriangles = 0;
  TriangleMesh remesh;
  std::vector<std::pair<std::string, double>> seconds;  // stage -> wall time
};

// Loads the mesh, checks its topology, reads and projects the landmarks. Problems are collected in
// work.problems (never thrown) so that every invalid specimen can be named at once.
void loadAndCheckSpecimen(SpecimenWork& work, const LandmarkTemplate& landmarkTemplate, const MeshLoader& loader,
                          const Progress& progress);

// Runs one specimen's stage job; an InvalidInputError or NumericalError of this specimen is stored
// in work.failure (stage: work.stage) instead of propagating. CancelledError, FileError and every
// other exception propagate (they concern the whole run).
void isolateSpecimenFailure(SpecimenWork& work, const std::function<void()>& job);

// Spherical conformal map and the landmark images on the sphere (refused when two images coincide,
// chordal distance < 1e-9: no rotation or diffeomorphism could separate them). Safe to run for several specimens
// at once (CHOLMOD with the reference BLAS keeps no shared state; see docs/correspondence.md).
void mapSpecimenToSphere(SpecimenWork& work, const std::vector<std::string>& landmarkNames,
                         const SphericalConformalMapOptions& options, const Progress& progress);

// The LDDMM d_i onto `consensus`, the fold check (NumericalError if any), spheres/<id>.ply,
// resampling onto `samplingSphere` and remesh/<id>.ply, all under `stagingDir`.
void correspondSpecimen(SpecimenWork& work, const Eigen::Matrix3d& rotation, const std::vector<Vec3>& consensus,
                        const std::vector<std::string>& landmarkNames, const SphereLddmmOptions& lddmmOptions,
                        const TriangleMesh& samplingSphere, const std::filesystem::path& stagingDir,
                        const Progress& progress);

}  // namespace ms::pipeline
