#include "tests/correspondence_bench/correspondence_measure.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <unistd.h>

#include "core/analysis/thin_plate_spline.h"
#include "core/common/errors.h"
#include "core/common/parallel_for.h"
#include "core/io/mesh_io.h"
#include "core/landmarks/landmark_io.h"

namespace ms::bench {
namespace fs = std::filesystem;
namespace {

std::string landmarkName(int index) {
  char name[16];
  std::snprintf(name, sizeof name, "L%02d", index + 1);
  return name;
}

// The ordered pairs (k, l), k != l, of specimens that have a remesh.
template <class Body>
void forEachPair(const std::vector<const TriangleMesh*>& remeshes, Body&& body) {
  for (std::size_t k = 0; k < remeshes.size(); ++k)
    for (std::size_t l = 0; l < remeshes.size(); ++l)
      if (k != l && remeshes[k] != nullptr && remeshes[l] != nullptr) body(static_cast<int>(k), static_cast<int>(l));
}

// body(j) for j in [0, count) on the hardware's threads; each j writes only its own slot, so the
// result does not depend on the thread count.
template <class Body>
void forEachPoint(std::size_t count, Body&& body) {
  parallelForChunks(static_cast<std::int64_t>(count), hardwareThreadCount(), [&](std::int64_t begin, std::int64_t end, std::int64_t) {
    for (std::int64_t j = begin; j < end; ++j) body(static_cast<std::size_t>(j));
  }, 1024);
}

}  // namespace

Project writePopulationProject(const CorrespondencePopulation& population, int landmarkCount,
                               const fs::path& folder, const ProjectSettings& settings) {
  if (landmarkCount < 1 || landmarkCount > static_cast<int>(population.landmarkVertices.size()))
    throw InvalidInputError("The population has " + std::to_string(population.landmarkVertices.size()) +
                            " landmarks; " + std::to_string(landmarkCount) + " were asked for.");
  fs::create_directories(folder / "surfaces");
  const fs::path landmarkFolder = folder / ("landmarks-" + std::to_string(landmarkCount));
  fs::create_directories(landmarkFolder);
  Project project;
  project.file = folder / ("project-" + std::to_string(landmarkCount) + ".json");
  project.settings = settings;
  for (int j = 0; j < landmarkCount; ++j) project.landmarks.names.push_back(landmarkName(j));
  for (const PopulationSpecimen& specimen : population.specimens) {
    const fs::path mesh = folder / "surfaces" / (specimen.id + ".ply");
    if (!fs::exists(mesh)) writePly(mesh, specimen.surface);
    LandmarkList landmarks;
    for (int j = 0; j < landmarkCount; ++j) landmarks.push_back({landmarkName(j), specimen.landmarks[static_cast<std::size_t>(j)]});
    const fs::path landmarkFile = landmarkFolder / (specimen.id + ".csv");
    writeLandmarksCsv(landmarkFile, landmarks);
    project.specimens.push_back({specimen.id, mesh, "", landmarkFile});
  }
  saveProject(project, project.file);
  return project;
}

std::vector<double> runCorrespondenceErrors(const CorrespondencePopulation& population,
                                            const std::vector<const TriangleMesh*>& remeshes) {
  std::vector<double> errors;
  forEachPair(remeshes, [&](int k, int l) {
    const TriangleMesh& from = *remeshes[static_cast<std::size_t>(k)];
    const TriangleMesh& to = *remeshes[static_cast<std::size_t>(l)];
    const std::size_t offset = errors.size();
    errors.resize(offset + from.vertices.size());
    forEachPoint(from.vertices.size(), [&](std::size_t j) {
      errors[offset + j] = (population.trueCorrespondentOnSurface(k, from.vertices[j], l) - to.vertices[j]).norm();
    });
  });
  return errors;
}

BaselineErrors thinPlateSplineErrors(const CorrespondencePopulation& population, int landmarkCount,
                                     const std::vector<const TriangleMesh*>& remeshes) {
  BaselineErrors errors;
  const auto firstLandmarks = [&](int k) {
    const auto& all = population.specimens[static_cast<std::size_t>(k)].landmarks;
    return std::vector<Vec3>(all.begin(), all.begin() + landmarkCount);
  };
  forEachPair(remeshes, [&](int k, int l) {
    const ThinPlateSpline spline = fitThinPlateSpline(firstLandmarks(k), firstLandmarks(l));
    const TriangleMesh& from = *remeshes[static_cast<std::size_t>(k)];
    const TriangleBvh& target = *population.specimens[static_cast<std::size_t>(l)].surfaceTree;
    const std::size_t offset = errors.floor.size();
    errors.thinPlateSpline.resize(offset + from.vertices.size());
    errors.floor.resize(offset + from.vertices.size());
    forEachPoint(from.vertices.size(), [&](std::size_t j) {
      const Vec3& p = from.vertices[j];
      const TriangleHit truth = target.closest(population.trueCorrespondent(k, p, l));
      errors.thinPlateSpline[offset + j] = (target.closest(spline(p)).point - truth.point).norm();
      errors.floor[offset + j] = truth.distance();
    });
  });
  return errors;
}

CorrespondenceErrors summarize(const std::vector<double>& distances, double sizeDiagonal) {
  CorrespondenceErrors errors;
  errors.millimetres = summarizeDistances(distances);
  errors.meanRelative = errors.millimetres.mean / sizeDiagonal;
  errors.percentile95Relative = errors.millimetres.percentile95 / sizeDiagonal;
  return errors;
}

CorrespondenceBenchmarkResult measureCorrespondence(const CorrespondencePopulation& population,
                                                    const CorrespondenceMeasureOptions& options,
                                                    const Progress& progress) {
  const bool temporary = options.workDir.empty();
  const fs::path workDir = temporary ? fs::temp_directory_path() / ("ms_correspondence_bench_" + std::to_string(::getpid()))
                                     : options.workDir;
  if (temporary) fs::remove_all(workDir);
  fs::create_directories(workDir);
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ignored;
      if (!dir.empty()) fs::remove_all(dir, ignored);
    }
  } cleanup{temporary ? workDir : fs::path()};

  ProjectAnalysisOptions analysisOptions = options.analysis;
  analysisOptions.shapeAnalysis = false;
  if (!analysisOptions.cache) {
    ConformalMapCacheOptions cacheOptions;
    cacheOptions.folder = workDir / "conformal-map-cache";
    analysisOptions.cache = std::make_shared<ConformalMapCache>(cacheOptions);
  }

  CorrespondenceBenchmarkResult result;
  result.specimens = static_cast<int>(population.specimens.size());
  result.baseVertices = population.base.vertexCount();
  result.samplingLevel = options.settings.samplingLevel;
  result.sizeDiagonal = population.sizeDiagonal;
  const int counts = static_cast<int>(options.landmarkCounts.size());
  for (int c = 0; c < counts; ++c) {
    const int n = options.landmarkCounts[static_cast<std::size_t>(c)];
    Project project = writePopulationProject(population, n, workDir, options.settings);
    if (options.editProject) {
      options.editProject(project);
      saveProject(project, project.file);
    }
    ProjectAnalysis analysis(project, analysisOptions);
    const auto start = std::chrono::steady_clock::now();
    analysis.update(progress.sub(double(c) / counts, double(c + 1) / counts));
    LandmarkCountResult row;
    row.landmarks = n;
    row.runSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const ProjectResults& results = analysis.results();
    result.samplingVertices = results.samplingVertices;
    if (results.alignment) {
      row.kernelWidth = results.alignment->kernelWidth;
      row.kernelWidthFromSettings = results.alignment->kernelWidthFromSettings;
    }
    row.failed = results.failed;
    std::vector<const TriangleMesh*> remeshes(population.specimens.size(), nullptr);
    for (std::size_t i = 0; i < results.specimens.size(); ++i) {
      const SpecimenResults& specimen = results.specimens[i];
      if (!specimen.corresponded()) continue;
      remeshes[i] = &specimen.outputRemesh().remesh;  // the refined one with settings.refinement
      row.maxLandmarkResidualRad = std::max(row.maxLandmarkResidualRad, specimen.flow->lddmm.landmarkResidual);
      row.foldedTriangles += specimen.flow->folds.foldedTriangles;
      if (const auto& refined = specimen.refinement) {
        row.maxLandmarkResidualRad = std::max(row.maxLandmarkResidualRad, refined->landmarkResidual);
        row.foldedTriangles += refined->folds.foldedTriangles;
      }
    }
    forEachPair(remeshes, [&](int, int) { ++row.pairs; });
    row.run = summarize(runCorrespondenceErrors(population, remeshes), population.sizeDiagonal);
    const BaselineErrors baseline = thinPlateSplineErrors(population, n, remeshes);
    row.thinPlateSpline = summarize(baseline.thinPlateSpline, population.sizeDiagonal);
    row.floor = summarize(baseline.floor, population.sizeDiagonal);
    result.rows.push_back(std::move(row));
  }
  return result;
}

BenchmarkCase smallestBenchmarkCase() {
  BenchmarkCase smallest;
  smallest.population.specimens = 3;
  smallest.population.baseVertices = 10000;
  smallest.population.landmarks = 30;
  smallest.measure.landmarkCounts = {6, 30};
  smallest.measure.settings.samplingLevel = 4;
  return smallest;
}

fs::path sharedDataFile(const fs::path& relative, const fs::path& sourceDir) {
  std::vector<fs::path> roots;
  if (const char* shared = std::getenv("MORPHOSPHERE_SHARED_DATA")) roots.emplace_back(shared);
  roots.push_back(sourceDir / ".." / "shared" / "data");
  for (const fs::path& root : roots)
    if (fs::exists(root / relative)) return root / relative;
  return {};
}

std::string correspondenceTable(const CorrespondenceBenchmarkResult& result) {
  std::string table =
      "| landmarks | `run` mean | `run` 95th pct | TPS + closest point mean | TPS 95th pct | run / TPS (mean) | "
      "kernel width | floor (mean) |\n|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const LandmarkCountResult& row : result.rows) {
    std::snprintf(line, sizeof line,
                  "| %d | %.3f mm (%.2f%%) | %.3f mm (%.2f%%) | %.3f mm (%.2f%%) | %.3f mm (%.2f%%) | %.2f | %.3f%s | %.3f mm |\n",
                  row.landmarks, row.run.millimetres.mean, 100.0 * row.run.meanRelative,
                  row.run.millimetres.percentile95, 100.0 * row.run.percentile95Relative,
                  row.thinPlateSpline.millimetres.mean, 100.0 * row.thinPlateSpline.meanRelative,
                  row.thinPlateSpline.millimetres.percentile95, 100.0 * row.thinPlateSpline.percentile95Relative,
                  row.run.millimetres.mean / row.thinPlateSpline.millimetres.mean, row.kernelWidth,
                  row.kernelWidthFromSettings ? " (set)" : "", row.floor.millimetres.mean);
    table += line;
  }
  return table;
}

}  // namespace ms::bench
