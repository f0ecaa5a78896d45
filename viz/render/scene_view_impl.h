#pragma once
// Internal to viz/render: SceneView's private state (the layers, the camera, the render targets) and
// the small geometry of the camera it needs, shared by the parts of SceneView:
// scene_view.cpp (content: surfaces, textures, morphs, lines, arrows, landmarks),
// scene_view_camera.cpp (camera, picking, display <-> world, mouse) and
// scene_view_output.cpp (windows, offscreen renders, tiles, figure export).
#include <vtkCamera.h>
#include <vtkCullerCollection.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtk_glew.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "core/common/errors.h"
#include "viz/render/camera_motion.h"
#include "viz/render/figure_writer.h"
#include "viz/render/orientation_axes.h"
#include "viz/render/scene_props.h"
#include "viz/render/scene_view.h"
#include "viz/render/x_display.h"

namespace ms::viz {
namespace detail {

inline Vec3 toVec(const double* v) { return {v[0], v[1], v[2]}; }

// One render window with its scene renderer, the corner triad and the props built from the layers.
struct Target {
  vtkSmartPointer<vtkRenderWindow> window;
  vtkSmartPointer<vtkRenderer> renderer;
  vtkSmartPointer<vtkRenderer> axes;
  std::unique_ptr<detail::RendererProps> props;  // declared last: released before the renderer

  void create(void* display) {
    window = vtkSmartPointer<vtkRenderWindow>::New();
    window->SetDisplayId(display);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    // No frustum culling by prop bounds: a GPU morph's VTK bounds are its start shape's.
    renderer->GetCullers()->RemoveAllItems();
    // Lit by the light kit alone (RendererProps::sync): without this, a render before the first
    // sync (the offscreen context's creation) added VTK's automatic headlight at full intensity.
    renderer->AutomaticLightCreationOff();
    window->AddRenderer(renderer);
    props = std::make_unique<detail::RendererProps>(*renderer);
  }
  void release() {
    if (!window) return;
    props.reset();
    window->Finalize();
    axes = nullptr;
    renderer = nullptr;
    window = nullptr;
  }
};

}  // namespace detail

struct SceneView::Impl {
  detail::SceneContent content;
  std::shared_ptr<void> display;  // shared by every render window of this view
  int nextId = 1;
  vtkNew<vtkCamera> camera;
  bool cameraPlaced = false;

  detail::Target attached;
  detail::Target offscreen;  // kept between renders: its props and uploads persist
  int maxTileSide = 0;  // queried from OpenGL on the first offscreen render
  RenderTimings timings;
  bool showAxes = false;
  int width = 1;   // viewport in device pixels
  int height = 1;
  bool sizeKnown = false;  // set by setViewportSize (or a resize): until then fits reserve nothing
  double pixelRatio = 1.0;

  enum class Motion { None, Rotate, Pan, Zoom };
  Motion motion = Motion::None;
  bool interactingExplicitly = false;  // setInteracting
  bool animating = false;              // setAnimating
  std::size_t lastDrawnSurfaceTriangles = 0;
  bool interacting() const { return interactingExplicitly || animating || motion != Motion::None; }
  int lastX = 0;
  int lastY = 0;

  detail::SurfaceLayer& surface(SurfaceId id) {
    auto it = content.surfaces.find(id);
    if (it == content.surfaces.end()) {
      throw InvalidInputError("The scene has no surface with id " + std::to_string(id) + ".");
    }
    return it->second;
  }
  template <typename Layer>
  Layer& layer(std::map<int, Layer>& layers, LayerId id, const char* what) {
    auto it = layers.find(id);
    if (it == layers.end()) throw InvalidInputError(std::string("The scene has no ") + what + " layer with id " + std::to_string(id) + ".");
    return it->second;
  }

  // Adds a layer in place (its arrays wrap its own vectors, so it must not move afterwards);
  // nothing is added when `initialize` throws.
  template <typename Layer, typename Initialize>
  int addLayer(std::map<int, Layer>& layers, Initialize initialize) {
    const int id = nextId++;
    Layer& layer = layers[id];
    try {
      initialize(layer);
    } catch (...) {
      layers.erase(id);
      throw;
    }
    changed();
    return id;
  }

  void changed() {
    if (!cameraPlaced) {
      if (const auto bounds = detail::sceneBounds(content)) {
        detail::placeCamera(*camera, *bounds, StandardView::PlusZ);
        cameraPlaced = true;
      }
    }
  }

  void* requireDisplay() { return detail::requireXDisplay(display); }

  // Camera axes: rows right, up, back.
  Eigen::Matrix3d rotation() const {
    vtkMatrix4x4* view = camera->GetViewTransformMatrix();
    Eigen::Matrix3d r;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) r(i, j) = view->GetElement(i, j);
    return r;
  }
  double aspect() const { return static_cast<double>(width) / height; }
  double scalarBarReservation() const { return sizeKnown ? detail::scalarBarReservation(content, width, height) : 0.0; }
  Vec2 windowCentre() const { return {camera->GetWindowCenter()[0], camera->GetWindowCenter()[1]}; }
  double tanHalfAngle() const { return std::tan(camera->GetViewAngle() * M_PI / 360.0); }

  // Normalized device coordinates [-1, 1] (y up) of a logical position, and back.
  Vec2 ndcOf(double x, double y) const {
    const double dx = x * pixelRatio;
    const double dy = height - y * pixelRatio;
    return {2.0 * dx / width - 1.0, 2.0 * dy / height - 1.0};
  }
  std::pair<Vec3, Vec3> ray(double x, double y) const {
    const Vec2 ndc = ndcOf(x, y) + windowCentre();  // the frustum spans [c - 1, c + 1] (see fitCamera)
    const Eigen::Matrix3d r = rotation();
    const Vec3 right = r.row(0).transpose();
    const Vec3 up = r.row(1).transpose();
    const Vec3 forward = -r.row(2).transpose();
    const double aspect = static_cast<double>(width) / height;
    const Vec3 position = detail::toVec(camera->GetPosition());
    if (camera->GetParallelProjection()) {
      const double scale = camera->GetParallelScale();
      return {position + ndc.x() * scale * aspect * right + ndc.y() * scale * up, forward};
    }
    const double t = tanHalfAngle();
    return {position, (forward + ndc.x() * t * aspect * right + ndc.y() * t * up).normalized()};
  }

  // Normalized device coordinates of a world point for an image of the given aspect; nullopt
  // behind a perspective camera.
  std::optional<Vec2> ndcOfWorld(const Vec3& point, double aspect) const {
    const Vec3 local = rotation() * (point - detail::toVec(camera->GetPosition()));  // x right, y up, z back
    if (camera->GetParallelProjection()) {
      const double scale = camera->GetParallelScale();
      return Vec2(local.x() / (scale * aspect), local.y() / scale) - windowCentre();
    }
    const double depth = -local.z();
    if (!(depth > 0.0)) return std::nullopt;
    const double t = tanHalfAngle();
    return Vec2(local.x() / (depth * t * aspect), local.y() / (depth * t)) - windowCentre();
  }

  // Whether no visible surface lies between the camera and `point` (beyond `tolerance` of it).
  bool unoccluded(const Vec3& point, double tolerance) const {
    const Vec3 forward = -rotation().row(2).transpose();
    const Vec3 origin = camera->GetParallelProjection() ? Vec3(point - 1e3 * (point - detail::toVec(camera->GetPosition())).norm() * forward)
                                                        : detail::toVec(camera->GetPosition());
    const Vec3 toPoint = point - origin;
    const double distance = toPoint.norm();
    if (!(distance > tolerance)) return true;
    for (const auto& [id, layer] : content.surfaces) {
      if (!layer.visible || layer.style.opacity <= 0.0 || layer.mesh.triangles.empty()) continue;
      // During a GPU morph: hidden only when the surface hides the point at both endpoints.
      bool hidden = true;
      for (const TriangleBvh* tree : layer.occluderTrees()) {
        const auto hit = tree->firstHit(origin, toPoint / distance);
        hidden = hidden && hit && hit->distance() < distance - tolerance;
      }
      if (hidden) return false;
    }
    return true;
  }

  // Label anchors (image pixels, origin bottom-left) of the landmarks seen from the camera.
  std::vector<std::optional<Vec2>> labelAnchors(int imageWidth, int imageHeight) const {
    std::vector<std::optional<Vec2>> anchors(content.landmarks.size());
    if (!content.landmarkStyle.showLabels) return anchors;
    const auto bounds = detail::sceneBounds(content);
    const double tolerance = 2.0 * content.landmarkStyle.radiusRelative * (bounds ? bounds->diagonal() : 1.0);
    for (std::size_t i = 0; i < content.landmarks.size(); ++i) {
      const Landmark& landmark = content.landmarks[i];
      if (landmark.label.empty() || !unoccluded(landmark.position, tolerance)) continue;
      if (const auto ndc = ndcOfWorld(landmark.position, static_cast<double>(imageWidth) / imageHeight)) {
        anchors[i] = Vec2(0.5 * (ndc->x() + 1.0) * imageWidth, 0.5 * (ndc->y() + 1.0) * imageHeight);
      }
    }
    return anchors;
  }

  // standIns: large surfaces drawn as their stand-ins (the camera is moving), else whole.
  void syncTarget(detail::Target& target, int imageWidth, int imageHeight, bool standIns) {
    target.props->sync(content);
    lastDrawnSurfaceTriangles = target.props->drawStandIns(content, standIns);
    target.renderer->SetActiveCamera(camera);
    resetClippingRange(*target.renderer);
    target.props->adaptToImage(content, imageWidth, imageHeight);
  }

  // VTK's prop bounds are those of the uploaded points, i.e. a GPU morph's start: the scene's own
  // bounds (CPU positions at the current t) are merged in so the morphed shape is never clipped.
  void resetClippingRange(vtkRenderer& renderer) const {
    double bounds[6];
    renderer.ComputeVisiblePropBounds(bounds);
    if (const auto own = detail::sceneBounds(content)) {
      const bool valid = bounds[0] <= bounds[1];
      for (int axis = 0; axis < 3; ++axis) {
        bounds[2 * axis] = valid ? std::min(bounds[2 * axis], own->min[axis]) : own->min[axis];
        bounds[2 * axis + 1] = valid ? std::max(bounds[2 * axis + 1], own->max[axis]) : own->max[axis];
      }
    }
    if (bounds[0] <= bounds[1]) {
      renderer.ResetCameraClippingRange(bounds);
    } else {
      renderer.ResetCameraClippingRange();
    }
  }

  void ensureOffscreen() {
    if (offscreen.window) return;
    offscreen.create(requireDisplay());
    offscreen.window->SetOffScreenRendering(1);
    offscreen.window->SetMultiSamples(0);  // identical images on every OpenGL implementation
    offscreen.window->SetAlphaBitPlanes(1);
    offscreen.window->SetSize(1, 1);
    offscreen.window->Render();  // creates the context
    offscreen.window->MakeCurrent();
    GLint renderbuffer = 0;
    GLint viewport[2] = {0, 0};
    if (auto* gl = vtkOpenGLRenderWindow::SafeDownCast(offscreen.window)) {
      gl->GetState()->vtkglGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
      gl->GetState()->vtkglGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
    }
    maxTileSide = std::max(64, std::min({static_cast<int>(renderbuffer), static_cast<int>(viewport[0]),
                                         static_cast<int>(viewport[1]), kMaxFigureSide}));
  }

  // The scene at width x height, 3 or 4 channels, rows in the given order (VTK's and the figure
  // writers' bottom first, or images' top first); tiles no larger than tileLimit; standIns: see
  // syncTarget (figures never).
  enum class RowOrder { BottomFirst, TopFirst };
  std::vector<std::uint8_t> renderOffscreen(int imageWidth, int imageHeight, bool rgba, bool transparent, int tileLimit,
                                            RowOrder order, bool standIns = false);
};

}  // namespace ms::viz
