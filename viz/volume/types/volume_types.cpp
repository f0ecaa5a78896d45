#include "viz/volume/types/volume_types.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <string>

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

bool isTiffName(const fs::path& file) {
  const std::string name = lower(file.filename().string());
  return endsWith(name, ".tif") || endsWith(name, ".tiff");
}

bool hasDicomPreamble(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char buffer[132] = {};
  if (!in.read(buffer, sizeof buffer)) return false;
  return std::string(buffer + 128, 4) == "DICM";
}

// Regular files of a folder, sorted by name.
std::vector<fs::path> sortedFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<fs::path> tiffSlicesOfFolder(const fs::path& folder) {
  std::vector<fs::path> slices = sortedFiles(folder);
  slices.erase(std::remove_if(slices.begin(), slices.end(), [](const fs::path& f) { return !isTiffName(f); }), slices.end());
  return slices;
}

VolumeFormat volumeFormatFromPath(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    for (const fs::path& file : sortedFiles(path)) {
      if (endsWith(lower(file.filename().string()), ".dcm") || hasDicomPreamble(file)) return VolumeFormat::DicomFolder;
    }
    return tiffSlicesOfFolder(path).empty() ? VolumeFormat::Unknown : VolumeFormat::TiffStackFolder;
  }
  const std::string name = lower(path.filename().string());
  if (endsWith(name, ".nii") || endsWith(name, ".nii.gz")) return VolumeFormat::Nifti;
  if (endsWith(name, ".mha") || endsWith(name, ".mhd")) return VolumeFormat::MetaImage;
  if (isTiffName(path)) return VolumeFormat::Tiff;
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

}  // namespace ms::viz
