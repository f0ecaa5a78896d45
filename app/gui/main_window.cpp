#include "app/gui/main_window.h"

#include <algorithm>
#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QShowEvent>
#include <QTimer>
#include <QDockWidget>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QHeaderView>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTableView>
#include <QTextBrowser>
#include <QUndoStack>
#include <cstdio>
#include <memory>

#include "app/gui/about_dialog.h"
#include "app/gui/annotation_actions.h"
#include "app/gui/prepare_reaction.h"
#include "app/gui/reactions.h"
#include "app/gui/task_status.h"
#include "core/common/errors.h"

namespace ms::gui {
namespace {

// A dark slate gradient: bone-coloured surfaces and white labels read well on it.
const viz::Rgb kBackgroundBottom{0.13, 0.15, 0.19};
const viz::Rgb kBackgroundTop{0.36, 0.39, 0.46};

}  // namespace

MainWindow::MainWindow(bool batch, QWidget* parent) : QMainWindow(parent), batch_(batch) {
  setAcceptDrops(true);
  scene_ = new SceneWidget(this);
  scene_->view().setBackground(kBackgroundBottom, kBackgroundTop);
  scene_->view().setOrientationAxesVisible(true);
  setCentralWidget(scene_);
  reportView_ = new QTextBrowser;
  meshInfo_ = new QLabel;
  specimenView_ = std::make_unique<SpecimenView>(document_, selection_, *scene_, *reportView_, *meshInfo_);
  context_ = std::make_unique<AppContext>(AppContext{
      document_, selection_, *scene_, tasks_, this,
      [this](const QString& title, const QString& message) { reportError(title, message); },
      [this](const QString& message) { taskStatus_->showMessage(message); },
      [this](const QStringList& files) { session_->openFiles(files); }, [this] { return session_->lastFolder(); },
      *specimenView_, [this](int row) { selectRow(row); }});
  annotation_ = std::make_unique<AnnotationController>(*context_);
  autosave_ = std::make_unique<AutosaveController>(document_);
  session_ = std::make_unique<ProjectSession>(*context_, *autosave_, batch_);
  connect(session_.get(), &ProjectSession::projectOpened, this, &MainWindow::projectOpened);
  connect(specimenView_.get(), &SpecimenView::sceneRebuilt, annotation_.get(), &AnnotationController::showLandmarks);
  connect(specimenView_.get(), &SpecimenView::shown, this, [this](int row) {
    updateTitle();
    emit currentSpecimenChanged(row);
  });
  connect(autosave_.get(), &AutosaveController::failed, this,
          [this](const QString& message) { taskStatus_->showMessage(tr("Recovery file not written: %1").arg(message)); });
  connect(scene_, &SceneWidget::renderFailed, this,
          [this](const QString& message) { reportError(tr("3D view unavailable"), message); });
  tasks_.setErrorHandler([this](const QString& title, std::exception_ptr error) { handleTaskError(title, error); });
  buildDocks();
  buildMenus();
  taskStatus_ = new TaskStatus(*statusBar(), tasks_, meshInfo_);
  statusBar()->showMessage(tr("Ready. Open a project or meshes (Ctrl+O), or add meshes by dropping them here."));
  connectDocument();
  updateTitle();
}

void MainWindow::connectDocument() {
  SpecimenModel& model = document_.specimens();
  // Rows inserted or removed (open, remove, undo, redo): keep a sensible current specimen.
  connect(&model, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex&, int first, int) {
    for (int column = 0; column < SpecimenModel::ColumnCount; ++column) specimenTable_->resizeColumnToContents(column);
    selectRow(first);
  });
  connect(&model, &QAbstractItemModel::rowsRemoved, this, [this](const QModelIndex&, int first, int) {
    const int count = document_.specimens().count();
    selectRow(count == 0 ? -1 : std::min(first, count - 1));
  });
  // A specimen replaced in place (keep prepared surface, undo, redo): show it anew. Landmark, id
  // and group edits and a finished topology check need no new surface.
  connect(&model, &QAbstractItemModel::dataChanged, this, [this](const QModelIndex& topLeft, const QModelIndex& bottomRight) {
    if (topLeft.row() != currentRow()) return;
    const int column = topLeft.column();
    const bool surfaceChanged = column != bottomRight.column() ||
                                (column != SpecimenModel::LandmarksColumn && column != SpecimenModel::IdColumn &&
                                 column != SpecimenModel::GroupColumn && column != SpecimenModel::CheckColumn);
    if (surfaceChanged) {
      specimenView_->show(/*fitCamera=*/false);
    } else {
      specimenView_->showReport();
      updateTitle();
    }
  });
  connect(&document_.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
  connect(&document_, &ProjectDocument::fileChanged, this, &MainWindow::updateTitle);
}

MainWindow::~MainWindow() {
  // The document's undo stack signals cleanChanged while it is destroyed, after the selection this
  // window's slots read is gone: stop listening first.
  document_.undoStack().disconnect(this);
  document_.disconnect(this);
  specimenView_->disconnect();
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
  specimenTable_->horizontalHeader()->setStretchLastSection(true);
  specimenTable_->horizontalHeader()->setHighlightSections(false);
  specimenTable_->horizontalHeader()->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
  connect(specimenTable_->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
          [this](const QModelIndex& current, const QModelIndex&) {
            const int row = current.isValid() ? current.row() : -1;
            selection_.setSpecimen(row);
            selection_.setLandmark(row >= 0 ? nextMissing(document_.points(row), -1) : -1);
            specimenView_->show();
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
  new NewProjectAction(newProject, *context_, *session_);
  QAction* open = file->addAction(tr("&Open…"));
  open->setShortcut(QKeySequence::Open);
  open->setToolTip(tr("Open a project (.json) or add meshes"));
  new OpenProjectReaction(open, *context_);
  session_->setRecentMenu(file->addMenu(tr("Open &Recent")));
  QAction* addMeshes = file->addAction(tr("&Add Meshes…"));
  addMeshes->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
  new OpenMeshReaction(addMeshes, *context_);
  file->addSeparator();
  QAction* saveAction = file->addAction(tr("&Save"));
  saveAction->setShortcut(QKeySequence::Save);
  new SaveAction(saveAction, *context_, *session_, /*askName=*/false);
  QAction* saveAsAction = file->addAction(tr("Save &As…"));
  saveAsAction->setShortcut(QKeySequence::SaveAs);
  new SaveAction(saveAsAction, *context_, *session_, /*askName=*/true);
  file->addSeparator();
  QAction* exportFigure = file->addAction(tr("&Export Figure…"));
  exportFigure->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  new ExportFigureReaction(exportFigure, *context_);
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
  new RemoveSpecimenReaction(remove, *context_);

  QMenu* landmarks = menuBar()->addMenu(tr("&Landmarks"));
  const auto add = [&](const QString& label, const QKeySequence& key, const char* name) {
    QAction* action = landmarks->addAction(label);
    action->setShortcut(key);
    action->setObjectName(QString::fromLatin1(name));
    return action;
  };
  new StepSpecimenAction(add(tr("Next &Specimen"), QKeySequence(Qt::Key_PageDown), "actionNextSpecimen"), *context_, 1);
  new StepSpecimenAction(add(tr("Previous S&pecimen"), QKeySequence(Qt::Key_PageUp), "actionPreviousSpecimen"), *context_, -1);
  new StepLandmarkAction(add(tr("&Next Landmark"), QKeySequence(Qt::Key_BracketRight), "actionNextLandmark"), *context_, 1);
  new StepLandmarkAction(add(tr("Pre&vious Landmark"), QKeySequence(Qt::Key_BracketLeft), "actionPreviousLandmark"), *context_, -1);
  landmarks->addSeparator();
  new DeleteLandmarkAction(add(tr("&Delete Landmark"), QKeySequence::Delete, "actionDeleteLandmark"), *context_, *annotation_);
  new AcceptProposalAction(add(tr("&Accept Proposal"), QKeySequence(Qt::Key_Return), "actionAcceptProposal"), *context_,
                           *annotation_);
  new ProposeLandmarksAction(add(tr("P&ropose Landmarks"), QKeySequence(Qt::CTRL | Qt::Key_P), "actionPropose"),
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
  new PrepareReaction(prepare, *context_, *preparation);
  QAction* keep = specimen->addAction(tr("&Keep Prepared Surface"));
  new KeepPreparedReaction(keep, *context_, *preparation);
  QAction* savePrepared = specimen->addAction(tr("&Save Prepared Surface As…"));
  new SavePreparedReaction(savePrepared, *context_, *preparation);
  specimenTable_->setContextMenuPolicy(Qt::ActionsContextMenu);
  specimenTable_->addActions({prepare, keep, savePrepared});

  QMenu* view = menuBar()->addMenu(tr("&View"));
  QAction* reset = view->addAction(tr("&Reset Camera"));
  reset->setShortcut(QKeySequence(Qt::Key_R));
  new ResetCameraReaction(reset, *context_);
  QMenu* standard = view->addMenu(tr("&Standard Views"));
  const std::pair<const char*, viz::StandardView> views[] = {
      {"Look from +&X", viz::StandardView::PlusX}, {"Look from −X", viz::StandardView::MinusX},
      {"Look from +&Y", viz::StandardView::PlusY}, {"Look from −Y", viz::StandardView::MinusY},
      {"Look from +&Z", viz::StandardView::PlusZ}, {"Look from −Z", viz::StandardView::MinusZ},
      {"&Isometric", viz::StandardView::Isometric}};
  for (const auto& [label, standardView] : views) new StandardViewReaction(standard->addAction(tr(label)), *context_, standardView);
  new ColorByMenu(view->addMenu(tr("&Colour By")), *context_);
  view->addSeparator();
  new ShowEdgesReaction(view->addAction(tr("Show Triangle &Edges")), *context_);
  QAction* axes = view->addAction(tr("Show Orientation &Axes"));
  axes->setCheckable(true);
  axes->setChecked(true);
  new OrientationAxesReaction(axes, *context_);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  QAction* about = help->addAction(tr("&About MorphoSphere"));
  connect(about, &QAction::triggered, this, [this] { showAboutDialog(this); });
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

void MainWindow::handleTaskError(const QString& title, std::exception_ptr error) {
  try {
    std::rethrow_exception(error);
  } catch (const ms::CancelledError&) {
    taskStatus_->showMessage(tr("%1: cancelled.").arg(title), 5000);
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
    specimenView_->show();
    return;
  }
  const bool same = currentRow() == row;
  specimenTable_->selectionModel()->setCurrentIndex(document_.specimens().index(row, 0),
                                                    QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  // currentRowChanged does not fire when the row number stays the same but its specimen changed.
  if (same) {
    selection_.setLandmark(nextMissing(document_.points(row), -1));
    specimenView_->show();
  }
}

void MainWindow::setColorBy(const std::string& field) { specimenView_->setColorBy(field); }

QRect MainWindow::sceneRectInWindow() const { return QRect(scene_->mapTo(this, QPoint(0, 0)), scene_->size()); }

}  // namespace ms::gui
