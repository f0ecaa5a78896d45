#include "app/gui/results/analysis_run.h"

#include <mutex>
#include <string>

#include "app/gui/results/run_report_rows.h"
#include "core/common/errors.h"
#include "core/common/progress.h"
#include "core/pipeline/correspondence_pipeline.h"
#include "core/pipeline/shape_analysis_stage.h"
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
};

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
    try {
      Project project = loadProject(request.projectFile);
      if (request.samplingLevel) project.settings.samplingLevel = *request.samplingLevel;
      CorrespondencePipelineOptions options;
      options.loadMesh = viz::anyFormatLoader();
      options.overwrite = request.overwrite;
      options.workers = request.workers;
      options.analysis = shapeAnalysisStage(project.settings);
      const CorrespondenceRun run = runCorrespondencePipeline(project, request.outputDir, options, progress);
      end = Shared::End::Finished;
      outputDir = run.outputDir.string();
      partial = !run.complete();
      summary = runReportSummary(run.report);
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
