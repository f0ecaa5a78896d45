#pragma once
// Landmark annotation in the 3D view: turns the view's mouse and key events into landmark edits
// through the Qt-free LandmarkInteraction (picking through the view), pushes them on the undo
// stack, moves the selection on, and keeps the landmark markers of the view up to date.
#include <QObject>
#include <memory>

#include "app/gui/annotation/landmark_interaction.h"
#include "app/gui/app_context.h"

namespace ms::gui {

class AnnotationController : public QObject {
  Q_OBJECT
public:
  explicit AnnotationController(AppContext& context, QObject* parent = nullptr);
  ~AnnotationController() override;

  // Redraws the current specimen's landmark markers (after the scene was rebuilt too).
  void showLandmarks();
  bool labelsVisible() const { return labelsVisible_; }
  void setLabelsVisible(bool visible);
  // Delete / accept the current landmark (also bound to keys in the view).
  void deleteCurrent();
  void acceptCurrent();

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  void apply(const LandmarkEdit& edit);

  AppContext& context_;
  std::unique_ptr<SurfacePicker> picker_;
  LandmarkInteraction interaction_;
  bool labelsVisible_ = true;
};

}  // namespace ms::gui
