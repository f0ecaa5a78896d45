#include "app/gui/results/analysis_run.h"

#include <mutex>
#include <string>

#include "app/gui/project_document.h"
#include "app/gui/results/run_report_rows.h"
#include "core/common/errors.h"
#include "core/common/progress.h"
#include "core/pipeline/project_analysis.h"
#include "core/pipeline/run_report.h"
#include "core/project/project.h"
#include "viz/io/mesh_loader.h"

namespace ms::gui {

// What the worker and the GUI thread share. Everything but `cancel` is guarded by `mutex`.
struct AnalysisRun::Shared {
  std::atomic<bool> cancel{false};
  std::mutex mutex;
  double fraction = 0.0;
  std::string stage;
  bool progressChanged = false;
  enum class End { Running, Finished, Failed, Cancelled } end = End::Running;
  std::string outputDir;
  bool partial = false;
  std::string summary;
  std::string error;
  std::shared_ptr<const ProjectAnalysis> analysis;
};

namespace {

std::string joined(const std::vector<std::string>& ids) {
  std::string text;
  for (const std::string& id : ids) text += (text.empty() ? "" : ", ") + id;
  return text;
}

// The run of one request on the worker thread: ProjectAnalysis with the request's landmarks, then
// the `run` output folder (writeRunOutputFolder: staged, committed only when complete).
std::shared_ptr<ProjectAnalysis> analyse(const AnalysisRunRequest& request, const Progress& progress) {
  Project project = !request.projectFile.empty() ? loadProject(request.projectFile) : request.project;
  if (project.specimens.size() < 2 && !request.leftOut.empty())
    throw InvalidInputError(std::to_string(project.specimens.size()) +
                            " specimen(s) have at least two placed landmarks; a run needs two. Not annotated yet: " +
                            joined(request.leftOut) + ".");
  if (request.samplingLevel) project.settings.samplingLevel = *request.samplingLevel;
  ProjectAnalysisOptions options;
  const MeshLoader fromDisk = viz::anyFormatLoader();
  const auto surfaces = request.surfaces;
  options.loadMesh = [fromDisk, surfaces](const std::filesystem::path& file) {
    const auto found = surfaces.find(file);
    return found != surfaces.end() && found->second ? TriangleMesh(*found->second) : fromDisk(file);
  };
  options.workers = request.workers;
  options.keepSurfaces = true;  // the window works on with the maps and surfaces
  options.cache = std::make_shared<ConformalMapCache>();
  auto analysis = std::make_shared<ProjectAnalysis>(project, options);
  for (const auto& [id, points] : request.landmarks) analysis->setLandmarks(id, points);
  analysis->update(progress.sub(0.0, 0.96));
  progress.step(0.96, "writing the results folder");
  RunOutputOptions output;
  output.overwrite = request.overwrite;
  writeRunOutputFolder(analysis->results(), project.settings, request.outputDir, output);
  progress.step(1.0, "finishing");
  return analysis;
}

}  // namespace

AnalysisRunRequest analysisRequestFromDocument(const ProjectDocument& document) {
  AnalysisRunRequest request;
  request.project = document.project();
  request.project.specimens.clear();
  const SpecimenModel& specimens = document.specimens();
  for (int i = 0; i < specimens.count(); ++i) {
    const Specimen& s = specimens.specimen(i);
    std::vector<std::optional<SurfacePoint>> points;
    int placed = 0;
    for (const AnnotatedPoint& p : s.landmarks) {
      const bool use = p.state == PointState::Placed;
      points.push_back(use ? std::optional<SurfacePoint>(p.surface) : std::nullopt);
      placed += use;
    }
    if (placed < 2) {
      request.leftOut.push_back(s.id);
      continue;
    }
    request.project.specimens.push_back({s.id, s.meshPath, s.group, s.landmarkPath});
    request.landmarks[s.id] = std::move(points);
    if (s.mesh) request.surfaces[s.meshPath] = s.mesh;
  }
  return request;
}

AnalysisRun::AnalysisRun(QObject* parent) : QObject(parent) {
  pollTimer_.setInterval(50);
  connect(&pollTimer_, &QTimer::timeout, this, &AnalysisRun::poll);
}

AnalysisRun::~AnalysisRun() {
  if (shared_) shared_->cancel = true;
  if (worker_.joinable()) worker_.join();
}

bool AnalysisRun::start(const AnalysisRunRequest& request) {
  if (running()) return false;
  shared_ = std::make_shared<Shared>();
  lastCancelSeconds_.reset();
  worker_ = std::thread([shared = shared_, request] {
    const Progress progress(
        [shared](double fraction, const std::string& stage) {
          std::lock_guard<std::mutex> lock(shared->mutex);
          shared->fraction = fraction;
          shared->stage = stage;
          shared->progressChanged = true;
        },
        &shared->cancel);
    Shared::End end = Shared::End::Failed;
    std::string error, outputDir, summary;
    bool partial = false;
    std::shared_ptr<const ProjectAnalysis> analysis;
    try {
      analysis = analyse(request, progress);
      end = Shared::End::Finished;
      outputDir = request.outputDir.string();
      partial = !analysis->results().complete();
      summary = runReportSummary(pipeline::buildRunReport(analysis->results()));
      if (!request.leftOut.empty())
        summary += "; left out (fewer than two landmarks placed): " + joined(request.leftOut);
    } catch (const CancelledError&) {
      end = Shared::End::Cancelled;
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::lock_guard<std::mutex> lock(shared->mutex);
    shared->end = end;
    shared->error = error;
    shared->outputDir = outputDir;
    shared->partial = partial;
    shared->summary = summary;
    shared->analysis = std::move(analysis);
  });
  pollTimer_.start();
  emit started(QString::fromStdString(request.outputDir.string()));
  return true;
}

void AnalysisRun::cancel() {
  if (!running() || shared_->cancel) return;
  cancelRequested_ = std::chrono::steady_clock::now();
  shared_->cancel = true;
}

void AnalysisRun::poll() {
  double fraction = 0.0;
  std::string stage;
  bool changed = false;
  Shared::End end;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    changed = shared_->progressChanged;
    shared_->progressChanged = false;
    fraction = shared_->fraction;
    stage = shared_->stage;
    end = shared_->end;
  }
  if (changed && end == Shared::End::Running) emit progressed(fraction, QString::fromStdString(stage));
  if (end == Shared::End::Running) return;
  // The worker has stored its end and is about to return: joining takes no time.
  worker_.join();
  pollTimer_.stop();
  const Shared& s = *shared_;
  switch (end) {
    case Shared::End::Finished:
      analysis_ = s.analysis;
      emit finished(QString::fromStdString(s.outputDir), s.partial, QString::fromStdString(s.summary));
      break;
    case Shared::End::Cancelled:
      lastCancelSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - cancelRequested_).count();
      emit cancelled();
      break;
    default:
      emit failed(QString::fromStdString(s.error));
      break;
  }
}

}  // namespace ms::gui
