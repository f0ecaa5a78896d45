#include "viz/render/orientation_axes.h"

#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCaptionActor2D.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace ms::viz::detail {
namespace {

constexpr int kTriadPixels = 110;

void styleCaption(vtkCaptionActor2D* caption) {
  vtkTextProperty* text = caption->GetCaptionTextProperty();
  text->SetColor(0.95, 0.95, 0.95);
  text->SetFontFamilyToArial();
  text->SetBold(true);
  text->SetItalic(false);
  text->SetShadow(false);
  text->SetFontSize(13);
  caption->GetTextActor()->SetTextScaleModeToNone();
}

}  // namespace

vtkSmartPointer<vtkRenderer> addOrientationAxes(vtkRenderWindow& window) {
  auto renderer = vtkSmartPointer<vtkRenderer>::New();
  renderer->SetLayer(1);
  renderer->InteractiveOff();
  vtkNew<vtkAxesActor> axes;
  axes->SetShaftTypeToCylinder();
  axes->SetCylinderRadius(0.04);
  axes->SetConeRadius(0.35);
  axes->SetNormalizedTipLength(0.25, 0.25, 0.25);
  styleCaption(axes->GetXAxisCaptionActor2D());
  styleCaption(axes->GetYAxisCaptionActor2D());
  styleCaption(axes->GetZAxisCaptionActor2D());
  renderer->AddActor(axes);
  window.SetNumberOfLayers(2);
  window.AddRenderer(renderer);
  return renderer;
}

void updateOrientationAxes(vtkRenderer& axes, vtkCamera& sceneCamera, int windowWidth, int windowHeight) {
  const double w = std::min(1.0, static_cast<double>(kTriadPixels) / std::max(windowWidth, 1));
  const double h = std::min(1.0, static_cast<double>(kTriadPixels) / std::max(windowHeight, 1));
  axes.SetViewport(0.0, 0.0, w, h);
  vtkCamera* camera = axes.GetActiveCamera();
  double direction[3];
  double up[3];
  sceneCamera.GetDirectionOfProjection(direction);
  sceneCamera.GetViewUp(up);
  // The unit axes seen from the scene camera's direction, at a distance that frames them.
  constexpr double kDistance = 5.2;
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetPosition(-kDistance * direction[0], -kDistance * direction[1], -kDistance * direction[2]);
  camera->SetViewUp(up);
  camera->SetViewAngle(30.0);
  axes.ResetCameraClippingRange();
}

}  // namespace ms::viz::detail
