#include "viz/render/scene_view.h"

#include <vtkCamera.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkOpenGLState.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>
#include <vtk_glew.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>

#include "core/common/errors.h"
#include "viz/render/camera_motion.h"
#include "viz/render/figure_writer.h"
#include "viz/render/orientation_axes.h"
#include "viz/render/scene_props.h"
#include "viz/render/x_display.h"

namespace ms::viz {
namespace {

Vec3 toVec(const double* v) { return {v[0], v[1], v[2]}; }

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

}  // namespace

struct SceneView::Impl {
  detail::SceneContent content;
  std::shared_ptr<void> display;  // shared by every render window of this view
  int nextId = 1;
  vtkNew<vtkCamera> camera;
  bool cameraPlaced = false;

  Target attached;
  Target offscreen;  // kept between renders: its props and uploads persist
  int maxTileSide = 0;  // queried from OpenGL on the first offscreen render
  RenderTimings timings;
  bool showAxes = false;
  int width = 1;   // viewport in device pixels
  int height = 1;
  double pixelRatio = 1.0;

  enum class Motion { None, Rotate, Pan, Zoom };
  Motion motion = Motion::None;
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
  double tanHalfAngle() const { return std::tan(camera->GetViewAngle() * M_PI / 360.0); }

  // Normalized device coordinates [-1, 1] (y up) of a logical position, and back.
  Vec2 ndcOf(double x, double y) const {
    const double dx = x * pixelRatio;
    const double dy = height - y * pixelRatio;
    return {2.0 * dx / width - 1.0, 2.0 * dy / height - 1.0};
  }
  std::pair<Vec3, Vec3> ray(double x, double y) const {
    const Vec2 ndc = ndcOf(x, y);
    const Eigen::Matrix3d r = rotation();
    const Vec3 right = r.row(0).transpose();
    const Vec3 up = r.row(1).transpose();
    const Vec3 forward = -r.row(2).transpose();
    const double aspect = static_cast<double>(width) / height;
    const Vec3 position = toVec(camera->GetPosition());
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
    const Vec3 local = rotation() * (point - toVec(camera->GetPosition()));  // x right, y up, z back
    if (camera->GetParallelProjection()) {
      const double scale = camera->GetParallelScale();
      return Vec2(local.x() / (scale * aspect), local.y() / scale);
    }
    const double depth = -local.z();
    if (!(depth > 0.0)) return std::nullopt;
    const double t = tanHalfAngle();
    return Vec2(local.x() / (depth * t * aspect), local.y() / (depth * t));
  }

  // Whether no visible surface lies between the camera and `point` (beyond `tolerance` of it).
  bool unoccluded(const Vec3& point, double tolerance) const {
    const Vec3 forward = -rotation().row(2).transpose();
    const Vec3 origin = camera->GetParallelProjection() ? Vec3(point - 1e3 * (point - toVec(camera->GetPosition())).norm() * forward)
                                                        : toVec(camera->GetPosition());
    const Vec3 toPoint = point - origin;
    const double distance = toPoint.norm();
    if (!(distance > tolerance)) return true;
    for (const auto& [id, layer] : content.surfaces) {
      if (!layer.visible || layer.style.opacity <= 0.0 || layer.mesh.triangles.empty()) continue;
      if (!layer.bvh) layer.bvh = std::make_unique<TriangleBvh>(layer.mesh);
      const auto hit = layer.bvh->firstHit(origin, toPoint / distance);
      if (hit && hit->distance() < distance - tolerance) return false;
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

  void syncTarget(Target& target, int imageWidth, int imageHeight) {
    target.props->sync(content);
    target.renderer->SetActiveCamera(camera);
    target.renderer->ResetCameraClippingRange();
    target.props->adaptToImage(content, imageWidth, imageHeight);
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

  // The scene at width x height, bottom row first, 3 or 4 channels; tiles no larger than tileLimit.
  std::vector<std::uint8_t> renderOffscreen(int imageWidth, int imageHeight, bool rgba, bool transparent, int tileLimit);
};

std::vector<std::uint8_t> SceneView::Impl::renderOffscreen(int imageWidth, int imageHeight, bool rgba, bool transparent,
                                                           int tileLimit) {
  using Clock = std::chrono::steady_clock;
  detail::requireFigureSize(imageWidth, imageHeight);
  timings = RenderTimings{};
  ensureOffscreen();
  const int limit = tileLimit > 0 ? std::min(tileLimit, maxTileSide) : maxTileSide;
  const int columns = (imageWidth + limit - 1) / limit;
  const int rows = (imageHeight + limit - 1) / limit;
  const int channels = rgba ? 4 : 3;
  Target& target = offscreen;
  const auto syncStart = Clock::now();
  syncTarget(target, imageWidth, imageHeight);
  timings.renderSeconds += std::chrono::duration<double>(Clock::now() - syncStart).count();
  target.renderer->SetBackgroundAlpha(transparent ? 0.0 : 1.0);
  if (transparent) target.renderer->GradientBackgroundOff();
  if (showAxes && !target.axes) target.axes = detail::addOrientationAxes(*target.window);
  if (target.axes) target.axes->SetDraw(showAxes);

  // A tile is the full image's view frustum cut down: the view angle (or parallel scale) shrinks
  // to the tile's height and the window centre moves to the tile's centre (vtkCamera's frustum is
  // [(c - 1) w, (c + 1) w] for window centre c and half-width w).
  const std::vector<std::optional<Vec2>> anchors = labelAnchors(imageWidth, imageHeight);
  vtkNew<vtkCamera> tileCamera;
  const double fullTan = tanHalfAngle();
  std::vector<std::uint8_t> image(static_cast<std::size_t>(channels) * imageWidth * imageHeight);
  vtkNew<vtkUnsignedCharArray> tilePixels;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const int x0 = column * imageWidth / columns;
      const int x1 = (column + 1) * imageWidth / columns;
      const int y0 = row * imageHeight / rows;
      const int y1 = (row + 1) * imageHeight / rows;
      const int tileWidth = x1 - x0;
      const int tileHeight = y1 - y0;
      target.window->SetSize(tileWidth, tileHeight);
      const bool tiled = columns > 1 || rows > 1;
      if (tiled) {
        tileCamera->DeepCopy(camera);
        const double fraction = static_cast<double>(tileHeight) / imageHeight;
        tileCamera->SetViewAngle(2.0 * std::atan(fullTan * fraction) * 180.0 / M_PI);
        tileCamera->SetParallelScale(camera->GetParallelScale() * fraction);
        const double centreX = 2.0 * (x0 + 0.5 * tileWidth) / imageWidth - 1.0;
        const double centreY = 2.0 * (y0 + 0.5 * tileHeight) / imageHeight - 1.0;
        tileCamera->SetWindowCenter(centreX * imageWidth / tileWidth, centreY * imageHeight / tileHeight);
        target.renderer->SetActiveCamera(tileCamera);
        target.renderer->ResetCameraClippingRange();
      }
      target.props->placeOverlays(imageWidth, imageHeight, x0, y0, tileWidth, tileHeight);
      target.props->placeLabels(content, anchors, x0, y0);
      if (target.axes && showAxes) {
        // The corner triad belongs to the lower-left tile only.
        target.axes->SetDraw(x0 == 0 && y0 == 0);
        detail::updateOrientationAxes(*target.axes, *camera, tileWidth, tileHeight);
      }
      const auto renderStart = Clock::now();
      target.window->Render();
      const auto readStart = Clock::now();
      timings.renderSeconds += std::chrono::duration<double>(readStart - renderStart).count();
      if (rgba) {
        target.window->GetRGBACharPixelData(0, 0, tileWidth - 1, tileHeight - 1, 0, tilePixels);
      } else {
        target.window->GetPixelData(0, 0, tileWidth - 1, tileHeight - 1, 0, tilePixels);
      }
      const auto* source = tilePixels->GetPointer(0);
      const std::size_t rowBytes = static_cast<std::size_t>(channels) * tileWidth;
      for (int y = 0; y < tileHeight; ++y) {
        std::memcpy(image.data() + static_cast<std::size_t>(channels) * (static_cast<std::size_t>(y0 + y) * imageWidth + x0),
                    source + rowBytes * y, rowBytes);
      }
      timings.readBackSeconds += std::chrono::duration<double>(Clock::now() - readStart).count();
    }
  }
  timings.tiles = rows * columns;
  target.renderer->SetActiveCamera(camera);
  target.renderer->SetBackgroundAlpha(1.0);
  return image;
}

SceneView::SceneView() : impl_(std::make_unique<Impl>()) {
  impl_->camera->SetViewAngle(30.0);
  // Coincident lines and surfaces are resolved by depth offsets (set per mapper in scene_props).
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
}

SceneView::~SceneView() {
  detachFromWindow();
  impl_->offscreen.release();
}

SceneView::SurfaceId SceneView::addSurface(const TriangleMesh& mesh, const SurfaceStyle& style) {
  return impl_->addLayer(impl_->content.surfaces, [&](detail::SurfaceLayer& layer) {
    detail::initializeSurface(layer, mesh);
    layer.style = style;
  });
}

void SceneView::setSurfacePositions(SurfaceId id, const std::vector<Vec3>& positions) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  if (positions.size() != layer.mesh.vertices.size()) {
    throw InvalidInputError("New positions: " + std::to_string(positions.size()) + " given, but the surface has " +
                            std::to_string(layer.mesh.vertices.size()) + " vertices.");
  }
  detail::updateSurfacePositions(layer, positions);
}

const TriangleMesh& SceneView::surfaceMesh(SurfaceId id) const { return impl_->surface(id).mesh; }

void SceneView::setScalars(SurfaceId id, const ScalarColoring& coloring) {
  detail::SurfaceLayer& entry = impl_->surface(id);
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
  vtkPointData* pointData = entry.polyData->GetPointData();
  auto* values = vtkDoubleArray::SafeDownCast(pointData->GetScalars());
  if (values == nullptr) {
    vtkNew<vtkDoubleArray> created;
    pointData->SetScalars(created);
    values = created;
  }
  values->SetName(coloring.name.empty() ? "scalars" : coloring.name.c_str());
  values->SetNumberOfValues(static_cast<vtkIdType>(coloring.values.size()));  // same count: same storage
  std::copy(coloring.values.begin(), coloring.values.end(), values->GetPointer(0));
  values->Modified();
  const bool barChanged = !entry.coloring || entry.coloring->name != coloring.name ||
                          entry.coloring->units != coloring.units ||
                          entry.coloring->showScalarBar != coloring.showScalarBar;
  const bool propsChanged = !entry.coloring;
  // The table is shared by every mapper and the bar: new colours or range are written into it.
  const vtkSmartPointer<vtkLookupTable> colors = detail::lookupTable(coloring.map, low, high);
  entry.lookup->DeepCopy(colors);
  entry.lookup->Modified();
  entry.coloring = coloring;
  entry.coloring->values.clear();  // kept once, in the VTK array
  if (propsChanged) ++entry.version;
  if (barChanged) ++impl_->content.scalarBarVersion;
}

void SceneView::setScalarRange(SurfaceId id, double low, double high) {
  detail::SurfaceLayer& entry = impl_->surface(id);
  if (!std::isfinite(low) || !std::isfinite(high) || !(low < high)) {
    throw InvalidInputError("A colour range needs finite bounds with low < high; got [" + std::to_string(low) + ", " +
                            std::to_string(high) + "].");
  }
  entry.lookup->SetTableRange(low, high);
  entry.lookup->Modified();
}

void SceneView::clearScalars(SurfaceId id) {
  detail::SurfaceLayer& entry = impl_->surface(id);
  entry.polyData->GetPointData()->SetScalars(nullptr);
  entry.coloring.reset();
  ++entry.version;
  ++impl_->content.scalarBarVersion;
}

namespace {
void writeTextureCoordinates(detail::SurfaceLayer& layer, const std::vector<Vec2>& uv) {
  if (uv.size() != layer.mesh.vertices.size()) {
    throw InvalidInputError("Texture coordinates: " + std::to_string(uv.size()) + " given, but the surface has " +
                            std::to_string(layer.mesh.vertices.size()) + " vertices.");
  }
  if (!layer.textureCoordinates) {
    layer.textureCoordinates = vtkSmartPointer<vtkFloatArray>::New();
    layer.textureCoordinates->SetName("TextureCoordinates");
    layer.textureCoordinates->SetNumberOfComponents(2);
  }
  layer.textureCoordinates->SetNumberOfTuples(static_cast<vtkIdType>(uv.size()));
  float* target = layer.textureCoordinates->GetPointer(0);
  for (std::size_t i = 0; i < uv.size(); ++i) {
    target[2 * i] = static_cast<float>(uv[i].x());
    target[2 * i + 1] = static_cast<float>(uv[i].y());
  }
  layer.textureCoordinates->Modified();
  layer.polyData->GetPointData()->SetTCoords(layer.textureCoordinates);
}
}  // namespace

void SceneView::setTexture(SurfaceId id, const TextureImage& image, const std::vector<Vec2>& uvPerVertex) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw InvalidInputError("A texture of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                            " texels needs " + std::to_string(4LL * image.width * image.height) + " RGBA bytes; got " +
                            std::to_string(image.rgba.size()) + ".");
  }
  writeTextureCoordinates(layer, uvPerVertex);
  auto texture = vtkSmartPointer<vtkImageData>::New();
  texture->SetDimensions(image.width, image.height, 1);
  texture->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  std::memcpy(texture->GetScalarPointer(), image.rgba.data(), image.rgba.size());
  layer.texture = texture;
  ++layer.version;
  ++impl_->content.scalarBarVersion;
}

void SceneView::setTextureCoordinates(SurfaceId id, const std::vector<Vec2>& uvPerVertex) {
  writeTextureCoordinates(impl_->surface(id), uvPerVertex);
}

void SceneView::clearTexture(SurfaceId id) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  layer.texture = nullptr;
  layer.polyData->GetPointData()->SetTCoords(nullptr);
  layer.textureCoordinates = nullptr;
  ++layer.version;
  ++impl_->content.scalarBarVersion;
}

void SceneView::setStyle(SurfaceId id, const SurfaceStyle& style) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  layer.style = style;
  ++layer.version;
}

void SceneView::setVisible(SurfaceId id, bool visible) {
  impl_->surface(id).visible = visible;
  ++impl_->content.scalarBarVersion;
  impl_->changed();
}

void SceneView::removeSurface(SurfaceId id) {
  impl_->surface(id);  // throws for an unknown id
  impl_->content.surfaces.erase(id);
  ++impl_->content.scalarBarVersion;
}

void SceneView::clear() {
  impl_->content.surfaces.clear();
  impl_->content.lines.clear();
  impl_->content.arrows.clear();
  impl_->content.landmarks.clear();
  ++impl_->content.landmarkVersion;
  ++impl_->content.scalarBarVersion;
}

int SceneView::surfaceCount() const { return static_cast<int>(impl_->content.surfaces.size()); }

void SceneView::setLandmarks(const std::vector<Landmark>& landmarks, const LandmarkStyle& style) {
  impl_->content.landmarks = landmarks;
  impl_->content.landmarkStyle = style;
  ++impl_->content.landmarkVersion;
  impl_->changed();
}

SceneView::LayerId SceneView::addLines(const LineSet& lines, const LineStyle& style) {
  return impl_->addLayer(impl_->content.lines, [&](detail::LineLayer& layer) {
    detail::initializeLines(layer, lines);
    layer.style = style;
  });
}

void SceneView::setLinePoints(LayerId id, const std::vector<Vec3>& points) {
  detail::LineLayer& layer = impl_->layer(impl_->content.lines, id, "line");
  if (points.size() != layer.points.size()) {
    throw InvalidInputError("New line points: " + std::to_string(points.size()) + " given, but the line set has " +
                            std::to_string(layer.points.size()) + ".");
  }
  std::copy(points.begin(), points.end(), layer.points.begin());  // same storage: still wrapped
  layer.polyData->GetPoints()->Modified();
  layer.polyData->Modified();
}

void SceneView::setLineStyle(LayerId id, const LineStyle& style) {
  detail::LineLayer& layer = impl_->layer(impl_->content.lines, id, "line");
  layer.style = style;
  ++layer.version;
}

SceneView::LayerId SceneView::addArrows(const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors,
                                        const ArrowStyle& style) {
  return impl_->addLayer(impl_->content.arrows, [&](detail::ArrowLayer& layer) {
    detail::updateArrows(layer, origins, vectors);
    layer.style = style;
  });
}

void SceneView::setArrows(LayerId id, const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors) {
  detail::updateArrows(impl_->layer(impl_->content.arrows, id, "arrow"), origins, vectors);
}

void SceneView::setLayerVisible(LayerId id, bool visible) {
  if (auto it = impl_->content.lines.find(id); it != impl_->content.lines.end()) {
    it->second.visible = visible;
  } else {
    impl_->layer(impl_->content.arrows, id, "line or arrow").visible = visible;
  }
}

void SceneView::removeLayer(LayerId id) {
  if (impl_->content.lines.erase(id) == 0 && impl_->content.arrows.erase(id) == 0) {
    throw InvalidInputError("The scene has no line or arrow layer with id " + std::to_string(id) + ".");
  }
}

void SceneView::setOrientationAxesVisible(bool visible) { impl_->showAxes = visible; }

void SceneView::setBackground(const Rgb& bottom, const std::optional<Rgb>& top) {
  impl_->content.background = bottom;
  impl_->content.backgroundTop = top;
  ++impl_->content.scalarBarVersion;  // the bar's text colour follows the background
  ++impl_->content.landmarkVersion;
}

void SceneView::resetCamera() {
  if (const auto bounds = detail::sceneBounds(impl_->content)) detail::fitCamera(*impl_->camera, *bounds);
}

void SceneView::setStandardView(StandardView view) {
  if (const auto bounds = detail::sceneBounds(impl_->content)) detail::placeCamera(*impl_->camera, *bounds, view);
}

CameraPose SceneView::camera() const {
  CameraPose pose;
  pose.position = toVec(impl_->camera->GetPosition());
  pose.focalPoint = toVec(impl_->camera->GetFocalPoint());
  pose.viewUp = toVec(impl_->camera->GetViewUp());
  pose.viewAngleDegrees = impl_->camera->GetViewAngle();
  return pose;
}

void SceneView::setCamera(const CameraPose& pose) {
  const Vec3 direction = pose.focalPoint - pose.position;
  if (!pose.position.allFinite() || !pose.focalPoint.allFinite() || !pose.viewUp.allFinite() ||
      !(direction.norm() > 0.0) || !(direction.normalized().cross(pose.viewUp).norm() > 1e-9) ||
      !(pose.viewAngleDegrees > 0.0 && pose.viewAngleDegrees < 180.0)) {
    throw InvalidInputError("A camera needs distinct finite position and focal point, a view-up not parallel to the "
                            "viewing direction and a view angle in (0, 180) degrees.");
  }
  impl_->camera->SetPosition(pose.position.data());
  impl_->camera->SetFocalPoint(pose.focalPoint.data());
  impl_->camera->SetViewUp(pose.viewUp.data());
  impl_->camera->SetViewAngle(pose.viewAngleDegrees);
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
  detail::placeCamera(*impl_->camera, box, direction.normalized(), up);
  impl_->cameraPlaced = true;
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
    if (!layer.bvh) layer.bvh = std::make_unique<TriangleBvh>(layer.mesh);
    const auto hit = layer.bvh->firstHit(origin, direction);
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

void SceneView::wheel(double steps) { detail::zoomCamera(*impl_->camera, std::pow(1.1, steps)); }

void SceneView::attachToNativeWindow(std::uintptr_t windowId, int width, int height) {
  detachFromWindow();
  impl_->attached.create(impl_->requireDisplay());
  impl_->attached.window->SetWindowId(reinterpret_cast<void*>(windowId));
  impl_->attached.axes = detail::addOrientationAxes(*impl_->attached.window);
  resizeWindow(width, height);
}

void SceneView::resizeWindow(int width, int height) {
  setViewportSize(width, height);
  if (impl_->attached.window) impl_->attached.window->SetSize(impl_->width, impl_->height);
}

void SceneView::detachFromWindow() { impl_->attached.release(); }

bool SceneView::isAttached() const { return impl_->attached.window != nullptr; }

void SceneView::render() {
  Target& target = impl_->attached;
  if (!target.window) return;
  impl_->syncTarget(target, impl_->width, impl_->height);
  target.props->placeOverlays(impl_->width, impl_->height, 0, 0, impl_->width, impl_->height);
  target.props->placeLabels(impl_->content, impl_->labelAnchors(impl_->width, impl_->height), 0, 0);
  target.axes->SetDraw(impl_->showAxes);
  if (impl_->showAxes) detail::updateOrientationAxes(*target.axes, *impl_->camera, impl_->width, impl_->height);
  target.window->Render();
  detail::syncXDisplay(impl_->display.get());  // the frame is on screen when render() returns
}

RgbImage SceneView::renderImage(int width, int height) const {
  const std::vector<std::uint8_t> bottomUp = impl_->renderOffscreen(width, height, false, false, 0);
  RgbImage result;
  result.width = width;
  result.height = height;
  result.pixels.resize(bottomUp.size());
  const std::size_t rowBytes = 3 * static_cast<std::size_t>(width);
  for (int row = 0; row < height; ++row) {  // VTK's rows start at the bottom
    std::memcpy(result.pixels.data() + rowBytes * static_cast<std::size_t>(row),
                bottomUp.data() + rowBytes * static_cast<std::size_t>(height - 1 - row), rowBytes);
  }
  return result;
}

std::vector<std::uint8_t> SceneView::renderRgba(int width, int height, bool transparentBackground, int maxTileSide) const {
  std::vector<std::uint8_t> bottomUp = impl_->renderOffscreen(width, height, true, transparentBackground, maxTileSide);
  const std::size_t rowBytes = 4 * static_cast<std::size_t>(width);
  for (int row = 0; row < height / 2; ++row) {
    std::swap_ranges(bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * row),
                     bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * (row + 1)),
                     bottomUp.begin() + static_cast<std::ptrdiff_t>(rowBytes * (height - 1 - row)));
  }
  return bottomUp;
}

RenderTimings SceneView::lastRenderTimings() const { return impl_->timings; }

int SceneView::maximumTileSide() const {
  impl_->ensureOffscreen();
  return impl_->maxTileSide;
}

void SceneView::exportPng(const std::filesystem::path& path, int width, int height) const {
  FigureOutput out;
  out.path = path;
  out.width = width;
  out.height = height;
  exportFigure(out);
}

void SceneView::exportFigure(const FigureOutput& out) const {
  detail::requireFigureSize(out.width, out.height);
  if (out.format == FigureOutput::Format::Png) {
    const bool alpha = out.transparentBackground;
    std::vector<std::uint8_t> pixels =
        impl_->renderOffscreen(out.width, out.height, alpha, out.transparentBackground, out.maxTileSide);
    detail::writePng(out, pixels, alpha ? 4 : 3, /*bottomRowFirst=*/true, &impl_->timings.encodeSeconds,
                     &impl_->timings.writeSeconds);
    return;
  }
  std::string underlay;
  if (out.format == FigureOutput::Format::Svg) {  // see writeVectorFigure: the 3D part as an image
    impl_->ensureOffscreen();
    impl_->offscreen.props->sync(impl_->content);
    impl_->offscreen.props->setTextVisible(false);
    std::vector<std::uint8_t> pixels = impl_->renderOffscreen(out.width, out.height, false, false, out.maxTileSide);
    impl_->offscreen.props->setTextVisible(true);
    underlay = detail::encodePng(out.width, out.height, pixels, 3, 6);
  }
  impl_->ensureOffscreen();
  Target& target = impl_->offscreen;
  target.window->SetSize(out.width, out.height);
  impl_->syncTarget(target, out.width, out.height);
  target.props->placeOverlays(out.width, out.height, 0, 0, out.width, out.height);
  target.props->placeLabels(impl_->content, impl_->labelAnchors(out.width, out.height), 0, 0);
  if (target.axes) target.axes->SetDraw(false);
  target.window->Render();
  detail::writeVectorFigure(out, *target.window, underlay.empty() ? nullptr : &underlay);
}

}  // namespace ms::viz
