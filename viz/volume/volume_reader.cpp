#include "viz/volume/volume_reader.h"

#include <vtkCommand.h>
#include <vtkDICOMImageReader.h>
#include <vtkDataArray.h>
#include <vtkImageReader2.h>
#include <vtkLogger.h>
#include <vtkMetaImageReader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkPointData.h>
#include <vtkStringArray.h>
#include <vtkTIFFReader.h>

#include <string>

#include "core/common/errors.h"
#include "viz/io/vtk_output_capture.h"

namespace ms::viz {
namespace {

namespace fs = std::filesystem;

// Runs the reader with VTK's output captured; throws ParseError with VTK's message on failure.
vtkSmartPointer<vtkImageData> runReader(vtkImageReader2* reader, const fs::path& path) {
  OutputCapture capture;
  vtkNew<ErrorObserver> observer;
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->Update();
  vtkImageData* image = reader->GetOutput();
  const bool empty = image == nullptr || image->GetNumberOfPoints() == 0 || image->GetPointData()->GetScalars() == nullptr;
  if (observer->errors > 0 || empty) {
    std::string message = observer->message.empty() ? capture.text() : observer->message;
    while (!message.empty() && (message.back() == '\n' || message.back() == ' ')) message.pop_back();
    throw ParseError(path, "volume data",
                     "VTK could not read the volume" + (message.empty() ? std::string(".") : ": " + message));
  }
  vtkSmartPointer<vtkImageData> copy = vtkSmartPointer<vtkImageData>::New();
  copy->DeepCopy(image);
  return copy;
}

}  // namespace

VolumeInfo describeVolume(vtkImageData* image) {
  VolumeInfo info;
  int dims[3];
  image->GetDimensions(dims);
  double spacing[3], origin[3];
  image->GetSpacing(spacing);
  image->GetOrigin(origin);
  for (int k = 0; k < 3; ++k) {
    info.dimensions[k] = dims[k];
    info.spacing[k] = spacing[k];
    info.origin[k] = origin[k];
  }
  if (vtkDataArray* scalars = image->GetPointData()->GetScalars()) {
    double range[2];
    scalars->GetRange(range, 0);
    info.minValue = range[0];
    info.maxValue = range[1];
    info.components = scalars->GetNumberOfComponents();
  }
  return info;
}

vtkSmartPointer<vtkImageData> readVolume(const fs::path& path, VolumeInfo* info) {
  std::error_code error;
  if (!fs::exists(path, error)) throw FileError(path, "The volume does not exist.");
  const VolumeFormat format = volumeFormatFromPath(path);
  vtkSmartPointer<vtkImageData> image;
  switch (format) {
    case VolumeFormat::Nifti: {
      vtkNew<vtkNIFTIImageReader> reader;
      reader->SetFileName(path.string().c_str());
      image = runReader(reader, path);
      break;
    }
    case VolumeFormat::MetaImage: {
      vtkNew<vtkMetaImageReader> reader;
      reader->SetFileName(path.string().c_str());
      image = runReader(reader, path);
      break;
    }
    case VolumeFormat::Tiff: {
      vtkNew<vtkTIFFReader> reader;  // a multi-page TIFF is read as a stack of z slices
      reader->SetFileName(path.string().c_str());
      image = runReader(reader, path);
      break;
    }
    case VolumeFormat::TiffStackFolder: {
      vtkNew<vtkStringArray> names;
      for (const fs::path& file : tiffSlicesOfFolder(path)) names->InsertNextValue(file.string());
      vtkNew<vtkTIFFReader> reader;
      reader->SetFileNames(names);
      image = runReader(reader, path);
      break;
    }
    case VolumeFormat::DicomFolder: {
      vtkNew<vtkDICOMImageReader> reader;
      reader->SetDirectoryName(path.string().c_str());
      image = runReader(reader, path);
      break;
    }
    case VolumeFormat::Unknown:
      throw FileError(path,
                      "This is not a volume MorphoSphere reads (.nii, .nii.gz, .mha, .mhd, .tif, .tiff, or a folder "
                      "of TIFF slices or DICOM files).");
  }
  if (info) {
    *info = describeVolume(image);
    info->format = format;
  }
  return image;
}

}  // namespace ms::viz
