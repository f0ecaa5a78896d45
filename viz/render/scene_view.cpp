#include "viz/render/scene_view.h"

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkMapper.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "viz/render/gpu_shaders.h"
#include "viz/render/scene_view_impl.h"

// SceneView's content: surfaces (positions, scalars, textures, GPU morphs), lines, arrows,
// landmarks. The camera and picking: scene_view_camera.cpp; rendering: scene_view_output.cpp.
namespace ms::viz {

SceneView::SceneView() : impl_(std::make_unique<Impl>()) {
  impl_->camera->SetViewAngle(30.0);
  // Coincident lines and surfaces are resolved by depth offsets (set per mapper in scene_props).
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
}

SceneView::~SceneView() {
  detachFromWindow();
  impl_->offscreen.release();
}

PreparedSurface::PreparedSurface(TriangleMesh mesh) : layer_(std::make_unique<detail::SurfaceLayer>()) {
  detail::initializeSurface(*layer_, std::move(mesh));
  // The pick tree now rather than on the first click. A surface the tree refuses (no triangle, a
  // non-finite corner) is still shown as addSurface would show it; its first pick says why.
  try {
    layer_->bvh = std::make_unique<TriangleBvh>(layer_->mesh, /*threads=*/2);
  } catch (const InvalidInputError&) {
    layer_->bvh.reset();
  }
  layer_->standIn(detail::StandInOptions{});
}
PreparedSurface::PreparedSurface(PreparedSurface&&) noexcept = default;
PreparedSurface& PreparedSurface::operator=(PreparedSurface&&) noexcept = default;
PreparedSurface::~PreparedSurface() = default;

SceneView::SurfaceId SceneView::addSurface(PreparedSurface&& surface, const SurfaceStyle& style) {
  if (surface.empty()) throw InvalidInputError("This prepared surface was added to a view already.");
  std::unique_ptr<detail::SurfaceLayer> prepared = std::move(surface.layer_);
  return impl_->addLayer(impl_->content.surfaces, [&](detail::SurfaceLayer& layer) {
    layer = std::move(*prepared);
    layer.style = style;
  });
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
  // The same range again changes nothing: a new range re-maps and re-uploads every vertex's colour.
  const double* current = entry.lookup->GetTableRange();
  if (current[0] == low && current[1] == high) return;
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

void requireTexture(const TextureImage& image) {
  if (image.width < 1 || image.height < 1 ||
      image.rgba.size() != 4 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height)) {
    throw InvalidInputError("A texture of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                            " texels needs " + std::to_string(4LL * image.width * image.height) + " RGBA bytes; got " +
                            std::to_string(image.rgba.size()) + ".");
  }
}

vtkSmartPointer<vtkImageData> textureData(const TextureImage& image) {
  auto texture = vtkSmartPointer<vtkImageData>::New();
  texture->SetDimensions(image.width, image.height, 1);
  texture->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  std::memcpy(texture->GetScalarPointer(), image.rgba.data(), image.rgba.size());
  return texture;
}

}  // namespace

TextureImage periodicInU(const TextureImage& image) {
  TextureImage twice;
  twice.width = 2 * image.width;
  twice.height = image.height;
  twice.rgba.resize(2 * image.rgba.size());
  const std::size_t row = 4 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* source = image.rgba.data() + row * static_cast<std::size_t>(y);
    std::uint8_t* target = twice.rgba.data() + 2 * row * static_cast<std::size_t>(y);
    std::memcpy(target, source, row);
    std::memcpy(target + row, source, row);
  }
  return twice;
}

void SceneView::setTexture(SurfaceId id, const TextureImage& image, const std::vector<Vec2>& uvPerVertex) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  requireTexture(image);
  writeTextureCoordinates(layer, uvPerVertex);
  layer.texture = textureData(image);
  layer.sphericalFrame.reset();
  layer.polyData->GetPointData()->RemoveArray(detail::kSphereDirectionArray);
  ++layer.version;
  ++impl_->content.scalarBarVersion;
}

void SceneView::setSphericalTexture(SurfaceId id, const TextureImage& image, const std::vector<Vec3>& sphereDirections,
                                    const Eigen::Matrix3d& frame) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  requireTexture(image);
  if (sphereDirections.size() != layer.mesh.vertices.size()) {
    throw InvalidInputError("Sphere directions: " + std::to_string(sphereDirections.size()) + " given, but the surface has " +
                            std::to_string(layer.mesh.vertices.size()) + " vertices.");
  }
  vtkNew<vtkFloatArray> directions;
  directions->SetName(detail::kSphereDirectionArray);
  directions->SetNumberOfComponents(3);
  directions->SetNumberOfTuples(static_cast<vtkIdType>(sphereDirections.size()));
  for (std::size_t v = 0; v < sphereDirections.size(); ++v) {
    const double length = sphereDirections[v].norm();
    if (!(length > 0.0) || !std::isfinite(length)) {
      throw InvalidInputError("The sphere direction of vertex " + std::to_string(v) + " is zero or not finite.");
    }
    const Vec3 d = sphereDirections[v] / length;
    directions->SetTuple3(static_cast<vtkIdType>(v), d.x(), d.y(), d.z());
  }
  // VTK sets a texture up only with texture coordinates: constant ones, replaced per fragment.
  writeTextureCoordinates(layer, std::vector<Vec2>(sphereDirections.size(), Vec2(0.5, 0.5)));
  layer.polyData->GetPointData()->AddArray(directions);
  layer.texture = textureData(periodicInU(image));
  layer.sphericalFrame = frame;
  ++layer.version;
  ++impl_->content.scalarBarVersion;
}

void SceneView::setSphericalTextureFrame(SurfaceId id, const Eigen::Matrix3d& frame) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  if (!layer.sphericalFrame) {
    throw InvalidInputError("setSphericalTextureFrame: the surface has no spherical texture (setSphericalTexture first).");
  }
  if (!frame.allFinite()) throw InvalidInputError("A spherical texture frame must be finite.");
  layer.sphericalFrame = frame;
}

void SceneView::setSurfaceMorph(SurfaceId id, const std::vector<Vec3>& end) { detail::startSurfaceMorph(impl_->surface(id), end); }

void SceneView::setSurfaceMorphT(SurfaceId id, double t) { detail::setSurfaceMorphParameter(impl_->surface(id), t); }

void SceneView::setLineMorph(LayerId id, const std::vector<Vec3>& end) {
  detail::startLineMorph(impl_->layer(impl_->content.lines, id, "line"), end);
}

void SceneView::setLineMorphT(LayerId id, double t) {
  detail::setLineMorphParameter(impl_->layer(impl_->content.lines, id, "line"), t);
}

void SceneView::setTextureCoordinates(SurfaceId id, const std::vector<Vec2>& uvPerVertex) {
  writeTextureCoordinates(impl_->surface(id), uvPerVertex);
}

void SceneView::clearTexture(SurfaceId id) {
  detail::SurfaceLayer& layer = impl_->surface(id);
  layer.texture = nullptr;
  layer.sphericalFrame.reset();
  layer.polyData->GetPointData()->RemoveArray(detail::kSphereDirectionArray);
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

PreparedSurface SceneView::takeSurface(SurfaceId id) {
  detail::SurfaceLayer& layer = impl_->surface(id);  // throws for an unknown id
  PreparedSurface taken;
  taken.layer_ = std::make_unique<detail::SurfaceLayer>(std::move(layer));  // the wrapped vectors keep their storage
  impl_->content.surfaces.erase(id);
  ++impl_->content.scalarBarVersion;
  return taken;
}

bool SceneView::hasSurface(SurfaceId id) const { return impl_->content.surfaces.count(id) > 0; }

void SceneView::clear() {
  impl_->content.surfaces.clear();
  impl_->content.lines.clear();
  impl_->content.arrows.clear();
  impl_->content.landmarks.clear();
  ++impl_->content.landmarkVersion;
  if (!impl_->content.message.empty()) setMessage({});
  ++impl_->content.scalarBarVersion;
}

int SceneView::surfaceCount() const { return static_cast<int>(impl_->content.surfaces.size()); }

namespace {

bool sameColor(const Rgb& a, const Rgb& b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

bool sameLandmarkStyle(const LandmarkStyle& a, const LandmarkStyle& b) {
  return sameColor(a.color, b.color) && sameColor(a.proposedColor, b.proposedColor) &&
         sameColor(a.currentColor, b.currentColor) && a.radiusRelative == b.radiusRelative &&
         a.currentScale == b.currentScale && a.showLabels == b.showLabels &&
         a.labelHeightRelative == b.labelHeightRelative;
}

// The same landmarks drawn the same way, wherever they are.
bool onlyPositionsDiffer(const std::vector<Landmark>& a, const std::vector<Landmark>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].label != b[i].label || a[i].state != b[i].state || a[i].current != b[i].current) return false;
  }
  return true;
}

}  // namespace

void SceneView::setLandmarks(const std::vector<Landmark>& landmarks, const LandmarkStyle& style) {
  detail::SceneContent& content = impl_->content;
  const bool moved = sameLandmarkStyle(content.landmarkStyle, style) && onlyPositionsDiffer(content.landmarks, landmarks);
  content.landmarks = landmarks;
  content.landmarkStyle = style;
  ++(moved ? content.landmarkPositionsVersion : content.landmarkVersion);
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
  detail::endLineMorph(layer);
  std::copy(points.begin(), points.end(), layer.points.begin());  // same storage: still wrapped
  layer.polyData->GetPoints()->Modified();
  layer.polyData->Modified();
  detail::writeRibbonPositions(layer.ribbons, layer.points);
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
  ++impl_->content.scalarBarVersion;  // the bar's and the message's text colour follow the background
  ++impl_->content.messageVersion;
  ++impl_->content.landmarkVersion;
}

void SceneView::setMessage(const std::string& message) {
  if (message == impl_->content.message) return;
  impl_->content.message = message;
  ++impl_->content.messageVersion;
}

}  // namespace ms::viz
