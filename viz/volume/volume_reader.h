#pragma once
// Reading CT/MRI volumes through VTK: NIfTI (.nii, .nii.gz), MetaImage (.mha, .mhd), TIFF (a
// multi-page .tif/.tiff or a folder of single-page slices) and DICOM series (a folder).
#include <array>
#include <filesystem>
#include <string>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace ms::viz {

enum class VolumeFormat { Nifti, MetaImage, Tiff, TiffStackFolder, DicomFolder, Unknown };

// By extension; a folder is a DICOM series when it holds *.dcm files or files with the DICM
// preamble, else a TIFF stack when it holds *.tif/*.tiff files. Unknown for anything else.
VolumeFormat volumeFormatFromPath(const std::filesystem::path& path);
const char* volumeFormatName(VolumeFormat format);

struct VolumeInfo {
  VolumeFormat format = VolumeFormat::Unknown;
  std::array<int, 3> dimensions{0, 0, 0};
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  // mesh units per voxel (mm for CT/MRI)
  std::array<double, 3> origin{0.0, 0.0, 0.0};
  double minValue = 0.0;
  double maxValue = 0.0;
  int components = 1;  // scalar components per voxel; only the first is used
};

// Throws FileError (missing, unreadable, unsupported) or ParseError (the reader failed, with VTK's
// message). VTK's console output is captured into the message, never printed.
vtkSmartPointer<vtkImageData> readVolume(const std::filesystem::path& path, VolumeInfo* info = nullptr);

// Fills a VolumeInfo from an image already in memory.
VolumeInfo describeVolume(vtkImageData* image);

}  // namespace ms::viz
