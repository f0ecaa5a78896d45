#pragma once
// Runs the `run` pipeline (core/pipeline, the same call as morphosphere-cli run) on a worker
// thread. The worker only writes its progress into a shared slot; the GUI thread polls it at 20 Hz,
// so no event storm reaches the window however often the pipeline reports. Cancel sets the
// Progress flag the pipeline checks at its safe points; the pipeline then removes its staging
// folder, so a cancelled or failed run leaves no output folder.
#include <QObject>
#include <QString>
#include <QTimer>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

namespace ms::gui {

struct AnalysisRunRequest {
  std::filesystem::path projectFile;
  std::filesystem::path outputDir;
  std::optional<int> samplingLevel;  // overrides the project's settings.sampling_level
  bool overwrite = false;            // replace an existing results folder once the new run has finished
  int workers = 2;
};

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
};

}  // namespace ms::gui
