#pragma once
// The results of one project kept in memory, re-computed step by step where an edit changed an
// input (docs/analysis-object.md). Typical use in an interactive program:
//
//   ProjectAnalysis analysis(project, options);
//   analysis.update(progress);                       // first full run (conformal maps from the cache)
//   ... analysis.results().analysis->pca ...
//   analysis.moveLandmark("chimp_03", 4, point);     // cheap: marks what depends on it stale
//   analysis.update(progress);                       // consensus, changed flows + remeshes, shape analysis
//   writeRunOutputFolder(analysis.results(), out, {.overwrite = true});   // today's `run` folder
//
// Dependency rules (what an edit makes stale; update() re-runs exactly that):
//   moveLandmark / setLandmarks of specimen i: its landmark images, the spherical Procrustes and the
//       consensus, then every flow whose rotation, sources, targets or kernel width changed (in
//       practice all of them, since the consensus moves), their remeshes, the shape analysis.
//       Never a conformal map.
//   addSpecimen: that specimen's load, check and conformal map (cache first), then as above.
//   removeSpecimen: drops its results; Procrustes, flows that changed, shape analysis.
//   setSettings: sampling level -> every remesh; kernel width -> every flow; compare -> shape analysis.
// Results equal a full run from scratch bit for bit (tests/pipeline/test_project_analysis.cpp).
//
// Threads: the object is not thread-safe; call everything from one thread (a GUI calls update()
// on a worker thread and reads results() only after it returned). update() uses options.workers
// threads inside. Cancel through the Progress: CancelledError leaves the object consistent (the
// finished steps are kept, the rest stays stale) and a later update() goes on from there.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/analysis/shape_analysis.h"
#include "core/common/progress.h"
#include "core/conformal/spherical_conformal_map.h"
#include "core/correspondence/sphere_lddmm.h"
#include "core/io/mesh_io.h"
#include "core/pipeline/conformal_map_cache.h"
#include "core/pipeline/specimen_results.h"
#include "core/project/project.h"

namespace ms {

struct ProjectAnalysisOptions {
  MeshLoader loadMesh;              // how mesh files are read; empty: ms::readMesh (PLY/OBJ/STL/OFF)
  std::optional<bool> skipInvalid;  // overrides settings.skipInvalid
  int workers = 2;                  // threads over specimens; results do not depend on it
  // At most this many bytes of specimens in flight at once (estimated from their vertex counts,
  // docs/analysis-object.md "Memory"): two 1M-vertex specimens fit in the default 8 GB. One
  // specimen always runs, whatever its size.
  std::size_t memoryBudgetBytes = std::size_t(8) << 30;
  SphericalConformalMapOptions conformal;
  SphereLddmmOptions lddmm;         // kernelWidth is taken from settings.kernelWidth when set there
  bool shapeAnalysis = true;        // step 7 (unit volume, Procrustes, PCA, means, comparison)
  ShapeAnalysisOptions analysis;
  // Conformal maps are looked up here before being computed, and stored after; null: no cache.
  std::shared_ptr<ConformalMapCache> cache;
  // false (batch `run`): each specimen's surface, map and h_i(M_i) are released once it is
  // remeshed and handed to onSpecimenRemeshed, so memory stays bounded on large samples; the
  // object can then not re-run flows (update() after an edit throws InvalidInputError).
  bool keepSurfaces = true;
  // Called (on a worker thread, one specimen at a time per thread) when a specimen is remeshed,
  // before anything is released: the batch run writes spheres/<id>.ply and remesh/<id>.ply here
  // (and adds its write times to specimen.seconds).
  std::function<void(SpecimenResults& specimen)> onSpecimenRemeshed;
};

// Every result of the project, in project order.
struct ProjectResults {
  std::filesystem::path projectFile;
  std::vector<std::string> landmarkNames;
  LandmarkTemplate landmarkTemplate;  // names, descriptions, midplane flags, directions (report.json)
  int samplingLevel = 7;
  int samplingVertices = 0;
  int workers = 1;
  int refinementIterations = 0;                // settings.refinement of these results (0: off)
  std::vector<SpecimenResults> specimens;      // every specimen of the project, project order
  std::vector<SkippedSpecimen> skipped;        // invalid ones left out (skip_invalid)
  std::vector<FailedSpecimen> failed;          // valid ones whose computation failed, project order
  std::optional<SampleAlignment> alignment;    // spherical Procrustes + consensus of the sample
  std::optional<ShapeAnalysisResult> analysis; // step 7 (when options.shapeAnalysis)
  StageSeconds stageSeconds;                   // report.json totals.seconds of the last update

  // True when every specimen of the project is in the output (nothing skipped or failed).
  bool complete() const { return skipped.empty() && failed.empty(); }
  // The specimens in the output (corresponded()), project order.
  std::vector<const SpecimenResults*> corresponded() const;
  // The shape analysis' input: groups, landmarks, and the corresponded remeshes streamed from these
  // results (so it reads them, and must be used while they stay as they are).
  ShapeAnalysisInput shapeAnalysisInput(const ProjectSettings& settings) const;
};

// How many times each step ran (in the last update, or since construction).
struct StepCounts {
  int loads = 0;            // mesh read + topology check + landmark projection
  int conformalMaps = 0;    // computed (not from the cache)
  int cachedMaps = 0;       // read from the cache
  int landmarkImages = 0;
  int alignments = 0;       // spherical Procrustes of the sample
  int flows = 0;            // LDDMM shooting + flow of the surface + fold check
  int remeshes = 0;
  int shapeAnalyses = 0;
};

class ProjectAnalysis {
public:
  // Nothing is computed until update(). Throws InvalidInputError for a project that cannot be
  // analysed at all (no specimens, fewer than two landmarks, ids that are no file names, sampling
  // level out of range).
  explicit ProjectAnalysis(Project project, ProjectAnalysisOptions options = {});
  ~ProjectAnalysis();
  ProjectAnalysis(const ProjectAnalysis&) = delete;
  ProjectAnalysis& operator=(const ProjectAnalysis&) = delete;

  // Brings every result up to date. The errors are those of `run`: InvalidInputError naming every
  // invalid specimen (unless skipping), NumericalError / InvalidInputError when fewer than two
  // specimens survive, CancelledError, FileError. A specimen whose own step fails is recorded in
  // results().failed and the others go on.
  void update(const Progress& progress = {});

  // Edits. Each only marks what depends on it stale (cheap); update() recomputes.
  // landmarkIndex is in template order; nullopt marks the landmark missing. InvalidInputError for
  // an unknown id, an index out of range or a point that is not on the specimen's surface. Before
  // the specimen is loaded (a new analysis, an added specimen), the landmarks are kept and replace
  // the file's when it is read; a point off the surface then makes the specimen invalid.
  void moveLandmark(const std::string& specimenId, int landmarkIndex, const std::optional<SurfacePoint>& point);
  void setLandmarks(const std::string& specimenId, const std::vector<std::optional<SurfacePoint>>& points);
  // A new specimen (its files are read by the next update()); InvalidInputError for a duplicate id.
  void addSpecimen(const SpecimenEntry& entry);
  void removeSpecimen(const std::string& specimenId);
  void setSettings(const ProjectSettings& settings);

  const Project& project() const { return project_; }
  const ProjectResults& results() const { return results_; }
  // Moves the results out (a batch run hands them on without a copy); the object must then be
  // discarded.
  ProjectResults takeResults() { return std::move(results_); }
  // True when update() has nothing left to do.
  bool upToDate() const;
  StepCounts lastUpdateCounts() const { return lastCounts_; }
  StepCounts totalCounts() const { return totalCounts_; }

private:
  struct State;
  struct Update;
  friend struct Update;
  Project project_;
  ProjectAnalysisOptions options_;
  ProjectResults results_;
  std::unique_ptr<State> state_;
  StepCounts lastCounts_, totalCounts_;
};

struct RunOutputOptions {
  bool overwrite = false;  // replace a non-empty folder (otherwise InvalidInputError)
};

// Writes today's `run` output folder from the results (docs/correspondence.md "Outputs"):
// spheres/, remesh/, consensus.csv, report.json and the shape analysis' files, into a staging
// folder renamed to `outDir` only when everything is written. Needs results kept with
// keepSurfaces (spheres/ is written from the flows' h_i(M_i)).
void writeRunOutputFolder(const ProjectResults& results, const ProjectSettings& settings,
                          const std::filesystem::path& outDir, const RunOutputOptions& options = {});

}  // namespace ms
