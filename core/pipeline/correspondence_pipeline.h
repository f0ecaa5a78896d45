#pragma once
// The batch `run` pipeline: landmark-calibrated consistent parameterization of a whole sample
// (Specht, Lebrun & Zollikofer 2007, steps 1-6; docs/correspondence.md):
//   load + check every specimen -> landmarks projected onto the surfaces -> spherical conformal map
//   f_i -> landmark images f_i(l_ij) -> spherical Procrustes g_i and consensus c_j -> sphere LDDMM
//   d_i with d_i(g_i(f_i(l_ij))) = c_j -> h_i = d_i o g_i o f_i -> icosphere resampling.
// Outputs (written into a hidden sibling folder, renamed to `outDir` only when everything succeeded):
//   spheres/<id>.ply   h_i(M_i): the specimen's own vertices and triangles on the unit sphere
//   remesh/<id>.ply    the consistent remesh at settings.samplingLevel (icosphere connectivity)
//   consensus.csv      name,x,y,z of the consensus landmarks on the sphere
//   report.json        per specimen: conformal quality, GPA residual, LDDMM energy/residual, folds,
//                      resampling fallbacks, timings; totals (layout in docs/correspondence.md)
// The computation is ProjectAnalysis (project_analysis.h) without keeping the surfaces: each
// specimen's files are written as soon as it is remeshed, then its surface and maps are released.
#include <filesystem>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/common/progress.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/io/mesh_io.h"
#include "core/mesh/triangle_mesh.h"
#include "core/pipeline/conformal_map_cache.h"
#include "core/pipeline/specimen_results.h"
#include "core/project/project.h"

namespace ms {

// One specimen after resampling: what an analysis stage needs.
struct SpecimenCorrespondence {
  std::string id;
  std::string group;
  TriangleMesh remesh;                            // icosphere connectivity, positions on the surface
  std::vector<std::optional<Vec3>> landmarks;     // projected on the surface, template order; nullopt = missing
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // g_i of the spherical Procrustes
};

struct CorrespondenceRun {
  std::vector<std::string> landmarkNames;
  std::vector<Vec3> consensus;                   // c_j on S^2, canonically oriented
  std::vector<SpecimenCorrespondence> specimens; // the analysed ones, in project order
  std::vector<SkippedSpecimen> skipped;          // invalid specimens left out (skip_invalid)
  std::vector<FailedSpecimen> failed;            // valid specimens whose computation failed, project order
  // True when every specimen of the project is in the output (nothing skipped or failed);
  // report.json says "status": "complete" or "partial".
  bool complete() const { return skipped.empty() && failed.empty(); }
  int samplingLevel = 7;
  double kernelWidth = 0.0;
  nlohmann::json report;                         // what report.json holds
  std::filesystem::path outputDir;
};

// Called after resampling, before the output folder is committed: the place where the shape
// analysis (unit volume, Procrustes, PCA, ...) is appended. It may write more files into
// `stagingDir` and add keys to `report`; throwing aborts the run and leaves no output folder.
using AnalysisStage = std::function<void(const CorrespondenceRun& run, const std::filesystem::path& stagingDir,
                                         nlohmann::json& report, const Progress& progress)>;

struct CorrespondencePipelineOptions {
  MeshLoader loadMesh;                 // how mesh files are read; empty: ms::readMesh (PLY/OBJ/STL/OFF)
  std::optional<bool> skipInvalid;     // overrides settings.skipInvalid
  bool overwrite = false;              // replace a non-empty outDir (otherwise InvalidInputError)
  int workers = 2;                     // threads over specimens; results do not depend on it
  SphericalConformalMapOptions conformal;
  SphereLddmmOptions lddmm;            // kernelWidth is taken from settings.kernelWidth when set there
  AnalysisStage analysis;              // optional, see AnalysisStage
  // Conformal maps are read from / stored in this cache (null: always computed; `--no-cache`).
  std::shared_ptr<ConformalMapCache> cache;
  // Specimens in flight at once are limited to this estimated memory (ProjectAnalysisOptions).
  std::size_t memoryBudgetBytes = std::size_t(8) << 30;
};

// Runs the pipeline on `project` and writes `outDir`. Throws InvalidInputError naming every invalid
// specimen with its reasons (before any mapping) unless skipping. A specimen whose own computation
// fails later (conformal map, landmark images, LDDMM, folds, resampling: an InvalidInputError or
// NumericalError of that specimen) is recorded in `failed` and the others go on; the output then
// holds the survivors and report.json lists the failed ones ("status": "partial"). Fewer than two
// survivors: NumericalError (InvalidInputError if every failure was one) naming every failure.
// CancelledError, FileError and errors of the whole sample (Procrustes, analysis) stop the run.
// On any exception no `outDir` is created (an existing one is left untouched) and the staging
// folder is removed.
CorrespondenceRun runCorrespondencePipeline(const Project& project, const std::filesystem::path& outDir,
                                            const CorrespondencePipelineOptions& options = {},
                                            const Progress& progress = {});

}  // namespace ms
