#include "core/pipeline/correspondence_pipeline.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <sstream>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "core/correspondence/spherical_procrustes.h"
#include "core/mesh/icosphere.h"
#include "core/pipeline/parallel_specimens.h"
#include "core/pipeline/run_report.h"
#include "core/pipeline/specimen_stages.h"
#include "core/pipeline/staged_output_folder.h"

namespace ms {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Specimen ids become file names: refuse the ones that cannot be one.
void requireFileNameIds(const Project& project) {
  std::vector<std::string> bad;
  for (const SpecimenEntry& s : project.specimens)
    if (s.id.empty() || s.id == "." || s.id == ".." || s.id.find_first_of("/\\:*?\"<>|") != std::string::npos ||
        s.id.find('\0') != std::string::npos)
      bad.push_back("'" + s.id + "'");
  if (bad.empty()) return;
  std::string list;
  for (const std::string& b : bad) list += (list.empty() ? "" : ", ") + b;
  throw InvalidInputError("Project " + project.file.string() + ": specimen ids " + list +
                          " cannot be used as output file names (no / \\ : * ? \" < > |).");
}

std::string consensusCsv(const std::vector<std::string>& names, const std::vector<Vec3>& consensus) {
  std::ostringstream out;
  out << "name,x,y,z\n" << std::setprecision(17);
  for (size_t j = 0; j < names.size(); ++j)
    out << names[j] << ',' << consensus[j].x() << ',' << consensus[j].y() << ',' << consensus[j].z() << '\n';
  return out.str();
}

// Moves the specimens whose stage failed from `work` to `failed` (project order is kept in both),
// removes whatever they wrote into the staging folder, and refuses to go on with fewer than two.
void separateFailures(std::vector<pipeline::SpecimenWork>& work, std::vector<FailedSpecimen>& failed,
                      const fs::path& staging, const Project& project) {
  std::vector<pipeline::SpecimenWork> survivors;
  for (pipeline::SpecimenWork& w : work) {
    if (!w.failure) {
      survivors.push_back(std::move(w));
      continue;
    }
    for (const char* folder : {"spheres", "remesh"}) {
      std::error_code ignored;
      fs::remove(staging / folder / (w.entry->id + ".ply"), ignored);
    }
    failed.push_back(*w.failure);
  }
  work = std::move(survivors);
  std::sort(failed.begin(), failed.end(), [&](const FailedSpecimen& a, const FailedSpecimen& b) {
    auto index = [&](const std::string& id) {
      for (size_t i = 0; i < project.specimens.size(); ++i)
        if (project.specimens[i].id == id) return i;
      return project.specimens.size();
    };
    return index(a.id) < index(b.id);
  });
  if (work.size() >= 2) return;
  std::string message = "Project " + project.file.string() + ": " + std::to_string(work.size()) + " of " +
                        std::to_string(project.specimens.size()) +
                        " specimens could be mapped; a consensus needs at least two (nothing was written).";
  bool numerical = false;
  for (const FailedSpecimen& f : failed) {
    message += "\n  " + f.id + " (" + f.stage + "): " + f.message;
    numerical = numerical || f.numerical;
  }
  if (numerical) throw NumericalError(message);
  throw InvalidInputError(message);
}

}  // namespace

CorrespondenceRun runCorrespondencePipeline(const Project& project, const fs::path& outDir,
                                            const CorrespondencePipelineOptions& options, const Progress& progress) {
  const auto runStart = Clock::now();
  std::vector<std::pair<std::string, double>> stageSeconds;
  const bool skipInvalid = options.skipInvalid.value_or(project.settings.skipInvalid);
  const int workers = std::max(1, options.workers);
  const std::vector<std::string>& names = project.landmarks.names;
  if (project.specimens.empty()) throw InvalidInputError("Project " + project.file.string() + " has no specimens.");
  if (names.size() < 2)
    throw InvalidInputError("Project " + project.file.string() + " needs at least two landmarks in its template.");
  requireFileNameIds(project);
  const int samplingLevel = project.settings.samplingLevel;
  if (samplingLevel < 0 || samplingLevel > kMaxIcosphereLevel)
    throw InvalidInputError("Project " + project.file.string() + ": sampling_level " + std::to_string(samplingLevel) +
                            " is outside 0.." + std::to_string(kMaxIcosphereLevel) + ".");
  pipeline::StagedOutputFolder output(outDir, options.overwrite);

  // 1. Load and check every specimen; stop before any mapping unless invalid ones are skipped.
  auto start = Clock::now();
  std::vector<pipeline::SpecimenWork> all(project.specimens.size());
  for (size_t i = 0; i < all.size(); ++i) all[i].entry = &project.specimens[i];
  pipeline::forEachSpecimen(static_cast<int>(all.size()), workers, progress.sub(0.0, 0.1), "checking",
                            [&](int i, const Progress& p) { pipeline::loadAndCheckSpecimen(all[i], project.landmarks, options.loadMesh, p); });
  std::vector<SkippedSpecimen> skipped;
  std::vector<pipeline::SpecimenWork> work;
  for (pipeline::SpecimenWork& w : all) {
    if (w.problems.empty()) work.push_back(std::move(w));
    else skipped.push_back({w.entry->id, w.problems});
  }
  all.clear();
  if (!skipped.empty() && !skipInvalid) {
    std::string message = std::to_string(skipped.size()) + " of " + std::to_string(project.specimens.size()) +
                          " specimens of " + project.file.string() + " are invalid (nothing was computed):";
    for (const SkippedSpecimen& s : skipped)
      for (const std::string& r : s.reasons) message += "\n  " + s.id + ": " + r;
    message += "\nFix them, or skip them with settings.skip_invalid / --skip-invalid.";
    throw InvalidInputError(message);
  }
  if (work.size() < 2)
    throw InvalidInputError("Project " + project.file.string() + " has " + std::to_string(work.size()) +
                            " valid specimen(s); a consensus needs at least two.");
  stageSeconds.emplace_back("load_and_check", since(start));

  // 2. Spherical conformal maps f_i and the landmark images f_i(l_ij).
  start = Clock::now();
  // A specimen whose own computation fails from here on is left out and listed; the others go on.
  std::vector<FailedSpecimen> failed;
  SphericalConformalMapOptions conformal = options.conformal;
  if (workers > 1 && conformal.threads == 0) conformal.threads = 1;  // the workers already fill the cores
  pipeline::forEachSpecimen(static_cast<int>(work.size()), workers, progress.sub(0.1, 0.55), "conformal maps",
                            [&](int i, const Progress& p) {
                              pipeline::isolateSpecimenFailure(work[i], [&] {
                                pipeline::mapSpecimenToSphere(work[i], names, conformal, p);
                              });
                            });
  separateFailures(work, failed, output.staging(), project);
  stageSeconds.emplace_back("conformal_maps", since(start));

  // 3. Spherical Procrustes: rotations g_i and the canonically oriented consensus c_j.
  start = Clock::now();
  SphericalLandmarkSets sets;
  SphericalProcrustesOptions gpaOptions;
  gpaOptions.landmarkNames = names;
  for (const pipeline::SpecimenWork& w : work) {
    sets.push_back(w.sphereLandmarks);
    gpaOptions.specimenNames.push_back(w.entry->id);
  }
  const SphericalProcrustesResult gpa = alignSphericalLandmarks(sets, gpaOptions, progress.sub(0.55, 0.56));
  for (size_t i = 0; i < work.size(); ++i) {
    work[i].rotation = gpa.rotations[i];
    work[i].gpaResidual = gpa.specimenResidual[i];
  }
  stageSeconds.emplace_back("spherical_procrustes", since(start));

  // 4-6. LDDMM d_i, h_i = d_i o g_i o f_i, spheres/ and remesh/ outputs.
  start = Clock::now();
  SphereLddmmOptions lddmm = options.lddmm;
  const bool widthFromSettings = project.settings.kernelWidth.has_value();
  if (widthFromSettings) lddmm.kernelWidth = *project.settings.kernelWidth;
  const double kernelWidth =
      lddmm.kernelWidth ? *lddmm.kernelWidth : defaultSphereKernelWidth(gpa.consensus, lddmm.kernelWidthFactor);
  lddmm.kernelWidth = kernelWidth;  // one kernel for every specimen
  const TriangleMesh samplingSphere = makeIcosphere(samplingLevel);
  for (const char* folder : {"spheres", "remesh"}) {
    std::error_code ec;
    fs::create_directories(output.staging() / folder, ec);
    if (ec) throw FileError(output.staging() / folder, "cannot create the folder: " + ec.message() + ".");
  }
  pipeline::forEachSpecimen(static_cast<int>(work.size()), workers, progress.sub(0.56, 0.97), "correspondence",
                            [&](int i, const Progress& p) {
                              pipeline::isolateSpecimenFailure(work[i], [&] {
                                pipeline::correspondSpecimen(work[i], work[i].rotation, gpa.consensus, names, lddmm,
                                                             samplingSphere, output.staging(), p);
                              });
                            });
  // The consensus stays the one of every specimen that reached the Procrustes stage (report.json:
  // gpa.specimens): the survivors are still mapped onto one common target.
  separateFailures(work, failed, output.staging(), project);
  stageSeconds.emplace_back("correspondence", since(start));

  CorrespondenceRun run;
  run.landmarkNames = names;
  run.consensus = gpa.consensus;
  run.samplingLevel = samplingLevel;
  run.kernelWidth = kernelWidth;
  run.skipped = skipped;
  run.failed = failed;
  run.outputDir = output.target();
  for (size_t i = 0; i < work.size(); ++i) {
    SpecimenCorrespondence s;
    s.id = work[i].entry->id;
    s.group = work[i].entry->group;
    s.remesh = std::move(work[i].remesh);
    s.landmarks = work[i].landmarkPositions;
    s.rotation = work[i].rotation;
    run.specimens.push_back(std::move(s));
  }

  pipeline::RunFacts facts;
  facts.project = &project;
  facts.landmarkNames = names;
  facts.gpa = &gpa;
  facts.gpaSpecimens = gpaOptions.specimenNames;
  facts.kernelWidth = kernelWidth;
  facts.kernelWidthFromSettings = widthFromSettings;
  facts.samplingLevel = samplingLevel;
  facts.samplingVertices = samplingSphere.vertexCount();
  facts.workers = workers;
  facts.stageSeconds = stageSeconds;
  run.report = pipeline::buildRunReport(facts, work, skipped, failed);

  // ---- Analysis stage (shape analysis issue): appended here, on the remeshes + landmarks. ----
  if (options.analysis) {
    start = Clock::now();
    options.analysis(run, output.staging(), run.report, progress.sub(0.97, 0.995));
    run.report["totals"]["seconds"]["analysis"] = since(start);
  }

  writeTextFileAtomically(output.staging() / "consensus.csv", consensusCsv(names, gpa.consensus));
  run.report["totals"]["seconds"]["wall"] = since(runStart);
  writeTextFileAtomically(output.staging() / "report.json", run.report.dump(2) + "\n");
  progress.step(1.0, "finishing");
  output.commit();
  return run;
}

}  // namespace ms
