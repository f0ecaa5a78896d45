#include "app/gui/specimen_view.h"

#include <algorithm>

#include <QEvent>
#include <QFutureWatcher>
#include <QLabel>
#include <QLocale>
#include <QTextBrowser>
#include <QtConcurrent/QtConcurrentRun>

#include "app/gui/annotation_selection.h"
#include "app/gui/check_report_html.h"
#include "app/gui/project_document.h"
#include "app/gui/scene_widget.h"
#include "core/common/errors.h"
#include "viz/views/view_pose.h"

namespace ms::gui {

SpecimenView::SpecimenView(ProjectDocument& document, AnnotationSelection& selection, SceneWidget& scene,
                           QTextBrowser& report, QLabel& meshInfo, QObject* parent)
    : QObject(parent), document_(document), selection_(selection), scene_(scene), report_(report), meshInfo_(meshInfo) {
  scene_.installEventFilter(this);
}

bool SpecimenView::eventFilter(QObject* watched, QEvent* event) {
  const QEvent::Type type = event->type();
  if (watched == &scene_ && (type == QEvent::MouseButtonPress || type == QEvent::Wheel)) cameraTouched_ = true;
  // After the widget has taken its new size, so that the fit uses the new aspect.
  if (watched == &scene_ && type == QEvent::Resize && !cameraTouched_)
    QMetaObject::invokeMethod(this, [this] {
      if (cameraTouched_) return;
      refitUntouched();
      scene_.refresh();
    }, Qt::QueuedConnection);
  return QObject::eventFilter(watched, event);
}

namespace {

// How far the first view turns from the pure lateral one (posed frame: +y left, +z superior, +x anterior).
constexpr double kObliqueSuperior = 0.55;
constexpr double kObliqueAnterior = 0.45;

const Specimen* currentSpecimen(const ProjectDocument& document, const AnnotationSelection& selection) {
  const int row = selection.specimen();
  return row >= 0 && row < document.specimens().count() ? &document.specimens().specimen(row) : nullptr;
}

bool holdsSurfaceFor(const PreparedForView* prepared, const std::shared_ptr<const TriangleMesh>& mesh) {
  return prepared != nullptr && prepared->surface && prepared->from.lock() == mesh;
}

// The prepared surface for `mesh` out of `prepared` (left empty), if it holds one.
std::optional<viz::PreparedSurface> takeIfFor(PreparedForView* prepared, const std::shared_ptr<const TriangleMesh>& mesh) {
  if (!holdsSurfaceFor(prepared, mesh)) return std::nullopt;
  std::optional<viz::PreparedSurface> surface = std::move(prepared->surface);
  prepared->surface.reset();
  return surface;
}

// What a worker thread made of a mesh for the view, or why it could not.
struct ViewPreparation {
  std::shared_ptr<PreparedForView> prepared;
  QString error;
};

// A prepared surface not taken by its specimen's first show is of no more use: its memory goes.
void dropPreparedSurfaces(const SpecimenModel& specimens) {
  for (int i = 0; i < specimens.count(); ++i) {
    if (PreparedForView* prepared = specimens.specimen(i).preparedForView.get()) prepared->surface.reset();
  }
}

}  // namespace

void SpecimenView::show(bool fitCamera) {
  viz::SceneView& view = scene_.view();
  keepShownSurface();
  view.clear();
  shown_ = {};
  const Specimen* s = currentSpecimen(document_, selection_);
  if (s == nullptr) {
    report_.clear();
    meshInfo_.clear();
  } else {
    report_.setHtml(checkReportHtml(*s));
    if (s->mesh && preparesAhead(*s)) {
      if (fitCamera) this->fitCamera();  // noted: the fit comes with the surface
      dropPreparedSurfaces(document_.specimens());
      meshInfo_.setText(tr("%1: preparing the view of %2 triangles\u2026")
                            .arg(QString::fromStdString(s->id), QLocale().toString(s->mesh->triangleCount())));
      view.setMessage(tr("Preparing the view of %1\u2026").arg(QString::fromStdString(s->id)).toStdString());
      trimKeptSurfaces();
      scene_.refresh();  // the former specimen's surface goes now, not when this one comes
      emit shown(selection_.specimen());
      return;
    }
    if (s->mesh) {
      shown_ = {s->mesh, addSurface(*s)};
      applyColorBy(shown_.id, s->scalars);
      if (fitCamera) this->fitCamera();
      meshInfo_.setText(tr("%1: %2 vertices, %3 triangles")
                            .arg(QString::fromStdString(s->id))
                            .arg(QLocale().toString(s->mesh->vertexCount()))
                            .arg(QLocale().toString(s->mesh->triangleCount())));
    } else {
      meshInfo_.clear();
    }
  }
  dropPreparedSurfaces(document_.specimens());
  preparedAhead_.reset();
  preparing_ = {};
  trimKeptSurfaces();
  emit sceneRebuilt();  // the landmarks go on top and render
  emit shown(s != nullptr ? selection_.specimen() : -1);
}

viz::SceneView::SurfaceId SpecimenView::addSurface(const Specimen& specimen) {
  viz::SceneView& view = scene_.view();
  if (auto surface = takeIfFor(specimen.preparedForView.get(), specimen.mesh)) return view.addSurface(std::move(*surface), surfaceStyle());
  if (auto surface = takeIfFor(preparedAhead_.get(), specimen.mesh)) return view.addSurface(std::move(*surface), surfaceStyle());
  for (const auto& kept : kept_)
    if (auto surface = takeIfFor(kept.get(), specimen.mesh)) return view.addSurface(std::move(*surface), surfaceStyle());
  return view.addSurface(*specimen.mesh, surfaceStyle());
}

bool SpecimenView::preparesAhead(const Specimen& specimen) {
  const auto preparedFor = [&](const std::shared_ptr<PreparedForView>& prepared) {
    return holdsSurfaceFor(prepared.get(), specimen.mesh);
  };
  if (specimen.mesh->triangleCount() < preparationAheadMinimum_ || preparedFor(specimen.preparedForView) ||
      preparedFor(preparedAhead_) || std::any_of(kept_.begin(), kept_.end(), preparedFor)) {
    return false;
  }
  if (preparing_.mesh == specimen.mesh) return true;  // shown again while its preparation runs: it waits
  preparing_ = {specimen.mesh, false};
  preparedAhead_.reset();
  // The worker holds the mesh, not this object: a preparation that outlives the view is dropped.
  auto* watcher = new QFutureWatcher<ViewPreparation>(this);
  connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, mesh = specimen.mesh] {
    const ViewPreparation result = watcher->result();
    watcher->deleteLater();
    preparationDone(mesh, result.prepared, result.error);
  });
  watcher->setFuture(QtConcurrent::run([mesh = specimen.mesh]() -> ViewPreparation {
    try {
      return {std::make_shared<PreparedForView>(PreparedForView{mesh, viz::PreparedSurface(*mesh)}), {}};
    } catch (const std::exception& e) {
      return {nullptr, QString::fromStdString(e.what())};
    }
  }));
  return true;
}

void SpecimenView::keepShownSurface() {
  viz::SceneView& view = scene_.view();
  if (!shown_.mesh || !view.hasSurface(shown_.id) || shown_.mesh->triangleCount() < preparationAheadMinimum_) return;
  kept_.insert(kept_.begin(), std::make_shared<PreparedForView>(PreparedForView{shown_.mesh, view.takeSurface(shown_.id)}));
}

void SpecimenView::trimKeptSurfaces() {
  // Taken ones and those of meshes no specimen holds any more go; of the rest, the last shown stays.
  kept_.erase(std::remove_if(kept_.begin(), kept_.end(),
                             [](const auto& kept) { return !kept->surface || kept->from.expired(); }),
              kept_.end());
  if (kept_.size() > 1) kept_.resize(1);
}

void SpecimenView::preparationDone(const std::shared_ptr<const TriangleMesh>& mesh,
                                   const std::shared_ptr<PreparedForView>& prepared, const QString& error) {
  if (preparing_.mesh != mesh) return;  // another specimen was shown since: of no more use
  const Specimen* s = currentSpecimen(document_, selection_);
  if (s == nullptr || s->mesh != mesh) {
    preparing_ = {};
    return;
  }
  if (!prepared) {
    preparing_ = {};
    const QString message = tr("%1: the view could not be prepared: %2").arg(QString::fromStdString(s->id), error);
    meshInfo_.setText(message);
    scene_.view().setMessage(message.toStdString());
    scene_.refresh();
    return;
  }
  const bool fit = preparing_.fitCamera;
  preparing_ = {};
  preparedAhead_ = prepared;
  show(fit);
  if (!fit) refitUntouched();  // a standard view chosen meanwhile, on the surface now there
}

const SpecimenView::ShownSurface* SpecimenView::currentShownSurface() const {
  const Specimen* s = currentSpecimen(document_, selection_);
  return s != nullptr && shown_.mesh != nullptr && s->mesh == shown_.mesh ? &shown_ : nullptr;
}

viz::SurfaceStyle SpecimenView::surfaceStyle() const {
  viz::SurfaceStyle style;
  style.showEdges = showEdges_;
  return style;
}

void SpecimenView::applyColorBy(viz::SceneView::SurfaceId surface, const std::vector<ScalarField>& fields) {
  viz::SceneView& view = scene_.view();
  for (const ScalarField& field : fields) {
    if (field.name == colorBy_) {
      view.setScalars(surface, coloringFor(field));
      return;
    }
  }
  view.clearScalars(surface);
}

void SpecimenView::refitUntouched() {
  if (cameraTouched_) return;
  if (standardView_) {
    scene_.view().setStandardView(*standardView_);
  } else {
    fitCamera();
  }
}

void SpecimenView::fitCamera() {
  cameraTouched_ = false;
  standardView_.reset();
  if (preparing()) {  // nothing to fit yet: fitted when the surface comes
    preparing_.fitCamera = true;
    return;
  }
  const Specimen* s = currentSpecimen(document_, selection_);
  if (s == nullptr || !s->mesh || s->mesh->vertices.empty()) {
    scene_.view().resetCamera();
    return;
  }
  // The pose from the template's midplane landmarks where this specimen has three placed, else
  // the principal axes; the camera on the left side (the figures' default) raised towards superior
  // and anterior, superior up: the midplane landmarks then lie on the visible surface, not on its
  // outline, and the left side's landmarks face the camera.
  const LandmarkTemplate& t = document_.landmarkTemplate();
  viz::PoseOptions options;
  std::vector<LabelledPoint> landmarks;
  for (int j = 0; j < t.size() && j < static_cast<int>(s->landmarks.size()); ++j) {
    const std::string& name = t.names[static_cast<size_t>(j)];
    if (j < static_cast<int>(t.midplane.size()) && t.midplane[static_cast<size_t>(j)]) options.midplaneLandmarks.push_back(name);
    if (s->landmarks[static_cast<size_t>(j)].present()) landmarks.push_back({name, s->landmarks[static_cast<size_t>(j)].position});
  }
  if (const auto it = t.directions.find("anterior"); it != t.directions.end()) options.anteriorLandmark = it->second;
  if (const auto it = t.directions.find("superior"); it != t.directions.end()) options.superiorLandmark = it->second;
  try {
    const viz::Pose pose = viz::canonicalPose(s->mesh->vertices, landmarks, options);
    const viz::CameraDirection left = viz::cameraDirection(viz::CameraPreset::Left);
    const Vec3 direction = (left.direction + kObliqueSuperior * viz::cameraDirection(viz::CameraPreset::Superior).direction +
                            kObliqueAnterior * viz::cameraDirection(viz::CameraPreset::Anterior).direction)
                               .normalized();
    // posed = R (p - c): a posed-frame direction d is R^T d in the world.
    scene_.view().setCameraFitting(pose.rotation.transpose() * direction, pose.rotation.transpose() * left.up);
  } catch (const ms::Error&) {
    scene_.view().resetCamera();  // a degenerate surface (e.g. all points on a line): the default view
  }
}

void SpecimenView::setStandardView(viz::StandardView view) {
  cameraTouched_ = false;
  standardView_ = view;
  preparing_.fitCamera = false;  // the surface, when it comes, takes this view
  scene_.view().setStandardView(view);
}

void SpecimenView::showReport() {
  if (const Specimen* s = currentSpecimen(document_, selection_)) {
    report_.setHtml(checkReportHtml(*s));
    emit reportShown(selection_.specimen());
  }
}

void SpecimenView::showPreview(const QString& reportHtml, const TriangleMesh& mesh, const viz::ScalarColoring& coloring) {
  viz::SceneView& view = scene_.view();
  view.clear();
  shown_ = {};
  view.setScalars(view.addSurface(mesh, surfaceStyle()), coloring);
  report_.setHtml(reportHtml);
  meshInfo_.setText(tr("prepared: %1 vertices, %2 triangles")
                        .arg(QLocale().toString(mesh.vertexCount()))
                        .arg(QLocale().toString(mesh.triangleCount())));
  scene_.refresh();
}

void SpecimenView::setShowEdges(bool show) {
  showEdges_ = show;
  if (const ShownSurface* surface = currentShownSurface()) {
    scene_.view().setStyle(surface->id, surfaceStyle());
    scene_.refresh();
  } else {
    this->show(/*fitCamera=*/false);
  }
}

void SpecimenView::setColorBy(const std::string& field) {
  colorBy_ = field;
  // A camera the user has not moved is fitted again: the colour bar comes (or goes) with the
  // colouring, and the fit keeps its side of the view free.
  if (const ShownSurface* surface = currentShownSurface()) {
    applyColorBy(surface->id, currentSpecimen(document_, selection_)->scalars);
    refitUntouched();
    scene_.refresh();
  } else {
    show(/*fitCamera=*/false);
    refitUntouched();
  }
  emit colorByChanged();
}

}  // namespace ms::gui
