// The layers' data kept for VTK in place: a surface's or a line set's points, normals and morph
// endpoints wrapped as VTK arrays (no copies), their picking trees, in-place position and vector
// updates, and each surface's lookup table. scene_props.cpp builds the props that draw them.
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkIdTypeArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <string>

#include "core/common/errors.h"
#include "core/mesh/icosphere.h"
#include "core/topology/mesh_edges.h"
#include "viz/render/gpu_shaders.h"
#include "viz/render/scene_props.h"

namespace ms::viz::detail {
namespace {

constexpr int kLookupTableColors = 256;

// A double array that reads and writes `values` in place (VTK does not free it).
vtkSmartPointer<vtkDoubleArray> wrap(std::vector<Vec3>& values, const char* name) {
  auto array = vtkSmartPointer<vtkDoubleArray>::New();
  array->SetName(name);
  array->SetNumberOfComponents(3);
  array->SetArray(values.empty() ? nullptr : values.front().data(), 3 * static_cast<vtkIdType>(values.size()),
                  /*save=*/1);
  return array;
}

// Triangles on points and normals that the VTK arrays wrap in place (the vectors must outlive it
// and not move).
vtkSmartPointer<vtkCellArray> triangleCells(const std::vector<Triangle>& triangles) {
  vtkNew<vtkIdTypeArray> offsets;
  vtkNew<vtkIdTypeArray> connectivity;
  const vtkIdType count = static_cast<vtkIdType>(triangles.size());
  offsets->SetNumberOfValues(count + 1);
  connectivity->SetNumberOfValues(3 * count);
  for (vtkIdType t = 0; t < count; ++t) {
    offsets->SetValue(t, 3 * t);
    for (int k = 0; k < 3; ++k) connectivity->SetValue(3 * t + k, triangles[static_cast<std::size_t>(t)][k]);
  }
  offsets->SetValue(count, 3 * count);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

vtkSmartPointer<vtkPolyData> wrappedSurface(std::vector<Vec3>& positions, const std::vector<Triangle>& triangles,
                                            std::vector<Vec3>& normals) {
  vtkNew<vtkPoints> points;
  points->SetData(wrap(positions, "Points"));
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  polyData->SetPoints(points);
  polyData->SetPolys(triangleCells(triangles));
  polyData->GetPointData()->SetNormals(wrap(normals, "Normals"));
  return polyData;
}

// See SurfaceLayer::closedOrientation: the topology check's own edge pairing (every edge run once
// each way, no face repeating a vertex), then the sign of the enclosed volume.
int closedOrientation(const TriangleMesh& mesh) {
  if (mesh.triangles.empty()) return 0;
  if (std::any_of(mesh.triangles.begin(), mesh.triangles.end(), hasRepeatedVertex)) return 0;
  if (firstUnpairedEdge(mesh, buildMeshEdges(mesh))) return 0;
  const double volume = signedVolume(mesh);
  return volume > 0.0 ? 1 : (volume < 0.0 ? -1 : 0);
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
  layer.polyData = wrappedSurface(layer.mesh.vertices, layer.mesh.triangles, layer.normals);
  layer.lookup = lookupTable(ColorMap::Viridis, 0.0, 1.0);
  layer.closedOrientation = closedOrientation(layer.mesh);
}

namespace {
// The positions at t, and their bounding box in the same pass (a morph frame needs both: the box
// for the clipping range).
BoundingBox lerpInto(const GpuMorph& morph, double t, std::vector<Vec3>& out) {
  BoundingBox box{Vec3::Constant(std::numeric_limits<double>::infinity()), Vec3::Constant(-std::numeric_limits<double>::infinity())};
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = (1.0 - t) * morph.start[i] + t * morph.end[i];
    box.min = box.min.cwiseMin(out[i]);
    box.max = box.max.cwiseMax(out[i]);
  }
  return box;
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
  const BoundingBox box = lerpInto(*layer.morph, t, layer.mesh.vertices);  // not wrapped by VTK during the morph: nothing uploads
  layer.positionsChanged();
  if (!layer.mesh.vertices.empty()) layer.box = box;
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
  writeRibbonMorphEnd(layer.ribbons, morph->end);  // the start: the ribbons' present positions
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
  removeRibbonMorphEnd(layer.ribbons);
  writeRibbonPositions(layer.ribbons, layer.points);  // the shape at the morph's last t
  layer.morph.reset();
  ++layer.version;
}

const TriangleBvh& SurfaceLayer::pickTree() const {
  if (!bvh) bvh = std::make_unique<TriangleBvh>(mesh);
  return *bvh;
}

namespace {
// The coarsest subdivision level of `triangles` with at most `target` triangles (at least one level
// coarser), when its closed orientation is the surface's (its culling and lighting stay right).
std::optional<std::vector<Triangle>> coarserLevelFor(const TriangleMesh& mesh, int closedOrientationOfMesh, int target) {
  std::optional<std::vector<Triangle>> coarse = coarserSubdivisionTriangles(mesh.triangles);
  if (!coarse) return std::nullopt;
  while (static_cast<int>(coarse->size()) > target) {
    std::optional<std::vector<Triangle>> coarser = coarserSubdivisionTriangles(*coarse);
    if (!coarser) break;
    coarse = std::move(coarser);
  }
  TriangleMesh coarseMesh;
  coarseMesh.vertices = mesh.vertices;
  coarseMesh.triangles = *coarse;
  if (closedOrientation(coarseMesh) != closedOrientationOfMesh) return std::nullopt;
  return coarse;
}
}  // namespace

const SurfaceStandIn* SurfaceLayer::standIn(const StandInOptions& options) const {
  const int triangleCount = static_cast<int>(mesh.triangles.size());
  const int target = std::max(options.triangles, 4);
  if (!notSubdivision && triangleCount >= options.minimumTriangles / 2) {
    if (!subdivisionStandInCache || subdivisionStandInCache->clusterTarget != target) {
      subdivisionStandInCache.reset();
      if (std::optional<std::vector<Triangle>> coarse = coarserLevelFor(mesh, closedOrientation, target)) {
        auto built = std::make_unique<SurfaceStandIn>();
        built->sharesSurfaceArrays = true;
        built->clusterTarget = target;
        built->polyData = vtkSmartPointer<vtkPolyData>::New();
        built->polyData->SetPolys(triangleCells(*coarse));
        subdivisionStandInCache = std::move(built);
      } else {
        notSubdivision = true;
      }
    }
    if (subdivisionStandInCache) {
      // The surface's own arrays, shared again when any was replaced or added (a morph's ends).
      SurfaceStandIn& shared = *subdivisionStandInCache;
      if (shared.polyData->GetPoints() != polyData->GetPoints()) shared.polyData->SetPoints(polyData->GetPoints());
      if (shared.pointDataTime != polyData->GetPointData()->GetMTime()) {
        shared.polyData->GetPointData()->ShallowCopy(polyData->GetPointData());
        shared.pointDataTime = polyData->GetPointData()->GetMTime();
      }
      return &shared;
    }
  }
  if (morph || texture != nullptr || triangleCount < options.minimumTriangles) return nullptr;
  if (!standInCache || standInCache->clusterTarget != target) {
    auto built = std::make_unique<SurfaceStandIn>();
    built->clusterTarget = target;
    built->clustered = clusterVertices(mesh, target);
    built->normals = clusterNormals(built->clustered, normals);
    TriangleMesh& coarse = built->clustered.mesh;
    built->polyData = wrappedSurface(coarse.vertices, coarse.triangles, built->normals);
    standInCache = std::move(built);
  }
  // The surface's scalars, averaged per cluster when they changed since.
  auto* scalars = coloring ? vtkDoubleArray::SafeDownCast(polyData->GetPointData()->GetScalars()) : nullptr;
  vtkPointData* standInData = standInCache->polyData->GetPointData();
  if (!scalars) {
    standInData->SetScalars(nullptr);
    standInCache->scalarsTime = 0;
  } else if (scalars->GetMTime() != standInCache->scalarsTime) {
    const std::vector<double> values(scalars->GetPointer(0), scalars->GetPointer(0) + scalars->GetNumberOfValues());
    const std::vector<double> means = clusterMeans(standInCache->clustered, values);
    vtkNew<vtkDoubleArray> averaged;
    averaged->SetName(scalars->GetName());
    averaged->SetNumberOfValues(static_cast<vtkIdType>(means.size()));
    std::copy(means.begin(), means.end(), averaged->GetPointer(0));
    standInData->SetScalars(averaged);
    standInCache->scalarsTime = scalars->GetMTime();
  }
  return standInCache.get();
}

const BoundingBox& SurfaceLayer::bounds() const {
  if (!box) box = boundingBox(mesh);
  return *box;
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
  layer.positionsChanged();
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
  layer.ribbons = makeLineRibbons(lines.polylines, layer.points);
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

}  // namespace ms::viz::detail
