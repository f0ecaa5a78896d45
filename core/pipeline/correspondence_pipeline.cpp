#include "core/pipeline/correspondence_pipeline.h"

#include <chrono>

#include "core/common/atomic_file.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/run_output_files.h"
#include "core/pipeline/run_report.h"
#include "core/pipeline/staged_output_folder.h"

namespace ms {

CorrespondenceRun runCorrespondencePipeline(const Project& project, const std::filesystem::path& outDir,
                                            const CorrespondencePipelineOptions& options, const Progress& progress) {
  const auto runStart = std::chrono::steady_clock::now();
  ProjectAnalysisOptions analysisOptions;
  analysisOptions.loadMesh = options.loadMesh;
  analysisOptions.skipInvalid = options.skipInvalid;
  analysisOptions.workers = options.workers;
  analysisOptions.memoryBudgetBytes = options.memoryBudgetBytes;
  analysisOptions.conformal = options.conformal;
  analysisOptions.lddmm = options.lddmm;
  analysisOptions.shapeAnalysis = false;  // options.analysis, on the CorrespondenceRun below
  analysisOptions.cache = options.cache;
  analysisOptions.keepSurfaces = false;
  // Streaming: a specimen's files are written when it is remeshed, then its surface is released.
  std::filesystem::path staging;
  analysisOptions.onSpecimenRemeshed = [&staging](SpecimenResults& s) {
    pipeline::writeSpecimenFiles(staging, s, &s.seconds);
  };
  ProjectAnalysis analysis(project, analysisOptions);  // refuses an unusable project before any file is made
  pipeline::StagedOutputFolder output(outDir, options.overwrite);
  staging = output.staging();
  pipeline::createSpecimenFolders(staging);
  analysis.update(progress.sub(0.0, 0.97));
  ProjectResults results = analysis.takeResults();

  CorrespondenceRun run;
  run.landmarkNames = results.landmarkNames;
  run.consensus = results.alignment->procrustes.consensus;
  run.skipped = results.skipped;
  run.failed = results.failed;
  run.samplingLevel = results.samplingLevel;
  run.kernelWidth = results.alignment->kernelWidth;
  run.outputDir = output.target();
  run.report = pipeline::buildRunReport(results);
  for (SpecimenResults& s : results.specimens) {
    if (!s.corresponded()) continue;
    SpecimenCorrespondence c;
    c.id = s.entry.id;
    c.group = s.entry.group;
    c.remesh = s.refinement ? std::move(s.refinement->remesh.remesh) : std::move(s.remesh->remesh);
    c.landmarks = s.input.landmarkPositions;
    c.rotation = s.flow->rotation;
    run.specimens.push_back(std::move(c));
  }

  if (options.analysis) {
    const auto start = std::chrono::steady_clock::now();
    options.analysis(run, output.staging(), run.report, progress.sub(0.97, 0.995));
    run.report["totals"]["seconds"]["analysis"] =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  pipeline::writeConsensusFile(output.staging(), results);
  run.report["totals"]["seconds"]["wall"] =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - runStart).count();
  writeTextFileAtomically(output.staging() / "report.json", run.report.dump(2) + "\n");
  progress.step(1.0, "finishing");
  output.commit();
  return run;
}

}  // namespace ms
