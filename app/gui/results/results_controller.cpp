#include "app/gui/results/results_controller.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMainWindow>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSettings>
#include <QStatusBar>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>

#include "app/gui/results/analysis_panel.h"
#include "app/gui/results/export_figure_dialog.h"
#include "app/gui/results/results_window.h"
#include "app/gui/scene_widget.h"
#include "core/common/errors.h"
#include "core/common/progress.h"

namespace ms::gui {
namespace {

constexpr int kRecentFolders = 8;
const QString kRecentKey = QStringLiteral("results/recentFolders");
const QString kLastExportKey = QStringLiteral("results/lastExportFolder");
const QString kGeometryKey = QStringLiteral("results/windowGeometry");
const QString kStateKey = QStringLiteral("results/windowState");

QStringList recentFolders() { return QSettings().value(kRecentKey).toStringList(); }

void rememberFolder(const QString& folder) {
  QStringList list = recentFolders();
  const QString absolute = QDir(folder).absolutePath();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kRecentFolders) list.removeLast();
  QSettings().setValue(kRecentKey, list);
}

}  // namespace

ResultsController::ResultsController(QMainWindow& window) : QObject(&window), window_(window) {
  panel_ = new AnalysisPanel;
  dock_ = new QDockWidget(tr("Analysis"), &window);
  dock_->setObjectName(QStringLiteral("analysis"));
  dock_->setWidget(panel_);
  dock_->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
  window.addDockWidget(Qt::BottomDockWidgetArea, dock_);  // the wide report table reads best below the view
  dock_->hide();
  results_ = new ResultsWindow(&window);
  results_->setWindowFlag(Qt::Window);
  results_->resize(1200, 720);
  QSettings settings;
  results_->restoreGeometry(settings.value(kGeometryKey).toByteArray());
  results_->restoreState(settings.value(kStateKey).toByteArray());
  connect(panel_, &AnalysisPanel::resultsReady, this, [this](const QString& dir) { openResults(dir); });
  connect(panel_, &AnalysisPanel::runFailed, this,
          [this](const QString& message) { report(tr("The analysis failed"), message); });
  buildMenus();
}

ResultsController::~ResultsController() {
  QSettings settings;
  settings.setValue(kGeometryKey, results_->saveGeometry());
  settings.setValue(kStateKey, results_->saveState());
}

void ResultsController::setProjectFile(const QString& path) { panel_->setProjectFile(path); }

void ResultsController::report(const QString& title, const QString& message) {
  if (batch_) {
    std::fprintf(stderr, "morphosphere: %s: %s\n", title.toLocal8Bit().constData(), message.toLocal8Bit().constData());
    return;
  }
  QMessageBox::critical(&window_, title, message);
}

bool ResultsController::openResults(const QString& folder) {
  try {
    results_->openFolder(folder);
  } catch (const std::exception& e) {
    report(tr("Cannot open the results"), QString::fromStdString(e.what()));
    return false;
  }
  panel_->showReport(folder);
  rememberFolder(folder);
  rebuildRecentMenu();
  results_->show();
  results_->raise();
  return true;
}

QString ResultsController::askSavePath(const QString& title, const QString& filter, const QString& suffix) {
  QSettings settings;
  const QString folder = settings.value(kLastExportKey, QDir::homePath()).toString();
  QString path = QFileDialog::getSaveFileName(results_, title, folder, filter);
  if (path.isEmpty()) return path;
  if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + suffix;
  settings.setValue(kLastExportKey, QFileInfo(path).absolutePath());
  return path;
}

void ResultsController::buildMenus() {
  QMenuBar* bar = window_.menuBar();
  QAction* before = nullptr;
  for (QAction* a : bar->actions())
    if (a->text().remove(QLatin1Char('&')) == tr("Help")) before = a;
  auto* analysis = new QMenu(tr("&Analysis"), bar);
  bar->insertMenu(before, analysis);
  QAction* run = analysis->addAction(tr("&Run Analysis…"));
  run->setObjectName(QStringLiteral("actionRunAnalysis"));
  run->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
  connect(run, &QAction::triggered, this, [this] {
    dock_->show();
    dock_->raise();
    // A third of the window at most: the 3D view stays the main thing on a small screen.
    window_.resizeDocks({dock_}, {std::max(220, window_.height() / 3)}, Qt::Vertical);
  });
  QAction* cancel = analysis->addAction(tr("&Cancel Analysis"));
  connect(cancel, &QAction::triggered, &panel_->run(), &AnalysisRun::cancel);
  analysis->addSeparator();
  QAction* open = analysis->addAction(tr("&Open Results Folder…"));
  open->setObjectName(QStringLiteral("actionOpenResults"));
  connect(open, &QAction::triggered, this, [this] {
    QSettings settings;
    const QStringList recent = recentFolders();
    const QString dir = QFileDialog::getExistingDirectory(&window_, tr("Open Results Folder"),
                                                          recent.isEmpty() ? QDir::homePath() : recent.front());
    if (!dir.isEmpty()) openResults(dir);
  });
  recentMenu_ = analysis->addMenu(tr("Recent Results"));
  rebuildRecentMenu();
  QAction* show = analysis->addAction(tr("Show Results &Window"));
  connect(show, &QAction::triggered, this, [this] {
    results_->show();
    results_->raise();
  });

  // The results window's own menu: exports of what it shows.
  QMenu* file = results_->menuBar()->addMenu(tr("&Export"));
  QAction* figure = file->addAction(tr("&Figure…"));
  figure->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  connect(figure, &QAction::triggered, this, [this] {
    if (!results_->hasResults()) return;
    QSettings settings;
    FigureRequest initial;
    initial.path = settings.value(kLastExportKey, QDir::homePath()).toString() + QStringLiteral("/figure.png");
    initial.width = settings.value(QStringLiteral("results/figureWidth"), 1600).toInt();
    initial.height = settings.value(QStringLiteral("results/figureHeight"), 1200).toInt();
    ExportFigureDialog dialog(initial, results_->tpsView().isVisible(), results_->hasPca(), results_);
    if (dialog.exec() != QDialog::Accepted) return;
    const FigureRequest request = dialog.request();
    settings.setValue(kLastExportKey, QFileInfo(request.path).absolutePath());
    settings.setValue(QStringLiteral("results/figureWidth"), request.width);
    settings.setValue(QStringLiteral("results/figureHeight"), request.height);
    try {
      results_->exportFigure(request);
      results_->statusBar()->showMessage(tr("Wrote %1").arg(request.path), 5000);
    } catch (const std::exception& e) {
      report(tr("Cannot export the figure"), QString::fromStdString(e.what()));
    }
  });
  QAction* animation = file->addAction(tr("Morph &Animation (PNG frames and video)…"));
  connect(animation, &QAction::triggered, this, [this] {
    if (!results_->hasResults()) return;
    const QString dir = QFileDialog::getExistingDirectory(results_, tr("New or Empty Folder for the Morph Animation"),
                                                          QSettings().value(kLastExportKey).toString());
    if (dir.isEmpty()) return;
    bool ok = false;
    const int frames = QInputDialog::getInt(results_, tr("Morph Animation"), tr("Frames from t = 0 to t = 1:"), 31, 2,
                                            1000, 1, &ok);
    if (!ok) return;
    exportMorphAnimation(dir, frames);
  });
  file->addSeparator();
  QAction* scores = file->addAction(tr("PCA &Scores (CSV)…"));
  connect(scores, &QAction::triggered, this, [this] {
    const QString path = askSavePath(tr("Export PCA Scores"), tr("CSV files (*.csv)"), QStringLiteral("csv"));
    if (path.isEmpty()) return;
    try {
      results_->exportScoresCsv(path);
    } catch (const std::exception& e) {
      report(tr("Cannot export the scores"), QString::fromStdString(e.what()));
    }
  });
  QAction* surface = file->addAction(tr("Shown &Surface (PLY)…"));
  connect(surface, &QAction::triggered, this, [this] {
    const QString path = askSavePath(tr("Export Shown Surface"), tr("PLY files (*.ply)"), QStringLiteral("ply"));
    if (path.isEmpty()) return;
    try {
      results_->exportShownSurfacePly(path);
    } catch (const std::exception& e) {
      report(tr("Cannot export the surface"), QString::fromStdString(e.what()));
    }
  });
}

ResultsController::AnimationExport ResultsController::exportMorphAnimation(const QString& folder, int frames) {
  QProgressDialog dialog(tr("Writing the morph animation…"), tr("Cancel"), 0, frames, results_);
  dialog.setWindowTitle(tr("Morph Animation"));
  dialog.setWindowModality(Qt::WindowModal);
  dialog.setMinimumDuration(0);
  dialog.setAutoClose(false);  // closed with the export, at "frame N of N"
  dialog.setAutoReset(false);
  std::atomic<bool> cancel{false};
  connect(&dialog, &QProgressDialog::canceled, this, [&cancel] { cancel = true; });
  dialog.setValue(0);
  dialog.show();  // before the first frame, which also builds the scene
  QCoreApplication::processEvents();
  // Called on the GUI thread after each frame: show it, let the window repaint and Cancel be clicked.
  const ms::Progress progress(
      [&](double fraction, const std::string& stage) {
        dialog.setLabelText(tr("Writing the morph animation: %1").arg(QString::fromStdString(stage)));
        dialog.setValue(static_cast<int>(std::lround(fraction * frames)));
        QCoreApplication::processEvents();
      },
      &cancel);
  const bool wasPlaying = results_->playing();
  results_->setPlaying(false);  // the window's own morph stands still while the frames are rendered
  AnimationExport outcome = AnimationExport::Failed;
  try {
    const auto written = results_->exportMorphAnimation(folder, frames, 1280, 960, progress);
    results_->statusBar()->showMessage(
        tr("Wrote %1 files (%2 frames and the video) to %3").arg(written.size()).arg(frames).arg(folder), 5000);
    outcome = AnimationExport::Written;
  } catch (const CancelledError&) {
    results_->statusBar()->showMessage(tr("Animation export cancelled"), 5000);
    outcome = AnimationExport::Cancelled;
  } catch (const std::exception& e) {
    dialog.hide();  // the error box alone
    report(tr("Cannot export the animation"), QString::fromStdString(e.what()));
  }
  results_->setPlaying(wasPlaying);
  return outcome;
}

void ResultsController::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = recentFolders();
  recentMenu_->setEnabled(!recent.isEmpty());
  for (const QString& folder : recent) {
    QAction* a = recentMenu_->addAction(folder);
    connect(a, &QAction::triggered, this, [this, folder] { openResults(folder); });
  }
}

}  // namespace ms::gui
