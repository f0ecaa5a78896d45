#include "app/gui/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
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
  setWindowTitle(tr("MorphoSphere"));
  undoStack_ = new QUndoStack(this);
  scene_ = new SceneWidget(this);
  scene_->view().setBackground(kBackgroundBottom, kBackgroundTop);
  scene_->view().setOrientationAxesVisible(true);
  setCentralWidget(scene_);
  connect(scene_, &SceneWidget::renderFailed, this,
          [this](const QString& message) { reportError(tr("3D view unavailable"), message); });
  tasks_.setErrorHandler([this](const QString& title, std::exception_ptr error) { handleTaskError(title, error); });
  buildDocks();
  buildMenus();
  buildStatusBar();
  // Rows inserted or removed (open, remove, undo, redo): keep a sensible current specimen.
  connect(&model_, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex&, int first, int) {
    for (int column = 0; column < SpecimenModel::CheckColumn; ++column) specimenTable_->resizeColumnToContents(column);
    selectRow(first);
  });
  connect(&model_, &QAbstractItemModel::rowsRemoved, this, [this](const QModelIndex&, int first, int) {
    selectRow(model_.count() == 0 ? -1 : std::min(first, model_.count() - 1));
  });
  // A specimen replaced in place (keep prepared surface, undo, redo): show it anew.
  connect(&model_, &QAbstractItemModel::dataChanged, this, [this](const QModelIndex& topLeft, const QModelIndex&) {
    if (topLeft.row() == currentRow_) {
      showCurrentSpecimen(/*fitCamera=*/false);
      emit currentSpecimenChanged(currentRow_);
    }
  });
}

MainWindow::~MainWindow() = default;

void MainWindow::buildDocks() {
  specimenTable_ = new QTableView;
  specimenTable_->setModel(&model_);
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
            currentRow_ = current.isValid() ? current.row() : -1;
            showCurrentSpecimen();
            emit currentSpecimenChanged(currentRow_);
          });
  auto* specimenDock = new QDockWidget(tr("Specimens"), this);
  specimenDock->setObjectName(QStringLiteral("specimens"));
  specimenDock->setWidget(specimenTable_);
  specimenDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, specimenDock);

  reportView_ = new QTextBrowser;
  reportView_->setOpenLinks(false);
  reportView_->setPlaceholderText(tr("Open a mesh or a project to see its topology check."));
  auto* reportDock = new QDockWidget(tr("Check Report"), this);
  reportDock->setObjectName(QStringLiteral("report"));
  reportDock->setWidget(reportView_);
  reportDock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::LeftDockWidgetArea, reportDock);
  resizeDocks({specimenDock}, {460}, Qt::Horizontal);
  resizeDocks({specimenDock, reportDock}, {300, 400}, Qt::Vertical);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  QAction* openMesh = file->addAction(tr("Open &Mesh…"));
  openMesh->setShortcut(QKeySequence::Open);
  new OpenMeshReaction(openMesh, *this);
  QAction* openProject = file->addAction(tr("Open &Project…"));
  openProject->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
  new OpenProjectReaction(openProject, *this);
  file->addSeparator();
  QAction* exportFigure = file->addAction(tr("&Export Figure…"));
  exportFigure->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
  new ExportFigureReaction(exportFigure, *this);
  file->addSeparator();
  QAction* quit = file->addAction(tr("&Quit"));
  quit->setShortcut(QKeySequence::Quit);
  connect(quit, &QAction::triggered, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  QAction* undo = undoStack_->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = undoStack_->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  edit->addAction(undo);
  edit->addAction(redo);
  edit->addSeparator();
  QAction* remove = edit->addAction(tr("&Remove Specimen"));
  remove->setShortcut(QKeySequence::Delete);
  new RemoveSpecimenReaction(remove, *this);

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
  connect(about, &QAction::triggered, this, [this] {
    QMessageBox::about(this, tr("About MorphoSphere"),
                       tr("<b>MorphoSphere %1</b><p>Geometric morphometrics of closed genus-0 surfaces by "
                          "landmark-calibrated spherical conformal parameterization (Specht, Lebrun &amp; "
                          "Zollikofer 2007).</p><p>3D view: left drag rotates, middle or shift-drag pans, right "
                          "drag or wheel zooms.</p>")
                           .arg(QApplication::applicationVersion()));
  });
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
  statusBar()->showMessage(tr("Ready. Open a mesh (Ctrl+O) or a project (Ctrl+Shift+O)."));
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
    const QString name = QFileInfo(path).fileName();
    emit projectOpened(QFileInfo(path).absoluteFilePath());
    tasks_.submit(tr("Opening project %1").arg(name), [this, file, name](const ms::Progress& progress) {
      auto result = std::make_shared<SpecimenLoadResult>(loadProjectSpecimens(file, progress));
      return TaskRunner::Apply([this, result, name] {
        if (!result->specimens.empty()) {
          undoStack_->push(new AddSpecimensCommand(model_, std::move(result->specimens), tr("Open %1").arg(name)));
        }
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
      if (!result->specimens.empty()) {
        undoStack_->push(new AddSpecimensCommand(model_, std::move(result->specimens), title));
      }
      if (!result->failures.empty()) reportError(tr("Could not open"), joinSentences(result->failures));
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
    currentRow_ = -1;
    showCurrentSpecimen();
    emit currentSpecimenChanged(-1);
    return;
  }
  specimenTable_->selectionModel()->setCurrentIndex(model_.index(row, 0),
                                                    QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  // currentRowChanged does not fire when the row number stays the same but its specimen changed.
  if (currentRow_ == row) showCurrentSpecimen();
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
  if (currentRow_ < 0 || currentRow_ >= model_.count()) return;
  const Specimen& s = model_.specimen(currentRow_);
  if (!s.scalars.empty()) colorMenu_->addSeparator();
  for (const ScalarField& field : s.scalars) addEntry(QString::fromStdString(field.name), field.name);
}

void MainWindow::showCurrentSpecimen(bool fitCamera) {
  viz::SceneView& view = scene_->view();
  view.clear();
  if (currentRow_ < 0 || currentRow_ >= model_.count()) {
    reportView_->clear();
    meshInfo_->clear();
    rebuildColorMenu();
    setWindowTitle(tr("MorphoSphere"));
    scene_->refresh();
    return;
  }
  const Specimen& s = model_.specimen(currentRow_);
  setWindowTitle(tr("%1 — MorphoSphere").arg(QString::fromStdString(s.id)));
  reportView_->setHtml(checkReportHtml(s));
  rebuildColorMenu();
  if (s.mesh) {
    viz::SurfaceStyle style;
    style.showEdges = showEdges_;
    const auto surface = view.addSurface(*s.mesh, style);
    for (const ScalarField& field : s.scalars) {
      if (field.name == colorBy_) view.setScalars(surface, coloringFor(field));
    }
    view.setLandmarks(s.landmarks);
    if (fitCamera) view.resetCamera();
    meshInfo_->setText(tr("%1: %2 vertices, %3 triangles")
                           .arg(QString::fromStdString(s.id))
                           .arg(QLocale().toString(s.mesh->vertexCount()))
                           .arg(QLocale().toString(s.mesh->triangleCount())));
  } else {
    meshInfo_->clear();
  }
  scene_->refresh();
}

void MainWindow::showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring) {
  viz::SceneView& view = scene_->view();
  view.clear();
  viz::SurfaceStyle style;
  style.showEdges = showEdges_;
  view.setScalars(view.addSurface(mesh, style), coloring);
  if (currentRow_ >= 0 && currentRow_ < model_.count()) view.setLandmarks(model_.specimen(currentRow_).landmarks);
  reportView_->setHtml(reportHtml);
  meshInfo_->setText(tr("prepared: %1 vertices, %2 triangles")
                         .arg(QLocale().toString(mesh.vertexCount()))
                         .arg(QLocale().toString(mesh.triangleCount())));
  scene_->refresh();
}

QRect MainWindow::sceneRectInWindow() const { return QRect(scene_->mapTo(this, QPoint(0, 0)), scene_->size()); }

}  // namespace ms::gui
