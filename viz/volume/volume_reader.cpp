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

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>
#include <vector>

#include "core/common/errors.h"
#include "viz/io/vtk_output_capture.h"

namespace ms::viz {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool hasDicomPreamble(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char buffer[132] = {};
  if (!in.read(buffer, sizeof buffer)) return false;
  return std::string(buffer + 128, 4) == "DICM";
}

// Regular files of a folder, sorted by name (slice order of a TIFF stack).
std::vector<fs::path> sortedFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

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

VolumeFormat volumeFormatFromPath(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    bool tiff = false;
    for (const fs::path& file : sortedFiles(path)) {
      const std::string name = lower(file.filename().string());
      if (endsWith(name, ".dcm") || hasDicomPreamble(file)) return VolumeFormat::DicomFolder;
      if (endsWith(name, ".tif") || endsWith(name, ".tiff")) tiff = true;
    }
    return tiff ? VolumeFormat::TiffStackFolder : VolumeFormat::Unknown;
  }
  const std::string name = lower(path.filename().string());
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return VolumeFormat::Nifti;
  if (endsWith(name, ".mha") || endsWith(name, ".mhd")) return VolumeFormat::MetaImage;
  if (endsWith(name, ".tif") || endsWith(name, ".tiff")) return VolumeFormat::Tiff;
  return VolumeFormat::Unknown;
}

const char* volumeFormatName(VolumeFormat format) {
  switch (format) {
    case VolumeFormat::Nifti: return "NIfTI";
    case VolumeFormat::MetaImage: return "MetaImage";
    case VolumeFormat::Tiff: return "TIFF";
    case VolumeFormat::TiffStackFolder: return "TIFF stack";
    case VolumeFormat::DicomFolder: return "DICOM series";
    case VolumeFormat::Unknown: break;
  }
  return "unknown";
}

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
      for (const fs::path& file : sortedFiles(path)) {
        const std::string name = lower(file.filename().string());
        if (endsWith(name, ".tif") || endsWith(name, ".tiff")) names->InsertNextValue(file.string());
      }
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
