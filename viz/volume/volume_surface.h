#pragma once
// From a volume to a prepared surface: iso-surface at a threshold (vtkFlyingEdges3D; Schroeder,
// Maynard & Geveci 2015) or the boundary of one label (the label mask's 0.5 iso-surface), smoothed
// without shrinking by a windowed-sinc low-pass filter (Taubin, Zhang & Golub 1996, ECCV), then
// converted to ms::TriangleMesh and handed to ms::prepareSurface.
#include <filesystem>
#include <optional>

#include <vtkImageData.h>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/prepare/prepare_surface.h"
#include "viz/volume/volume_reader.h"

namespace ms::viz {

struct SurfaceExtractionOptions {
  // At most one of threshold and label. Neither: threshold halfway between the volume's minimum
  // and maximum (right for a binary mask, a guess for grey levels, reported in the result).
  std::optional<double> threshold;  // surface where the value crosses this; inside = above
  std::optional<int> label;         // surface around the voxels whose value equals this label
  int smoothingIterations = 20;     // windowed sinc; 0 disables smoothing
  double smoothingPassBand = 0.1;   // lower = smoother (VTK's range 0..2)
};

struct ExtractedSurface {
  TriangleMesh mesh;
  VolumeInfo volume;
  double isoValue = 0.0;     // the threshold used (0.5 on the label mask for a label)
  bool fromLabel = false;
  bool thresholdGuessed = false;  // neither threshold nor label was given
  int rawVertices = 0;       // straight out of flying edges, before smoothing
};

// Throws InvalidInputError when both threshold and label are given, when the label does not occur,
// or when the surface is empty (threshold outside the value range).
ExtractedSurface extractSurface(vtkImageData* image, const SurfaceExtractionOptions& options = {},
                                const Progress& progress = {});

struct VolumePreparationResult {
  ExtractedSurface extraction;
  PreparationResult preparation;  // preparation.inputReport describes the extracted surface
};

// readVolume + extractSurface + prepareSurface.
VolumePreparationResult prepareVolume(const std::filesystem::path& path, const SurfaceExtractionOptions& extraction = {},
                                      const PreparationOptions& preparation = {}, const Progress& progress = {});

}  // namespace ms::viz
