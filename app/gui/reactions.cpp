#include "app/gui/reactions.h"

#include <QAction>
#include <QActionGroup>
#include <QFileDialog>
#include <QMenu>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"
#include "app/gui/scene_widget.h"
#include "app/gui/specimen_commands.h"
#include "app/gui/specimen_view.h"
#include "core/common/errors.h"

namespace ms::gui {

void OpenMeshReaction::onTriggered() {
  const QStringList files = QFileDialog::getOpenFileNames(
      context().dialogParent, tr("Add Meshes"), context().lastFolder(),
      tr("Surface meshes (*.ply *.obj *.stl *.off *.vtp *.vtk);;All files (*)"));
  if (!files.isEmpty()) context().openFiles(files);
}

void OpenProjectReaction::onTriggered() {
  const QStringList files = QFileDialog::getOpenFileNames(
      context().dialogParent, tr("Open"), context().lastFolder(),
      tr("Projects and meshes (*.json *.ply *.obj *.stl *.off *.vtp *.vtk);;MorphoSphere projects (*.json);;"
         "Surface meshes (*.ply *.obj *.stl *.off *.vtp *.vtk);;All files (*)"));
  if (!files.isEmpty()) context().openFiles(files);
}

void ExportFigureReaction::onTriggered() {
  QString file = QFileDialog::getSaveFileName(context().dialogParent, tr("Export Figure"), context().lastFolder(),
                                              tr("PNG images (*.png)"));
  if (file.isEmpty()) return;
  if (!file.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) file += QStringLiteral(".png");
  SceneWidget& scene = context().scene;
  const QSize size = scene.size() * scene.devicePixelRatioF() * 2;
  try {
    scene.view().exportPng(file.toStdString(), size.width(), size.height());
    context().showStatus(tr("Figure written: %1 (%2 × %3 pixels)").arg(file).arg(size.width()).arg(size.height()));
  } catch (const ms::Error& e) {
    context().reportError(tr("Export Figure"), QString::fromStdString(e.what()));
  }
}

void ResetCameraReaction::onTriggered() {
  context().specimenView.fitCamera();
  context().scene.refresh();
}

StandardViewReaction::StandardViewReaction(QAction* action, AppContext& context, viz::StandardView view)
    : ContextAction(action, context), view_(view) {}

void StandardViewReaction::onTriggered() {
  context().specimenView.setStandardView(view_);
  context().scene.refresh();
}

ShowEdgesReaction::ShowEdgesReaction(QAction* action, AppContext& context) : ContextAction(action, context) {
  action->setCheckable(true);
  action->setChecked(context.specimenView.showEdges());
}

void ShowEdgesReaction::onTriggered() { context().specimenView.setShowEdges(action()->isChecked()); }

void OrientationAxesReaction::onTriggered() {
  context().scene.view().setOrientationAxesVisible(action()->isChecked());
  context().scene.refresh();
}

ColorByReaction::ColorByReaction(QAction* action, AppContext& context, std::string field)
    : ContextAction(action, context), field_(std::move(field)) {}

void ColorByReaction::onTriggered() { context().specimenView.setColorBy(field_); }

ColorByMenu::ColorByMenu(QMenu* menu, AppContext& context) : QObject(menu), menu_(menu), context_(context) {
  connect(&context.specimenView, &SpecimenView::shown, this, [this](int) { rebuild(); });
  connect(&context.specimenView, &SpecimenView::colorByChanged, this, [this] { rebuild(); });
  rebuild();
}

void ColorByMenu::rebuild() {
  // Deferred deletion: this runs from inside the triggered() of one of these actions.
  for (QAction* old : menu_->actions()) {
    menu_->removeAction(old);
    old->deleteLater();
  }
  if (group_ != nullptr) group_->deleteLater();
  group_ = new QActionGroup(this);
  const auto addEntry = [this](const QString& label, const std::string& field) {
    auto* action = new QAction(label, menu_);
    menu_->addAction(action);
    action->setCheckable(true);
    action->setChecked(field == context_.specimenView.colorBy());
    group_->addAction(action);
    new ColorByReaction(action, context_, field);
  };
  addEntry(tr("Solid Colour"), "");
  const int row = context_.selection.specimen();
  if (row < 0 || row >= context_.document.specimens().count()) return;
  const Specimen& s = context_.document.specimens().specimen(row);
  if (!s.scalars.empty()) menu_->addSeparator();
  for (const ScalarField& field : s.scalars) addEntry(QString::fromStdString(field.name), field.name);
}

RemoveSpecimenReaction::RemoveSpecimenReaction(QAction* action, AppContext& context) : ContextAction(action, context) {
  action->setEnabled(false);
  connect(&context.specimenView, &SpecimenView::shown, this, [this](int row) { this->action()->setEnabled(row >= 0); });
}

void RemoveSpecimenReaction::onTriggered() {
  const int row = context().selection.specimen();
  if (row < 0) return;
  context().document.undoStack().push(new RemoveSpecimenCommand(context().document.specimens(), row));
}

}  // namespace ms::gui
