#include "viz/render/scene_props.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkArrowSource.h>
#include <vtkCoordinate.h>
#include <vtkGlyph3DMapper.h>
#include <vtkImageData.h>
#include <vtkLight.h>
#include <vtkLightCollection.h>
#include <vtkLightKit.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextMapper.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/common/errors.h"
#include "viz/render/gpu_shaders.h"

namespace ms::viz::detail {
namespace {

// vtkLightKit's key, fill, head and two back lights, all directional and fixed to the camera:
// the lit surfaces' fragment shader is written for exactly these (addDirectionalLightingShader).
constexpr int kLightKitLights = 5;

// From this many vertices on, a closed surface is lit per vertex (addVertexDirectionalLightingShader):
// a level-7 remesh (163,842) or a scanned endocast, whose triangles cover a few pixels even in a
// large figure, so the interpolated shading cannot be told from the per-fragment one, and the
// fragment work that limits llvmpipe's frame rate drops to the colour lookup.
constexpr vtkIdType kVertexLightingMinVertices = 100000;

void styleText(vtkTextProperty& text, const Rgb& color, int size, bool bold) {
  text.SetColor(color.r, color.g, color.b);
  text.SetFontSize(size);
  text.SetBold(bold);
  text.SetItalic(false);
  text.SetShadow(false);
  text.SetFontFamilyToArial();
}

// The mapper of a surface (or of its stand-in, drawing `polyData`).
vtkSmartPointer<vtkPolyDataMapper> surfaceMapper(const SurfaceLayer& surface, vtkPolyData* polyData) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  mapper->SetInputData(polyData);
  // Surfaces are pushed back in depth a little so lines lying on them are never hidden (the lines'
  // own offset pulls them forward: see lineActor).
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(1.0, 1.0);
  if (surface.coloring && surface.texture == nullptr) {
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
  return mapper;
}

// The actor of a surface, drawing `polyData`: the surface's own, or its subdivision stand-in's,
// which shares its arrays (SurfaceStandIn).
vtkSmartPointer<vtkActor> surfaceActor(const SurfaceLayer& surface, vtkPolyData* polyData) {
  const vtkSmartPointer<vtkPolyDataMapper> mapper = surfaceMapper(surface, polyData);
  const bool textured = surface.texture != nullptr;
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  const Rgb color = textured ? Rgb{1.0, 1.0, 1.0} : surface.style.color;
  property->SetColor(color.r, color.g, color.b);
  property->SetOpacity(surface.style.opacity);
  property->SetInterpolationToPhong();
  // A closed surface drawn opaque shows one side only: the other is culled.
  const bool oneSideCulled = surface.style.opacity >= 1.0 && !surface.style.showEdges && surface.closedOrientation != 0;
  if (oneSideCulled) {
    if (surface.closedOrientation > 0) property->BackfaceCullingOn();
    if (surface.closedOrientation < 0) property->FrontfaceCullingOn();
  }
  if (surface.style.lit) {
    // Moderate diffuse plus some ambient: shape reads without bleaching the colour map.
    property->SetAmbient(0.15);
    property->SetDiffuse(0.68);
    property->SetSpecular(0.06);
    property->SetSpecularPower(40.0);
    if (oneSideCulled && surface.polyData->GetNumberOfPoints() >= kVertexLightingMinVertices) {
      addVertexDirectionalLightingShader(*actor, kLightKitLights, surface.closedOrientation < 0);
    } else {
      addDirectionalLightingShader(*actor, kLightKitLights);
    }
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
  return actor;
}

// Per frame, nothing uploaded: a morph's t, a camera-fixed texture's frame.
void setSurfaceUniforms(vtkActor& actor, const SurfaceLayer& layer) {
  if (layer.morph) setMorphParameter(actor, layer.morph->t);
  if (layer.sphericalFrame && layer.texture) setSphericalFrame(actor, *layer.sphericalFrame);
}

vtkSmartPointer<vtkActor> lineActor(const LineLayer& lines) {
  const bool tubes = lines.style.renderAsTubes;
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(tubes ? lines.polyData : lines.ribbons.polyData);
  mapper->ScalarVisibilityOff();
  // Pulled towards the camera by a few depth units: no z-fighting with a surface they lie on (the
  // ribbons are triangles, so theirs is the polygon offset).
  if (tubes) mapper->SetRelativeCoincidentTopologyLineOffsetParameters(-2.0, -4.0);
  else mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(-2.0, -4.0);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  vtkProperty* property = actor->GetProperty();
  property->SetColor(lines.style.color.r, lines.style.color.g, lines.style.color.b);
  property->SetOpacity(lines.style.opacity);
  property->SetRenderLinesAsTubes(tubes);
  if (!tubes) property->LightingOff();  // flat lines keep their exact colour
  property->SetLineWidth(static_cast<float>(lines.style.width));
  if (!tubes) addRibbonLineShader(*actor, *mapper, lines.morph != nullptr);
  if (tubes && lines.morph) addMorphShader(*actor, *mapper, false);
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

// A landmark's sphere is a unit sphere scaled and moved by its actor, so that a landmark that only
// moves (each morph frame, each drag step) costs a new matrix, not a new mesh, mapper and upload.
void placeLandmarkSphere(vtkActor& sphere, const Landmark& landmark, const LandmarkStyle& style, double sceneDiagonal) {
  sphere.SetPosition(landmark.position.x(), landmark.position.y(), landmark.position.z());
  sphere.SetScale(style.radiusRelative * sceneDiagonal * (landmark.current ? style.currentScale : 1.0));
}

double landmarkSceneDiagonal(const SceneContent& content) {
  const auto bounds = sceneBounds(content);
  return bounds ? std::max(bounds->diagonal(), 1e-12) : 1.0;
}

std::vector<vtkSmartPointer<vtkProp>> landmarkProps(const SceneContent& content) {
  std::vector<vtkSmartPointer<vtkProp>> props;
  const double diagonal = landmarkSceneDiagonal(content);
  const LandmarkStyle& style = content.landmarkStyle;
  for (const Landmark& landmark : content.landmarks) {
    const bool proposed = landmark.state == LandmarkState::Proposed;
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    placeLandmarkSphere(*actor, landmark, style, diagonal);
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
      // surface, hidden only when the landmark itself is hidden behind a surface. A text mapper on
      // a 2D actor, not a vtkTextActor, which renders and uploads its text again whenever it moves
      // (as a label does on every morph frame and camera turn).
      vtkNew<vtkTextMapper> text;
      text->SetInput(landmark.label.c_str());
      styleText(*text->GetTextProperty(), {0.97, 0.97, 0.97}, 13, true);
      // A dark box keeps the label readable over light surfaces and light backgrounds alike.
      text->GetTextProperty()->SetBackgroundColor(0.08, 0.09, 0.11);
      text->GetTextProperty()->SetBackgroundOpacity(0.72);
      auto label = vtkSmartPointer<vtkActor2D>::New();
      label->SetMapper(text);
      label->GetPositionCoordinate()->SetCoordinateSystemToViewport();
      label->VisibilityOff();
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

bool showsScalarBar(const SceneContent& content) { return scalarBarSurface(content) != nullptr; }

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
    const BoundingBox& box = surface.bounds();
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

// The view's message, centred in the viewport at any size.
std::vector<vtkSmartPointer<vtkProp>> messageProps(const SceneContent& content) {
  if (content.message.empty()) return {};
  auto text = vtkSmartPointer<vtkTextActor>::New();
  text->SetInput(content.message.c_str());
  styleText(*text->GetTextProperty(), textColorFor(content), 16, false);
  text->GetTextProperty()->SetJustificationToCentered();
  text->GetTextProperty()->SetVerticalJustificationToCentered();
  text->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  text->SetPosition(0.5, 0.5);
  text->PickableOff();
  return {text};
}

vtkTextMapper* landmarkLabel(vtkProp* prop) {
  auto* actor = vtkActor2D::SafeDownCast(prop);
  return actor ? vtkTextMapper::SafeDownCast(actor->GetMapper()) : nullptr;
}

RendererProps::RendererProps(vtkRenderer& renderer) : renderer_(renderer) {}

RendererProps::~RendererProps() {
  for (auto* group : {&surfaces_, &lines_, &arrows_}) {
    for (auto& [id, built] : *group) removeAll(built);
  }
  removeAll(landmarks_);
  removeAll(scalarBar_);
  for (auto& [id, standIn] : standIns_) renderer_.RemoveViewProp(standIn.actor);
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
  syncLayers(surfaces_, content.surfaces,
             [](const SurfaceLayer& l) -> vtkSmartPointer<vtkProp> { return surfaceActor(l, l.polyData); });
  syncLayers(lines_, content.lines, [](const LineLayer& l) -> vtkSmartPointer<vtkProp> { return lineActor(l); });
  syncLayers(arrows_, content.arrows, [](const ArrowLayer& l) -> vtkSmartPointer<vtkProp> { return arrowActor(l); });
  // Shader parameters: a morph frame or a camera-fixed grid frame is a uniform, nothing uploads.
  for (auto& [id, built] : surfaces_) {
    const SurfaceLayer& layer = content.surfaces.at(id);
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (actor) setSurfaceUniforms(*actor, layer);
  }
  for (auto& [id, built] : lines_) {
    const LineLayer& layer = content.lines.at(id);
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (actor && layer.morph) setMorphParameter(*actor, layer.morph->t);
  }
  if (landmarks_.version != content.landmarkVersion) {
    replace(landmarks_, landmarkProps(content), content.landmarkVersion);
    landmarkPositionsKey_ = content.landmarkPositionsVersion;
  } else if (landmarkPositionsKey_ != content.landmarkPositionsVersion) {
    placeLandmarks(content);
  }
  if (scalarBar_.version != content.scalarBarVersion) replace(scalarBar_, scalarBarProps(content), content.scalarBarVersion);
  if (message_.version != content.messageVersion) replace(message_, messageProps(content), content.messageVersion);
}

void RendererProps::placeLandmarks(const SceneContent& content) {
  const double diagonal = landmarkSceneDiagonal(content);
  std::size_t next = 0;  // the sphere actors follow the landmarks in order, each maybe with its label
  for (const auto& prop : landmarks_.props) {
    auto* sphere = vtkActor::SafeDownCast(prop);  // not a label (a 2D actor)
    if (sphere && next < content.landmarks.size()) placeLandmarkSphere(*sphere, content.landmarks[next++], content.landmarkStyle, diagonal);
  }
  landmarkPositionsKey_ = content.landmarkPositionsVersion;
}

std::size_t RendererProps::drawStandIns(const SceneContent& content, bool moving) {
  for (auto it = standIns_.begin(); it != standIns_.end();) {
    if (surfaces_.count(it->first) == 0) {
      renderer_.RemoveViewProp(it->second.actor);
      it = standIns_.erase(it);
    } else {
      ++it;
    }
  }
  for (auto& [id, built] : surfaces_) {
    const SurfaceLayer& layer = content.surfaces.at(id);
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (!actor) continue;
    const SurfaceStandIn* standIn = moving ? layer.standIn(content.standIns) : nullptr;
    const auto existing = standIns_.find(id);
    if (!standIn) {
      actor->SetVisibility(true);
      if (existing != standIns_.end()) existing->second.actor->SetVisibility(false);
      continue;
    }
    if (existing == standIns_.end() || existing->second.surfaceActor.Get() != actor ||
        existing->second.polyData.Get() != standIn->polyData.Get()) {
      if (existing != standIns_.end()) renderer_.RemoveViewProp(existing->second.actor);
      // Never the mesh's edges, which would show the stand-in's triangles as if they were the
      // mesh's. A subdivision stand-in is closed as the surface is: its shaders too. A clustered
      // one need not be closed: the whole surface's property (colour, opacity, culling, material)
      // with VTK's own lighting.
      StandInActor entry;
      if (standIn->sharesSurfaceArrays) {
        entry.actor = surfaceActor(layer, standIn->polyData);
      } else {
        entry.actor = vtkSmartPointer<vtkActor>::New();
        entry.actor->SetMapper(surfaceMapper(layer, standIn->polyData));
        entry.actor->GetProperty()->DeepCopy(actor->GetProperty());
      }
      entry.actor->GetProperty()->EdgeVisibilityOff();
      entry.actor->PickableOff();
      entry.surfaceActor = actor;
      entry.polyData = standIn->polyData;
      renderer_.AddViewProp(entry.actor);
      standIns_[id] = entry;
    }
    standIns_[id].actor->SetVisibility(true);
    if (standIn->sharesSurfaceArrays) setSurfaceUniforms(*standIns_[id].actor, layer);
    actor->SetVisibility(false);
  }
  // What the renderer will draw, read back from the actors.
  std::size_t drawn = 0;
  for (auto& [id, built] : surfaces_) {
    auto* actor = built.props.empty() ? nullptr : vtkActor::SafeDownCast(built.props.front());
    if (actor && actor->GetVisibility()) drawn += content.surfaces.at(id).mesh.triangles.size();
  }
  for (const auto& [id, standIn] : standIns_) {
    if (standIn.actor->GetVisibility()) drawn += static_cast<std::size_t>(standIn.polyData->GetNumberOfPolys());
  }
  return drawn;
}

}  // namespace ms::viz::detail
