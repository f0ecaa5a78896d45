#pragma once
// Runs the `run` pipeline (core/pipeline, the same call as morphosphere-cli run) on a worker
// thread. The worker only writes its progress into a shared slot; the GUI thread polls it at 20 Hz,
// so no event storm reaches the window however often the pipeline reports. Cancel sets the
// Progress flag the pipeline checks at its safe points; the pipeline then removes its staging
// folder, so a cancelled or failed run leaves no output folder.
//
// The run analyses the document as it is in memory (ProjectAnalysis, core/pipeline/project_analysis.h):
// its specimen list, template and settings, every placed landmark whether saved or not, and the
// surfaces the window already holds. The finished ProjectAnalysis (surfaces, maps, consensus) is
// kept for what the window does next, e.g. proposing landmarks through the consistent parameterization.
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/mesh/surface_point.h"
#include "core/mesh/triangle_mesh.h"
#include "core/project/project.h"

namespace ms {
class ProjectAnalysis;
}

namespace ms::gui {

class ProjectDocument;

struct AnalysisRunRequest {
  // What is analysed: `project` as given (in memory), or, when projectFile is set, that file as
  // the worker reads it (what `morphosphere-cli run` would read).
  Project project;
  std::filesystem::path projectFile;
  // Per specimen id, landmarks in template order (nullopt = missing) replacing its file's.
  std::map<std::string, std::vector<std::optional<SurfacePoint>>> landmarks;
  // Surfaces already in memory, by mesh path (read from disk otherwise).
  std::map<std::filesystem::path, std::shared_ptr<const TriangleMesh>> surfaces;
  // Specimens of the document left out before the run (fewer than two landmarks placed).
  std::vector<std::string> leftOut;
  std::filesystem::path outputDir;
  std::optional<int> samplingLevel;  // overrides the project's settings.sampling_level
  bool overwrite = false;            // replace an existing results folder once the new run has finished
  int workers = 2;
};

// The document's current state as a run request: every specimen with at least two placed
// landmarks (proposed ones are not used until accepted), the template and settings as edited, the
// loaded surfaces. Unsaved edits included.
AnalysisRunRequest analysisRequestFromDocument(const ProjectDocument& document);

class AnalysisRun : public QObject {
  Q_OBJECT
public:
  explicit AnalysisRun(QObject* parent = nullptr);
  ~AnalysisRun() override;  // cancels and joins a running worker

  // Starts a run; false (and nothing started) while another runs.
  bool start(const AnalysisRunRequest& request);
  bool running() const { return worker_.joinable(); }
  // Seconds from the last cancel() to the worker's end (set once cancelled() is emitted).
  std::optional<double> lastCancelSeconds() const { return lastCancelSeconds_; }
  // The analysis of the last finished run (null before one finished).
  std::shared_ptr<const ProjectAnalysis> analysis() const { return analysis_; }

public slots:
  void cancel();

signals:
  void started(const QString& outputDir);
  // fraction of the whole run in [0, 1]; stage as the pipeline names it ("conformal maps: mapped skull_03").
  void progressed(double fraction, const QString& stage);
  // The output folder exists; partial: some specimens failed or were skipped (they are in the report).
  void finished(const QString& outputDir, bool partial, const QString& summary);
  void failed(const QString& message);  // names the specimen(s) and the reason; no output folder
  void cancelled();                     // no output folder

private:
  struct Shared;
  void poll();

  std::shared_ptr<Shared> shared_;
  std::thread worker_;
  QTimer pollTimer_;
  std::chrono::steady_clock::time_point cancelRequested_;
  std::optional<double> lastCancelSeconds_;
  std::shared_ptr<const ProjectAnalysis> analysis_;
};

}  // namespace ms::gui
