#pragma once
// Reading CT/MRI volumes through VTK: NIfTI (.nii, .nii.gz), MetaImage (.mha, .mhd), TIFF (a
// multi-page .tif/.tiff or a folder of single-page slices) and DICOM series (a folder).
#include <filesystem>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "viz/volume/types/volume_types.h"  // VolumeFormat, volumeFormatFromPath, VolumeInfo

namespace ms::viz {

// Throws FileError (missing, unreadable, unsupported) or ParseError (the reader failed, with VTK's
// message). VTK's console output is captured into the message, never printed.
vtkSmartPointer<vtkImageData> readVolume(const std::filesystem::path& path, VolumeInfo* info = nullptr);

// Fills a VolumeInfo from an image already in memory.
VolumeInfo describeVolume(vtkImageData* image);

}  // namespace ms::viz
