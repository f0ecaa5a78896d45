#include "app/gui/reactions.h"

#include <QAction>
#include <QFileDialog>
#include <QStatusBar>

#include "app/gui/main_window.h"
#include "app/gui/specimen_commands.h"
#include "core/common/errors.h"

namespace ms::gui {

Reaction::Reaction(QAction* action, MainWindow& window) : QObject(action), action_(action), window_(window) {
  connect(action, &QAction::triggered, this, [this] { onTriggered(); });
}

void OpenMeshReaction::onTriggered() {
  const QStringList files = QFileDialog::getOpenFileNames(
      &window(), tr("Add Meshes"), window().lastFolder(),
      tr("Surface meshes (*.ply *.obj *.stl *.off *.vtp *.vtk);;All files (*)"));
  if (!files.isEmpty()) window().openFiles(files);
}

void OpenProjectReaction::onTriggered() {
  const QStringList files = QFileDialog::getOpenFileNames(
      &window(), tr("Open"), window().lastFolder(),
      tr("Projects and meshes (*.json *.ply *.obj *.stl *.off *.vtp *.vtk);;MorphoSphere projects (*.json);;"
         "Surface meshes (*.ply *.obj *.stl *.off *.vtp *.vtk);;All files (*)"));
  if (!files.isEmpty()) window().openFiles(files);
}

void ExportFigureReaction::onTriggered() {
  QString file = QFileDialog::getSaveFileName(&window(), tr("Export Figure"), window().lastFolder(),
                                              tr("PNG images (*.png)"));
  if (file.isEmpty()) return;
  if (!file.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) file += QStringLiteral(".png");
  const QSize size = window().scene().size() * window().scene().devicePixelRatioF() * 2;
  try {
    window().scene().view().exportPng(file.toStdString(), size.width(), size.height());
    window().statusBar()->showMessage(
        tr("Figure written: %1 (%2 × %3 pixels)").arg(file).arg(size.width()).arg(size.height()), 8000);
  } catch (const ms::Error& e) {
    window().reportError(tr("Export Figure"), QString::fromStdString(e.what()));
  }
}

void ResetCameraReaction::onTriggered() {
  window().scene().view().resetCamera();
  window().scene().refresh();
}

StandardViewReaction::StandardViewReaction(QAction* action, MainWindow& window, viz::StandardView view)
    : Reaction(action, window), view_(view) {}

void StandardViewReaction::onTriggered() {
  window().scene().view().setStandardView(view_);
  window().scene().refresh();
}

void ShowEdgesReaction::onTriggered() { window().setShowEdges(action()->isChecked()); }

void OrientationAxesReaction::onTriggered() {
  window().scene().view().setOrientationAxesVisible(action()->isChecked());
  window().scene().refresh();
}

ColorByReaction::ColorByReaction(QAction* action, MainWindow& window, std::string field)
    : Reaction(action, window), field_(std::move(field)) {}

void ColorByReaction::onTriggered() { window().setColorBy(field_); }

RemoveSpecimenReaction::RemoveSpecimenReaction(QAction* action, MainWindow& window) : Reaction(action, window) {
  action->setEnabled(false);
  connect(&window, &MainWindow::currentSpecimenChanged, this, [this](int row) { this->action()->setEnabled(row >= 0); });
}

void RemoveSpecimenReaction::onTriggered() {
  const int row = window().currentRow();
  if (row < 0) return;
  window().undoStack().push(new RemoveSpecimenCommand(window().specimens(), row));
}

}  // namespace ms::gui
