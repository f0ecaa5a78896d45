// morphosphere-cli run: the whole correspondence pipeline of a project (conformal maps, spherical
// Procrustes, sphere LDDMM, icosphere remeshes) and the shape analysis, into one output folder.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "app/cli/vtk_formats.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/project/project.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli run PROJECT.json --out DIR [--skip-invalid] [--overwrite] [--workers N] [--no-cache] [--quiet]\n"
    "\n"
    "Maps every specimen to the sphere, aligns the landmark images (spherical Procrustes), matches them\n"
    "onto the consensus by a diffeomorphism of the sphere (LDDMM) and resamples every surface on the\n"
    "icosphere of settings.sampling_level, then analyses the remeshes (unit volume, Procrustes, PCA,\n"
    "group means, comparison of settings.compare or the first two groups, TPS). Writes DIR/spheres/,\n"
    "DIR/remesh/, DIR/pca/, DIR/means/, DIR/compare/, DIR/consensus.csv, DIR/semilandmarks.csv,\n"
    "DIR/landmarks_aligned.csv and DIR/report.json. DIR appears only when the run finished; a failed or\n"
    "cancelled run leaves no DIR (and an existing one untouched).\n"
    "\n"
    "Failures: invalid specimens (unreadable, not genus 0, unusable landmarks) stop the run before any\n"
    "mapping, unless --skip-invalid. A specimen whose mapping fails (conformal map, landmark matching,\n"
    "folds, resampling) is left out and the others are mapped and analysed. Skipped and failed specimens\n"
    "are listed on stdout and in report.json (\"skipped\", \"failed\" with id, stage and message,\n"
    "\"status\": \"partial\"). Exit code 0: every specimen is in DIR; 3: DIR holds a partial result;\n"
    "1: the run failed (then no DIR; e.g. fewer than two specimens could be mapped); 2: bad arguments\n"
    "or unreadable input.\n"
    "  --out DIR        the output folder (new or empty)\n"
    "  --skip-invalid   leave out invalid specimens instead of stopping (also settings.skip_invalid)\n"
    "  --overwrite      replace a non-empty DIR (only once the new run has finished)\n"
    "  --workers N      threads over specimens (default 2; fewer run at once when their meshes would\n"
    "                   need more than 8 GB together)\n"
    "  --no-cache       compute every conformal map; by default they are read from and stored in\n"
    "                   $XDG_CACHE_HOME/morphosphere/conformal-maps (~/.cache/...), at most 4 GB,\n"
    "                   keyed by the mesh's content, the map options and the program version\n"
    "  --quiet          no progress on stderr\n";

}  // namespace

int runRun(const Args& args) {
  const Arguments arguments(args, {"--help", "--quiet", "--skip-invalid", "--overwrite", "--no-cache"}, {"--out", "--workers"});
  if (arguments.has("--help")) {
    std::fputs(kUsage, stdout);
    return kExitOk;
  }
  if (arguments.positional().size() != 1) throw UsageError("expected exactly one PROJECT.json.");
  const std::string out = arguments.required("--out");
  const long workers = arguments.integer("--workers", 2);
  if (workers < 1 || workers > 64) throw UsageError("--workers needs a number from 1 to 64.");

  const Project project = loadProject(arguments.positional().front());
  CorrespondencePipelineOptions options;
  options.loadMesh = formats::anyFormatLoader();
  if (arguments.has("--skip-invalid")) options.skipInvalid = true;
  options.overwrite = arguments.has("--overwrite");
  options.workers = static_cast<int>(workers);
  options.analysis = shapeAnalysisStage(project.settings);
  if (!arguments.has("--no-cache")) options.cache = std::make_shared<ConformalMapCache>();
  const CorrespondenceRun run = runCorrespondencePipeline(project, out, options, stderrProgress(arguments.has("--quiet")));

  // Specimens that are not in the output go to stdout, before the summary, so that nobody misses
  // them; the exit code is non-zero unless every specimen of the project was mapped.
  if (!run.failed.empty()) {
    std::printf("FAILED: %zu of %zu specimens could not be mapped and are not in the output:\n", run.failed.size(),
                project.specimens.size());
    for (const FailedSpecimen& f : run.failed) std::printf("  %s [%s]: %s\n", f.id.c_str(), f.stage.c_str(), f.message.c_str());
  }
  if (!run.skipped.empty()) {
    std::printf("SKIPPED: %zu of %zu specimens are invalid and are not in the output:\n", run.skipped.size(),
                project.specimens.size());
    for (const SkippedSpecimen& s : run.skipped)
      for (const std::string& r : s.reasons) std::printf("  %s: %s\n", s.id.c_str(), r.c_str());
  }
  const auto& totals = run.report["totals"];
  std::printf("Wrote %s: %zu of %zu specimens mapped and analysed (%zu failed, %zu skipped), max landmark error %.3g rad, "
              "%d folded triangles, %.2f s.\n",
              run.outputDir.string().c_str(), run.specimens.size(), project.specimens.size(), run.failed.size(),
              run.skipped.size(), totals["max_landmark_residual_rad"].get<double>(), totals["folded_triangles"].get<int>(),
              totals["seconds"]["wall"].get<double>());
  if (!run.complete()) {
    std::printf("The result is partial (report.json: \"status\": \"partial\"); exit code %d.\n", kExitPartial);
    return kExitPartial;
  }
  return kExitOk;
}

}  // namespace ms::cli
