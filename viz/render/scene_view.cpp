#include "viz/render/scene_view.h"

#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"
#include "viz/render/camera_motion.h"
#include "viz/render/orientation_axes.h"
#include "viz/render/scene_props.h"
#include "viz/render/x_display.h"

namespace ms::viz {
namespace {

constexpr int kMaxImageSide = 16384;

// Grabs the back buffer of a rendered window as VTK image data (origin bottom-left).
vtkSmartPointer<vtkImageData> grabWindow(vtkRenderWindow& window) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(&window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->ShouldRerenderOff();
  grab->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(grab->GetOutput());
  return image;
}

void requireSize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw InvalidInputError("An image of " + std::to_string(width) + " x " + std::to_string(height) +
                            " pixels was requested; each side must be between 1 and " +
                            std::to_string(kMaxImageSide) + ".");
  }
}

}  // namespace

struct SceneView::Impl {
  detail::SceneContent content;
  std::shared_ptr<void> display;  // shared by every render window of this view
  int nextId = 1;
  vtkNew<vtkCamera> camera;
  bool cameraPlaced = false;

  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderer> axesRenderer;
  bool showAxes = false;
  bool sceneChanged = true;
  int width = 1;
  int height = 1;

  enum class Motion { None, Rotate, Pan, Zoom };
  Motion motion = Motion::None;
  int lastX = 0;
  int lastY = 0;

  detail::SurfaceEntry& surface(SurfaceId id) {
    auto it = content.surfaces.find(id);
    if (it == content.surfaces.end()) {
      throw InvalidInputError("The scene has no surface with id " + std::to_string(id) + ".");
    }
    return it->second;
  }

  void changed() {
    sceneChanged = true;
    if (!cameraPlaced) {
      if (const auto bounds = detail::sceneBounds(content)) {
        detail::placeCamera(*camera, *bounds, StandardView::PlusZ);
        cameraPlaced = true;
      }
    }
  }

  // Opens the X connection on first use; throws ms::Error when there is none.
  void* requireDisplay() {
    if (!display) {
      std::string why;
      display = detail::openXDisplay(&why);
      if (!display) throw Error(why);
    }
    return display.get();
  }

  // The renderer settings every frame needs, on screen or off.
  void prepare(vtkRenderer& target) const {
    target.SetActiveCamera(camera);
    target.ResetCameraClippingRange();
  }
};

SceneView::SceneView() : impl_(std::make_unique<Impl>()) {
  impl_->camera->SetViewAngle(30.0);
}

SceneView::~SceneView() { detachFromWindow(); }

SceneView::SurfaceId SceneView::addSurface(const TriangleMesh& mesh, const SurfaceStyle& style) {
  detail::SurfaceEntry entry;
  entry.polyData = detail::polyDataFromMesh(mesh);
  entry.mesh = mesh;
  entry.style = style;
  const SurfaceId id = impl_->nextId++;
  impl_->content.surfaces.emplace(id, std::move(entry));
  impl_->changed();
  return id;
}

void SceneView::setScalars(SurfaceId id, const ScalarColoring& coloring) {
  detail::SurfaceEntry& entry = impl_->surface(id);
  if (coloring.values.size() != entry.mesh.vertices.size()) {
    throw InvalidInputError("The scalar field '" + coloring.name + "' has " + std::to_string(coloring.values.size()) +
                            " values, but the surface has " + std::to_string(entry.mesh.vertices.size()) +
                            " vertices.");
  }
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  for (double v : coloring.values) {
    if (!std::isfinite(v)) continue;
    low = std::min(low, v);
    high = std::max(high, v);
  }
  if (!(low <= high)) low = high = 0.0;  // no finite value: everything is drawn in the NaN colour
  if (coloring.symmetricAroundZero) {
    const double m = std::max(std::abs(low), std::abs(high));
    low = -m;
    high = m;
  }
  low = coloring.minimum.value_or(low);
  high = coloring.maximum.value_or(high);
  if (!(low < high)) {  // a constant field still needs a non-empty range
    const double pad = std::max(std::abs(low) * 1e-6, 1e-12);
    low -= pad;
    high += pad;
  }
  vtkNew<vtkDoubleArray> values;
  values->SetName(coloring.name.empty() ? "scalars" : coloring.name.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(coloring.values.size()));
  for (std::size_t i = 0; i < coloring.values.size(); ++i) values->SetValue(static_cast<vtkIdType>(i), coloring.values[i]);
  entry.polyData->GetPointData()->SetScalars(values);
  entry.coloring = coloring;
  entry.coloring->values.clear();  // kept once, in the VTK array
  entry.rangeMin = low;
  entry.rangeMax = high;
  impl_->changed();
}

void SceneView::clearScalars(SurfaceId id) {
  detail::SurfaceEntry& entry = impl_->surface(id);
  entry.polyData->GetPointData()->SetScalars(nullptr);
  entry.coloring.reset();
  impl_->changed();
}

void SceneView::setStyle(SurfaceId id, const SurfaceStyle& style) {
  impl_->surface(id).style = style;
  impl_->changed();
}

void SceneView::setVisible(SurfaceId id, bool visible) {
  impl_->surface(id).visible = visible;
  impl_->changed();
}

void SceneView::removeSurface(SurfaceId id) {
  impl_->surface(id);  // throws for an unknown id
  impl_->content.surfaces.erase(id);
  impl_->changed();
}

void SceneView::clear() {
  impl_->content.surfaces.clear();
  impl_->content.landmarks.clear();
  impl_->changed();
}

int SceneView::surfaceCount() const { return static_cast<int>(impl_->content.surfaces.size()); }

void SceneView::setLandmarks(const std::vector<Landmark>& landmarks, const LandmarkStyle& style) {
  impl_->content.landmarks = landmarks;
  impl_->content.landmarkStyle = style;
  impl_->changed();
}

void SceneView::setOrientationAxesVisible(bool visible) { impl_->showAxes = visible; }

void SceneView::setBackground(const Rgb& bottom, const std::optional<Rgb>& top) {
  impl_->content.background = bottom;
  impl_->content.backgroundTop = top;
  impl_->changed();
}

void SceneView::resetCamera() {
  if (const auto bounds = detail::sceneBounds(impl_->content)) detail::fitCamera(*impl_->camera, *bounds);
}

void SceneView::setStandardView(StandardView view) {
  if (const auto bounds = detail::sceneBounds(impl_->content)) detail::placeCamera(*impl_->camera, *bounds, view);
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

void SceneView::wheel(double steps) { detail::zoomCamera(*impl_->camera, std::pow(1.1, steps)); }

void SceneView::attachToNativeWindow(std::uintptr_t windowId, int width, int height) {
  detachFromWindow();
  void* display = impl_->requireDisplay();
  impl_->window = vtkSmartPointer<vtkRenderWindow>::New();
  impl_->window->SetDisplayId(display);
  impl_->window->SetWindowId(reinterpret_cast<void*>(windowId));
  impl_->renderer = vtkSmartPointer<vtkRenderer>::New();
  impl_->window->AddRenderer(impl_->renderer);
  impl_->axesRenderer = detail::addOrientationAxes(*impl_->window);
  impl_->sceneChanged = true;
  resizeWindow(width, height);
}

void SceneView::resizeWindow(int width, int height) {
  impl_->width = std::max(width, 1);
  impl_->height = std::max(height, 1);
  if (impl_->window) impl_->window->SetSize(impl_->width, impl_->height);
}

void SceneView::detachFromWindow() {
  if (!impl_->window) return;
  impl_->window->Finalize();
  impl_->axesRenderer = nullptr;
  impl_->renderer = nullptr;
  impl_->window = nullptr;
}

bool SceneView::isAttached() const { return impl_->window != nullptr; }

void SceneView::render() {
  if (!impl_->window) return;
  if (impl_->sceneChanged) {
    detail::populateRenderer(*impl_->renderer, impl_->content);
    impl_->sceneChanged = false;
  }
  impl_->prepare(*impl_->renderer);
  impl_->axesRenderer->SetDraw(impl_->showAxes);
  if (impl_->showAxes) detail::updateOrientationAxes(*impl_->axesRenderer, *impl_->camera, impl_->width, impl_->height);
  impl_->window->Render();
  detail::syncXDisplay(impl_->display.get());  // the frame is on screen when render() returns
}

RgbImage SceneView::renderImage(int width, int height) const {
  requireSize(width, height);
  void* display = impl_->requireDisplay();
  vtkNew<vtkRenderWindow> window;
  window->SetDisplayId(display);
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);  // identical images on every OpenGL implementation
  window->SetSize(width, height);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  detail::populateRenderer(*renderer, impl_->content);
  impl_->prepare(*renderer);
  if (impl_->showAxes) {
    const vtkSmartPointer<vtkRenderer> axes = detail::addOrientationAxes(*window);
    detail::updateOrientationAxes(*axes, *impl_->camera, width, height);
  }
  window->Render();
  const vtkSmartPointer<vtkImageData> image = grabWindow(*window);
  window->Finalize();

  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height) {
    throw Error("The offscreen renderer produced " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
                " pixels instead of the requested " + std::to_string(width) + " x " + std::to_string(height) + ".");
  }
  RgbImage result;
  result.width = width;
  result.height = height;
  result.pixels.resize(3 * static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const auto* source = static_cast<const std::uint8_t*>(image->GetScalarPointer());
  const std::size_t rowBytes = 3 * static_cast<std::size_t>(width);
  for (int row = 0; row < height; ++row) {  // VTK's rows start at the bottom
    std::memcpy(result.pixels.data() + rowBytes * static_cast<std::size_t>(row),
                source + rowBytes * static_cast<std::size_t>(height - 1 - row), rowBytes);
  }
  return result;
}

void SceneView::exportPng(const std::filesystem::path& path, int width, int height) const {
  const RgbImage pixels = renderImage(width, height);
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* target = static_cast<std::uint8_t*>(image->GetScalarPointer());
  const std::size_t rowBytes = 3 * static_cast<std::size_t>(width);
  for (int row = 0; row < height; ++row) {
    std::memcpy(target + rowBytes * static_cast<std::size_t>(height - 1 - row),
                pixels.pixels.data() + rowBytes * static_cast<std::size_t>(row), rowBytes);
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* encoded = writer->GetResult();
  if (encoded == nullptr || encoded->GetNumberOfValues() == 0) {
    throw FileError(path, "The PNG encoder produced no data.");
  }
  const auto* bytes = reinterpret_cast<const char*>(encoded->GetPointer(0));
  const auto count = static_cast<std::streamsize>(encoded->GetNumberOfValues());
  writeFileAtomically(path, [bytes, count](std::ostream& out) { out.write(bytes, count); }, /*binary=*/true);
}

}  // namespace ms::viz
