#pragma once
// The per-specimen steps of the run pipeline (internal to core/pipeline), each a function from
// earlier results to its own result object (specimen_results.h). Errors name the specimen.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/progress.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/io/mesh_io.h"
#include "core/pipeline/conformal_map_cache.h"
#include "core/pipeline/specimen_results.h"
#include "core/project/project.h"

namespace ms::pipeline {

// Step 1: reads the mesh (and its content hash), checks its topology, reads and projects the
// landmarks. Problems are collected in input.problems (never thrown) so that every invalid
// specimen can be named at once.
void loadAndCheckSpecimen(SpecimenResults& specimen, const LandmarkTemplate& landmarkTemplate,
                          const MeshLoader& loader, const Progress& progress);

// Step 1 again after a landmark edit: positions from the surface points, and the problems of the
// landmarks (fewer than two present, coinciding ones) replace the earlier landmark problems.
void placeLandmarks(SpecimenResults& specimen, const std::vector<std::optional<SurfacePoint>>& points,
                    const LandmarkTemplate& landmarkTemplate);

// Runs one specimen's step; an InvalidInputError or NumericalError of this specimen is stored in
// specimen.failure (the step named by `stage` when it was thrown) instead of propagating.
// CancelledError, FileError and every other exception propagate (they concern the whole run).
void isolateSpecimenFailure(SpecimenResults& specimen, const std::function<void(std::string& stage)>& job);

// Hands out stateful conformal mappers (topology check and ordering done once per connectivity)
// for the connectivities that several specimens share, one per thread at a time; the others are
// mapped by the one-off function. Same output either way (SphericalConformalMapper is bit for bit
// computeSphericalConformalMap).
class SharedConnectivityMappers {
public:
  // `surfaces`: the surfaces about to be mapped; a mapper pays for a connectivity seen twice or more.
  SharedConnectivityMappers(const std::vector<const TriangleMesh*>& surfaces, SphericalConformalMapOptions options);
  ~SharedConnectivityMappers();
  // The map of `surface` (one of those given), through a mapper of its connectivity when shared.
  SphericalMapResult map(const TriangleMesh& surface, const Progress& progress);
  int mappersMade() const { return made_; }

private:
  struct Pool;
  SphericalConformalMapOptions options_;
  std::unique_ptr<Pool> pool_;
  int made_ = 0;
};

// Step 2: the spherical conformal map f_i, read from `cache` when it holds it (then stored there
// when computed), computed through `mappers` when given. Safe to run for several specimens at
// once (see docs/correspondence.md).
SpecimenConformalMap mapSpecimenToSphere(const SpecimenResults& specimen, const SphericalConformalMapOptions& options,
                                         ConformalMapCache* cache, SharedConnectivityMappers* mappers,
                                         const Progress& progress);

// The landmark images f_i(l_ij), refused when two coincide (chordal distance < 1e-9) or all lie on
// one point and its antipode (no rotation could be fitted).
std::vector<std::optional<Vec3>> landmarkImagesOnSphere(const SpecimenResults& specimen,
                                                        const std::vector<std::string>& landmarkNames);

// The inputs of step 4 for this specimen: g_i, g_i(f_i(l_ij)) and c_j of its present landmarks.
SpecimenFlow flowInputs(const SpecimenResults& specimen, const Eigen::Matrix3d& rotation,
                        const std::vector<Vec3>& consensus, double kernelWidth);

// Steps 4-5: the LDDMM d_i from flow.sources to flow.targets, h_i(M_i), the fold check
// (NumericalError if any) and the landmark residual on the piecewise-flat h_i(M_i).
void flowSpecimen(const SpecimenResults& specimen, SpecimenFlow& flow, const std::vector<std::string>& landmarkNames,
                  const SphereLddmmOptions& lddmmOptions, StageSeconds& seconds, std::string& stage,
                  const Progress& progress);

// Step 6: resampling h_i^-1 on `samplingSphere`.
SpecimenRemesh remeshSpecimen(const SpecimenResults& specimen, const TriangleMesh& samplingSphere,
                              const Progress& progress);

// The working memory of the heaviest step (the conformal map) of a mesh of `vertexCount` vertices,
// an upper estimate measured on 150k-1M-vertex meshes (docs/analysis-object.md "Memory").
std::size_t estimatedSpecimenBytes(int vertexCount);

}  // namespace ms::pipeline
