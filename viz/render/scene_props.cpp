#include "viz/render/scene_props.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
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
#include <vtkTextProperty.h>

#include <algorithm>
#include <string>

#include "core/common/errors.h"

namespace ms::viz::detail {
namespace {

constexpr int kLookupTableColors = 256;

// Black text on light backgrounds, white on dark ones (Rec. 709 luma of the mean background).
Rgb textColorFor(const SceneContent& content) {
  Rgb mean = content.background;
  if (content.backgroundTop) {
    mean = {(mean.r + content.backgroundTop->r) / 2, (mean.g + content.backgroundTop->g) / 2,
            (mean.b + content.backgroundTop->b) / 2};
  }
  const double luma = 0.2126 * mean.r + 0.7152 * mean.g + 0.0722 * mean.b;
  return luma > 0.5 ? Rgb{0.08, 0.08, 0.10} : Rgb{0.95, 0.95, 0.95};
}

void styleText(vtkTextProperty& text, const Rgb& color, int size, bool bold) {
  text.SetColor(color.r, color.g, color.b);
  text.SetFontSize(size);
  text.SetBold(bold);
  text.SetItalic(false);
  text.SetShadow(false);
  text.SetFontFamilyToArial();
}

vtkSmartPointer<vtkActor> surfaceActor(const SurfaceEntry& surface) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(surface.polyData);
  if (surface.coloring) {
    mapper->SetLookupTable(lookupTable(surface.coloring->map, surface.rangeMin, surface.rangeMax));
    mapper->SetScalarRange(surface.rangeMin, surface.rangeMax);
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
  property->SetColor(surface.style.color.r, surface.style.color.g, surface.style.color.b);
  property->SetOpacity(surface.style.opacity);
  property->SetInterpolationToPhong();
  if (surface.style.lit) {
    property->SetAmbient(0.08);
    property->SetDiffuse(0.85);
    property->SetSpecular(0.12);
    property->SetSpecularPower(24.0);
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
  return actor;
}

vtkSmartPointer<vtkScalarBarActor> scalarBar(const SurfaceEntry& surface, const Rgb& textColor) {
  auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
  bar->SetLookupTable(lookupTable(surface.coloring->map, surface.rangeMin, surface.rangeMax));
  bar->SetTitle(surface.coloring->name.c_str());
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-#6.3g");
  bar->SetOrientationToVertical();
  bar->SetUnconstrainedFontSize(true);
  bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  bar->GetPositionCoordinate()->SetValue(0.88, 0.18);
  bar->SetWidth(0.10);
  bar->SetHeight(0.64);
  bar->SetBarRatio(0.28);
  bar->SetTextPositionToPrecedeScalarBar();
  styleText(*bar->GetTitleTextProperty(), textColor, 14, true);
  styleText(*bar->GetLabelTextProperty(), textColor, 12, false);
  return bar;
}

void addLandmarks(vtkRenderer& renderer, const SceneContent& content) {
  const auto bounds = sceneBounds(content);
  const double diagonal = bounds ? std::max(bounds->diagonal(), 1e-12) : 1.0;
  const LandmarkStyle& style = content.landmarkStyle;
  const double radius = style.radiusRelative * diagonal;
  for (const Landmark& landmark : content.landmarks) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(landmark.position.x(), landmark.position.y(), landmark.position.z());
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(24);
    sphere->SetPhiResolution(16);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(style.color.r, style.color.g, style.color.b);
    actor->GetProperty()->SetSpecular(0.3);
    actor->GetProperty()->SetSpecularPower(30.0);
    renderer.AddActor(actor);
    if (style.showLabels && !landmark.label.empty()) {
      vtkNew<vtkBillboardTextActor3D> label;
      label->SetInput(landmark.label.c_str());
      label->SetPosition(landmark.position.x(), landmark.position.y(), landmark.position.z());
      label->SetDisplayOffset(8, 8);
      styleText(*label->GetTextProperty(), {0.97, 0.97, 0.97}, 13, true);
      // A dark box keeps the label readable over light surfaces and light backgrounds alike.
      label->GetTextProperty()->SetBackgroundColor(0.08, 0.09, 0.11);
      label->GetTextProperty()->SetBackgroundOpacity(0.72);
      label->PickableOff();
      renderer.AddActor(label);
    }
  }
}

}  // namespace

vtkSmartPointer<vtkPolyData> polyDataFromMesh(const TriangleMesh& mesh) {
  const int vertexCount = mesh.vertexCount();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(vertexCount);
  for (int v = 0; v < vertexCount; ++v) points->SetPoint(v, mesh.vertices[v].data());
  vtkNew<vtkCellArray> cells;
  cells->AllocateExact(mesh.triangleCount(), 3 * static_cast<vtkIdType>(mesh.triangleCount()));
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const Triangle& triangle = mesh.triangles[t];
    vtkIdType ids[3];
    for (int k = 0; k < 3; ++k) {
      if (triangle[k] < 0 || triangle[k] >= vertexCount) {
        throw InvalidInputError("Triangle " + std::to_string(t) + " refers to vertex " + std::to_string(triangle[k]) +
                                ", but the surface has " + std::to_string(vertexCount) + " vertices.");
      }
      ids[k] = triangle[k];
    }
    cells->InsertNextCell(3, ids);
  }
  // Smooth shading from the core's area-weighted vertex normals.
  const std::vector<Vec3> normals = vertexNormals(mesh);
  vtkNew<vtkDoubleArray> normalArray;
  normalArray->SetName("Normals");
  normalArray->SetNumberOfComponents(3);
  normalArray->SetNumberOfTuples(vertexCount);
  for (int v = 0; v < vertexCount; ++v) normalArray->SetTuple(v, normals[v].data());
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(cells);
  polyData->GetPointData()->SetNormals(normalArray);
  return polyData;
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
  for (const Landmark& landmark : content.landmarks) include(landmark.position);
  return result;
}

void populateRenderer(vtkRenderer& renderer, const SceneContent& content) {
  renderer.RemoveAllViewProps();
  renderer.RemoveAllLights();
  renderer.SetBackground(content.background.r, content.background.g, content.background.b);
  if (content.backgroundTop) {
    renderer.GradientBackgroundOn();
    renderer.SetBackground2(content.backgroundTop->r, content.backgroundTop->g, content.backgroundTop->b);
  } else {
    renderer.GradientBackgroundOff();
  }
  // A key/fill/back light kit that follows the camera reads shape better than one headlight.
  vtkNew<vtkLightKit> lights;
  lights->AddLightsToRenderer(&renderer);

  const Rgb textColor = textColorFor(content);
  const SurfaceEntry* barSurface = nullptr;
  for (const auto& [id, surface] : content.surfaces) {
    if (!surface.visible) continue;
    renderer.AddActor(surfaceActor(surface));
    if (!barSurface && surface.coloring && surface.coloring->showScalarBar) barSurface = &surface;
  }
  if (barSurface) renderer.AddActor2D(scalarBar(*barSurface, textColor));
  addLandmarks(renderer, content);
}

}  // namespace ms::viz::detail
