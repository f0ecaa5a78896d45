#pragma once
// Internal to viz/render: a small X/Y/Z triad in the lower-left corner that turns with the camera,
// drawn by a second renderer layer (no interactor or widget needed).
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

class vtkCamera;
class vtkRenderWindow;

namespace ms::viz::detail {

// Adds the triad renderer as layer 1 of `window` (which gets two layers).
vtkSmartPointer<vtkRenderer> addOrientationAxes(vtkRenderWindow& window);
// Call before every render: the corner viewport for this window size, and the main camera's orientation.
void updateOrientationAxes(vtkRenderer& axes, vtkCamera& sceneCamera, int windowWidth, int windowHeight);

}  // namespace ms::viz::detail
