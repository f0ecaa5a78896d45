#include "core/pipeline/shape_analysis_stage.h"

#include "core/common/errors.h"

namespace ms {

ShapeAnalysisInput shapeAnalysisInput(const CorrespondenceRun& run, const ProjectSettings& settings) {
  ShapeAnalysisInput input;
  input.landmarkNames = run.landmarkNames;
  for (const SpecimenCorrespondence& specimen : run.specimens) {
    input.ids.push_back(specimen.id);
    input.groups.push_back(specimen.group);
    input.landmarks.push_back(specimen.landmarks);
  }
  // Streamed from the run's remeshes, one copy at a time (they share the icosphere's triangles).
  if (!run.specimens.empty()) {
    const TriangleMesh& first = run.specimens.front().remesh;
    input.streamed = StreamedRemeshes{first.triangles, first.vertexCount(),
                                      [&run](std::size_t i) { return run.specimens.at(i).remesh.vertices; }};
  }
  setComparison(input, settings);
  return input;
}

void setComparison(ShapeAnalysisInput& input, const ProjectSettings& settings) {
  if (settings.compareFrom.has_value() != settings.compareTo.has_value())
    throw InvalidInputError("settings.compare needs both \"from\" and \"to\" groups.");
  if (settings.compareFrom) input.compare = ComparePair{*settings.compareFrom, *settings.compareTo};
}

AnalysisStage shapeAnalysisStage(const ProjectSettings& settings, const ShapeAnalysisOptions& options) {
  return [settings, options](const CorrespondenceRun& run, const std::filesystem::path& stagingDir,
                             nlohmann::json& report, const Progress& progress) {
    const ShapeAnalysisInput input = shapeAnalysisInput(run, settings);
    const ShapeAnalysisResult result = analyzeShapes(input, options, progress.sub(0.0, 0.8));
    progress.step(0.8, "writing the shape analysis");
    writeShapeAnalysisOutputs(stagingDir, input, result);
    report["analysis"] = shapeAnalysisReport(result);
    progress.step(1.0, "shape analysis done");
  };
}

}  // namespace ms
