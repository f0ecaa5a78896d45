#pragma once
// Analysis > Run: the run's settings (project, output folder, sampling level), Run and Cancel,
// a progress bar with the pipeline's current stage and specimen, and the run report as a table
// (per specimen: landmark error, folds, distortion, time). The work runs in AnalysisRun's worker;
// a heartbeat timer records the largest gap of the GUI event loop while it runs.
#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include "app/gui/results/analysis_run.h"

class QCheckBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace ms::gui {

class ProjectDocument;

class AnalysisPanel : public QWidget {
  Q_OBJECT
public:
  explicit AnalysisPanel(QWidget* parent = nullptr);

  void setProjectFile(const QString& path);  // also proposes "<project folder>/results" as the output
  // Runs analyse this document as it is in memory (unsaved landmarks and template edits included)
  // instead of a project file, and the finished analysis is handed back to it.
  void setDocument(ProjectDocument* document);
  QString projectFile() const { return projectFile_; }
  void setOutputFolder(const QString& path);
  void setSamplingLevel(int level);
  AnalysisRun& run() { return run_; }
  // The largest interval between two heartbeats of the event loop during the last run (ms).
  double largestEventLoopGapMs() const { return largestGapMs_; }
  // Starts the gap measurement anew (e.g. after a caller blocked the loop on purpose).
  void restartEventLoopGapMeasurement() {
    largestGapMs_ = 0.0;
    sinceBeat_.restart();
  }
  // Shows report.json's rows (also for a results folder opened from disk).
  void showReport(const QString& resultsFolder);

public slots:
  void startRun();

signals:
  void resultsReady(const QString& outputDir);  // a finished run (complete or partial)
  void runFailed(const QString& message);

private:
  void setRunning(bool running);
  void onHeartbeat();

  void showSource();

  QString projectFile_;
  ProjectDocument* document_ = nullptr;
  AnalysisRun run_;
  QLabel* projectLabel_ = nullptr;
  QLineEdit* outputEdit_ = nullptr;
  QSpinBox* levelSpin_ = nullptr;
  QCheckBox* overwriteBox_ = nullptr;
  QPushButton* runButton_ = nullptr;
  QPushButton* cancelButton_ = nullptr;
  QProgressBar* progress_ = nullptr;
  QLabel* stageLabel_ = nullptr;
  QTableWidget* table_ = nullptr;
  QTimer heartbeat_;
  QElapsedTimer sinceBeat_;
  double largestGapMs_ = 0.0;
};

}  // namespace ms::gui
