#include "viz/render/line_ribbons.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace ms::viz::detail {
namespace {

vtkSmartPointer<vtkFloatArray> vectorArray(const char* name, vtkIdType tuples) {
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetNumberOfTuples(tuples);
  return array;
}

// Vertex 4s + k of segment s = (a, b): k = 0, 1 at a, k = 2, 3 at b. Across a segment the shader
// turns "along" (towards the other endpoint) by 90 degrees, which flips between a and b, so the
// sides are +1, -1 at a and -1, +1 at b for vertices 0 and 2 (and 1 and 3) to lie on one side.
constexpr float kSide[4] = {1.0f, -1.0f, -1.0f, 1.0f};

void writeEndpoints(const std::vector<std::array<int, 2>>& segments, const std::vector<Vec3>& points, vtkFloatArray& own,
                    vtkFloatArray& other) {
  float* ownValues = own.GetPointer(0);
  float* otherValues = other.GetPointer(0);
  for (std::size_t s = 0; s < segments.size(); ++s) {
    for (int k = 0; k < 4; ++k) {
      const Vec3& here = points[static_cast<std::size_t>(segments[s][k / 2])];
      const Vec3& there = points[static_cast<std::size_t>(segments[s][1 - k / 2])];
      for (int c = 0; c < 3; ++c) {
        ownValues[3 * (4 * s + k) + c] = static_cast<float>(here[c]);
        otherValues[3 * (4 * s + k) + c] = static_cast<float>(there[c]);
      }
    }
  }
  own.Modified();
  other.Modified();
}

// VTK's own points of the ribbons, which only its bounds and culling read: the endpoints, each
// pair moved apart a thousandth of the segment's length, since VTK draws nothing of triangles that
// have no area (the shader places every vertex from its exact endpoint).
void writeVtkPoints(const std::vector<std::array<int, 2>>& segments, const std::vector<Vec3>& points, vtkPoints& vtk) {
  for (std::size_t s = 0; s < segments.size(); ++s) {
    const Vec3& a = points[static_cast<std::size_t>(segments[s][0])];
    const Vec3& b = points[static_cast<std::size_t>(segments[s][1])];
    const Vec3 along = b - a;
    Vec3 across = along.cross(Vec3::UnitX());
    if (across.squaredNorm() < 0.25 * along.squaredNorm()) across = along.cross(Vec3::UnitY());
    const Vec3 apart = across.squaredNorm() > 0.0 ? (1e-3 * along.norm() / across.norm()) * across : Vec3(1e-6, 0.0, 0.0);
    for (int k = 0; k < 4; ++k) {
      const Vec3 p = (k / 2 == 0 ? a : b) + kSide[k] * (k / 2 == 0 ? 1.0 : -1.0) * apart;
      vtk.SetPoint(static_cast<vtkIdType>(4 * s + k), p.data());
    }
  }
  vtk.Modified();
}

}  // namespace

LineRibbons makeLineRibbons(const std::vector<std::vector<int>>& polylines, const std::vector<Vec3>& points) {
  LineRibbons ribbons;
  for (const std::vector<int>& polyline : polylines) {
    for (std::size_t i = 0; i + 1 < polyline.size(); ++i) ribbons.segments.push_back({polyline[i], polyline[i + 1]});
  }
  const auto vertices = 4 * static_cast<vtkIdType>(ribbons.segments.size());
  vtkNew<vtkPoints> positions;
  positions->SetDataTypeToFloat();
  positions->SetNumberOfPoints(vertices);
  vtkNew<vtkFloatArray> sides;
  sides->SetName(kRibbonSideArray);
  sides->SetNumberOfTuples(vertices);
  vtkNew<vtkCellArray> triangles;
  for (vtkIdType s = 0; s < static_cast<vtkIdType>(ribbons.segments.size()); ++s) {
    for (int k = 0; k < 4; ++k) sides->SetValue(4 * s + k, kSide[k]);
    const vtkIdType first[3] = {4 * s, 4 * s + 1, 4 * s + 2};
    const vtkIdType second[3] = {4 * s + 1, 4 * s + 3, 4 * s + 2};
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  }
  ribbons.polyData = vtkSmartPointer<vtkPolyData>::New();
  ribbons.polyData->SetPoints(positions);
  ribbons.polyData->SetPolys(triangles);
  ribbons.polyData->GetPointData()->AddArray(vectorArray(kRibbonOwnArray, vertices));
  ribbons.polyData->GetPointData()->AddArray(vectorArray(kRibbonOtherArray, vertices));
  ribbons.polyData->GetPointData()->AddArray(sides);
  writeRibbonPositions(ribbons, points);
  return ribbons;
}

void writeRibbonPositions(LineRibbons& ribbons, const std::vector<Vec3>& points) {
  vtkPolyData& poly = *ribbons.polyData;
  writeEndpoints(ribbons.segments, points, *vtkFloatArray::SafeDownCast(poly.GetPointData()->GetArray(kRibbonOwnArray)),
                 *vtkFloatArray::SafeDownCast(poly.GetPointData()->GetArray(kRibbonOtherArray)));
  writeVtkPoints(ribbons.segments, points, *poly.GetPoints());
  poly.Modified();
}

void writeRibbonMorphEnd(LineRibbons& ribbons, const std::vector<Vec3>& end) {
  vtkPolyData& poly = *ribbons.polyData;
  const vtkIdType vertices = poly.GetNumberOfPoints();
  auto own = vectorArray(kRibbonOwnMorphEndArray, vertices);
  auto other = vectorArray(kRibbonOtherMorphEndArray, vertices);
  writeEndpoints(ribbons.segments, end, *own, *other);
  poly.GetPointData()->AddArray(own);
  poly.GetPointData()->AddArray(other);
  poly.Modified();
}

void removeRibbonMorphEnd(LineRibbons& ribbons) {
  ribbons.polyData->GetPointData()->RemoveArray(kRibbonOwnMorphEndArray);
  ribbons.polyData->GetPointData()->RemoveArray(kRibbonOtherMorphEndArray);
  ribbons.polyData->Modified();
}

}  // namespace ms::viz::detail
