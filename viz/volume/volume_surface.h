#pragma once
// From a volume to a prepared surface: iso-surface at a threshold (vtkFlyingEdges3D; Schroeder,
// Maynard & Geveci 2015) or the boundary of one label (the label mask's 0.5 iso-surface), smoothed
// without shrinking by a windowed-sinc low-pass filter (Taubin, Zhang & Golub 1996, ECCV), then
// converted to ms::TriangleMesh and handed to ms::prepareSurface.
#include <filesystem>

#include <vtkImageData.h>

#include "core/common/progress.h"
#include "core/mesh/triangle_mesh.h"
#include "core/prepare/prepare_surface.h"
#include "viz/volume/types/volume_types.h"  // the option and result structs
#include "viz/volume/volume_reader.h"

namespace ms::viz {

// Throws InvalidInputError when both threshold and label are given, when the label does not occur,
// or when the surface is empty (threshold outside the value range).
ExtractedSurface extractSurface(vtkImageData* image, const SurfaceExtractionOptions& options = {},
                                const Progress& progress = {});

// readVolume + extractSurface + prepareSurface.
VolumePreparationResult prepareVolume(const std::filesystem::path& path, const SurfaceExtractionOptions& extraction = {},
                                      const PreparationOptions& preparation = {}, const Progress& progress = {});

}  // namespace ms::viz
