#pragma once
// Internal to viz/render: camera placement and mouse-driven motion, computed here rather than by
// a VTK interactor so that no VTK event loop is ever involved.
#include "core/mesh/triangle_mesh.h"
#include "viz/render/scene_view.h"

class vtkCamera;

namespace ms::viz::detail {

// Puts the whole box in view along the camera's current direction of projection, for a viewport of
// the given aspect (width / height): a view narrower than high fits the horizontal angle. The
// right `reservedRight` fraction of the width stays free: the box is fitted into the rest and the
// window centre moves its middle there (the camera still turns about the box centre).
void fitCamera(vtkCamera& camera, const BoundingBox& box, double aspect = 1.0, double reservedRight = 0.0);
// Looks at the box centre from the named side, then fits.
void placeCamera(vtkCamera& camera, const BoundingBox& box, StandardView view, double aspect = 1.0,
                 double reservedRight = 0.0);
// Camera on the side `fromCentre` (unit) of the box centre, `up` made orthogonal, then fitted.
void placeCamera(vtkCamera& camera, const BoundingBox& box, const Vec3& fromCentre, const Vec3& up, double aspect = 1.0,
                 double reservedRight = 0.0);

// dx, dy: pointer motion in pixels (y down, as Qt); width, height: the viewport in pixels.
void rotateCamera(vtkCamera& camera, int dx, int dy, int width, int height);
void panCamera(vtkCamera& camera, int dx, int dy, int height);
// factor > 1 moves towards the focal point.
void zoomCamera(vtkCamera& camera, double factor);

}  // namespace ms::viz::detail
