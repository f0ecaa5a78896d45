#pragma once
// The correspondence error of `run` and of a landmark thin-plate spline on a population with known
// truth (correspondence_population.h; docs/correspondence.md "Correspondence benchmark").
//   truth_{k->l}(p): p's true base point evaluated on l's dense mesh, then moved to the closest
//         point of l's surface (both methods give points on the surface they were given).
//   run:  ProjectAnalysis on the specimens' surfaces and the first n landmarks; semilandmark j of
//         specimen k (remesh vertex j) should correspond to semilandmark j of specimen l. Error of
//         the pair (k, l) at j: |truth_{k->l}(r_kj) - r_lj|.
//   TPS:  the thin-plate spline on the same n landmarks from specimen k to l (Bookstein 1989),
//         r_kj warped and projected onto l's surface (closest point). Error: |that - truth_{k->l}(r_kj)|.
// Both are evaluated at the same points r_kj, over every ordered pair k != l.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/common/distance_statistics.h"
#include "core/common/progress.h"
#include "core/pipeline/project_analysis.h"
#include "core/project/project.h"
#include "tests/correspondence_bench/correspondence_population.h"

namespace ms::bench {

struct CorrespondenceMeasureOptions {
  std::vector<int> landmarkCounts{6, 12, 30, 60};
  // Settings of the project `run` gets (sampling level, kernel width, and whatever the pipeline
  // reads from the project's settings). The default sampling level is modest for speed.
  ProjectSettings settings = [] {
    ProjectSettings s;
    s.samplingLevel = 5;
    return s;
  }();
  // Options of the analysis (LDDMM options, workers, conformal map options). shapeAnalysis is
  // switched off and a conformal-map cache in workDir is set when none is given.
  ProjectAnalysisOptions analysis;
  // Called on every project before it is analysed (e.g. to set extraSettings).
  std::function<void(Project&)> editProject;
  // Where the specimens, landmark files and project files are written (kept, so a project can be
  // re-run with `morphosphere-cli run`). Empty: a fresh folder under the system's temp directory,
  // removed afterwards.
  std::filesystem::path workDir;
};

struct CorrespondenceErrors {
  DistanceStatistics millimetres;  // in the population's units (mm for brain.ply)
  double meanRelative = 0.0;       // mean / population.sizeDiagonal
  double percentile95Relative = 0.0;
};

struct LandmarkCountResult {
  int landmarks = 0;
  CorrespondenceErrors run;
  CorrespondenceErrors thinPlateSpline;
  // How far the true correspondent on l's dense mesh is from l's (remeshed) surface, where it is
  // projected to be compared: the size of the remeshing's own approximation, for scale.
  CorrespondenceErrors floor;
  double kernelWidth = 0.0;              // the LDDMM kernel width run used (chordal, unit sphere)
  bool kernelWidthFromSettings = false;
  double maxLandmarkResidualRad = 0.0;   // over specimens
  int foldedTriangles = 0;               // over specimens
  std::vector<FailedSpecimen> failed;    // specimens run could not map (left out of the errors)
  int pairs = 0;                         // ordered pairs measured
  double runSeconds = 0.0;               // wall time of ProjectAnalysis::update
};

struct CorrespondenceBenchmarkResult {
  int specimens = 0;
  int baseVertices = 0;
  int samplingLevel = 0;
  int samplingVertices = 0;
  double sizeDiagonal = 0.0;
  std::vector<LandmarkCountResult> rows;
};

// Writes the population's surfaces (PLY), the landmark files of the n-landmark set (CSV) and a
// project file for it into `folder`; returns the project (absolute paths, settings as given).
Project writePopulationProject(const CorrespondencePopulation& population, int landmarkCount,
                               const std::filesystem::path& folder, const ProjectSettings& settings);

// Errors of `r_kj` -> r_lj over every ordered pair of corresponded specimens, given the remesh of
// every specimen (same vertex count; empty: not corresponded).
std::vector<double> runCorrespondenceErrors(const CorrespondencePopulation& population,
                                            const std::vector<const TriangleMesh*>& remeshes);

// TPS + closest-point errors at the same points, with the first `landmarkCount` landmarks.
struct BaselineErrors {
  std::vector<double> thinPlateSpline;
  std::vector<double> floor;
};
BaselineErrors thinPlateSplineErrors(const CorrespondencePopulation& population, int landmarkCount,
                                     const std::vector<const TriangleMesh*>& remeshes);

CorrespondenceErrors summarize(const std::vector<double>& distances, double sizeDiagonal);

// Runs everything: per landmark count, the project through ProjectAnalysis, then both error sets.
// InvalidInputError / NumericalError of the pipeline pass through (e.g. fewer than two specimens
// mapped); a single failed specimen is listed in the row and left out.
CorrespondenceBenchmarkResult measureCorrespondence(const CorrespondencePopulation& population,
                                                    const CorrespondenceMeasureOptions& options = {},
                                                    const Progress& progress = {});

// The benchmark's smallest case, for tests: 3 specimens of the base simplified to 10,000 vertices,
// 30 landmarks, `run` at sampling level 4 with 6 and 30 of them. (At 2,000 vertices the surfaces'
// faceting, 0.4 mm, and at level 3 the refinement's coarse field keep `run` behind the spline at 30.)
struct BenchmarkCase {
  PopulationOptions population;
  CorrespondenceMeasureOptions measure;
};
BenchmarkCase smallestBenchmarkCase();

// A file of the shared real data (e.g. "conformal-benchmark/brain.ply"): looked for in
// $MORPHOSPHERE_SHARED_DATA, then in ../shared/data beside `sourceDir` (the project root); empty
// when neither has it (tests then skip).
std::filesystem::path sharedDataFile(const std::filesystem::path& relative, const std::filesystem::path& sourceDir);

// The markdown table of docs/correspondence.md.
std::string correspondenceTable(const CorrespondenceBenchmarkResult& result);

}  // namespace ms::bench
