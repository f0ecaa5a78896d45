#include <chrono>
#include <iomanip>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/io/mesh_io.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/run_output_files.h"
#include "core/pipeline/run_report.h"
#include "core/pipeline/staged_output_folder.h"

namespace ms {
namespace pipeline {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

void createSpecimenFolders(const fs::path& staging) {
  for (const char* folder : {"spheres", "remesh"}) {
    std::error_code ec;
    fs::create_directories(staging / folder, ec);
    if (ec) throw FileError(staging / folder, "cannot create the folder: " + ec.message() + ".");
  }
}

void writeSpecimenFiles(const fs::path& staging, const SpecimenResults& specimen, StageSeconds* seconds) {
  const std::string& id = specimen.entry.id;
  auto start = Clock::now();
  TriangleMesh sphereMesh;
  sphereMesh.triangles = specimen.input.surface.triangles;
  sphereMesh.vertices = specimen.outputSphere();
  if (sphereMesh.vertices.size() != static_cast<size_t>(specimen.input.vertexCount) || sphereMesh.triangles.empty())
    throw InvalidInputError("Specimen '" + id + "': its surface on the sphere was not kept (keepSurfaces), so " +
                            "spheres/" + id + ".ply cannot be written.");
  writePly(staging / "spheres" / (id + ".ply"), sphereMesh);
  if (seconds) seconds->emplace_back("write_sphere", since(start));
  start = Clock::now();
  writePly(staging / "remesh" / (id + ".ply"), specimen.outputRemesh().remesh);
  if (seconds) seconds->emplace_back("write_remesh", since(start));
}

void writeConsensusFile(const fs::path& staging, const ProjectResults& results) {
  const std::vector<Vec3>& consensus = results.alignment->procrustes.consensus;
  std::ostringstream out;
  out << "name,x,y,z\n" << std::setprecision(17);
  for (size_t j = 0; j < results.landmarkNames.size(); ++j)
    out << results.landmarkNames[j] << ',' << consensus[j].x() << ',' << consensus[j].y() << ',' << consensus[j].z()
        << '\n';
  writeTextFileAtomically(staging / "consensus.csv", out.str());
}

}  // namespace pipeline

void writeRunOutputFolder(const ProjectResults& results, const ProjectSettings& settings, const std::filesystem::path& outDir,
                          const RunOutputOptions& options) {
  if (!results.alignment || results.corresponded().size() < 2)
    throw InvalidInputError("The analysis has no results to write yet (update() has not finished).");
  pipeline::StagedOutputFolder output(outDir, options.overwrite);
  pipeline::createSpecimenFolders(output.staging());
  for (const SpecimenResults* specimen : results.corresponded()) pipeline::writeSpecimenFiles(output.staging(), *specimen);
  nlohmann::json report = pipeline::buildRunReport(results);
  if (results.analysis) {
    writeShapeAnalysisOutputs(output.staging(), results.shapeAnalysisInput(settings), *results.analysis);
    report["analysis"] = shapeAnalysisReport(*results.analysis);
  }
  pipeline::writeConsensusFile(output.staging(), results);
  writeTextFileAtomically(output.staging() / "report.json", report.dump(2) + "\n");
  output.commit();
}

}  // namespace ms
