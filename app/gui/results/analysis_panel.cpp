#include "app/gui/results/analysis_panel.h"

#include <QCheckBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QVBoxLayout>
#include <fstream>

#include "app/gui/project_document.h"
#include "app/gui/results/run_report_rows.h"
#include "core/common/errors.h"

namespace ms::gui {
namespace {

QString number(const std::optional<double>& value, char format, int precision) {
  return value ? QString::number(*value, format, precision) : QString();
}

}  // namespace

AnalysisPanel::AnalysisPanel(QWidget* parent) : QWidget(parent) {
  projectLabel_ = new QLabel(tr("No project open: open one with File > Open Project."));
  projectLabel_->setWordWrap(true);
  outputEdit_ = new QLineEdit;
  outputEdit_->setPlaceholderText(tr("a new or empty folder"));
  auto* browse = new QPushButton(tr("Browse…"));
  connect(browse, &QPushButton::clicked, this, [this] {
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Results Folder"), outputEdit_->text());
    if (!dir.isEmpty()) outputEdit_->setText(dir);
  });
  auto* outputRow = new QHBoxLayout;
  outputRow->addWidget(outputEdit_, 1);
  outputRow->addWidget(browse);
  levelSpin_ = new QSpinBox;
  levelSpin_->setRange(0, 8);
  levelSpin_->setValue(7);
  levelSpin_->setToolTip(tr("Icosphere level of the consistent remesh: 10·4^L + 2 vertices (7: 163,842)."));
  overwriteBox_ = new QCheckBox(tr("Replace an existing results folder"));
  overwriteBox_->setToolTip(tr("The old folder is replaced only once the new run has finished."));
  runButton_ = new QPushButton(tr("Run Analysis"));
  runButton_->setObjectName(QStringLiteral("runAnalysisButton"));
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->setObjectName(QStringLiteral("cancelAnalysisButton"));
  cancelButton_->setEnabled(false);
  // Level, replace and the buttons on one line, progress and stage on the next: the dock stays low
  // enough for the 3D view on a 1366 x 768 screen.
  auto* settingsRow = new QHBoxLayout;
  settingsRow->addWidget(levelSpin_);
  settingsRow->addSpacing(12);
  settingsRow->addWidget(overwriteBox_);
  settingsRow->addStretch(1);
  settingsRow->addWidget(runButton_);
  settingsRow->addWidget(cancelButton_);
  progress_ = new QProgressBar;
  progress_->setRange(0, 1000);
  progress_->setFormat(QStringLiteral("%p%"));
  stageLabel_ = new QLabel(tr("Not running."));
  stageLabel_->setObjectName(QStringLiteral("analysisStage"));
  stageLabel_->setWordWrap(true);
  stageLabel_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  table_ = new QTableWidget(0, 8);
  table_->setObjectName(QStringLiteral("runReportTable"));
  table_->setHorizontalHeaderLabels({tr("Specimen"), tr("Group"), tr("Status"), tr("Landmark error (rad)"),
                                     tr("Folds"), tr("Angle dist. (°)"), tr("Area dist."), tr("Time (s)")});
  table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table_->verticalHeader()->hide();
  table_->verticalHeader()->setDefaultSectionSize(table_->fontMetrics().height() + 6);
  table_->setAlternatingRowColors(true);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setWordWrap(false);
  table_->setMinimumHeight(3 * table_->fontMetrics().height());

  progress_->setMaximumWidth(260);
  auto* progressRow = new QHBoxLayout;
  progressRow->addWidget(progress_, 1);
  progressRow->addWidget(stageLabel_, 3);
  auto* form = new QFormLayout;
  form->setVerticalSpacing(4);
  form->addRow(tr("Project:"), projectLabel_);
  form->addRow(tr("Output folder:"), outputRow);
  form->addRow(tr("Sampling level:"), settingsRow);
  auto* layout = new QVBoxLayout(this);
  layout->setSpacing(4);
  layout->addLayout(form);
  layout->addLayout(progressRow);
  layout->addWidget(table_, 1);

  connect(runButton_, &QPushButton::clicked, this, &AnalysisPanel::startRun);
  connect(cancelButton_, &QPushButton::clicked, &run_, &AnalysisRun::cancel);
  connect(cancelButton_, &QPushButton::clicked, this, [this] { stageLabel_->setText(tr("Cancelling…")); });
  connect(&run_, &AnalysisRun::progressed, this, [this](double fraction, const QString& stage) {
    progress_->setValue(static_cast<int>(fraction * 1000.0));
    stageLabel_->setText(stage);
  });
  connect(&run_, &AnalysisRun::finished, this, [this](const QString& dir, bool partial, const QString& summary) {
    setRunning(false);
    if (document_ != nullptr) document_->setAnalysis(run_.analysis());
    progress_->setValue(1000);
    stageLabel_->setText((partial ? tr("Finished with failures: ") : tr("Finished: ")) + summary +
                         tr(". Largest event-loop gap %1 ms.").arg(largestGapMs_, 0, 'f', 0));
    showReport(dir);
    emit resultsReady(dir);
  });
  connect(&run_, &AnalysisRun::failed, this, [this](const QString& message) {
    setRunning(false);
    progress_->setValue(0);
    stageLabel_->setText(tr("The run failed; no results folder was written.\n%1").arg(message));
    emit runFailed(message);
  });
  connect(&run_, &AnalysisRun::cancelled, this, [this] {
    setRunning(false);
    progress_->setValue(0);
    stageLabel_->setText(tr("Cancelled after %1 s; no results folder was written.")
                             .arg(run_.lastCancelSeconds().value_or(0.0), 0, 'f', 2));
  });
  heartbeat_.setInterval(10);
  connect(&heartbeat_, &QTimer::timeout, this, &AnalysisPanel::onHeartbeat);
}

void AnalysisPanel::setProjectFile(const QString& path) {
  projectFile_ = path;
  if (!path.isEmpty() && outputEdit_->text().isEmpty())
    outputEdit_->setText(QFileInfo(path).absolutePath() + QStringLiteral("/results"));
  showSource();
}

void AnalysisPanel::setDocument(ProjectDocument* document) {
  document_ = document;
  if (document_ == nullptr) return;
  const auto update = [this] {
    const std::filesystem::path file = document_->file();
    if (!file.empty()) setProjectFile(QString::fromStdString(file.string()));
    else showSource();
  };
  connect(document_, &ProjectDocument::fileChanged, this, update);
  connect(&document_->undoStack(), &QUndoStack::cleanChanged, this, [this] { showSource(); });
  update();
}

void AnalysisPanel::showSource() {
  if (document_ != nullptr) {
    const int count = document_->specimens().count();
    projectLabel_->setText(count == 0 ? tr("No specimens yet: open a project or add meshes.")
                                      : tr("%1 as it is in the window (%2 specimens%3)")
                                            .arg(document_->displayName())
                                            .arg(count)
                                            .arg(document_->isModified() ? tr(", unsaved edits included") : QString()));
    return;
  }
  projectLabel_->setText(projectFile_.isEmpty() ? tr("No project open: open one with File > Open Project.") : projectFile_);
}

void AnalysisPanel::setOutputFolder(const QString& path) { outputEdit_->setText(path); }
void AnalysisPanel::setSamplingLevel(int level) { levelSpin_->setValue(level); }

void AnalysisPanel::startRun() {
  if (run_.running()) return;
  const bool fromDocument = document_ != nullptr && document_->specimens().count() > 0;
  if (!fromDocument && projectFile_.isEmpty()) {
    stageLabel_->setText(tr("Open a project first (File > Open Project)."));
    return;
  }
  if (outputEdit_->text().trimmed().isEmpty()) {
    stageLabel_->setText(tr("Choose an output folder."));
    return;
  }
  AnalysisRunRequest request;
  if (fromDocument) request = analysisRequestFromDocument(*document_);
  else request.projectFile = projectFile_.toStdString();
  request.outputDir = outputEdit_->text().trimmed().toStdString();
  request.samplingLevel = levelSpin_->value();
  request.overwrite = overwriteBox_->isChecked();
  table_->setRowCount(0);
  largestGapMs_ = 0.0;
  sinceBeat_.start();
  heartbeat_.start();
  run_.start(request);
  setRunning(true);
  stageLabel_->setText(tr("Starting…"));
}

void AnalysisPanel::setRunning(bool running) {
  runButton_->setEnabled(!running);
  cancelButton_->setEnabled(running);
  outputEdit_->setEnabled(!running);
  levelSpin_->setEnabled(!running);
  overwriteBox_->setEnabled(!running);
  if (!running) heartbeat_.stop();
}

void AnalysisPanel::onHeartbeat() {
  largestGapMs_ = std::max(largestGapMs_, static_cast<double>(sinceBeat_.nsecsElapsed()) * 1e-6);
  sinceBeat_.restart();
}

void AnalysisPanel::showReport(const QString& resultsFolder) {
  std::ifstream in((resultsFolder + QStringLiteral("/report.json")).toStdString());
  std::vector<RunReportRow> rows;
  try {
    rows = runReportRows(nlohmann::json::parse(in));
  } catch (const std::exception& e) {
    stageLabel_->setText(tr("Cannot show the run report: %1").arg(QString::fromStdString(e.what())));
    return;
  }
  table_->setRowCount(static_cast<int>(rows.size()));
  for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
    const RunReportRow& row = rows[r];
    const QStringList cells = {QString::fromStdString(row.id),
                               QString::fromStdString(row.group),
                               QString::fromStdString(row.status),
                               number(row.landmarkErrorRad, 'g', 3),
                               row.foldedTriangles ? QString::number(*row.foldedTriangles) : QString(),
                               number(row.angleDistortionDeg, 'f', 2),
                               number(row.areaDistortion, 'f', 3),
                               number(row.seconds, 'f', 2)};
    for (int c = 0; c < cells.size(); ++c) {
      auto* item = new QTableWidgetItem(cells[c]);
      if (!row.message.empty()) item->setToolTip(QString::fromStdString(row.message));
      if (c >= 3) item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      table_->setItem(r, c, item);
    }
  }
}

}  // namespace ms::gui
