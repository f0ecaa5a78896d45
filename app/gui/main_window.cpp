#include "app/gui/main_window.h"

#include <algorithm>
#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QShowEvent>
#include <QTimer>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QHeaderView>
#include <QKeySequence>
#include <QLocale>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QUndoStack>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/gui/about_dialog.h"
#include "app/gui/annotation_actions.h"
#include "app/gui/check_report_html.h"
#include "app/gui/prepare_reaction.h"
#include "app/gui/reactions.h"
#include "app/gui/specimen_commands.h"
#include "app/gui/specimen_loading.h"
#include "core/common/errors.h"

namespace ms::gui {
namespace {

// A dark slate gradient: bone-coloured surfaces and white labels read well on it.
const viz::Rgb kBackgroundBottom{0.13, 0.15, 0.19};
const viz::Rgb kBackgroundTop{0.36, 0.39, 0.46};

QString joinSentences(const std::vector<std::string>& sentences) {
  QStringList list;
  for (const std::string& s : sentences) list << QString::fromStdString(s);
  return list.join(QStringLiteral("\n\n"));
}

}  // namespace

MainWindow::MainWindow(bool batch, QWidget* parent) : QMainWindow(parent), batch_(batch) {
  setAcceptDrops(true);
  scene_ = new SceneWidget(this);
  scene_->view().setBackground(kBackgroundBottom, kBackgroundTop);
  scene_->view().setOrientationAxesVisible(true);
  setCentralWidget(scene_);
  context_ = std::make_unique<AppContext>(AppContext{
      document_, selection_, *scene_, tasks_, this,
      [this](const QString& title, const QString& message) { reportError(title, message); },
      [this](const QString& message) { statusBar()->showMessage(message, 10000); },
      [this](const QStringList& files) { openFiles(files); }, [this] { return lastFolder_; }});
  annotation_ = std::make_unique<AnnotationController>(*context_);
  autosave_ = std::make_unique<AutosaveController>(document_);
  connect(autosave_.get(), &AutosaveController::failed, this,
          [this](const QString& message) { statusBar()->showMessage(tr("Recovery file not written: %1").arg(message), 10000); });
  connect(scene_, &SceneWidget::renderFailed, this,
          [this](const QString& message) { reportError(tr("3D view unavailable"), message); });
  tasks_.setErrorHandler([this](const QString& title, std::exception_ptr error) { handleTaskError(title, error); });
  buildDocks();
  buildMenus();
  buildStatusBar();
  SpecimenModel& model = document_.specimens();
  // Rows inserted or removed (open, remove, undo, redo): keep a sensible current specimen.
  connect(&model, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex&, int first, int) {
    for (int column = 0; column < SpecimenModel::CheckColumn; ++column) specimenTable_->resizeColumnToContents(column);
    selectRow(first);
  });
  connect(&model, &QAbstractItemModel::rowsRemoved, this, [this](const QModelIndex&, int first, int) {
    const int count = document_.specimens().count();
    selectRow(count == 0 ? -1 : std::min(first, count - 1));
  });
  // A specimen replaced in place (keep prepared surface, undo, redo): show it anew. Landmark, id
  // and group edits need no new surface.
  connect(&model, &QAbstractItemModel::dataChanged, this, [this](const QModelIndex& topLeft, const QModelIndex& bottomRight) {
    if (topLeft.row() != currentRow()) return;
    const bool surfaceChanged = topLeft.column() != bottomRight.column() ||
                                (topLeft.column() != SpecimenModel::LandmarksColumn && topLeft.column() != SpecimenModel::IdColumn &&
                                 topLeft.column() != SpecimenModel::GroupColumn);
    if (surfaceChanged) {
      showCurrentSpecimen(/*fitCamera=*/false);
      emit currentSpecimenChanged(currentRow());
    } else {
      reportView_->setHtml(checkReportHtml(document_.specimens().specimen(currentRow())));
      updateTitle();
    }
  });
  connect(&document_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&document_, &ProjectDocument::fileChanged, this, &MainWindow::updateTitle);
  rebuildRecentMenu();
  updateTitle();
}

MainWindow::~MainWindow() {
  // The document's undo stack signals cleanChanged while it is destroyed, after the selection this
  // window's slots read is gone: stop listening first.
  document_.undoStack().disconnect(this);
  document_.disconnect(this);
  annotation_.reset();  // before the scene widget it filters goes
  // The panels' models read the document, a member that goes before QWidget's destructor would
  // delete (and first hide) the panels: delete them while the document is still there.
  for (QDockWidget* dock : findChildren<QDockWidget*>()) delete dock;
}

void MainWindow::buildDocks() {
  specimenTable_ = new QTableView;
  specimenTable_->setModel(&document_.specimens());
  specimenTable_->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
  specimenTable_->setToolTip(tr("Double-click an id or group to edit it."));
  specimenTable_->setSelectionBehavior(QAbstractItemView::SelectRows);
  specimenTable_->setSelectionMode(QAbstractItemView::SingleSelection);
  specimenTable_->setAlternatingRowColors(true);
  specimenTable_->setShowGrid(false);
  specimenTable_->setWordWrap(false);
  specimenTable_->verticalHeader()->hide();
  specimenTable_->verticalHeader()->setDefaultSectionSize(specimenTable_->fontMetrics().height() + 6);
  specimenTable_->horizontalHeader()->setStretchLastSection(false);
  specimenTable_->horizontalHeader()->setSectionResizeMode(SpecimenModel::CheckColumn, QHeaderView::Stretch);
  specimenTable_->horizontalHeader()->setHighlightSections(false);
  specimenTable_->horizontalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  connect(specimenTable_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current, const QModelIndex&) {
            const int row = current.isValid() ? current.row() : -1;
            selection_.setSpecimen(row);
            selection_.setLandmark(row >= 0 ? nextMissing(document_.points(row), -1) : -1);
            showCurrentSpecimen();
            emit currentSpecimenChanged(row);
          });
  // A dock that can be moved and floated but not closed (there is no menu to bring it back).
  const auto addPanel = [this](const QString& title, const char* name, QWidget* widget, Qt::DockWidgetArea area) {
    auto* dock = new QDockWidget(title, this);
    dock->setObjectName(QString::fromLatin1(name));
    dock->setWidget(widget);
    dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
    addDockWidget(area, dock);
    return dock;
  };
  QDockWidget* specimenDock = addPanel(tr("Specimens"), "specimens", specimenTable_, Qt::LeftDockWidgetArea);
  reportView_ = new QTextBrowser;
  reportView_->setOpenLinks(false);
  reportView_->setPlaceholderText(tr("Open a mesh or a project to see its topology check."));
  QDockWidget* reportDock = addPanel(tr("Check Report"), "report", reportView_, Qt::LeftDockWidgetArea);
  annotationPanel_ = new AnnotationPanel(*context_);
  QDockWidget* landmarkDock = addPanel(tr("Landmarks"), "landmarks", annotationPanel_, Qt::RightDockWidgetArea);
  templatePanel_ = new TemplatePanel(*context_);
  QDockWidget* templateDock = addPanel(tr("Landmark Template"), "template", templatePanel_, Qt::RightDockWidgetArea);
  tabifyDockWidget(landmarkDock, templateDock);
  landmarkDock->raise();
  resizeDocks({specimenDock, reportDock}, {300, 400}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* newProject = file->addAction(tr("&New Project"));
  newProject->setShortcut(QKeySequence::New);
  connect(newProject, &QAction::triggered, this, &MainWindow::newProject);
  QAction* open = file->addAction(tr("&Open…"));
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(tr("Open a project (.json) or add meshes"));
  new OpenProjectReaction(open, *this);
  recentMenu_ = file->addMenu(tr("Open &Recent"));
  QAction* addMeshes = file->addAction(tr("&Add Meshes…"));
  addMeshes->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
  new OpenMeshReaction(addMeshes, *this);
  file->addSeparator();
  QAction* saveAction = file->addAction(tr("&Save"));
  saveAction->setShortcut(QKeySequence::Save);
  connect(saveAction, &QAction::triggered, this, [this] { save(); });
  QAction* saveAsAction = file->addAction(tr("Save &As…"));
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  connect(saveAsAction, &QAction::triggered, this, [this] { saveAs(); });
  file->addSeparator();
  QAction* exportFigure = file->addAction(tr("&Export Figure…"));
  exportFigure->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  new ExportFigureReaction(exportFigure, *this);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = document_.undoStack().createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = document_.undoStack().createRedoAction(this, tr("&Redo"));
  redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence::Redo});
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* remove = edit->addAction(tr("&Remove Specimen"));
  remove->setShortcut(QKeySequence(Qt::SHIFT | Qt::Key_Delete));
  new RemoveSpecimenReaction(remove, *this);

  QMenu* landmarks = menuBar()->addMenu(tr("&Landmarks"));
  const auto add = [&](const QString& label, const QKeySequence& key, const char* name) {
    QAction* action = landmarks->addAction(label);
    action->setShortcut(key);
    action->setObjectName(QString::fromLatin1(name));
    return action;
  };
  const auto selectRowFunction = [this](int row) { selectRow(row); };
  new StepSpecimenAction(add(tr("Next &Specimen"), QKeySequence(Qt::Key_PageDown), "actionNextSpecimen"), *context_, 1,
                         selectRowFunction);
  new StepSpecimenAction(add(tr("Previous S&pecimen"), QKeySequence(Qt::Key_PageUp), "actionPreviousSpecimen"), *context_, -1,
                         selectRowFunction);
  new StepLandmarkAction(add(tr("&Next Landmark"), QKeySequence(Qt::Key_BracketRight), "actionNextLandmark"), *context_, 1);
  new StepLandmarkAction(add(tr("Pre&vious Landmark"), QKeySequence(Qt::Key_BracketLeft), "actionPreviousLandmark"), *context_, -1);
  landmarks->addSeparator();
  new DeleteLandmarkAction(add(tr("&Delete Landmark"), QKeySequence::Delete, "actionDeleteLandmark"), *context_, *annotation_);
  new AcceptProposalAction(add(tr("&Accept Proposal"), QKeySequence(Qt::Key_Return), "actionAcceptProposal"), *context_,
                           *annotation_);
  new ProposeLandmarksAction(add(tr("P&ropose from Annotated Specimen"), QKeySequence(Qt::CTRL | Qt::Key_P), "actionPropose"),
                             *context_);
  landmarks->addSeparator();
  new ImportLandmarksAction(add(tr("&Import Landmarks…"), QKeySequence(Qt::CTRL | Qt::Key_I), "actionImportLandmarks"), *context_);
  new SaveLandmarksAsAction(add(tr("Save Landmarks &As…"), QKeySequence(), "actionSaveLandmarksAs"), *context_);
  landmarks->addSeparator();
  new ShowLabelsAction(add(tr("Show &Labels"), QKeySequence(Qt::Key_L), "actionShowLabels"), *context_, *annotation_);

  QMenu* specimen = menuBar()->addMenu(tr("&Specimen"));
  auto* preparation = new PreparationSession(this);
  QAction* prepare = specimen->addAction(tr("&Prepare…"));
  prepare->setObjectName(QStringLiteral("actionPrepare"));  // found by --prepare in main.cpp
  new PrepareReaction(prepare, *this, *preparation);
  QAction* keep = specimen->addAction(tr("&Keep Prepared Surface"));
  new KeepPreparedReaction(keep, *this, *preparation);
  QAction* savePrepared = specimen->addAction(tr("&Save Prepared Surface As…"));
  new SavePreparedReaction(savePrepared, *this, *preparation);
  specimenTable_->setContextMenuPolicy(Qt::ActionsContextMenu);
  specimenTable_->addActions({prepare, keep, savePrepared});

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset Camera"));
  reset->setShortcut(QKeySequence(Qt::Key_R));
  new ResetCameraReaction(reset, *this);
  QMenu* standard = view->addMenu(tr("&Standard Views"));
  const std::pair<const char*, viz::StandardView> views[] = {
      {"Look from +&X", viz::StandardView::PlusX}, {"Look from −X", viz::StandardView::MinusX},
      {"Look from +&Y", viz::StandardView::PlusY}, {"Look from −Y", viz::StandardView::MinusY},
      {"Look from +&Z", viz::StandardView::PlusZ}, {"Look from −Z", viz::StandardView::MinusZ},
      {"&Isometric", viz::StandardView::Isometric}};
  for (const auto& [label, standardView] : views) new StandardViewReaction(standard->addAction(tr(label)), *this, standardView);
  colorMenu_ = view->addMenu(tr("&Colour By"));
  rebuildColorMenu();
  view->addSeparator();
  QAction* edges = view->addAction(tr("Show Triangle &Edges"));
  edges->setCheckable(true);
  new ShowEdgesReaction(edges, *this);
  QAction* axes = view->addAction(tr("Show Orientation &Axes"));
  axes->setCheckable(true);
  axes->setChecked(true);
  new OrientationAxesReaction(axes, *this);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* about = help->addAction(tr("&About MorphoSphere"));
  connect(about, &QAction::triggered, this, [this] { showAboutDialog(this); });
}

void MainWindow::buildStatusBar() {
  meshInfo_ = new QLabel;
  progressBar_ = new QProgressBar;
  progressBar_->setRange(0, 1000);
  progressBar_->setMaximumWidth(220);
  progressBar_->setTextVisible(false);
  progressBar_->hide();
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->hide();
  statusBar()->addPermanentWidget(meshInfo_);
  statusBar()->addPermanentWidget(progressBar_);
  statusBar()->addPermanentWidget(cancelButton_);
  connect(cancelButton_, &QPushButton::clicked, &tasks_, &TaskRunner::cancel);
  connect(&tasks_, &TaskRunner::started, this, [this](const QString& title) {
    statusBar()->showMessage(title);
    progressBar_->setValue(0);
    progressBar_->show();
    cancelButton_->show();
  });
  connect(&tasks_, &TaskRunner::progressed, this, [this](double fraction, const QString& stage) {
    progressBar_->setValue(static_cast<int>(fraction * 1000));
    statusBar()->showMessage(stage);
  });
  connect(&tasks_, &TaskRunner::idle, this, [this] {
    progressBar_->hide();
    cancelButton_->hide();
  });
  connect(&tasks_, &TaskRunner::finished, this, [this] { statusBar()->clearMessage(); });
  statusBar()->showMessage(tr("Ready. Open a project or meshes (Ctrl+O), or add meshes by dropping them here."));
}

void MainWindow::openFiles(const QStringList& paths) {
  std::vector<std::filesystem::path> meshes;
  for (const QString& path : paths) {
    const std::filesystem::path file = path.toStdString();
    lastFolder_ = QFileInfo(path).absolutePath();
    if (!isProjectFile(file)) {
      meshes.push_back(file);
      continue;
    }
    if (!maybeKeepChanges()) return;
    const QString name = QFileInfo(path).fileName();
    rememberRecent(QFileInfo(path).absoluteFilePath());
    emit projectOpened(QFileInfo(path).absoluteFilePath());
    tasks_.submit(tr("Opening project %1").arg(name), [this, file](const ms::Progress& progress) {
      auto result = std::make_shared<SpecimenLoadResult>(loadProjectSpecimens(file, progress));
      return TaskRunner::Apply([this, result] {
        document_.reset(std::move(result->project), std::move(result->specimens));
        if (!result->failures.empty()) reportError(tr("Some specimens could not be read"), joinSentences(result->failures));
      });
    });
  }
  if (meshes.empty()) return;
  const QString title = meshes.size() == 1 ? tr("Opening %1").arg(QString::fromStdString(meshes.front().filename().string()))
                                           : tr("Opening %1 meshes").arg(meshes.size());
  tasks_.submit(title, [this, meshes, title](const ms::Progress& progress) {
    auto result = std::make_shared<SpecimenLoadResult>(loadMeshSpecimens(meshes, progress));
    return TaskRunner::Apply([this, result, title] {
      if (!result->specimens.empty()) document_.addSpecimens(std::move(result->specimens), title);
      if (!result->failures.empty()) reportError(tr("Could not open"), joinSentences(result->failures));
    });
  });
}

void MainWindow::newProject() {
  if (!maybeKeepChanges()) return;
  autosave_->discard();
  document_.reset(Project{}, {});
}

bool MainWindow::saveTo(const QString& file) {
  try {
    document_.save(file.toStdString());
  } catch (const ms::Error& e) {
    reportError(tr("Save"), QString::fromStdString(e.what()));
    return false;
  }
  rememberRecent(QFileInfo(file).absoluteFilePath());
  lastFolder_ = QFileInfo(file).absolutePath();
  statusBar()->showMessage(tr("Saved %1 and its changed landmark files.").arg(file), 8000);
  return true;
}

bool MainWindow::save() {
  if (document_.file().empty()) return saveAs();
  return saveTo(QString::fromStdString(document_.file().string()));
}

bool MainWindow::saveAs() {
  const QString suggested = document_.file().empty() ? lastFolder_ + QStringLiteral("/project.json")
                                                     : QString::fromStdString(document_.file().string());
  QString file = QFileDialog::getSaveFileName(this, tr("Save Project As"), suggested, tr("MorphoSphere projects (*.json)"));
  if (file.isEmpty()) return false;
  if (!file.endsWith(QStringLiteral(".json"), Qt::CaseInsensitive)) file += QStringLiteral(".json");
  return saveTo(file);
}

bool MainWindow::maybeKeepChanges() {
  if (!document_.isModified() || batch_) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them first?").arg(document_.displayName()),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Save) return save();
  autosave_->discard();
  return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!maybeKeepChanges()) {
    event->ignore();
    return;
  }
  if (!document_.isModified()) autosave_->discard();
  else autosave_->flush();  // batch runs: the unsaved state stays recoverable
  QSettings().setValue(QStringLiteral("window/geometry"), saveGeometry());
  QSettings().setValue(QStringLiteral("window/state"), saveState());
  event->accept();
}

void MainWindow::showEvent(QShowEvent* event) {
  QMainWindow::showEvent(event);
  if (docksSized_) return;
  docksSized_ = true;
  // Dock widths apply only once the window has its size: side panels narrow, the 3D view wide.
  QTimer::singleShot(0, this, [this] {
    const auto dock = [this](const char* name) { return findChild<QDockWidget*>(QString::fromLatin1(name)); };
    const int side = std::clamp(width() / 4, 260, 380);
    resizeDocks({dock("specimens"), dock("landmarks")}, {side, side}, Qt::Horizontal);
  });
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasUrls()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  QStringList files;
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile()) files << url.toLocalFile();
  if (files.isEmpty()) return;
  event->acceptProposedAction();
  openFiles(files);
}

void MainWindow::rememberRecent(const QString& file) {
  QSettings settings;
  QStringList recent = settings.value(QStringLiteral("recentProjects")).toStringList();
  recent.removeAll(file);
  recent.prepend(file);
  while (recent.size() > 8) recent.removeLast();
  settings.setValue(QStringLiteral("recentProjects"), recent);
  rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu() {
  recentMenu_->clear();
  const QStringList recent = QSettings().value(QStringLiteral("recentProjects")).toStringList();
  for (const QString& file : recent) {
    QAction* action = recentMenu_->addAction(QFileInfo(file).fileName() + QStringLiteral("  —  ") + QFileInfo(file).absolutePath());
    connect(action, &QAction::triggered, this, [this, file] { openFiles({file}); });
  }
  recentMenu_->setEnabled(!recent.isEmpty());
}

void MainWindow::updateTitle() {
  const int row = currentRow();
  const QString specimen = row >= 0 && row < document_.specimens().count()
                               ? QString::fromStdString(document_.specimens().specimen(row).id) + QStringLiteral(" — ")
                               : QString();
  setWindowTitle(QStringLiteral("%1%2%3 — MorphoSphere")
                     .arg(specimen, document_.displayName(), document_.isModified() ? QStringLiteral(" *") : QString()));
}

void MainWindow::restoreWindowGeometry() {
  const QByteArray geometry = QSettings().value(QStringLiteral("window/geometry")).toByteArray();
  if (!geometry.isEmpty() && restoreGeometry(geometry)) {
    docksSized_ = restoreState(QSettings().value(QStringLiteral("window/state")).toByteArray());
    return;
  }
  // First start: most of the screen's free area, never more (a 1366 x 768 laptop gets 1256 x 668).
  const QRect available = screen() != nullptr ? screen()->availableGeometry() : QRect(0, 0, 1366, 768);
  const QSize size(std::min(1400, available.width() * 92 / 100), std::min(880, available.height() * 87 / 100));
  resize(size);
  move(available.center() - QPoint(size.width() / 2, size.height() / 2));
}

void MainWindow::offerRecovery() {
  for (const Recovery& recovery : pendingRecoveries()) {
    const QString name = recovery.project.file.empty() ? tr("an untitled project")
                                                       : QString::fromStdString(recovery.project.file.string());
    const auto answer = QMessageBox::question(
        this, tr("Recover unsaved work"),
        tr("MorphoSphere was not closed properly while %1 had unsaved changes (last kept %2: %3 specimens, %4 "
           "landmarks placed or proposed).\n\nRecover them?")
            .arg(name, recovery.savedAt)
            .arg(recovery.specimens.size())
            .arg(recovery.placedPoints),
        QMessageBox::Yes | QMessageBox::No | QMessageBox::Discard, QMessageBox::Yes);
    if (answer == QMessageBox::Discard) QFile::remove(recovery.recoveryFile);
    if (answer == QMessageBox::Yes) {
      recover(recovery);
      return;
    }
  }
}

void MainWindow::recover(const Recovery& recovery) {
  std::vector<SpecimenEntry> entries;
  for (const RecoveredSpecimen& s : recovery.specimens) entries.push_back(s.entry);
  tasks_.submit(tr("Recovering unsaved work"), [this, entries, recovery](const ms::Progress& progress) {
    auto result = std::make_shared<SpecimenLoadResult>(loadSpecimenMeshes(entries, progress));
    return TaskRunner::Apply([this, result, recovery] {
      QStringList problems;
      for (size_t i = 0; i < result->specimens.size() && i < recovery.specimens.size(); ++i) {
        Specimen& s = result->specimens[i];
        s.landmarksModified = recovery.specimens[i].landmarksModified;
        s.landmarks = recovery.specimens[i].points;
        for (AnnotatedPoint& p : s.landmarks) {
          if (!p.present()) continue;
          if (!s.mesh || !isValidSurfacePoint(*s.mesh, p.surface, 1e-9)) {
            problems << tr("%1: a landmark no longer fits its mesh (changed on disk?); left missing.").arg(QString::fromStdString(s.id));
            p = AnnotatedPoint{};
            continue;
          }
          p.position = evaluateSurfacePoint(*s.mesh, p.surface);
        }
      }
      Project project = recovery.project;
      document_.reset(std::move(project), std::move(result->specimens), /*modified=*/true);
      QFile::remove(recovery.recoveryFile);
      autosave_->flush();
      statusBar()->showMessage(tr("Recovered the unsaved work; save it to keep it."), 10000);
      if (!result->failures.empty() || !problems.isEmpty())
        reportError(tr("Recovery"), joinSentences(result->failures) + QStringLiteral("\n\n") + problems.join(QLatin1Char('\n')));
    });
  });
}

void MainWindow::handleTaskError(const QString& title, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const ms::CancelledError&) {
    statusBar()->showMessage(tr("%1: cancelled.").arg(title), 5000);
  } catch (const ms::Error& e) {
    reportError(title, QString::fromStdString(e.what()));
  } catch (const std::bad_alloc&) {
    reportError(title, tr("Out of memory."));
  } catch (const std::exception& e) {
    reportError(title, tr("Internal error: %1").arg(QString::fromStdString(e.what())));
  }
}

void MainWindow::reportError(const QString& title, const QString& message) {
  ++errorCount_;
  if (batch_) {
    std::fprintf(stderr, "morphosphere: %s: %s\n", title.toLocal8Bit().constData(), message.toLocal8Bit().constData());
    return;
  }
  QMessageBox::critical(this, title, message);
}

void MainWindow::selectRow(int row) {
  if (row < 0) {
    specimenTable_->selectionModel()->clear();
    selection_.setSpecimen(-1);
    selection_.setLandmark(-1);
    showCurrentSpecimen();
    emit currentSpecimenChanged(-1);
    return;
  }
  const bool same = currentRow() == row;
  specimenTable_->selectionModel()->setCurrentIndex(document_.specimens().index(row, 0),
                                                    QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  // currentRowChanged does not fire when the row number stays the same but its specimen changed.
  if (same) {
    selection_.setLandmark(nextMissing(document_.points(row), -1));
    showCurrentSpecimen();
    emit currentSpecimenChanged(row);
  }
}

void MainWindow::setShowEdges(bool show) {
  showEdges_ = show;
  showCurrentSpecimen(/*fitCamera=*/false);
}

void MainWindow::setColorBy(const std::string& field) {
  colorBy_ = field;
  showCurrentSpecimen(/*fitCamera=*/false);
}

void MainWindow::rebuildColorMenu() {
  // Deferred deletion: this runs from inside the triggered() of one of these actions.
  for (QAction* old : colorMenu_->actions()) {
    colorMenu_->removeAction(old);
    old->deleteLater();
  }
  if (colorGroup_ != nullptr) colorGroup_->deleteLater();
  colorGroup_ = new QActionGroup(this);
  QActionGroup* group = colorGroup_;
  auto addEntry = [this, group](const QString& label, const std::string& field) {
    auto* action = new QAction(label, this);
    colorMenu_->addAction(action);
    action->setCheckable(true);
    action->setChecked(field == colorBy_);
    group->addAction(action);
    new ColorByReaction(action, *this, field);
  };
  addEntry(tr("Solid Colour"), "");
  if (currentRow() < 0 || currentRow() >= document_.specimens().count()) return;
  const Specimen& s = document_.specimens().specimen(currentRow());
  if (!s.scalars.empty()) colorMenu_->addSeparator();
  for (const ScalarField& field : s.scalars) addEntry(QString::fromStdString(field.name), field.name);
}

void MainWindow::showCurrentSpecimen(bool fitCamera) {
  viz::SceneView& view = scene_->view();
  view.clear();
  updateTitle();
  if (currentRow() < 0 || currentRow() >= document_.specimens().count()) {
    reportView_->clear();
    meshInfo_->clear();
    rebuildColorMenu();
    annotation_->showLandmarks();
    return;
  }
  const Specimen& s = document_.specimens().specimen(currentRow());
  reportView_->setHtml(checkReportHtml(s));
  rebuildColorMenu();
  if (s.mesh) {
    viz::SurfaceStyle style;
    style.showEdges = showEdges_;
    const auto surface = view.addSurface(*s.mesh, style);
    for (const ScalarField& field : s.scalars) {
      if (field.name == colorBy_) view.setScalars(surface, coloringFor(field));
    }
    if (fitCamera) view.resetCamera();
    meshInfo_->setText(tr("%1: %2 vertices, %3 triangles")
                           .arg(QString::fromStdString(s.id))
                           .arg(QLocale().toString(s.mesh->vertexCount()))
                           .arg(QLocale().toString(s.mesh->triangleCount())));
  } else {
    meshInfo_->clear();
  }
  annotation_->showLandmarks();  // renders
}

void MainWindow::showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring) {
  viz::SceneView& view = scene_->view();
  view.clear();
  viz::SurfaceStyle style;
  style.showEdges = showEdges_;
  view.setScalars(view.addSurface(mesh, style), coloring);
  reportView_->setHtml(reportHtml);
  meshInfo_->setText(tr("prepared: %1 vertices, %2 triangles")
                         .arg(QLocale().toString(mesh.vertexCount()))
                         .arg(QLocale().toString(mesh.triangleCount())));
  scene_->refresh();
}

QRect MainWindow::sceneRectInWindow() const { return QRect(scene_->mapTo(this, QPoint(0, 0)), scene_->size()); }

}  // namespace ms::gui
