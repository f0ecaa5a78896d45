#include "viz/render/scene_view.h"

#include <cmath>
#include <limits>

#include "viz/render/scene_view_impl.h"

namespace ms::viz {

using detail::toVec;

void SceneView::resetCamera() {
  if (const auto bounds = detail::sceneBounds(impl_->content))
    detail::fitCamera(*impl_->camera, *bounds, impl_->aspect(), impl_->scalarBarReservation());
}

void SceneView::setStandardView(StandardView view) {
  if (const auto bounds = detail::sceneBounds(impl_->content))
    detail::placeCamera(*impl_->camera, *bounds, view, impl_->aspect(), impl_->scalarBarReservation());
}

CameraPose SceneView::camera() const {
  CameraPose pose;
  pose.position = toVec(impl_->camera->GetPosition());
  pose.focalPoint = toVec(impl_->camera->GetFocalPoint());
  pose.viewUp = toVec(impl_->camera->GetViewUp());
  pose.viewAngleDegrees = impl_->camera->GetViewAngle();
  const double* centre = impl_->camera->GetWindowCenter();
  pose.windowCentre = Vec2(centre[0], centre[1]);
  return pose;
}

void SceneView::setCamera(const CameraPose& pose) {
  const Vec3 direction = pose.focalPoint - pose.position;
  if (!pose.position.allFinite() || !pose.focalPoint.allFinite() || !pose.viewUp.allFinite() ||
      !(direction.norm() > 0.0) || !(direction.normalized().cross(pose.viewUp).norm() > 1e-9) ||
      !(pose.viewAngleDegrees > 0.0 && pose.viewAngleDegrees < 180.0) || !pose.windowCentre.allFinite()) {
    throw InvalidInputError("A camera needs distinct finite position and focal point, a view-up not parallel to the "
                            "viewing direction, a view angle in (0, 180) degrees and a finite window centre.");
  }
  impl_->camera->SetPosition(pose.position.data());
  impl_->camera->SetFocalPoint(pose.focalPoint.data());
  impl_->camera->SetViewUp(pose.viewUp.data());
  impl_->camera->SetViewAngle(pose.viewAngleDegrees);
  impl_->camera->SetWindowCenter(pose.windowCentre.x(), pose.windowCentre.y());
  impl_->camera->OrthogonalizeViewUp();
  impl_->cameraPlaced = true;
}

void SceneView::setCameraFitting(const Vec3& direction, const Vec3& up) {
  if (!direction.allFinite() || !up.allFinite() || !(direction.norm() > 0.0) ||
      !(direction.normalized().cross(up).norm() > 1e-9)) {
    throw InvalidInputError("setCameraFitting needs a non-zero direction and an up vector not parallel to it.");
  }
  const auto bounds = detail::sceneBounds(impl_->content);
  const BoundingBox box = bounds ? *bounds : BoundingBox{Vec3::Constant(-1), Vec3::Constant(1)};
  detail::placeCamera(*impl_->camera, box, direction.normalized(), up, impl_->aspect(), impl_->scalarBarReservation());
  impl_->cameraPlaced = true;
}

double SceneView::scalarBarReservedPixels() const {
  return detail::scalarBarReservedPixels(impl_->content, impl_->width, impl_->height);
}

Eigen::Matrix3d SceneView::cameraRotation() const { return impl_->rotation(); }

void SceneView::setDevicePixelRatio(double ratio) {
  if (!(ratio > 0.0) || !std::isfinite(ratio)) {
    throw InvalidInputError("The device pixel ratio must be positive; got " + std::to_string(ratio) + ".");
  }
  impl_->pixelRatio = ratio;
}

void SceneView::setViewportSize(int width, int height) {
  impl_->width = std::max(width, 1);
  impl_->height = std::max(height, 1);
  impl_->sizeKnown = true;
}

std::pair<Vec3, Vec3> SceneView::displayToWorldRay(double x, double y) const { return impl_->ray(x, y); }

std::optional<Vec2> SceneView::worldToDisplay(const Vec3& point) const {
  const auto ndc = impl_->ndcOfWorld(point, static_cast<double>(impl_->width) / impl_->height);
  if (!ndc) return std::nullopt;
  const double deviceX = 0.5 * (ndc->x() + 1.0) * impl_->width;
  const double deviceY = impl_->height - 0.5 * (ndc->y() + 1.0) * impl_->height;
  return Vec2(deviceX / impl_->pixelRatio, deviceY / impl_->pixelRatio);
}

std::optional<SceneView::SurfacePick> SceneView::pick(double x, double y) const {
  const auto [origin, direction] = impl_->ray(x, y);
  std::optional<SurfacePick> best;
  double bestDistance = std::numeric_limits<double>::infinity();
  for (const auto& [id, layer] : impl_->content.surfaces) {
    if (!layer.visible || layer.style.opacity <= 0.0 || layer.mesh.triangles.empty()) continue;
    const auto hit = layer.pickTree().firstHit(origin, direction);
    if (!hit || !(hit->squaredDistance < bestDistance)) continue;
    bestDistance = hit->squaredDistance;
    best = SurfacePick{id, SurfacePoint{hit->triangle, hit->barycentric}, hit->point};
  }
  return best;
}

void SceneView::mousePress(MouseButton button, int x, int y, KeyModifiers modifiers) {
  using Motion = Impl::Motion;
  Motion motion = Motion::Rotate;
  if (button == MouseButton::Middle || (button == MouseButton::Left && modifiers.shift)) motion = Motion::Pan;
  if (button == MouseButton::Right || (button == MouseButton::Left && modifiers.control)) motion = Motion::Zoom;
  impl_->motion = motion;
  impl_->lastX = x;
  impl_->lastY = y;
}

void SceneView::mouseMove(int x, int y) {
  const int dx = x - impl_->lastX;
  const int dy = y - impl_->lastY;
  impl_->lastX = x;
  impl_->lastY = y;
  switch (impl_->motion) {
    case Impl::Motion::None:
      return;
    case Impl::Motion::Rotate:
      detail::rotateCamera(*impl_->camera, dx, dy, impl_->width, impl_->height);
      return;
    case Impl::Motion::Pan:
      detail::panCamera(*impl_->camera, dx, dy, impl_->height);
      return;
    case Impl::Motion::Zoom:
      // Dragging up zooms in; a drag over the full height changes the distance by e^2.
      detail::zoomCamera(*impl_->camera, std::exp(-2.0 * dy / std::max(impl_->height, 1)));
      return;
  }
}

void SceneView::mouseRelease(MouseButton /*button*/, int x, int y) {
  mouseMove(x, y);
  impl_->motion = Impl::Motion::None;
}

void SceneView::setInteracting(bool interacting) { impl_->interactingExplicitly = interacting; }

void SceneView::setAnimating(bool animating) { impl_->animating = animating; }

bool SceneView::interacting() const { return impl_->interacting(); }

void SceneView::setInteractionStandIns(int minimumTriangles, int triangles) {
  if (minimumTriangles < 1 || triangles < 4) {
    throw InvalidInputError("Stand-ins need a positive triangle threshold and at least 4 triangles; got " +
                            std::to_string(minimumTriangles) + " and " + std::to_string(triangles) + ".");
  }
  impl_->content.standIns = {minimumTriangles, triangles};  // a stand-in of another size is made again when drawn
}

std::size_t SceneView::lastDrawnSurfaceTriangles() const { return impl_->lastDrawnSurfaceTriangles; }

void SceneView::wheel(double steps) { detail::zoomCamera(*impl_->camera, std::pow(1.1, steps)); }

}  // namespace ms::viz
