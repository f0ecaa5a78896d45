#include "viz/render/scene_props.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3DMapper.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/common/errors.h"
#include "viz/render/gpu_shaders.h"

namespace ms::viz::detail {
namespace {

constexpr int kLookupTableColors = 256;
// vtkLightKit's key, fill, head and two back lights, all directional and fixed to the camera:
// the lit surfaces' fragment shader is written for exactly these (addDirectionalLightingShader).
constexpr int kLightKitLights = 5;

void styleText(vtkTextProperty& text, const Rgb& color, int size, bool bold) {
  text.SetColor(color.r, color.g, color.b);
  text.SetFontSize(size);
  text.SetBold(bold);
  text.SetItalic(false);
  text.SetShadow(false);
  text.SetFontFamilyToArial();
}

// A double array that reads and writes `values` in place (VTK does not free it).
vtkSmartPointer<vtkDoubleArray> wrap(std::vector<Vec3>& values, const char* name) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetArray(values.empty() ? nullptr : values.front().data(), 3 * static_cast<vtkIdType>(values.size()),
                  /*save=*/1);
  return array;
}

// See SurfaceLayer::closedOrientation. Every undirected edge must be used exactly twice, once in
// each direction; then the sign of the enclosed volume (divergence theorem) tells outward from inward.
int closedOrientation(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return 0;
  std::vector<std::uint64_t> edges;  // (min, max, direction bit)
  edges.reserve(3 * mesh.triangles.size());
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const auto a = static_cast<std::uint64_t>(t[k]);
      const auto b = static_cast<std::uint64_t>(t[(k + 1) % 3]);
      if (a == b) return 0;
      edges.push_back(((std::min(a, b) << 32 | std::max(a, b)) << 1) | (a < b ? 1u : 0u));
    }
  }
  std::sort(edges.begin(), edges.end());
  for (std::size_t i = 0; i < edges.size(); i += 2) {
    if (i + 1 >= edges.size() || (edges[i] >> 1) != (edges[i + 1] >> 1) || (edges[i] & 1u) != 0 || (edges[i + 1] & 1u) != 1) {
      return 0;
    }
  }
  double volume = 0.0;
  for (const Triangle& t : mesh.triangles) {
    volume += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  }
  return volume > 0.0 ? 1 : (volume < 0.0 ? -1 : 0);
}

vtkSmartPointer<vtkActor> surfaceActor(const SurfaceLayer& surface) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface.polyData);
  // Surfaces are pushed back in depth a little so lines lying on them are never hidden (the lines'
  // own offset pulls them forward: see lineActor).
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(1.0, 1.0);
  const bool textured = surface.texture != nullptr;
  if (surface.coloring && !textured) {
    mapper->SetLookupTable(surface.lookup);
    mapper->UseLookupTableScalarRangeOn();  // setScalarRange changes the shared table only
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToMapScalars();
    // Interpolating the scalar (not the colour) across triangles keeps the map's colours exact.
    mapper->InterpolateScalarsBeforeMappingOn();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  const Rgb color = textured ? Rgb{1.0, 1.0, 1.0} : surface.style.color;
  property->SetColor(color.r, color.g, color.b);
  property->SetOpacity(surface.style.opacity);
  property->SetInterpolationToPhong();
  if (surface.style.lit) {
    // Moderate diffuse plus some ambient: shape reads without bleaching the colour map.
    property->SetAmbient(0.15);
    property->SetDiffuse(0.68);
    property->SetSpecular(0.06);
    property->SetSpecularPower(40.0);
    addDirectionalLightingShader(*actor, kLightKitLights);
  } else {
    property->LightingOff();
    property->SetAmbient(0.0);
    property->SetDiffuse(1.0);
    property->SetSpecular(0.0);
  }
  if (surface.style.showEdges) {
    property->EdgeVisibilityOn();
    property->SetEdgeColor(0.25, 0.25, 0.28);
    property->SetLineWidth(1.0f);
  }
  if (textured) {
    vtkNew<vtkTexture> texture;  // per renderer: an OpenGL texture belongs to one context
    texture->SetInputData(surface.texture);
    texture->InterpolateOn();
    texture->RepeatOff();
    texture->EdgeClampOn();
    actor->SetTexture(texture);
    if (surface.sphericalFrame) addSphericalTextureShader(*actor, *mapper);
  }
  if (surface.morph) addMorphShader(*actor, *mapper, surface.style.lit);
  if (surface.style.opacity >= 1.0 && !surface.style.showEdges) {
    if (surface.closedOrientation > 0) property->BackfaceCullingOn();
    if (surface.closedOrientation < 0) property->FrontfaceCullingOn();
  }
  return actor;
}

vtkSmartPointer<vtkActor> lineActor(const LineLayer& lines) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines.polyData);
  mapper->ScalarVisibilityOff();
  // Pulled towards the camera by a few depth units: no z-fighting with a surface they lie on.
  mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2.0, -4.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(lines.style.color.r, lines.style.color.g, lines.style.color.b);
  property->SetOpacity(lines.style.opacity);
  property->SetRenderLinesAsTubes(lines.style.renderAsTubes);
  if (!lines.style.renderAsTubes) property->LightingOff();  // flat lines keep their exact colour
  property->SetLineWidth(static_cast<float>(lines.style.width));
  if (lines.morph) addMorphShader(*actor, *mapper, false);
  return actor;
}

vtkSmartPointer<vtkActor> arrowActor(const ArrowLayer& arrows) {
  vtkNew<vtkArrowSource> arrow;
  arrow->SetShaftRadius(arrows.style.shaftRadiusRelative);
  arrow->SetTipRadius(arrows.style.tipRadiusRelative);
  arrow->SetTipLength(arrows.style.tipLengthRelative);
  arrow->SetShaftResolution(16);
  arrow->SetTipResolution(24);
  vtkNew<vtkGlyph3DMapper> mapper;  // instanced: new vectors are one small upload
  mapper->SetInputData(arrows.polyData);
  mapper->SetSourceConnection(arrow->GetOutputPort());
  mapper->SetOrientationArray("vectors");
  mapper->SetOrientationModeToDirection();
  mapper->SetScaleArray("vectors");
  mapper->SetScaleModeToScaleByMagnitude();
  mapper->SetScaleFactor(arrows.style.scale);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(arrows.style.color.r, arrows.style.color.g, arrows.style.color.b);
  property->SetAmbient(0.2);
  property->SetDiffuse(0.75);
  property->SetSpecular(0.2);
  property->SetSpecularPower(30.0);
  return actor;
}

std::vector<vtkSmartPointer<vtkProp>> landmarkProps(const SceneContent& content) {
  std::vector<vtkSmartPointer<vtkProp>> props;
  const auto bounds = sceneBounds(content);
  const double diagonal = bounds ? std::max(bounds->diagonal(), 1e-12) : 1.0;
  const LandmarkStyle& style = content.landmarkStyle;
  for (const Landmark& landmark : content.landmarks) {
    const bool proposed = landmark.state == LandmarkState::Proposed;
    const double radius = style.radiusRelative * diagonal * (landmark.current ? style.currentScale : 1.0);
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(landmark.position.x(), landmark.position.y(), landmark.position.z());
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    const Rgb color = landmark.current ? style.currentColor : (proposed ? style.proposedColor : style.color);
    actor->GetProperty()->SetColor(color.r, color.g, color.b);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(30.0);
    if (proposed) {  // hollow: a cage of meridians and parallels, the surface visible through it
      actor->GetProperty()->SetRepresentationToWireframe();
      actor->GetProperty()->SetLineWidth(2.0f);
      actor->GetProperty()->LightingOff();
    }
    props.push_back(actor);
    if (style.showLabels && !landmark.label.empty()) {
      // A 2D text placed at the landmark's projection each frame (placeLabels): drawn over the
      // surface, hidden only when the landmark itself is hidden behind a surface.
      auto label = vtkSmartPointer<vtkTextActor>::New();
      label->SetInput(landmark.label.c_str());
      label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
      label->VisibilityOff();
      styleText(*label->GetTextProperty(), {0.97, 0.97, 0.97}, 13, true);
      // A dark box keeps the label readable over light surfaces and light backgrounds alike.
      label->GetTextProperty()->SetBackgroundColor(0.08, 0.09, 0.11);
      label->GetTextProperty()->SetBackgroundOpacity(0.72);
      label->PickableOff();
      props.push_back(label);
    }
  }
  return props;
}

const SurfaceLayer* scalarBarSurface(const SceneContent& content) {
  for (const auto& [id, surface] : content.surfaces) {
    if (surface.visible && surface.coloring && !surface.texture && surface.coloring->showScalarBar) return &surface;
  }
  return nullptr;
}

std::string scalarBarTitle(const ScalarColoring& coloring) {
  if (coloring.units.empty()) return coloring.name;
  return coloring.name + " (" + coloring.units + ")";
}

// The bar and its title; the title is a separate right-aligned text so a long title with units is
// never clipped by the image edge (the bar actor centres its own title over the narrow bar).
std::vector<vtkSmartPointer<vtkProp>> scalarBarProps(const SceneContent& content) {
  const SurfaceLayer* surface = scalarBarSurface(content);
  if (!surface) return {};
  const Rgb textColor = textColorFor(content);
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(surface->lookup);
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#6.3g");
  bar->SetOrientationToVertical();
  bar->SetUnconstrainedFontSize(true);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->SetBarRatio(0.30);
  bar->SetTextPositionToSucceedScalarBar();
  styleText(*bar->GetLabelTextProperty(), textColor, 12, false);
  auto title = vtkSmartPointer<vtkTextActor>::New();
  title->SetInput(scalarBarTitle(*surface->coloring).c_str());
  title->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  styleText(*title->GetTextProperty(), textColor, 14, true);
  title->GetTextProperty()->SetJustificationToRight();
  title->GetTextProperty()->SetVerticalJustificationToBottom();
  return {bar, title};
}

}  // namespace

void initializeSurface(SurfaceLayer& layer, TriangleMesh mesh) {
  const int vertexCount = mesh.vertexCount();
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.triangles[t][k];
      if (v < 0 || v >= vertexCount) {
        throw InvalidInputError("Triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) +
                                ", but the surface has " + std::to_string(vertexCount) + " vertices.");
      }
    }
  }
  layer.mesh = std::move(mesh);
  layer.normals = vertexNormals(layer.mesh);  // smooth shading from the core's area-weighted normals
  vtkNew<vtkCellArray> cells;
  {
    vtkNew<vtkIdTypeArray> offsets;
    vtkNew<vtkIdTypeArray> connectivity;
    offsets->SetNumberOfValues(layer.mesh.triangleCount() + 1);
    connectivity->SetNumberOfValues(3 * static_cast<vtkIdType>(layer.mesh.triangleCount()));
    for (int t = 0; t < layer.mesh.triangleCount(); ++t) {
      offsets->SetValue(t, 3 * static_cast<vtkIdType>(t));
      for (int k = 0; k < 3; ++k) connectivity->SetValue(3 * static_cast<vtkIdType>(t) + k, layer.mesh.triangles[t][k]);
    }
    offsets->SetValue(layer.mesh.triangleCount(), 3 * static_cast<vtkIdType>(layer.mesh.triangleCount()));
    cells->SetData(offsets, connectivity);
  }
  vtkNew<vtkPoints> points;
  points->SetData(wrap(layer.mesh.vertices, "Points"));
  layer.polyData = vtkSmartPointer<vtkPolyData>::New();
  layer.polyData->SetPoints(points);
  layer.polyData->SetPolys(cells);
  layer.polyData->GetPointData()->SetNormals(wrap(layer.normals, "Normals"));
  layer.lookup = lookupTable(ColorMap::Viridis, 0.0, 1.0);
  layer.closedOrientation = closedOrientation(layer.mesh);
}

namespace {
void lerpInto(const GpuMorph& morph, double t, std::vector<Vec3>& out) {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = (1.0 - t) * morph.start[i] + t * morph.end[i];
}
void requireMorphEnd(std::size_t expected, const std::vector<Vec3>& end, const char* what) {
  if (end.size() != expected) {
    throw InvalidInputError(std::string("Morph end of the ") + what + ": " + std::to_string(end.size()) +
                            " positions given, but it has " + std::to_string(expected) + ".");
  }
  for (const Vec3& p : end) {
    if (!p.allFinite()) throw InvalidInputError(std::string("The morph end of the ") + what + " has a non-finite position.");
  }
}
}  // namespace

void startSurfaceMorph(SurfaceLayer& layer, const std::vector<Vec3>& end) {
  requireMorphEnd(layer.mesh.vertices.size(), end, "surface");
  if (layer.morph) updateSurfacePositions(layer, layer.mesh.vertices);  // the current shape is the new start
  auto morph = std::make_unique<GpuMorph>();
  morph->start = layer.mesh.vertices;
  morph->end = end;
  TriangleMesh endMesh;
  endMesh.vertices = end;
  endMesh.triangles = layer.mesh.triangles;
  morph->endNormals = vertexNormals(endMesh);
  layer.polyData->GetPoints()->SetData(wrap(morph->start, "Points"));
  vtkPointData* data = layer.polyData->GetPointData();
  data->AddArray(wrap(morph->end, kMorphEndArray));
  data->AddArray(wrap(morph->endNormals, kMorphEndNormalArray));
  layer.polyData->Modified();
  layer.morph = std::move(morph);
  ++layer.version;  // the actor gets the morph shader
}

void setSurfaceMorphParameter(SurfaceLayer& layer, double t) {
  if (!layer.morph) throw InvalidInputError("setSurfaceMorphT: the surface has no morph (setSurfaceMorph first).");
  if (!(t >= 0.0 && t <= 1.0)) throw InvalidInputError("A morph parameter must lie in [0, 1]; got " + std::to_string(t) + ".");
  layer.morph->t = t;
  lerpInto(*layer.morph, t, layer.mesh.vertices);  // not wrapped by VTK during the morph: nothing uploads
  layer.bvh.reset();
}

void startLineMorph(LineLayer& layer, const std::vector<Vec3>& end) {
  requireMorphEnd(layer.points.size(), end, "line set");
  if (layer.morph) endLineMorph(layer);
  auto morph = std::make_unique<GpuMorph>();
  morph->start = layer.points;
  morph->end = end;
  layer.polyData->GetPoints()->SetData(wrap(morph->start, "Points"));
  layer.polyData->GetPointData()->AddArray(wrap(morph->end, kMorphEndArray));
  layer.polyData->Modified();
  layer.morph = std::move(morph);
  ++layer.version;
}

void setLineMorphParameter(LineLayer& layer, double t) {
  if (!layer.morph) throw InvalidInputError("setLineMorphT: the line set has no morph (setLineMorph first).");
  if (!(t >= 0.0 && t <= 1.0)) throw InvalidInputError("A morph parameter must lie in [0, 1]; got " + std::to_string(t) + ".");
  layer.morph->t = t;
  lerpInto(*layer.morph, t, layer.points);
}

void endLineMorph(LineLayer& layer) {
  if (!layer.morph) return;
  layer.polyData->GetPoints()->SetData(wrap(layer.points, "Points"));
  layer.polyData->GetPointData()->RemoveArray(kMorphEndArray);
  layer.polyData->Modified();
  layer.morph.reset();
  ++layer.version;
}

const TriangleBvh& SurfaceLayer::pickTree() const {
  if (!bvh) bvh = std::make_unique<TriangleBvh>(mesh);
  return *bvh;
}

std::vector<const TriangleBvh*> SurfaceLayer::occluderTrees() const {
  if (!morph) return {&pickTree()};
  if (!morph->startBvh) morph->startBvh = std::make_unique<TriangleBvh>(morph->start, mesh.triangles);
  if (!morph->endBvh) morph->endBvh = std::make_unique<TriangleBvh>(morph->end, mesh.triangles);
  return {morph->startBvh.get(), morph->endBvh.get()};
}

void updateSurfacePositions(SurfaceLayer& layer, const std::vector<Vec3>& positions) {
  if (layer.morph) {  // back to positions uploaded as they are
    layer.polyData->GetPoints()->SetData(wrap(layer.mesh.vertices, "Points"));
    layer.polyData->GetPointData()->RemoveArray(kMorphEndArray);
    layer.polyData->GetPointData()->RemoveArray(kMorphEndNormalArray);
    layer.morph.reset();
    ++layer.version;
  }
  std::copy(positions.begin(), positions.end(), layer.mesh.vertices.begin());  // same storage: still wrapped
  const std::vector<Vec3> normals = vertexNormals(layer.mesh);
  std::copy(normals.begin(), normals.end(), layer.normals.begin());
  layer.polyData->GetPoints()->Modified();
  layer.polyData->GetPointData()->GetNormals()->Modified();
  layer.polyData->Modified();
  layer.bvh.reset();
}

void initializeLines(LineLayer& layer, const LineSet& lines) {
  const int count = static_cast<int>(lines.points.size());
  vtkNew<vtkCellArray> cells;
  for (std::size_t l = 0; l < lines.polylines.size(); ++l) {
    const std::vector<int>& polyline = lines.polylines[l];
    if (polyline.size() < 2) {
      throw InvalidInputError("Polyline " + std::to_string(l) + " has " + std::to_string(polyline.size()) +
                              " points; a line needs at least 2.");
    }
    cells->InsertNextCell(static_cast<vtkIdType>(polyline.size()));
    for (int index : polyline) {
      if (index < 0 || index >= count) {
        throw InvalidInputError("Polyline " + std::to_string(l) + " refers to point " + std::to_string(index) +
                                ", but the line set has " + std::to_string(count) + " points.");
      }
      cells->InsertCellPoint(index);
    }
  }
  for (const Vec3& p : lines.points) {
    if (!p.allFinite()) throw InvalidInputError("A line point has a non-finite coordinate.");
  }
  layer.points = lines.points;
  vtkNew<vtkPoints> points;
  points->SetData(wrap(layer.points, "Points"));
  layer.polyData = vtkSmartPointer<vtkPolyData>::New();
  layer.polyData->SetPoints(points);
  layer.polyData->SetLines(cells);
}

void updateArrows(ArrowLayer& layer, const std::vector<Vec3>& origins, const std::vector<Vec3>& vectors) {
  if (origins.size() != vectors.size()) {
    throw InvalidInputError("Arrows: " + std::to_string(origins.size()) + " origins but " +
                            std::to_string(vectors.size()) + " vectors.");
  }
  for (std::size_t i = 0; i < origins.size(); ++i) {
    if (!origins[i].allFinite() || !vectors[i].allFinite()) {
      throw InvalidInputError("Arrow " + std::to_string(i) + " has a non-finite origin or vector.");
    }
  }
  if (!layer.polyData) {
    layer.polyData = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    layer.polyData->SetPoints(points);
    vtkNew<vtkDoubleArray> vectorArray;
    vectorArray->SetName("vectors");
    vectorArray->SetNumberOfComponents(3);
    layer.polyData->GetPointData()->AddArray(vectorArray);
  }
  vtkPoints* points = layer.polyData->GetPoints();
  auto* vectorArray = vtkDoubleArray::SafeDownCast(layer.polyData->GetPointData()->GetArray("vectors"));
  const auto n = static_cast<vtkIdType>(origins.size());
  points->SetNumberOfPoints(n);  // keeps the allocation when the count is unchanged
  vectorArray->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i) {
    points->SetPoint(i, origins[static_cast<std::size_t>(i)].data());
    vectorArray->SetTuple(i, vectors[static_cast<std::size_t>(i)].data());
  }
  points->Modified();
  vectorArray->Modified();
  layer.polyData->Modified();
}

vtkSmartPointer<vtkLookupTable> lookupTable(ColorMap map, double minimum, double maximum) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(kLookupTableColors);
  for (int i = 0; i < kLookupTableColors; ++i) {
    const Rgb c = colorMapAt(map, static_cast<double>(i) / (kLookupTableColors - 1));
    table->SetTableValue(i, c.r, c.g, c.b, 1.0);
  }
  table->SetTableRange(minimum, maximum);
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  return table;
}

std::optional<BoundingBox> sceneBounds(const SceneContent& content) {
  std::optional<BoundingBox> result;
  auto include = [&result](const Vec3& p) {
    if (!result) {
      result = BoundingBox{p, p};
    } else {
      result->min = result->min.cwiseMin(p);
      result->max = result->max.cwiseMax(p);
    }
  };
  for (const auto& [id, surface] : content.surfaces) {
    if (!surface.visible || surface.mesh.vertices.empty()) continue;
    const BoundingBox box = boundingBox(surface.mesh);
    include(box.min);
    include(box.max);
  }
  for (const auto& [id, lines] : content.lines) {
    if (!lines.visible) continue;
    for (const Vec3& p : lines.points) include(p);
  }
  for (const Landmark& landmark : content.landmarks) include(landmark.position);
  return result;
}

Rgb textColorFor(const SceneContent& content) {
  Rgb mean = content.background;
  if (content.backgroundTop) {
    mean = {(mean.r + content.backgroundTop->r) / 2, (mean.g + content.backgroundTop->g) / 2,
            (mean.b + content.backgroundTop->b) / 2};
  }
  const double luma = 0.2126 * mean.r + 0.7152 * mean.g + 0.0722 * mean.b;  // Rec. 709
  return luma > 0.5 ? Rgb{0.08, 0.08, 0.10} : Rgb{0.95, 0.95, 0.95};
}

RendererProps::RendererProps(vtkRenderer& renderer) : renderer_(renderer) {}

RendererProps::~RendererProps() {
  for (auto* group : {&surfaces_, &lines_, &arrows_}) {
    for (auto& [id, built] : *group) removeAll(built);
  }
  removeAll(landmarks_);
  removeAll(scalarBar_);
}

void RendererProps::removeAll(Built& built) {
  for (const auto& prop : built.props) renderer_.RemoveViewProp(prop);
  built.props.clear();
}

void RendererProps::replace(Built& built, std::vector<vtkSmartPointer<vtkProp>> props, unsigned version) {
  removeAll(built);
  built.props = std::move(props);
  built.version = version;
  for (const auto& prop : built.props) renderer_.AddViewProp(prop);
}

template <typename Layers, typename Make>
void RendererProps::syncLayers(std::map<int, Built>& built, const Layers& layers, Make make) {
  for (auto it = built.begin(); it != built.end();) {
    const auto layer = layers.find(it->first);
    if (layer == layers.end() || !layer->second.visible) {
      removeAll(it->second);
      it = built.erase(it);
    } else {
      ++it;
    }
  }
  for (const auto& [id, layer] : layers) {
    if (!layer.visible) continue;
    Built& entry = built[id];
    if (entry.version != layer.version) replace(entry, {make(layer)}, layer.version);
  }
}

void RendererProps::sync(const SceneContent& content) {
  renderer_.SetBackground(content.background.r, content.background.g, content.background.b);
  if (content.backgroundTop) {
    renderer_.GradientBackgroundOn();
    renderer_.SetBackground2(content.backgroundTop->r, content.backgroundTop->g, content.backgroundTop->b);
  } else {
    renderer_.GradientBackgroundOff();
  }
  if (!lightsAdded_) {
    // A key/fill/back light kit that follows the camera reads shape better than one headlight; the
    // key brighter than VTK's 0.75 so light surfaces stay light, below the level where the lit
    // side of a pale surface saturates to white and its shape no longer reads.
    vtkNew<vtkLightKit> lights;
    lights->SetKeyLightIntensity(1.25);
    lights->SetKeyToFillRatio(2.5);
    lights->SetKeyToHeadRatio(3.5);
    lights->AddLightsToRenderer(&renderer_);
    if (renderer_.GetLights()->GetNumberOfItems() != kLightKitLights) {
      throw std::logic_error("the light kit did not add the five lights the surface shader is written for");
    }
    lightsAdded_ = true;
  }
  syncLayers(surfaces_, content.surfaces, [](const SurfaceLayer& l) -> vtkSmartPointer<vtkProp> { return surfaceActor(l); });
  syncLayers(lines_, content.lines, [](const LineLayer& l) -> vtkSmartPointer<vtkProp> { return lineActor(l); });
  syncLayers(arrows_, content.arrows, [](const ArrowLayer& l) -> vtkSmartPointer<vtkProp> { return arrowActor(l); });
  // Shader parameters: a morph frame or a camera-fixed grid frame is a uniform, nothing uploads.
  for (auto& [id, built] : surfaces_) {
    const SurfaceLayer& layer = content.surfaces.at(id);
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (!actor) continue;
    if (layer.morph) setMorphParameter(*actor, layer.morph->t);
    if (layer.sphericalFrame && layer.texture) setSphericalFrame(*actor, *layer.sphericalFrame);
  }
  for (auto& [id, built] : lines_) {
    const LineLayer& layer = content.lines.at(id);
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (actor && layer.morph) setMorphParameter(*actor, layer.morph->t);
  }
  if (landmarks_.version != content.landmarkVersion) replace(landmarks_, landmarkProps(content), content.landmarkVersion);
  if (scalarBar_.version != content.scalarBarVersion) replace(scalarBar_, scalarBarProps(content), content.scalarBarVersion);
}

}  // namespace ms::viz::detail
