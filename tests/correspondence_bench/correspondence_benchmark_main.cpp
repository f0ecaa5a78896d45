// correspondence-benchmark: makes a population with known correspondence from a real surface,
// runs `run` (ProjectAnalysis) and the TPS + closest-point baseline on it at several landmark
// counts and prints the table of docs/correspondence.md (optionally writing it there).
//
//   correspondence-benchmark [--base MESH] [--specimens N] [--base-vertices V] [--level L]
//       [--landmarks 6,12,30,60] [--seed S] [--lipschitz X] [--affine A] [--kernel-width W]
//       [--workers N] [--keep DIR] [--write-doc docs/correspondence.md]
//       [--kernel-selection cross_validation|nearest_neighbour_rule] [--refinement ITERATIONS]
// --lipschitz 0 --affine 0 gives specimens of one shape that differ only by their triangulation.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "tests/correspondence_bench/correspondence_measure.h"

namespace {
namespace fs = std::filesystem;
using namespace ms;
using namespace ms::bench;

constexpr const char* kTableBegin = "<!-- correspondence-benchmark-table: written by correspondence-benchmark -->";
constexpr const char* kTableEnd = "<!-- /correspondence-benchmark-table -->";

void usage() {
  std::cerr << "usage: correspondence-benchmark [--base MESH] [--specimens N] [--base-vertices V] [--level L]\n"
               "         [--landmarks 6,12,30,60] [--seed S] [--lipschitz X] [--affine A] [--kernel-width W]\n"
               "         [--workers N] [--keep DIR] [--write-doc docs/correspondence.md]\n"
               "         [--kernel-selection cross_validation|nearest_neighbour_rule] [--refinement ITERATIONS]\n";
}

std::vector<int> parseCounts(const std::string& text) {
  std::vector<int> counts;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) counts.push_back(std::stoi(item));
  return counts;
}

// Replaces the block between the markers (or appends it) and saves atomically.
void writeTableIntoDoc(const fs::path& doc, const std::string& block) {
  std::string text = readWholeFile(doc);
  const std::size_t begin = text.find(kTableBegin);
  const std::size_t end = text.find(kTableEnd);
  const std::string replacement = std::string(kTableBegin) + "\n" + block + kTableEnd;
  if (begin != std::string::npos && end != std::string::npos && end > begin)
    text.replace(begin, end + std::string(kTableEnd).size() - begin, replacement);
  else
    text += "\n" + replacement + "\n";
  writeTextFileAtomically(doc, text);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path basePath = sharedDataFile("conformal-benchmark/brain.ply", MORPHOSPHERE_SOURCE_DIR);
  PopulationOptions population;
  CorrespondenceMeasureOptions measure;
  fs::path doc;
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      if (i + 1 >= argc) {
        usage();
        return 2;
      }
      const std::string value = argv[++i];
      if (arg == "--base") basePath = value;
      else if (arg == "--specimens") population.specimens = std::stoi(value);
      else if (arg == "--base-vertices") population.baseVertices = std::stoi(value);
      else if (arg == "--level") measure.settings.samplingLevel = std::stoi(value);
      else if (arg == "--landmarks") measure.landmarkCounts = parseCounts(value);
      else if (arg == "--seed") population.seed = std::stoull(value);
      else if (arg == "--lipschitz") population.deformation.lipschitzPerScale = std::stod(value);
      else if (arg == "--affine") population.deformation.affineStrength = std::stod(value);
      else if (arg == "--kernel-width") measure.settings.kernelWidth = std::stod(value);
      else if (arg == "--kernel-selection" && (value == "cross_validation" || value == "nearest_neighbour_rule"))
        measure.settings.kernelSelection = value == "cross_validation"
                                               ? ProjectSettings::KernelSelection::CrossValidation
                                               : ProjectSettings::KernelSelection::NearestNeighbourRule;
      else if (arg == "--refinement") measure.settings.refinementIterations = std::stoi(value);
      else if (arg == "--workers") measure.analysis.workers = std::stoi(value);
      else if (arg == "--keep") measure.workDir = value;
      else if (arg == "--write-doc") doc = value;
      else {
        usage();
        return 2;
      }
    }
  } catch (const std::exception&) {
    usage();
    return 2;
  }
  int largest = 0;
  for (const int n : measure.landmarkCounts) largest = std::max(largest, n);
  population.landmarks = largest;
  if (basePath.empty()) {
    std::cerr << "correspondence-benchmark: no base surface: ../shared/data/conformal-benchmark/brain.ply is absent "
                 "(set MORPHOSPHERE_SHARED_DATA or pass --base MESH)\n";
    return 2;
  }
  try {
    const auto start = std::chrono::steady_clock::now();
    const TriangleMesh base = readMesh(basePath);
    const CorrespondencePopulation made = makePopulation(base, population);
    const double generateSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "population: %d specimens from %s (%d -> %d vertices), size (mean bounding-box diagonal) %.2f, %.1f s\n",
                 population.specimens, basePath.filename().string().c_str(), base.vertexCount(), made.base.vertexCount(),
                 made.sizeDiagonal, generateSeconds);
    const CorrespondenceBenchmarkResult result = measureCorrespondence(made, measure);
    for (const LandmarkCountResult& row : result.rows) {
      std::fprintf(stderr, "%d landmarks: run %.1f s, %d pairs, kernel width %.4f, max landmark residual %.2e rad, %d folds, %zu failed\n",
                   row.landmarks, row.runSeconds, row.pairs, row.kernelWidth, row.maxLandmarkResidualRad,
                   row.foldedTriangles, row.failed.size());
      for (const FailedSpecimen& failed : row.failed)
        std::fprintf(stderr, "  failed %s (%s): %s\n", failed.id.c_str(), failed.stage.c_str(), failed.message.c_str());
    }
    std::string scales;
    for (const double s : population.deformation.scales) scales += (scales.empty() ? "" : " / ") + std::to_string(s).substr(0, 5);
    const std::string refinement = measure.settings.refinementIterations > 0
                                       ? "refinement " + std::to_string(measure.settings.refinementIterations) + " iterations"
                                       : "no refinement";
    char header[1024];
    std::snprintf(header, sizeof header,
                  "Population: %d specimens from `%s` simplified to %d vertices (seed %llu): linear part I + A "
                  "(|A_ij| <= %.2f), then Gaussian-bump fields of widths %s x the diagonal, %d bumps each, "
                  "Lipschitz %.2f each; each specimen remeshed independently (edge length x 1 +- %.2f). "
                  "`run` at sampling level %d (%d semilandmarks), kernel width %s (%s), %s; %d ordered pairs; "
                  "size = mean bounding-box diagonal %.1f mm.\n\n",
                  result.specimens, basePath.filename().string().c_str(), result.baseVertices,
                  static_cast<unsigned long long>(population.seed), population.deformation.affineStrength,
                  scales.c_str(), population.deformation.bumpsPerScale, population.deformation.lipschitzPerScale,
                  population.edgeJitter, result.samplingLevel, result.samplingVertices,
                  measure.settings.kernelWidth ? "as set" : "by default",
                  measure.settings.kernelWidth ? "settings.kernel_width"
                  : measure.settings.kernelSelection == ProjectSettings::KernelSelection::NearestNeighbourRule
                      ? "nearest_neighbour_rule"
                      : "cross_validation",
                  refinement.c_str(), result.rows.empty() ? 0 : result.rows.front().pairs, result.sizeDiagonal);
    const std::string block = std::string(header) + correspondenceTable(result);
    std::cout << block;
    if (!doc.empty()) writeTableIntoDoc(doc, block);
  } catch (const Error& error) {
    std::cerr << "correspondence-benchmark: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
