#pragma once
// The VTK-free part of volume import: the formats and their detection by path, and the option and
// result structs of volume preparation. Reading is in viz/volume/volume_reader.h (VTK), surface
// extraction in viz/volume/volume_surface.h (VTK); morphosphere-cli uses this header alone.
#include <array>
#include <filesystem>
#include <optional>
#include <vector>

#include "core/mesh/triangle_mesh.h"
#include "core/prepare/prepare_surface.h"

namespace ms::viz {

enum class VolumeFormat { Nifti, MetaImage, Tiff, TiffStackFolder, DicomFolder, Unknown };

// By extension; a folder is a DICOM series when it holds *.dcm files or files with the DICM
// preamble, else a TIFF stack when it holds *.tif/*.tiff files. Unknown for anything else.
VolumeFormat volumeFormatFromPath(const std::filesystem::path& path);
const char* volumeFormatName(VolumeFormat format);

// The *.tif/*.tiff files (case-insensitive) of a folder, sorted by name: the slice order of a stack.
std::vector<std::filesystem::path> tiffSlicesOfFolder(const std::filesystem::path& folder);

struct VolumeInfo {
  VolumeFormat format = VolumeFormat::Unknown;
  std::array<int, 3> dimensions{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  // mesh units per voxel (mm for CT/MRI)
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  double minValue = 0.0;
  double maxValue = 0.0;
  int components = 1;  // scalar components per voxel; only the first is used
};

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

struct VolumePreparationResult {
  ExtractedSurface extraction;
  PreparationResult preparation;  // preparation.inputReport describes the extracted surface
};

}  // namespace ms::viz
