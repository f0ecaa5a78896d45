#include "viz/volume/volume_surface.h"

#include <vtkCellArray.h>
#include <vtkCleanPolyData.h>
#include <vtkDataArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageConstantPad.h>
#include <vtkImageThreshold.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkTriangleFilter.h>
#include <vtkWindowedSincPolyDataFilter.h>

#include <sstream>
#include <string>

#include "core/common/errors.h"

namespace ms::viz {
namespace {

TriangleMesh toTriangleMesh(vtkPolyData* poly) {
  TriangleMesh mesh;
  vtkPoints* points = poly->GetPoints();
  if (points == nullptr) return mesh;
  mesh.vertices.reserve(static_cast<size_t>(points->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
    double p[3];
    points->GetPoint(i, p);
    mesh.vertices.emplace_back(p[0], p[1], p[2]);
  }
  vtkCellArray* polys = poly->GetPolys();
  vtkIdType count = 0;
  const vtkIdType* ids = nullptr;
  for (polys->InitTraversal(); polys->GetNextCell(count, ids);)
    if (count == 3) mesh.triangles.push_back({static_cast<int>(ids[0]), static_cast<int>(ids[1]), static_cast<int>(ids[2])});
  return mesh;
}

}  // namespace

ExtractedSurface extractSurface(vtkImageData* image, const SurfaceExtractionOptions& options, const Progress& progress) {
  if (image == nullptr || image->GetPointData()->GetScalars() == nullptr)
    throw InvalidInputError("The volume has no voxel values.");
  if (options.threshold && options.label)
    throw InvalidInputError("Give either a threshold or a label, not both.");
  ExtractedSurface result;
  result.volume = describeVolume(image);
  progress.step(0.0, "extracting surface");

  // A label becomes a 0/1 mask; a threshold works on the values themselves.
  vtkSmartPointer<vtkImageData> scalarImage = image;
  double outsideValue = result.volume.minValue;
  if (options.label) {
    if (*options.label < result.volume.minValue || *options.label > result.volume.maxValue)
      throw InvalidInputError("The label " + std::to_string(*options.label) + " lies outside the volume's values.");
    vtkNew<vtkImageThreshold> mask;
    mask->SetInputData(image);
    mask->ThresholdBetween(*options.label, *options.label);
    mask->SetInValue(1.0);
    mask->SetOutValue(0.0);
    mask->SetOutputScalarTypeToUnsignedChar();
    mask->Update();
    scalarImage = mask->GetOutput();
    result.isoValue = 0.5;
    result.fromLabel = true;
    outsideValue = 0.0;
  } else if (options.threshold) {
    result.isoValue = *options.threshold;
  } else {
    result.isoValue = 0.5 * (result.volume.minValue + result.volume.maxValue);
    result.thresholdGuessed = true;
  }
  if (!options.label && (result.isoValue <= result.volume.minValue || result.isoValue >= result.volume.maxValue)) {
    std::ostringstream message;
    message << "The threshold " << result.isoValue << " lies outside the volume's values (" << result.volume.minValue
            << " to " << result.volume.maxValue << "): there is no surface.";
    throw InvalidInputError(message.str());
  }

  // One voxel of "outside" around the volume, so objects touching its border still give closed surfaces.
  int extent[6];
  scalarImage->GetExtent(extent);
  vtkNew<vtkImageConstantPad> pad;
  pad->SetInputData(scalarImage);
  pad->SetOutputWholeExtent(extent[0] - 1, extent[1] + 1, extent[2] - 1, extent[3] + 1, extent[4] - 1, extent[5] + 1);
  pad->SetConstant(outsideValue);

  vtkNew<vtkFlyingEdges3D> flyingEdges;
  flyingEdges->SetInputConnection(pad->GetOutputPort());
  flyingEdges->SetValue(0, result.isoValue);
  flyingEdges->ComputeNormalsOff();
  flyingEdges->ComputeGradientsOff();
  flyingEdges->ComputeScalarsOff();
  flyingEdges->Update();
  progress.step(0.4, "extracting surface");
  result.rawVertices = static_cast<int>(flyingEdges->GetOutput()->GetNumberOfPoints());
  if (result.rawVertices == 0) throw InvalidInputError("The volume gives an empty surface at this threshold.");

  vtkNew<vtkCleanPolyData> clean;  // merges coincident points, drops degenerate cells
  clean->SetInputConnection(flyingEdges->GetOutputPort());
  clean->PointMergingOn();
  clean->SetTolerance(0.0);
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(clean->GetOutputPort());
  triangles->PassLinesOff();
  triangles->PassVertsOff();
  vtkSmartPointer<vtkPolyData> surface;
  if (options.smoothingIterations > 0) {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputConnection(triangles->GetOutputPort());
    smooth->SetNumberOfIterations(options.smoothingIterations);
    smooth->SetPassBand(options.smoothingPassBand);
    smooth->NormalizeCoordinatesOn();  // recommended for numerical stability
    smooth->BoundarySmoothingOff();
    smooth->FeatureEdgeSmoothingOff();
    smooth->NonManifoldSmoothingOn();
    smooth->Update();
    surface = smooth->GetOutput();
  } else {
    triangles->Update();
    surface = triangles->GetOutput();
  }
  progress.step(0.9, "extracting surface");
  result.mesh = toTriangleMesh(surface);
  if (result.mesh.triangles.empty()) throw InvalidInputError("The volume gives an empty surface at this threshold.");
  // Flying edges orients triangles by the gradient; the core's convention is outward (volume > 0).
  if (signedVolume(result.mesh) < 0.0)
    for (Triangle& t : result.mesh.triangles) std::swap(t[1], t[2]);
  progress.step(1.0, "extracting surface");
  return result;
}

VolumePreparationResult prepareVolume(const std::filesystem::path& path, const SurfaceExtractionOptions& extraction,
                                      const PreparationOptions& preparation, const Progress& progress) {
  VolumePreparationResult result;
  progress.step(0.0, "reading volume");
  VolumeInfo info;
  vtkSmartPointer<vtkImageData> image = readVolume(path, &info);
  result.extraction = extractSurface(image, extraction, progress.sub(0.1, 0.4));
  result.extraction.volume.format = info.format;
  result.preparation = prepareSurface(result.extraction.mesh, preparation, progress.sub(0.4, 1.0));
  return result;
}

}  // namespace ms::viz
