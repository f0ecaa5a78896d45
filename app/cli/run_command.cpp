// morphosphere-cli run: the whole correspondence pipeline of a project (conformal maps, spherical
// Procrustes, sphere LDDMM, icosphere remeshes) and the shape analysis, into one output folder.
#include <cstdio>
#include <string>

#include "app/cli/cli_support.h"
#include "app/cli/commands.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/shape_analysis_stage.h"
#include "core/project/project.h"
#include "viz/io/mesh_loader.h"

namespace ms::cli {
namespace {

constexpr const char* kUsage =
    "usage: morphosphere-cli run PROJECT.json --out DIR [--skip-invalid] [--overwrite] [--workers N] [--quiet]\n"
    "\n"
    "Maps every specimen to the sphere, aligns the landmark images (spherical Procrustes), matches them\n"
    "onto the consensus by a diffeomorphism of the sphere (LDDMM) and resamples every surface on the\n"
    "icosphere of settings.sampling_level, then analyses the remeshes (unit volume, Procrustes, PCA,\n"
    "group means, comparison of settings.compare or the first two groups, TPS). Writes DIR/spheres/,\n"
    "DIR/remesh/, DIR/pca/, DIR/means/, DIR/compare/, DIR/consensus.csv, DIR/semilandmarks.csv,\n"
    "DIR/landmarks_aligned.csv and DIR/report.json; DIR appears only when the whole run succeeded.\n"
    "  --out DIR        the output folder (new or empty)\n"
    "  --skip-invalid   leave out invalid specimens instead of stopping (also settings.skip_invalid)\n"
    "  --overwrite      replace a non-empty DIR\n"
    "  --workers N      threads over specimens (default 2)\n"
    "  --quiet          no progress on stderr\n";

}  // namespace

int runRun(const Args& args) {
  const Arguments arguments(args, {"--help", "--quiet", "--skip-invalid", "--overwrite"}, {"--out", "--workers"});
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
  options.loadMesh = ms::viz::anyFormatLoader();
  if (arguments.has("--skip-invalid")) options.skipInvalid = true;
  options.overwrite = arguments.has("--overwrite");
  options.workers = static_cast<int>(workers);
  options.analysis = shapeAnalysisStage(project.settings);
  const CorrespondenceRun run = runCorrespondencePipeline(project, out, options, stderrProgress(arguments.has("--quiet")));

  for (const SkippedSpecimen& s : run.skipped) {
    std::fprintf(stderr, "skipped %s:\n", s.id.c_str());
    for (const std::string& r : s.reasons) std::fprintf(stderr, "  %s\n", r.c_str());
  }
  const auto& totals = run.report["totals"];
  std::printf("Wrote %s: %zu specimens (%zu skipped), max landmark error %.3g rad, %d folded triangles, %.2f s.\n",
              run.outputDir.string().c_str(), run.specimens.size(), run.skipped.size(),
              totals["max_landmark_residual_rad"].get<double>(), totals["folded_triangles"].get<int>(),
              totals["seconds"]["wall"].get<double>());
  return kExitOk;
}

}  // namespace ms::cli
