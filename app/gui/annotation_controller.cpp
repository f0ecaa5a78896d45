#include "app/gui/annotation_controller.h"

#include <QEvent>
#include <QKeyEvent>
#include <QMouseEvent>

#include "app/gui/annotation_selection.h"
#include "app/gui/project_document.h"
#include "app/gui/scene_widget.h"

namespace ms::gui {
namespace {

// The 3D view as the interaction model sees it: exact picks and projections in logical pixels.
class ScenePicker : public SurfacePicker {
public:
  explicit ScenePicker(viz::SceneView& view) : view_(view) {}
  std::optional<SurfaceHit> pick(double x, double y) const override {
    const auto hit = view_.pick(x, y);
    if (!hit) return std::nullopt;
    return SurfaceHit{hit->point, hit->position};
  }
  std::optional<Eigen::Vector2d> toDisplay(const Vec3& world) const override { return view_.worldToDisplay(world); }

private:
  viz::SceneView& view_;
};

}  // namespace

AnnotationController::AnnotationController(AppContext& context, QObject* parent)
    : QObject(parent),
      context_(context),
      picker_(std::make_unique<ScenePicker>(context.scene.view())),
      interaction_(*picker_) {
  context_.scene.installEventFilter(this);
  ProjectDocument& document = context_.document;
  connect(&document, &ProjectDocument::pointChanged, this, [this](int specimen, int) {
    if (specimen == context_.selection.specimen()) showLandmarks();
  });
  connect(&document, &ProjectDocument::pointsChanged, this, [this](int specimen) {
    if (specimen == context_.selection.specimen()) showLandmarks();
  });
  connect(&document, &ProjectDocument::templateChanged, this, [this] { showLandmarks(); });
  connect(&context_.selection, &AnnotationSelection::landmarkChanged, this, [this] { showLandmarks(); });
}

AnnotationController::~AnnotationController() { context_.scene.removeEventFilter(this); }

void AnnotationController::setLabelsVisible(bool visible) {
  labelsVisible_ = visible;
  showLandmarks();
}

void AnnotationController::showLandmarks() {
  const int specimen = context_.selection.specimen();
  std::vector<viz::Landmark> markers;
  if (specimen >= 0 && specimen < context_.document.specimens().count()) {
    const SpecimenPoints& points = context_.document.points(specimen);
    const LandmarkTemplate& t = context_.document.landmarkTemplate();
    for (size_t i = 0; i < points.size() && i < t.names.size(); ++i) {
      if (!points[i].present()) continue;
      viz::Landmark marker;
      marker.label = t.names[i];
      marker.position = points[i].position;
      marker.state = points[i].state == PointState::Proposed ? viz::LandmarkState::Proposed : viz::LandmarkState::Placed;
      marker.current = static_cast<int>(i) == context_.selection.landmark();
      markers.push_back(marker);
    }
  }
  viz::LandmarkStyle style;
  style.showLabels = labelsVisible_;
  context_.scene.view().setLandmarks(markers, style);
  context_.scene.refresh();
}

void AnnotationController::apply(const LandmarkEdit& edit) {
  const int specimen = context_.selection.specimen();
  if (specimen < 0) return;
  const LandmarkTemplate& t = context_.document.landmarkTemplate();
  const QString name = edit.index >= 0 && edit.index < t.size() ? QString::fromStdString(t.names[static_cast<size_t>(edit.index)])
                                                                : QString();
  switch (edit.kind) {
    case LandmarkEdit::Kind::None:
    case LandmarkEdit::Kind::Camera:
      return;
    case LandmarkEdit::Kind::Select:
      context_.selection.setLandmark(edit.index);
      return;
    case LandmarkEdit::Kind::Preview:
      context_.document.setPoint(specimen, edit.index, edit.point);
      return;
    case LandmarkEdit::Kind::Place:
      context_.document.editPoint(specimen, edit.index, edit.original, edit.point,
                                  edit.original.state == PointState::Proposed && edit.original.surface.triangle == edit.point.surface.triangle &&
                                          edit.original.surface.barycentric == edit.point.surface.barycentric
                                      ? tr("Accept %1").arg(name)
                                      : tr("Place %1").arg(name));
      context_.selection.setLandmark(edit.nextCurrent);
      if (edit.nextCurrent < 0) context_.showStatus(tr("Every landmark of this specimen is placed."));
      return;
    case LandmarkEdit::Kind::Move:
      context_.document.editPoint(specimen, edit.index, edit.original, edit.point, tr("Move %1").arg(name));
      return;
    case LandmarkEdit::Kind::Remove:
      context_.document.editPoint(specimen, edit.index, edit.original, AnnotatedPoint{}, tr("Delete %1").arg(name));
      return;
  }
}

void AnnotationController::deleteCurrent() {
  const int specimen = context_.selection.specimen();
  if (specimen < 0) return;
  apply(interaction_.key(AnnotationKey::Delete, context_.document.points(specimen), context_.selection.landmark()));
}

void AnnotationController::acceptCurrent() {
  const int specimen = context_.selection.specimen();
  if (specimen < 0) return;
  apply(interaction_.key(AnnotationKey::Accept, context_.document.points(specimen), context_.selection.landmark()));
}

bool AnnotationController::eventFilter(QObject* watched, QEvent* event) {
  if (watched != &context_.scene) return false;
  const int specimen = context_.selection.specimen();
  if (specimen < 0 || specimen >= context_.document.specimens().count() || !context_.document.specimens().specimen(specimen).mesh)
    return false;
  const SpecimenPoints& points = context_.document.points(specimen);
  const int current = context_.selection.landmark();
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton || mouse->modifiers() != Qt::NoModifier) return false;
      const LandmarkEdit edit = interaction_.press(mouse->position().x(), mouse->position().y(), points, current);
      apply(edit);
      return edit.kind != LandmarkEdit::Kind::Camera;
    }
    case QEvent::MouseMove: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (!(mouse->buttons() & Qt::LeftButton)) return false;
      const LandmarkEdit edit = interaction_.move(mouse->position().x(), mouse->position().y(), points);
      apply(edit);
      return edit.kind != LandmarkEdit::Kind::Camera;
    }
    case QEvent::MouseButtonRelease: {
      auto* mouse = static_cast<QMouseEvent*>(event);
      if (mouse->button() != Qt::LeftButton) return false;
      const bool dragging = interaction_.draggingLandmark();
      apply(interaction_.release(mouse->position().x(), mouse->position().y(), points, current));
      return dragging;  // a click's release still ends the camera's press
    }
    case QEvent::KeyPress: {
      auto* key = static_cast<QKeyEvent*>(event);
      if (key->key() != Qt::Key_Escape) return false;
      apply(interaction_.key(AnnotationKey::Escape, points, current));
      return true;
    }
    default:
      return false;
  }
}

}  // namespace ms::gui
