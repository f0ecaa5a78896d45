#include "viz/render/camera_motion.h"

#include <vtkCamera.h>
#include <vtkMath.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace ms::viz::detail {
namespace {

// Degrees of rotation for a drag across the whole viewport (as VTK's trackball camera style).
constexpr double kDegreesPerViewport = 200.0;

Vec3 toVec(const double* v) { return {v[0], v[1], v[2]}; }

}  // namespace

void fitCamera(vtkCamera& camera, const BoundingBox& box, double aspect, double reservedRight) {
  const double reserved = std::clamp(reservedRight, 0.0, 0.9);
  const double usableAspect = aspect > 0.0 ? aspect * (1.0 - reserved) : 1.0;
  const double narrow = std::min(usableAspect, 1.0);  // horizontal extent / vertical
  // vtkCamera draws the focal point at x = -c in normalized device coordinates for window centre c:
  // the middle of the free part [-1, 1 - 2 reserved].
  camera.SetWindowCenter(reserved, 0.0);
  const Vec3 centre = 0.5 * (box.min + box.max);
  const double radius = std::max(0.5 * box.diagonal(), 1e-9);
  Vec3 direction = toVec(camera.GetDirectionOfProjection());  // from camera to focal point
  if (!(direction.norm() > 0.0)) direction = Vec3(0, 0, -1);
  direction.normalize();
  // Distance at which a sphere of `radius` fills the vertical view angle (or the horizontal one of a
  // narrow view), with a small margin.
  const double halfAngle = std::atan(std::tan(vtkMath::RadiansFromDegrees(camera.GetViewAngle()) / 2.0) * narrow);
  const double distance = 1.08 * radius / std::sin(halfAngle);
  const Vec3 position = centre - distance * direction;
  camera.SetFocalPoint(centre.data());
  camera.SetPosition(position.data());
  camera.SetParallelScale(radius / narrow);
  camera.SetClippingRange(std::max(distance - 2 * radius, 1e-3 * distance), distance + 2 * radius);
}

void placeCamera(vtkCamera& camera, const BoundingBox& box, StandardView view, double aspect, double reservedRight) {
  Vec3 fromCentre(0, 0, 1);
  Vec3 up(0, 1, 0);
  switch (view) {
    case StandardView::PlusX: fromCentre = {1, 0, 0}; up = {0, 0, 1}; break;
    case StandardView::MinusX: fromCentre = {-1, 0, 0}; up = {0, 0, 1}; break;
    case StandardView::PlusY: fromCentre = {0, 1, 0}; up = {0, 0, 1}; break;
    case StandardView::MinusY: fromCentre = {0, -1, 0}; up = {0, 0, 1}; break;
    case StandardView::PlusZ: fromCentre = {0, 0, 1}; up = {0, 1, 0}; break;
    case StandardView::MinusZ: fromCentre = {0, 0, -1}; up = {0, 1, 0}; break;
    case StandardView::Isometric: fromCentre = Vec3(1, -1, 1).normalized(); up = {0, 0, 1}; break;
  }
  placeCamera(camera, box, fromCentre, up, aspect, reservedRight);
}

void placeCamera(vtkCamera& camera, const BoundingBox& box, const Vec3& fromCentre, const Vec3& up, double aspect,
                 double reservedRight) {
  const Vec3 centre = 0.5 * (box.min + box.max);
  const Vec3 position = centre + fromCentre;
  const Vec3 orthogonalUp = (up - up.dot(fromCentre) * fromCentre).normalized();
  camera.SetFocalPoint(centre.data());
  camera.SetPosition(position.data());
  camera.SetViewUp(orthogonalUp.data());
  fitCamera(camera, box, aspect, reservedRight);
}

void rotateCamera(vtkCamera& camera, int dx, int dy, int width, int height) {
  const double azimuth = -kDegreesPerViewport * dx / std::max(width, 1);
  const double elevation = kDegreesPerViewport * dy / std::max(height, 1);
  camera.Azimuth(azimuth);
  camera.Elevation(elevation);
  camera.OrthogonalizeViewUp();
}

void panCamera(vtkCamera& camera, int dx, int dy, int height) {
  const Vec3 focal = toVec(camera.GetFocalPoint());
  const Vec3 position = toVec(camera.GetPosition());
  const double distance = (focal - position).norm();
  const double worldPerPixel =
      camera.GetParallelProjection()
          ? 2.0 * camera.GetParallelScale() / std::max(height, 1)
          : 2.0 * distance * std::tan(vtkMath::RadiansFromDegrees(camera.GetViewAngle()) / 2.0) / std::max(height, 1);
  const Vec3 forward = (focal - position).normalized();
  const Vec3 up = toVec(camera.GetViewUp()).normalized();
  const Vec3 right = forward.cross(up).normalized();
  // The scene follows the pointer: the camera moves the opposite way.
  const Vec3 shift = worldPerPixel * (-static_cast<double>(dx) * right + static_cast<double>(dy) * up);
  const Vec3 newFocal = focal + shift;
  const Vec3 newPosition = position + shift;
  camera.SetFocalPoint(newFocal.data());
  camera.SetPosition(newPosition.data());
}

void zoomCamera(vtkCamera& camera, double factor) {
  if (!(factor > 0.0)) return;
  if (camera.GetParallelProjection()) {
    camera.SetParallelScale(camera.GetParallelScale() / factor);
  } else {
    camera.Dolly(factor);
  }
}

}  // namespace ms::viz::detail
